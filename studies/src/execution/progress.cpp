#include "vsclab/studies/progress.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>

namespace vsclab {

Progress::Progress(bool enabled, std::string label, std::size_t total, std::size_t done,
                   std::FILE* out)
    : enabled_(enabled),
      label_(std::move(label)),
      total_(total),
      done_(done),
      resumed_(done),
      out_(out),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void Progress::step(bool failed) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  if (failed) ++failed_;
  draw(false);
}

void Progress::set_note(std::string note) {
  std::lock_guard<std::mutex> lock(mutex_);
  note_ = std::move(note);
}

void Progress::advance(std::size_t n) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  done_ += n;
  draw(false);
}

void Progress::clear() {
  if (!enabled_ || !shown_) return;
  fmt::print(out_, "\r\033[K");
  std::fflush(out_);
  shown_ = false;
}

void Progress::finish() {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  draw(true);
  fmt::print(out_, "\n");
  std::fflush(out_);
  shown_ = false;
}

void Progress::draw(bool force) {
  const auto now = std::chrono::steady_clock::now();
  if (!force && shown_ && now - last_ < std::chrono::milliseconds(250) && done_ != total_) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const std::size_t fresh = done_ - resumed_;
  const double rate = elapsed > 0 ? static_cast<double>(fresh) / elapsed : 0.0;
  std::string eta = "ETA --";
  if (rate > 0 && done_ < total_) {
    const double s = static_cast<double>(total_ - done_) / rate;
    eta = s < 100 ? fmt::format("ETA {:.0f} s", s)
                  : fmt::format("ETA {:.0f} min {:02.0f} s", std::floor(s / 60), std::fmod(s, 60));
  } else if (done_ == total_) {
    eta = fmt::format("done in {:.1f} s", elapsed);
  }
  fmt::print(
      out_, "\r\033[K{}: {}/{} {} ({:.0f} %)  {:.1f} {}/s  {}{}{}{}", label_, done_, total_, unit_,
      total_ ? 100.0 * static_cast<double>(done_) / static_cast<double>(total_) : 100.0, rate,
      unit_, eta, failed_ ? fmt::format("  {} failed", failed_) : "",
      resumed_ ? fmt::format("  ({} resumed)", resumed_) : "", note_.empty() ? "" : "  " + note_);
  std::fflush(out_);
  shown_ = true;
}

bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

}  // namespace vsclab
