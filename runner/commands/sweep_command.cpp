// gripperlab sweep: a design's success space under offsets of one nominal grasp (paper Section 5.5, Table 2,
// Figs. 19 and 22). The nominal grasp is the context's (--grasp; commands.hpp gives the default). Offsets are
// applied in the grasp frame G: x (the
// closing axis), y, z (the approach), and the rotations the paper names roll (about z) and yaw (about x), over
// each axis's range and step; two axes make a grid. Each grasp is classified as the paper does:
//   aligned     success with the object in the design's aligned pose: the pose model (sim/quality_indices.hpp)
//               the nominal grasp's outcome belongs to, or the largest one when the nominal grasp failed;
//   misaligned  success, but the object held in another pose;
//   otherwise   the failure mode (missed, dropped, slipped, collision, interference, unstable).
// Writes a CSV (offsets in m and degrees, outcome, class) and prints the share of each class.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <numbers>

#include "geometry/errors.hpp"
#include "runner/commands/evaluation_io.hpp"
#include "sim/grasp_batch.hpp"

namespace glab {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

struct SweepAxis {
  std::string name;
  double from = 0, to = 0, step = 0;
};

struct SweepArgs {
  ContextArgs context;
  int threads = 0;
  std::vector<std::string> axes;
  std::string out = "out/sweep.csv";
  bool json = false;
};

SweepAxis parse_axis(const std::string& text) {
  // NAME:FROM:TO:STEP, lengths in m, angles in degrees
  SweepAxis a;
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t at; (at = text.find(':', start)) != std::string::npos; start = at + 1)
    parts.push_back(text.substr(start, at - start));
  parts.push_back(text.substr(start));
  if (parts.size() != 4) throw InputError("--offset '" + text + "': expected NAME:FROM:TO:STEP, e.g. x:0:0.035:0.001");
  a.name = parts[0];
  if (a.name != "x" && a.name != "y" && a.name != "z" && a.name != "roll" && a.name != "yaw")
    throw InputError("--offset '" + text + "': unknown axis '" + a.name + "' (x, y, z in m; roll, yaw in degrees)");
  double* v[3] = {&a.from, &a.to, &a.step};
  for (int i = 0; i < 3; ++i) {
    char* end = nullptr;
    *v[i] = std::strtod(parts[static_cast<std::size_t>(i) + 1].c_str(), &end);
    if (parts[static_cast<std::size_t>(i) + 1].empty() || *end != '\0' || !std::isfinite(*v[i]))
      throw InputError("--offset '" + text + "': '" + parts[static_cast<std::size_t>(i) + 1] + "' is not a number");
  }
  if (!(a.step > 0)) throw InputError("--offset '" + text + "': the step must be > 0");
  if (a.to < a.from) throw InputError("--offset '" + text + "': TO must not be below FROM");
  if ((a.to - a.from) / a.step > 100000) throw InputError("--offset '" + text + "': more than 100,000 steps");
  return a;
}

std::vector<double> values_of(const SweepAxis& a) {
  std::vector<double> v;
  const long n = std::lround(std::floor((a.to - a.from) / a.step + 1e-9));
  for (long i = 0; i <= n; ++i) v.push_back(a.from + a.step * static_cast<double>(i));
  return v;
}

Eigen::Isometry3d offset_pose(const std::vector<std::pair<const SweepAxis*, double>>& offsets) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (const auto& [axis, value] : offsets) {
    if (axis->name == "x") X.translation().x() += value;
    else if (axis->name == "y") X.translation().y() += value;
    else if (axis->name == "z") X.translation().z() += value;
    else if (axis->name == "roll") X.rotate(Eigen::AngleAxisd(value * kDeg, Eigen::Vector3d::UnitZ()));
    else if (axis->name == "yaw") X.rotate(Eigen::AngleAxisd(value * kDeg, Eigen::Vector3d::UnitX()));
  }
  return X;
}

