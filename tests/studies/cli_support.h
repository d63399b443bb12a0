#pragma once
// Helpers of the study tests that run the vsclab CLI and look at the files it writes.

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace vsclab_test {

/// The whole content of a file ("" if it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

/// An empty folder <tmp>/vsclab_<suite>_<what>_<pid>.
inline std::filesystem::path scratch(const std::string& suite, const std::string& what) {
  const auto d = std::filesystem::temp_directory_path() / ("vsclab_" + suite + "_" + what + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

/// Runs `vsclab <args>` with stderr merged into stdout; returns the exit code (-1 if killed).
inline int run_cli(const std::string& args, std::string* out = nullptr) {
  FILE* p = popen((std::string(VSCLAB_CLI) + " " + args + " 2>&1").c_str(), "r");
  std::string text;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) text += buf.data();
  const int status = pclose(p);
  if (out) *out = text;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct CliResult {
  int code;
  std::string out;
};

/// run_cli's exit code and output together.
inline CliResult cli(const std::string& args) {
  CliResult r;
  r.code = run_cli(args, &r.out);
  return r;
}

}  // namespace vsclab_test
