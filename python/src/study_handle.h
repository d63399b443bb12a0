#pragma once
/// \file study_handle.h
/// A loaded study as the Python module holds it: the validated study and where it came from,
/// so that `analyze` and `tune` (which read a study file) can read the same one.

#include <filesystem>
#include <string>
#include <vector>

#include "vsclab/studies/study_config.h"

namespace vsclab::python {

struct StudyHandle {
  PreparedStudy study;
  std::string file;               ///< the study file's absolute path; "" for a study given as text
  std::string text;               ///< the text of a study given as text
  std::string source_name;        ///< what messages call a study given as text
  std::vector<std::string> sets;  ///< the overrides it was loaded with
};

/// A temporary folder, removed with what it holds when the object goes.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// The study file of `h`: its own, or its text written to `<tmp>/<name>.toml`.
std::string study_file(const StudyHandle& h, const TempDir& tmp);

}  // namespace vsclab::python
