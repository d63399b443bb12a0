#pragma once
/// \file output_files.h
/// Writing the files of a study's output folder so that a reader never sees half a file: each
/// is written under a temporary name and renamed when complete (a rename within one folder is
/// atomic), so an interrupted study leaves complete files or none.

#include <filesystem>
#include <string>

namespace vsclab {

/// Writes `content` to "<path>.part" and renames it to `path` when complete. Throws
/// std::runtime_error naming the file if it cannot be written.
void write_file_atomic(const std::filesystem::path& path, const std::string& content);

/// Creates the output folder `dir` and its parents. Throws std::runtime_error naming the folder
/// and why it cannot be made: the part of its path that is a file, or the system's reason.
void create_output_folder(const std::filesystem::path& dir);

/// Throws create_output_folder's error where a part of `dir`'s path is a file, without creating
/// anything: for a command that writes its folder only at its end (`vsclab analyze`).
void check_output_folder(const std::filesystem::path& dir);

}  // namespace vsclab
