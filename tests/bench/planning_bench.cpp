// Planning benchmark (not a test): prints one line per scenario, medians over repeated runs, one thread.
//   scenario=plan-rotorcap-side  planning until 1,000 filtered targets on the rotorcap, side task, default finger
//   scenario=filter-100k         the greedy filter over 100,000 grasp poses clustered like a cylinder's grasps
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>

#include "geometry/objects.hpp"
#include "sim/grasp_planner.hpp"

namespace {

template <typename Fn>
double median_seconds(int runs, Fn&& fn) {
  std::vector<double> t;
  for (int i = 0; i < runs; ++i) {
    const auto start = std::chrono::steady_clock::now();
    fn();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  using namespace glab;
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;

  SceneObject rotorcap;
  rotorcap.name = "rotorcap";
  rotorcap.mesh = std::make_shared<const TriangleMesh>(resolve_object("rotorcap").mesh);
  const Scene scene = builtin_scene("rotor", rotorcap);
  PlannerSettings settings;
  settings.target_count = 1000;
  settings.threads = 1;
  GraspPlan plan;
  const double plan_s = median_seconds(runs, [&] { plan = plan_grasps(scene, Gripper{}, builtin_task("side"), settings); });
  std::printf("scenario=plan-rotorcap-side filtered_targets=%zu targets=%zu samples=%zu tries=%zu threads=1 "
              "seconds_median=%.3f runs=%d\n",
              plan.stats.filtered_targets, plan.stats.targets, plan.stats.samples, plan.stats.tries, plan_s, runs);

  // Grasp centres of a cylinder lie near its axis: 100,000 poses within 2 mm of a 115 mm segment, random rotations.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Eigen::Isometry3d> poses(100000);
  std::vector<double> quality(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    poses[i] = Eigen::Isometry3d::Identity();
    poses[i].translation() << 0.004 * (u(rng) - 0.5), 0.004 * (u(rng) - 0.5), 0.115 * u(rng);
    poses[i].linear() =
        Eigen::Quaterniond(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5).normalized().toRotationMatrix();
    quality[i] = u(rng);
  }
  std::size_t kept = 0;
  const double filter_s = median_seconds(runs, [&] { kept = filter_grasps(poses, quality, FilterSettings{}).size(); });
  std::printf("scenario=filter-100k samples=%zu kept=%zu threads=1 seconds_median=%.3f runs=%d\n", poses.size(), kept,
              filter_s, runs);
  return 0;
}
