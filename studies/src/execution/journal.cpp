#include "vsclab/studies/journal.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace vsclab {

Journal::Journal(const std::filesystem::path& dir, int rank)
    : path_(dir / fmt::format("runs-{}.jsonl", rank)) {
  std::filesystem::create_directories(dir);
  // A line cut short by a kill must stay a line of its own (read() skips it), not swallow the
  // first record appended now.
  bool cut = false;
  {
    std::ifstream is(path_, std::ios::binary | std::ios::ate);
    if (is && is.tellg() > 0) {
      is.seekg(-1, std::ios::end);
      cut = is.get() != '\n';
    }
  }
  os_.open(path_, std::ios::binary | std::ios::app);
  if (!os_)
    throw std::runtime_error(
        fmt::format("cannot open the journal {} for appending", path_.string()));
  if (cut) os_ << '\n' << std::flush;
}

void Journal::append(const std::string& line) {
  std::lock_guard<std::mutex> lock(mutex_);
  os_ << line;
  os_.flush();
  if (!os_)
    throw std::runtime_error(fmt::format("cannot append to the journal {}", path_.string()));
}

std::map<std::size_t, CaseRecord> Journal::read(const std::filesystem::path& dir,
                                                std::size_t* skipped) {
  std::map<std::size_t, CaseRecord> out;
  std::size_t bad = 0;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return out;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".jsonl") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    std::ifstream is(f, std::ios::binary);
    std::string line;
    while (std::getline(is, line)) {
      if (is.eof()) {  // no newline: a line cut short
        ++bad;
        break;
      }
      auto r = parse_case_record(line);
      if (!r) {
        ++bad;
        continue;
      }
      const std::size_t i = r->index;
      out.insert_or_assign(i, std::move(*r));
    }
  }
  if (skipped) *skipped = bad;
  return out;
}

}  // namespace vsclab
