// Simulation benchmark (not a test): one line per scenario, medians, one core.
//   scenario=reference     the reference grasp of ../shared/reference/physics-measurements.md: a 48-segment cylinder
//                          (r 20 mm, h 60 mm, 0.1 kg), box fingers 100 x 20 x 25 mm at 30 N, opening 60 mm, the full
//                          1.517 s script; grasp 0 nominal, the rest offset by +-3 mm (x, y) and +-5 mm (z).
//   scenario=rotorcap-side planned side grasps of the rotorcap with the default finger, GripperLab's protocol
//                          (kinematic approach to 3 mm before contact, early end of close and hold).
// Usage: simulation_bench [N=100] [scenario=all|reference|rotorcap-side] [peer=PATH/grasp_mj]
// tests/bench/run_simulation_bench.sh builds the MuJoCo peer from ../shared when libmujoco-dev is installed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <random>
#include <string>

#include "geometry/objects.hpp"
#include "sim/grasp_planner.hpp"
#include "sim/grasp_simulator.hpp"
#include "sim/reference_scene.hpp"

namespace {

using namespace glab;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

void report(const char* name, const std::vector<GraspRecord>& records) {
  std::vector<double> ms, steps, slip, hull;
  std::map<std::string, int> outcomes;
  double pen = 0;
  int success = 0;
  for (const auto& r : records) {
    ms.push_back(r.wall_ms);
    hull.push_back(r.wrench_ms);
    steps.push_back(static_cast<double>(r.steps));
    outcomes[outcome_name(r.outcome)]++;
    success += r.outcome == Outcome::success;
    if (r.outcome == Outcome::success) slip.push_back(r.hold_creep);
    pen = std::max(pen, r.max_penetration);
  }
  const double creep = slip.empty() ? 0 : *std::max_element(slip.begin(), slip.end());
  std::printf("scenario=%s ms_per_grasp_median=%.1f (wrench hull %.1f) success=%d/%zu steps_median=%.0f "
              "creep_max_mm=%.4f penetration_max_mm=%.3f outcomes=",
              name, median(ms), median(hull), success, records.size(), median(steps), creep * 1e3, pen * 1e3);
  for (const auto& [k, v] : outcomes) std::printf("%s:%d,", k.c_str(), v);
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::map<std::string, std::string> args;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto eq = a.find('=');
    if (eq != std::string::npos) args[a.substr(0, eq)] = a.substr(eq + 1);
  }
  const int n = args.count("N") ? std::atoi(args["N"].c_str()) : 100;
  const std::string which = args.count("scenario") ? args["scenario"] : "all";

  if (which == "all" || which == "reference") {
    ReferenceSetup ref = reference_setup();
    const Scene& scene = ref.scene;
    const Gripper& g = ref.gripper;
    SimulationSettings& s = ref.settings;
    if (args.count("step")) s.step = std::atof(args["step"].c_str());
    if (args.count("k")) s.finger_object.stiffness = std::atof(args["k"].c_str());
    if (args.count("c")) s.finger_object.dissipation = std::atof(args["c"].c_str());
    if (args.count("spacing")) s.sample_spacing = std::atof(args["spacing"].c_str());
    const GraspSimulator sim(scene, g, s, 10);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<GraspRecord> records;
    for (int k = 0; k < n; ++k) {
      const double dx = k ? 0.003 * u(rng) : 0, dy = k ? 0.003 * u(rng) : 0, dz = k ? 0.005 * u(rng) : 0;
      const Eigen::Isometry3d X_WG = reference_grasp(dx, dy, 0.03 + dz);
      records.push_back(sim.simulate(X_WG));
      if (args.count("verbose"))
        std::printf("  grasp %d: %s (%s) t=%.3f steps=%zu slip=%.5f lift=%.4f pen=%.3fmm contacts=%zu ms=%.1f\n", k,
                    outcome_name(records.back().outcome), records.back().end_reason.c_str(), records.back().sim_time,
                    records.back().steps, records.back().slip, records.back().lift_gain,
                    records.back().max_penetration * 1e3, records.back().object_contacts.size(), records.back().wall_ms);
    }
    report("reference", records);
    // The MuJoCo peer in the same run (peer=PATH to its grasp_mj, built from ../shared/peers/mujoco-ode).
    if (args.count("peer")) {
      const std::string cmd = args["peer"] + " N=" + std::to_string(n) + " 2>&1";
      double peer_ms = -1;
      if (FILE* pipe = popen(cmd.c_str(), "r")) {
        char line[4096];
        while (std::fgets(line, sizeof line, pipe))
          if (const char* at = std::strstr(line, "mean_ms_per_grasp=")) peer_ms = std::atof(at + 18);
        pclose(pipe);
      }
      std::vector<double> ms;
      for (const auto& r : records) ms.push_back(r.wall_ms);
      double mean = 0;
      for (double m : ms) mean += m / static_cast<double>(ms.size());
      if (peer_ms > 0)
        std::printf("peer=mujoco ms_per_grasp_mean=%.1f gripperlab_ms_per_grasp_mean=%.1f ratio=%.2f\n", peer_ms, mean,
                    mean / peer_ms);
      else
        std::printf("peer=mujoco unavailable (%s did not run)\n", args["peer"].c_str());
    }
  }
  if (which == "all" || which == "rotorcap-side") {
    SceneObject cap;
    cap.name = "rotorcap";
    cap.mesh = std::make_shared<const TriangleMesh>(resolve_object("rotorcap").mesh);
    const Scene scene = builtin_scene("rotor", cap);
    const Gripper g;
    PlannerSettings ps;
    ps.target_count = static_cast<std::size_t>(n);
    const GraspPlan plan = plan_grasps(scene, g, builtin_task("side"), ps);
    const GraspSimulator sim(scene, g, SimulationSettings{}, 10);
    std::vector<GraspRecord> records;
    for (const auto& t : plan.filtered_targets) {
      records.push_back(sim.simulate(scene.target.X_WO * t.X_OG));
      if (args.count("verbose"))
        std::printf("  grasp %llu: %s (%s) close=%.3f lift=%.3f hold=%.3f end=%.3f steps=%zu ms=%.1f\n",
                    static_cast<unsigned long long>(t.index), outcome_name(records.back().outcome),
                    records.back().end_reason.c_str(), records.back().close_start, records.back().lift_start,
                    records.back().hold_start, records.back().sim_time, records.back().steps, records.back().wall_ms);
    }
    report("rotorcap-side", records);
  }
  return 0;
}
