#pragma once
/// \file study.h
/// A study: a set of runs (closed loops and their settings), figures and a report, read from
/// a TOML file. Loading validates everything — every key, value, component name, size and
/// period — and builds every simulator before anything runs, so a bad study fails with exit 2
/// and leaves no files. The file format is documented in docs/study-files.md.

#include <filesystem>
#include <string>
#include <vector>

#include "vsclab/core/catalog.h"
#include "vsclab/core/simulator.h"
#include "vsclab/studies/loop_builder.h"
#include "vsclab/studies/study_config.h"

namespace vsclab {

/// Reads and validates a study file. `overrides` are "KEY=VALUE" strings as given to
/// `vsclab run --set` (KEY: defaults.<key>, all.<key> or <run name>.<key>). Throws ConfigError
/// naming the file (or the override), the line, the key, the value and the rule.
PreparedStudy load_study(const std::filesystem::path& file, const Catalog& catalog,
                         const std::vector<std::string>& overrides = {});

/// The same from the text of a study file; `source_name` stands for the file in messages.
PreparedStudy load_study_text(const std::string& text, const std::string& source_name,
                              const Catalog& catalog,
                              const std::vector<std::string>& overrides = {});

/// The plug-in files a study asks for (`[study] plugins = [...]`), resolved relative to the study
/// file's folder; empty if there are none or the file cannot be read (load_study reports that).
/// load_study does not load them: the caller does, into the catalog it then passes (the CLI
/// does this before load_study).
std::vector<std::filesystem::path> study_plugins(const std::filesystem::path& file);

/// One of study_plugins(): its path, the value as the file writes it, and where the file writes
/// it ("study.toml:3:12"), for a message about that plug-in.
struct StudyPlugin {
  std::filesystem::path path;
  std::string written;
  std::string where;
};
std::vector<StudyPlugin> study_plugin_entries(const std::filesystem::path& file);

}  // namespace vsclab
