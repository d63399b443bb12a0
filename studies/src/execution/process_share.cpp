#include "execution/process_share.h"

#include <fmt/format.h>

#include <stdexcept>

namespace vsclab {

std::vector<std::size_t> share_of(const std::vector<std::optional<CaseRecord>>& records,
                                  const CaseTransport& tp) {
  const auto size = static_cast<std::size_t>(tp.size());
  const auto rank = static_cast<std::size_t>(tp.rank());
  std::vector<std::size_t> mine;
  std::size_t k = 0;  // position among the runs still to do
  for (std::size_t i = 0; i < records.size(); ++i)
    if (!records[i] && k++ % size == rank) mine.push_back(i);
  return mine;
}

namespace {

/// Puts the record lines `text` (from rank `from`; -1: from rank 0's broadcast) into `records`.
void put_records(const std::string& text, int from,
                 std::vector<std::optional<CaseRecord>>& records) {
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    std::optional<CaseRecord> rec = parse_case_record(text.substr(pos, end - pos + 1));
    if (!rec || rec->index >= records.size())
      throw std::runtime_error(
          from < 0 ? std::string("vsclab: a malformed run record broadcast by rank 0")
                   : fmt::format("vsclab: a malformed run record from rank {}", from));
    const std::size_t i = rec->index;
    records[i] = std::move(*rec);
    pos = end + 1;
  }
}

}  // namespace

void gather_records(CaseTransport& tp, const std::string& lines,
                    std::vector<std::optional<CaseRecord>>& records) {
  const std::vector<std::string> gathered = tp.gather(lines);
  for (std::size_t r = 1; r < gathered.size(); ++r)
    put_records(gathered[r], static_cast<int>(r), records);
}

void share_records(CaseTransport& tp, const std::string& lines,
                   std::vector<std::optional<CaseRecord>>& records) {
  if (tp.size() == 1) return;  // this process's records are all there are
  std::string all;
  for (const std::string& text : tp.gather(lines)) all += text;
  put_records(tp.broadcast(all), -1, records);
}

}  // namespace vsclab
