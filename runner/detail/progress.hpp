// Internal to runner: the progress of a long job on stderr. On a terminal, one line rewritten in place with what is
// done of the total, the rate and the time left; in a log (stderr not a terminal), nothing but what a caller logs.
#pragma once

#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace glab {

// The line itself, shared by every progress display; thread-safe.
class ProgressLine {
 public:
  explicit ProgressLine(bool enabled = true);
  bool on_terminal() const { return tty_; }
  double seconds() const;
  // "<done>/<total>, <rate>/s, ETA <n> s" of `done` of `total` in the time since construction.
  std::string rate_and_eta(std::size_t done, std::size_t total, double rate_count) const;
  void draw(const std::string& text);   // on a terminal only
  void log(const std::string& line);    // its own line, on a terminal or not
  void finish();                        // ends a drawn line

 private:
  bool tty_;
  bool drawn_ = false;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_;
};

// A command's progress: "<what> done/total, rate/s, ETA".
class Progress {
 public:
  explicit Progress(std::string what) : what_(std::move(what)) {}
  void operator()(std::size_t done, std::size_t total) {
    if (line_.on_terminal()) line_.draw(what_ + " " + line_.rate_and_eta(done, total, static_cast<double>(done)));
  }
  void finish() { line_.finish(); }

 private:
  std::string what_;
  ProgressLine line_;
};

}  // namespace glab
