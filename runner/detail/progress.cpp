#include "runner/detail/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace glab {

ProgressLine::ProgressLine(bool enabled)
    : tty_(enabled && ::isatty(STDERR_FILENO) != 0), start_(std::chrono::steady_clock::now()) {}

double ProgressLine::seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::string ProgressLine::rate_and_eta(std::size_t done, std::size_t total, double rate_count) const {
  const double rate = rate_count / std::max(seconds(), 1e-9);
  const double left = static_cast<double>(total > done ? total - done : 0);
  char buf[160];
  if (rate > 0)
    std::snprintf(buf, sizeof buf, "%zu/%zu, %.1f/s, ETA %.0f s", done, total, rate, left / rate);
  else
    std::snprintf(buf, sizeof buf, "%zu/%zu, ETA -", done, total);
  return buf;
}

void ProgressLine::draw(const std::string& text) {
  if (!tty_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  std::fprintf(stderr, "\r%s   ", text.c_str());
  drawn_ = true;
}

void ProgressLine::log(const std::string& line) {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::fprintf(stderr, "%s%s\n", tty_ && drawn_ ? "\n" : "", line.c_str());
  drawn_ = false;
}

void ProgressLine::finish() {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (tty_ && drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
}

}  // namespace glab
