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

namespace {
/// The first part of `dir`'s path (itself included) that exists and is not a folder; empty if
/// there is none.
std::filesystem::path file_in_the_way(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ignored;
  for (fs::path p = dir; !p.empty(); p = p.parent_path()) {
    if (fs::exists(p, ignored)) return fs::is_directory(p, ignored) ? fs::path() : p;
    if (p == p.parent_path()) break;
  }
  return {};
}

[[noreturn]] void throw_cannot_create(const std::filesystem::path& dir, const std::string& why) {
  throw std::runtime_error(
      fmt::format("cannot create the output folder {}: {}", dir.string(), why));
}
}  // namespace

void create_output_folder(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!ec) return;
  const std::filesystem::path file = file_in_the_way(dir);
  throw_cannot_create(
      dir, file.empty() ? ec.message() : fmt::format("{} is a file, not a folder", file.string()));
}

void check_output_folder(const std::filesystem::path& dir) {
  const std::filesystem::path file = file_in_the_way(dir);
  if (!file.empty())
    throw_cannot_create(dir, fmt::format("{} is a file, not a folder", file.string()));
}

}  // namespace vsclab
