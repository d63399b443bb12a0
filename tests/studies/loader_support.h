#pragma once
// Helpers of the study tests that load a study from text in process, named "s.toml" in
// messages: the loaded study, the message of the error it gives, and where a piece of its text
// is (the file:line:col the loader names).

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "vsclab/core/error.h"
#include "vsclab/studies/builtin.h"
#include "vsclab/studies/study.h"

namespace vsclab_test {

/// The study of `text` with the built-in catalog and the `--set` overrides `sets`.
inline vsclab::PreparedStudy load(const std::string& text,
                                  const std::vector<std::string>& sets = {}) {
  return vsclab::load_study_text(text, "s.toml", vsclab::builtin_catalog(), sets);
}

/// The message of the ConfigError that loading gives ("" if it loads).
inline std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    load(text, sets);
  } catch (const vsclab::ConfigError& e) {
    return e.what();
  }
  return "";
}

/// "s.toml:<line>:<col>" of the first occurrence of `needle` in `text` (both from 1).
inline std::string at(const std::string& text, const std::string& needle) {
  const std::size_t pos = text.find(needle);
  EXPECT_NE(pos, std::string::npos) << needle;
  const std::size_t line_start =
      text.rfind('\n', pos) == std::string::npos ? 0 : text.rfind('\n', pos) + 1;
  std::size_t line = 1;
  for (std::size_t i = 0; i < pos; ++i) line += text[i] == '\n';
  return fmt::format("s.toml:{}:{}", line, pos - line_start + 1);
}

}  // namespace vsclab_test
