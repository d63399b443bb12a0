#include "vsclab/studies/output_files.h"

#include <fmt/format.h>

#include <fstream>
#include <stdexcept>

namespace vsclab {

void write_file_atomic(const std::filesystem::path& path, const std::string& content) {
  std::filesystem::path part = path;
  part += ".part";
  std::error_code ec;
  {
    std::ofstream os(part, std::ios::binary);
    os << content;
    if (!os) {
      os.close();
      std::filesystem::remove(part, ec);
      throw std::runtime_error(fmt::format("cannot write {}", part.string()));
    }
  }
  std::filesystem::rename(part, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(part, ignored);
    throw std::runtime_error(fmt::format("cannot write {}: {}", path.string(), ec.message()));
  }
}

void create_output_folder(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!ec) return;
  std::string why = ec.message();
  std::error_code ignored;
  for (fs::path p = dir.parent_path(); !p.empty(); p = p.parent_path()) {
    if (fs::exists(p, ignored) && !fs::is_directory(p, ignored)) {
      why = fmt::format("{} is a file, not a folder", p.string());
      break;
    }
    if (p == p.parent_path()) break;
  }
  throw std::runtime_error(
      fmt::format("cannot create the output folder {}: {}", dir.string(), why));
}

}  // namespace vsclab
