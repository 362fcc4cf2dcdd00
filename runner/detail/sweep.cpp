#include "runner/detail/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/errors.hpp"
#include "sim/grasp_batch.hpp"
#include "sim/quality_indices.hpp"

namespace glab {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

Eigen::Isometry3d offset_pose(const std::vector<OffsetAxis>& axes, const std::vector<double>& values) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (std::size_t k = 0; k < axes.size(); ++k) {
    const std::string& name = axes[k].axis;
    const double value = values[k];
    if (name == "x") X.translation().x() += value;
    else if (name == "y") X.translation().y() += value;
    else if (name == "z") X.translation().z() += value;
    else if (name == "roll") X.rotate(Eigen::AngleAxisd(value * kDeg, Eigen::Vector3d::UnitZ()));
    else if (name == "yaw") X.rotate(Eigen::AngleAxisd(value * kDeg, Eigen::Vector3d::UnitX()));
  }
  return X;
}

}  // namespace

OffsetAxis parse_offset_axis(const std::string& text) {
  OffsetAxis a;
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t at; (at = text.find(':', start)) != std::string::npos; start = at + 1)
    parts.push_back(text.substr(start, at - start));
  parts.push_back(text.substr(start));
  if (parts.size() != 4) throw InputError("'" + text + "': expected NAME:FROM:TO:STEP, e.g. x:0:0.035:0.001");
  a.axis = parts[0];
  if (a.axis != "x" && a.axis != "y" && a.axis != "z" && a.axis != "roll" && a.axis != "yaw")
    throw InputError("'" + text + "': unknown axis '" + a.axis + "' (x, y, z in m; roll, yaw in degrees)");
  double* v[3] = {&a.from, &a.to, &a.step};
  for (std::size_t i = 0; i < 3; ++i) {
    char* end = nullptr;
    *v[i] = std::strtod(parts[i + 1].c_str(), &end);
    if (parts[i + 1].empty() || *end != '\0' || !std::isfinite(*v[i]))
      throw InputError("'" + text + "': '" + parts[i + 1] + "' is not a number");
  }
  if (!(a.step > 0)) throw InputError("'" + text + "': the step must be > 0");
  if (a.to < a.from) throw InputError("'" + text + "': TO must not be below FROM");
  if ((a.to - a.from) / a.step > 100000) throw InputError("'" + text + "': more than 100,000 steps");
  return a;
}

SweepResult run_sweep(const LoadedContext& ctx, const std::vector<OffsetAxis>& axes, int threads,
                      const std::function<void(std::size_t, std::size_t)>& progress) {
  if (axes.empty() || axes.size() > 2) throw InputError("sweep offsets: give one or two axes");
  if (axes.size() == 2 && axes[0].axis == axes[1].axis) throw InputError("sweep offsets: the two axes are the same");
  SweepResult r;
  for (double a : offset_values(axes[0])) {
    if (axes.size() == 1) r.offsets.push_back({a});
    else
      for (double b : offset_values(axes[1])) r.offsets.push_back({a, b});
  }
  const Eigen::Isometry3d X_WG0 = ctx.scene.target.X_WO * ctx.nominal_X_OG;
  std::vector<Eigen::Isometry3d> poses = {X_WG0};  // grasp 0 is the nominal one
  for (const auto& o : r.offsets) poses.push_back(X_WG0 * offset_pose(axes, o));
  const GraspSimulator simulator(ctx.scene, ctx.gripper, SimulationSettings{}, ctx.task.interference_limit);
  r.records = simulate_grasps(simulator, poses, threads, progress, &r.representatives);

  // The aligned pose: the pose model of the nominal grasp's outcome (or the largest).
  std::vector<Eigen::Isometry3d> before, after;
  std::vector<std::size_t> success_of;
  for (std::size_t i = 0; i < r.records.size(); ++i)
    if (r.records[i].outcome == Outcome::success) {
      before.push_back(r.records[i].X_GO_before);
      after.push_back(r.records[i].X_GO_after);
      success_of.push_back(i);
    }
  AlignmentSettings as;
  as.min_members = 1;
  const std::vector<PoseModel> models = find_pose_models(before, after, as).models;
  const PoseModel* aligned = models.empty() ? nullptr : &models.front();
  for (const PoseModel& m : models)
    for (std::size_t k : m.members)
      if (success_of[k] == 0) aligned = &m;
  r.classes.resize(r.records.size());
  for (std::size_t i = 0; i < r.records.size(); ++i) r.classes[i] = outcome_name(r.records[i].outcome);
  if (aligned) {
    std::vector<char> in(r.records.size(), 0);
    for (std::size_t k : aligned->members) in[success_of[k]] = 1;
    for (std::size_t i = 0; i < r.records.size(); ++i)
      if (r.records[i].outcome == Outcome::success) r.classes[i] = in[i] ? "aligned" : "misaligned";
  }
  for (std::size_t i = 1; i < r.records.size(); ++i) r.counts[r.classes[i]]++;
  return r;
}

std::optional<SweepTransition> first_not_aligned(const SweepResult& r) {
  if (r.offsets.empty() || r.offsets.front().size() != 1) return std::nullopt;
  std::vector<std::size_t> order(r.offsets.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return r.offsets[a][0] < r.offsets[b][0]; });
  std::size_t start = 0;
  for (std::size_t k = 1; k < order.size(); ++k)
    if (std::abs(r.offsets[order[k]][0]) < std::abs(r.offsets[order[start]][0])) start = k;
  for (std::size_t k = start; k < order.size(); ++k) {
    const std::size_t i = order[k] + 1;  // records[0] is the nominal grasp
    if (r.classes[i] != "aligned")
      return SweepTransition{r.offsets[order[k]][0], r.classes[i], outcome_name(r.records[i].outcome),
                             r.records[i].end_reason};
  }
  return std::nullopt;
}

}  // namespace glab
