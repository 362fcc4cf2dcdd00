#include "sim/grasp_batch.hpp"

#include <atomic>

#include "sim/parallel.hpp"

namespace glab {

std::vector<GraspRecord> simulate_grasps(const GraspSimulator& simulator, const std::vector<Eigen::Isometry3d>& X_WG,
                                         int threads, const std::function<void(std::size_t, std::size_t)>& progress) {
  std::vector<GraspRecord> records(X_WG.size());
  std::atomic<std::size_t> done{0};
  parallel_for(X_WG.size(), threads, [&](std::size_t i) {
    records[i] = simulator.simulate(X_WG[i]);
    const std::size_t d = ++done;
    if (progress) progress(d, X_WG.size());
  });
  return records;
}

}  // namespace glab
