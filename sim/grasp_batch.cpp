#include "sim/grasp_batch.hpp"

#include <algorithm>
#include <atomic>
#include <thread>

namespace glab {

std::vector<GraspRecord> simulate_grasps(const GraspSimulator& simulator, const std::vector<Eigen::Isometry3d>& X_WG,
                                         int threads, const std::function<void(std::size_t, std::size_t)>& progress) {
  std::vector<GraspRecord> records(X_WG.size());
  std::atomic<std::size_t> next{0}, done{0};
  auto work = [&] {
    for (std::size_t i = next++; i < X_WG.size(); i = next++) {
      records[i] = simulator.simulate(X_WG[i]);
      const std::size_t d = ++done;
      if (progress) progress(d, X_WG.size());
    }
  };
  std::vector<std::thread> pool;
  const int n = std::max(1, std::min<int>(threads, static_cast<int>(X_WG.size())));
  for (int t = 1; t < n; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  return records;
}

}  // namespace glab
