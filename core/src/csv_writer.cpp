#include "vsclab/core/csv_writer.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>

#include "vsclab/core/error.h"

namespace vsclab {

CsvWriter::CsvWriter(std::filesystem::path path) : path_(std::move(path)), part_(path_) {
  part_ += ".part";
  buffer_.reserve(1 << 16);
}

CsvWriter::~CsvWriter() {
  if (file_) {
    std::fclose(file_);
    std::error_code ec;
    std::filesystem::remove(part_, ec);
  }
}

void CsvWriter::begin(const std::vector<std::string>& columns) {
  file_ = std::fopen(part_.c_str(), "wb");
  if (!file_)
    throw std::runtime_error(
        fmt::format("cannot write {}: {}", part_.string(), std::strerror(errno)));
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i) buffer_ += ',';
    buffer_ += columns[i];
  }
  buffer_ += '\n';
}

void CsvWriter::row(ConstSpan values) {
  auto out = std::back_inserter(buffer_);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) buffer_ += ',';
    fmt::format_to(out, "{}", values[i]);  // shortest round-trip representation
  }
  buffer_ += '\n';
  ++rows_;
  if (buffer_.size() > (1 << 16) - 1024) flush_buffer();
}

void CsvWriter::flush_buffer() {
  if (!buffer_.empty() && std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size())
    throw std::runtime_error(
        fmt::format("cannot write {}: {}", part_.string(), std::strerror(errno)));
  buffer_.clear();
}

void CsvWriter::abort() {
  if (!file_) return;
  std::fclose(file_);
  file_ = nullptr;
  std::error_code ec;
  std::filesystem::remove(part_, ec);
}

void CsvWriter::end() {
  if (!file_) return;
  flush_buffer();
  const bool ok = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok) throw std::runtime_error(fmt::format("cannot close {}", part_.string()));
  std::filesystem::rename(part_, path_);
}

}  // namespace vsclab
