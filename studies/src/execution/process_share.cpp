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

void gather_records(CaseTransport& tp, const std::string& lines,
                    std::vector<std::optional<CaseRecord>>& records) {
  const std::vector<std::string> gathered = tp.gather(lines);
  for (std::size_t r = 1; r < gathered.size(); ++r) {
    const std::string& text = gathered[r];
    std::size_t pos = 0;
    while (pos < text.size()) {
      const std::size_t end = text.find('\n', pos);
      std::optional<CaseRecord> rec = parse_case_record(text.substr(pos, end - pos + 1));
      if (!rec || rec->index >= records.size())
        throw std::runtime_error(fmt::format("vsclab: a malformed run record from rank {}", r));
      const std::size_t i = rec->index;
      records[i] = std::move(*rec);
      pos = end + 1;
    }
  }
}

}  // namespace vsclab
