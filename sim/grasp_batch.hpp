// Many grasps on a pool of threads. Grasp i is simulated from its own pose only (no shared mutable state, no
// randomness), and records are stored by index, so the results are bit-identical for any thread count.
#pragma once

#include <functional>
#include <vector>

#include "sim/grasp_simulator.hpp"

namespace glab {

// `progress(done, total)` is called from worker threads after each grasp (may be empty).
std::vector<GraspRecord> simulate_grasps(const GraspSimulator& simulator, const std::vector<Eigen::Isometry3d>& X_WG,
                                         int threads,
                                         const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace glab
