#pragma once
// Helpers of the study tests that run the vsclab CLI and look at the files it writes.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace vsclab_test {

/// The whole content of a file ("" if it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

/// The rows of a CSV file (its header first), each split at its commas ({} for a missing file).
inline std::vector<std::vector<std::string>> csv_rows(const std::filesystem::path& file) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(slurp(file));
  for (std::string line; std::getline(in, line);) {
    rows.emplace_back();
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) rows.back().push_back(cell);
  }
  return rows;
}

/// The scratch folders this test process made, removed when it exits if none of its tests
/// failed. They are kept when one failed (its messages name the files), and always when the
/// environment sets VSCLAB_KEEP_SCRATCH. Only the process that made them removes them: a
/// forked child that exits normally does not.
class ScratchFolders {
 public:
  static ScratchFolders& instance() {
    ::testing::UnitTest::GetInstance();  // constructed first, so destroyed after this
    static ScratchFolders folders;
    return folders;
  }
  void add(const std::filesystem::path& d) { made_.push_back(d); }
  ScratchFolders(const ScratchFolders&) = delete;
  ScratchFolders& operator=(const ScratchFolders&) = delete;
  ~ScratchFolders() {
    if (::getpid() != owner_ || std::getenv("VSCLAB_KEEP_SCRATCH") ||
        ::testing::UnitTest::GetInstance()->Failed())
      return;
    for (const auto& d : made_) {
      std::error_code ec;
      std::filesystem::remove_all(d, ec);
    }
  }

 private:
  ScratchFolders() = default;
  pid_t owner_ = ::getpid();
  std::vector<std::filesystem::path> made_;
};

/// An empty folder <tmp>/vsclab_<suite>_<what>_<pid>, removed at the end of the process
/// (ScratchFolders).
inline std::filesystem::path scratch(const std::string& suite, const std::string& what) {
  const auto d = std::filesystem::temp_directory_path() /
                 ("vsclab_" + suite + "_" + what + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  ScratchFolders::instance().add(d);
  return d;
}

/// Runs `<program> <args>` with stderr merged into stdout; returns the exit code (-1 if
/// killed).
inline int run_program(const std::string& program, const std::string& args,
                       std::string* out = nullptr) {
  FILE* p = popen((program + " " + args + " 2>&1").c_str(), "r");
  std::string text;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) text += buf.data();
  const int status = pclose(p);
  if (out) *out = text;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// Runs `vsclab <args>` (see run_program).
inline int run_cli(const std::string& args, std::string* out = nullptr) {
  return run_program(VSCLAB_CLI, args, out);
}

struct CliResult {
  int code;
  std::string out;
};

/// run_program's exit code and output together.
inline CliResult program_result(const std::string& program, const std::string& args) {
  CliResult r;
  r.code = run_program(program, args, &r.out);
  return r;
}

/// The same for `vsclab <args>`.
inline CliResult cli(const std::string& args) { return program_result(VSCLAB_CLI, args); }

}  // namespace vsclab_test
