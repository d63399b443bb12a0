#include "study_handle.h"

#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace vsclab::python {

TempDir::TempDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "vsclab-py-XXXXXX").string();
  if (!mkdtemp(pattern.data()))
    throw std::runtime_error("vsclab: cannot create a temporary folder from " + pattern);
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::string study_file(const StudyHandle& h, const TempDir& tmp) {
  if (!h.file.empty()) return h.file;
  const std::filesystem::path file = tmp.path() / (h.study.study.name + ".toml");
  std::ofstream out(file);
  out << h.text;
  if (!out.flush()) throw std::runtime_error("vsclab: cannot write " + file.string());
  return file.string();
}

}  // namespace vsclab::python