void run(const SweepArgs& args) {
  const LoadedContext ctx = load_context(args.context);
  if (args.axes.empty() || args.axes.size() > 2) throw InputError("--offset: give one or two axes");
  std::vector<SweepAxis> axes;
  for (const auto& t : args.axes) axes.push_back(parse_axis(t));
  if (axes.size() == 2 && axes[0].name == axes[1].name) throw InputError("--offset: the two axes are the same");

  const Eigen::Isometry3d X_WG0 = ctx.scene.target.X_WO * ctx.nominal_X_OG;

  std::vector<std::vector<double>> grid;  // per grasp, the offset values (user units)
  for (double a : values_of(axes[0])) {
    if (axes.size() == 1) grid.push_back({a});
    else
      for (double b : values_of(axes[1])) grid.push_back({a, b});
  }
  std::vector<Eigen::Isometry3d> poses = {X_WG0};  // grasp 0 is the nominal one
  for (const auto& g : grid) {
    std::vector<std::pair<const SweepAxis*, double>> offsets;
    for (std::size_t k = 0; k < axes.size(); ++k) offsets.push_back({&axes[k], g[k]});
    poses.push_back(X_WG0 * offset_pose(offsets));
  }
  const GraspSimulator simulator(ctx.scene, ctx.gripper, SimulationSettings{}, ctx.task.interference_limit);
  Progress progress("swept grasps");
  const auto records = simulate_grasps(simulator, poses, resolve_threads(args.threads),
                                       [&](std::size_t done, std::size_t total) { progress(done, total); });
  progress.finish();

  // The aligned pose: the pose model of the nominal grasp's outcome (or the largest).
  std::vector<Eigen::Isometry3d> before, after;
  std::vector<std::size_t> success_of;
  for (std::size_t i = 0; i < records.size(); ++i)
    if (records[i].outcome == Outcome::success) {
      before.push_back(records[i].X_GO_before);
      after.push_back(records[i].X_GO_after);
      success_of.push_back(i);
    }
  AlignmentSettings as;
  as.min_members = 1;
  const std::vector<PoseModel> models = find_pose_models(before, after, as);
  const PoseModel* aligned = models.empty() ? nullptr : &models.front();
  for (const PoseModel& m : models)
    for (std::size_t k : m.members)
      if (success_of[k] == 0) aligned = &m;
  std::vector<std::string> cls(records.size());
  for (std::size_t i = 0; i < records.size(); ++i) cls[i] = outcome_name(records[i].outcome);
  if (aligned) {
    std::vector<char> in(records.size(), 0);
    for (std::size_t k : aligned->members) in[success_of[k]] = 1;
    for (std::size_t i = 0; i < records.size(); ++i)
      if (records[i].outcome == Outcome::success) cls[i] = in[i] ? "aligned" : "misaligned";
  }

  std::ofstream csv(args.out);
  if (!csv) throw InputError(args.out + ": cannot open for writing");
  for (const auto& a : axes) csv << a.name << (a.name == "roll" || a.name == "yaw" ? "_deg," : "_m,");
  csv << "outcome,class,end_reason\n";
  std::map<std::string, std::size_t> counts;
  for (std::size_t i = 1; i < records.size(); ++i) {
    for (double v : grid[i - 1]) csv << v << ",";
    csv << outcome_name(records[i].outcome) << "," << cls[i] << ",\"" << records[i].end_reason << "\"\n";
    counts[cls[i]]++;
  }
  const double n = static_cast<double>(grid.size());
  nlohmann::json summary = {{"nominal", {{"outcome", outcome_name(records[0].outcome)}, {"class", cls[0]}}},
                            {"grasps", grid.size()},
                            {"csv", args.out}};
  for (const auto& [k, v] : counts) summary["classes"][k] = {{"count", v}, {"share", static_cast<double>(v) / n}};
  if (args.json) {
    std::cout << summary.dump(2) << "\n";
    return;
  }
  std::printf("nominal grasp: %s (%s); %zu offset grasps:\n", outcome_name(records[0].outcome), cls[0].c_str(),
              grid.size());
  for (const auto& [k, v] : counts) std::printf("  %-13s %6zu  %5.1f %%\n", k.c_str(), v, 100.0 * static_cast<double>(v) / n);
  std::printf("wrote %s\n", args.out.c_str());
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand("sweep", "A design's success space under offsets of a nominal grasp "
                                              "(aligned, misaligned, or the failure mode)");
  add_context_options(*cmd, args->context);
  cmd->add_option("--offset", args->axes, "AXIS:FROM:TO:STEP (axes x, y, z in m; roll, yaw in degrees); once or twice")
      ->required();
  cmd->add_option("--threads", args->threads, "Worker threads (0: one per core); results do not depend on it")
      ->capture_default_str()
      ->check(CLI::Range(0, 256));
  cmd->add_option("--out", args->out, "CSV file")->capture_default_str();
  cmd->add_flag("--json", args->json, "Print the summary as JSON");
  cmd->callback([args] { run(*args); });
}

}  // namespace glab
