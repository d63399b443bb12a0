#pragma once
/// \file csv_writer.h
/// Streams rows to a CSV file. Values are written in the shortest form that reads back to the
/// same double, so files are lossless and byte-identical for identical runs. The file is written
/// under "<path>.part" and renamed to <path> by end(): a file with the final name is complete.

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "vsclab/core/signal_sink.h"

namespace vsclab {

class CsvWriter final : public SignalSink {
 public:
  explicit CsvWriter(std::filesystem::path path);
  ~CsvWriter() override;  ///< removes the partial file if end() was never called
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  void begin(const std::vector<std::string>& columns) override;
  void row(ConstSpan values) override;
  void end() override;
  void abort() override;  ///< closes and removes the partial file
  const std::filesystem::path& path() const { return path_; }
  std::size_t rows() const { return rows_; }

 private:
  void flush_buffer();
  std::filesystem::path path_, part_;
  std::FILE* file_ = nullptr;
  std::string buffer_;
  std::size_t rows_ = 0;
};

}  // namespace vsclab
