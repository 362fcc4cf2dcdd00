// Internal to runner: a batch's progress, cells and grasps done of the shard's total.
#pragma once

#include <algorithm>
#include <mutex>
#include <string>

#include "runner/detail/progress.hpp"

namespace glab {

// Cells and grasps done of the shard's total: a line rewritten in place on a terminal; otherwise one log line per
// finished cell.
class BatchProgress {
 public:
  BatchProgress(std::size_t cells, std::size_t grasps, bool enabled)
      : cells_(cells), grasps_(grasps), line_(enabled), log_(enabled && !line_.on_terminal()) {}
  void grasps_done(std::size_t planned_done, std::size_t simulated) {  // from worker threads too
    const std::lock_guard<std::mutex> lock(mutex_);
    done_grasps_ = std::max(done_grasps_, planned_done);
    simulated_ = simulated;
    draw();
  }
  void cell_finished(const std::string& label, const std::string& status) {
    const std::lock_guard<std::mutex> lock(mutex_);
    ++done_cells_;
    if (log_) {
      std::string line = "[";  // appended, not chained with +: GCC 12's -Wrestrict misfires on the chain here
      line.append(std::to_string(done_cells_)).append("/").append(std::to_string(cells_)).append("] ");
      line.append(label).append(": ").append(status);
      line_.log(line);
    }
    draw();
  }
  void finish() { line_.finish(); }
  void warn(const std::string& line) { line_.log(line); }  // always shown, on its own line

 private:
  void draw() {
    if (line_.on_terminal())
      line_.draw("cells " + std::to_string(done_cells_) + "/" + std::to_string(cells_) + ", grasps " +
                 line_.rate_and_eta(done_grasps_, grasps_, static_cast<double>(simulated_)));
  }
  std::size_t cells_, grasps_, done_cells_ = 0, done_grasps_ = 0, simulated_ = 0;
  ProgressLine line_;
  bool log_;
  std::mutex mutex_;
};

}  // namespace glab
