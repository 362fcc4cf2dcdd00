#include "sim/evaluation.hpp"

#include <chrono>

#include "geometry/finger_mount.hpp"
#include "sim/grasp_batch.hpp"
#include "sim/random.hpp"

namespace glab {

Eigen::Isometry3d pose_perturbation(const Task& task, std::uint64_t seed, std::uint64_t index) {
  GraspRng rng(seed ^ 0x5065727475726241ull, index);  // "PerturbA": its own stream, apart from the planner's
  auto draw = [&](double spread) {
    return task.distribution == Task::Distribution::uniform ? rng.uniform(-spread, spread) : spread * rng.normal();
  };
  Eigen::Vector3d t, r;
  for (int k = 0; k < 3; ++k) t[k] = draw(task.position_spread);
  for (int k = 0; k < 3; ++k) r[k] = draw(task.angle_spread);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = t;
  if (r.norm() > 0) X.linear() = Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix();
  return X;
}

Evaluation evaluate_design(const Scene& scene, const Gripper& gripper, const Task& task, const EvaluationSettings& s) {
  const auto start = std::chrono::steady_clock::now();
  Evaluation e;
  e.design = gripper.design;
  e.feasibility = evaluate_feasibility(
      gripper.design, gripper.custom_fingers ? gripper.custom_fingers->right_F : make_finger_mesh(gripper.design),
      s.limits, gripper.custom_fingers ? 0.0 : mount_volume(gripper.design, gripper.body.mount));

  PlannerSettings ps;
  ps.target_count = s.grasps;
  ps.seed = s.seed;
  ps.threads = s.threads;
  GraspPlan plan = plan_grasps(scene, gripper, task, ps);
  e.plan = plan.stats;
  e.targets = std::move(plan.filtered_targets);

  const GraspSimulator simulator(scene, gripper, s.simulation, task.interference_limit);
  std::vector<Eigen::Isometry3d> poses;
  for (const auto& g : e.targets) poses.push_back(scene.target.X_WO * g.X_OG);
  // Progress counts the first round against an estimate of both (the second round is at most as large).
  const std::size_t first = poses.size();
  auto report = [&](std::size_t offset, std::size_t total) {
    return [&s, offset, total](std::size_t done, std::size_t) {
      if (s.progress) s.progress(offset + done, total);
    };
  };
  e.records = simulate_grasps(simulator, poses, s.threads, report(0, s.robustness ? 2 * first : first),
                              s.keyframes ? &e.representatives : nullptr);

  if (s.robustness) {
    for (std::size_t i = 0; i < e.records.size(); ++i)
      if (e.records[i].outcome == Outcome::success) {
        e.perturbed_of.push_back(i);
        e.perturbed_X_WG.push_back(poses[i] * pose_perturbation(task, s.seed, e.targets[i].index));
      }
    const std::size_t total = first + e.perturbed_X_WG.size();
    e.perturbed = simulate_grasps(simulator, e.perturbed_X_WG, s.threads, report(first, total));
  }

  IndexInputs in;
  in.grasps = e.records;
  in.perturbed = e.perturbed;
  in.filtered_samples = e.plan.filtered_samples;
  in.friction = scene.friction.finger_object;
  in.V = e.feasibility.V;
  in.zeta = e.feasibility.zeta;
  in.alignment = s.alignment;
  in.alignment.seed = s.seed;
  in.seed = s.seed;
  in.threads = s.threads;
  e.indices = compute_indices(in, s.weights);
  e.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return e;
}

}  // namespace glab
