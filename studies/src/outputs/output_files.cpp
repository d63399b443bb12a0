#include "vsclab/studies/output_files.h"

#include <fmt/format.h>

#include <fstream>
#include <stdexcept>

namespace vsclab {

void write_file_atomic(const std::filesystem::path& path, const std::string& content) {
  std::filesystem::path part = path;
  part += ".part";
  {
    std::ofstream os(part, std::ios::binary);
    os << content;
    if (!os) throw std::runtime_error(fmt::format("cannot write {}", part.string()));
  }
  std::filesystem::rename(part, path);
}

}  // namespace vsclab
