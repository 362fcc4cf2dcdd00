// Grasp planning for a parallel gripper (paper Section 3.1): antipodal sampling, verification, filtering.
//
// 1. Sampling: an area-weighted surface point p1 with outward normal n1; a ray from it into the object along -n1,
//    tilted at random by up to `ray_jitter`, finds the opposite surface p2, n2 where it leaves the object. The pair
//    is kept when the normals are 130..230 deg apart and the width |p2 - p1| fits the jaw opening
//    [jawdist, jawdist + stroke]. The grasp (TCP) pose: at the midpoint (eq. 1), x along p2 - p1, a random roll
//    about x. Only poses whose approach (TCP z in W) the task allows join the samples.
// 2. Verification: the open gripper (base and both fingers at full opening) at the pose must not touch the target
//    or any fixed obstacle (table included). Samples that pass are targets; the others stay samples (coverage).
//    Movable neighbours are left to the simulation's interference check.
// 3. Filtering: the greedy filter of eqs. 2-3 over targets and over samples, quality = antipodality -n1.n2.
// Sampling runs until the filtered targets reach `target_count` or `max_tries` surface points are spent. Each
// surface point i draws from its own generator seeded from (seed, i) and results are merged in index order, so the
// sets are identical for any thread count.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/scene.hpp"
#include "sim/grasp_filter.hpp"

namespace glab {

enum class Rejection { ray_missed, normals_not_opposed, too_narrow, too_wide, approach, count };
const char* rejection_name(Rejection r);

struct Grasp {
  std::uint64_t index = 0;  // the surface sample it came from: seeds everything random about it
  Eigen::Isometry3d X_OG = Eigen::Isometry3d::Identity();  // TCP pose in the object frame
  Eigen::Vector3d p1_O, p2_O, n1_O, n2_O;                  // contacts and outward normals
  double width = 0;                                        // m
  double quality = 0;                                      // -n1 . n2
  bool collides = false;                                   // verification failed: a sample, not a target
};

struct PlannerSettings {
  std::size_t target_count = 100;  // filtered targets wanted
  std::size_t max_tries = 0;       // surface points; 0 = 25,000 + 100 per target
  std::uint64_t seed = 1;
  int threads = 1;
  double min_normal_angle = 2.2689280275926285;  // rad (130 deg); the rule is angle(n1, n2) in [130, 230] deg
  double ray_jitter = 0.1;                       // rad
  FilterSettings filter;
};

struct PlanStats {
  std::size_t tries = 0;  // surface points drawn
  std::array<std::size_t, static_cast<int>(Rejection::count)> rejected{};
  std::size_t samples = 0, targets = 0, collisions = 0;
  std::size_t filtered_samples = 0, filtered_targets = 0;
  bool budget_exhausted = false;
  std::string dominant_rejection() const;  // the most frequent reason, or collision
};

struct GraspPlan {
  std::vector<Grasp> samples;           // every sample (targets included), in index order
  std::vector<Grasp> filtered_samples;  // in filter order
  std::vector<Grasp> filtered_targets;  // in filter order, at most target_count
  PlanStats stats;
};

GraspPlan plan_grasps(const Scene& scene, const Gripper& gripper, const Task& task, const PlannerSettings& settings);

}  // namespace glab
