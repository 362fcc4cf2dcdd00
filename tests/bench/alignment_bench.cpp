// The cost of the alignment index and its bootstrap (sim/pose_models.hpp, sim/quality_indices.cpp) at 1,000
// grasps: the poses of three pose families and a uniform background (tests/sim/pose_family_mixtures.hpp), every
// grasp a success, 400 resamples. Prints the median of 7 runs of compute_indices and of the fit alone.
//   usage: alignment_bench [GRASPS]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "../sim/pose_family_mixtures.hpp"
#include "sim/quality_indices.hpp"

int main(int argc, char** argv) {
  using namespace glab;
  const std::size_t grasps = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 1000;
  std::vector<test::Family> families = test::two_families();
  test::Family third;
  third.share = 0.2;
  third.p_GO = Eigen::Vector3d(0, 6e-3, 0);
  third.after_mm = third.after_deg = 0.8;
  families[0].share = 0.4;
  families[1].share = 0.3;
  families.push_back(third);  // and 10 % background
  const test::Mixture m(families, grasps, 1);
  IndexInputs in;
  for (std::size_t i = 0; i < grasps; ++i) {
    GraspRecord r;
    r.outcome = Outcome::success;
    r.X_GO_before = m.before[i];
    r.X_GO_after = m.after[i];
    in.grasps.push_back(r);
  }
  auto median_seconds = [](auto&& run) {
    std::vector<double> s;
    for (int k = 0; k < 7; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      run();
      s.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(s.begin(), s.end());
    return s[3];
  };
  Indices x;
  const double all = median_seconds([&] { x = compute_indices(in, Weights{}); });
  const double fit = median_seconds([&] { find_pose_models(m.before, m.after, in.alignment); });
  std::printf("alignment_bench: %zu grasps, %zu families, A %.4f [%.4f, %.4f] (true %.4f)\n", grasps,
              x.pose_models.size(), x.A.value, x.A.low, x.A.high, m.true_alignment());
  std::printf("  compute_indices (A's fit and %d resamples, W's bootstrap): %.3f s median of 7\n", in.bootstrap, all);
  std::printf("  the fit alone: %.4f s median of 7\n", fit);
}
