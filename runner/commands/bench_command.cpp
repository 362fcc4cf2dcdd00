// gripperlab bench: the simulation benchmark (issue "speed"). One core, one line per scenario:
//   reference      the reference grasp of sim/reference_scene.hpp: the fixed 1.517 s script, grasp 0 nominal,
//                  the rest offset by up to +-3 mm in x, y and +-5 mm in z (as the peers do);
//   rotorcap-side  planned side grasps of the rotorcap in the rotor scene with the default finger, GripperLab's own
//                  protocol (kinematic approach to 3 mm before contact, early end of the close and the hold).
// With --mujoco / --ode (the reference peer programs, built by tests/bench/run_simulation_bench.sh)
// each peer runs the same reference batch right after ours, and the ratio of means is printed (the peers print
// only a mean). Ours, the peers and the rotorcap batch run in turn for --rounds rounds; each figure is the median
// over the rounds, and a ratio is taken within each round (the machine's speed drifts between minutes) before its
// median is printed. With MuJoCo, the rotorcap line is followed by its ratio to MuJoCo's reference script.
#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <map>
#include <optional>
#include <random>
#include <string>

#include "geometry/objects.hpp"
#include "runner/commands/commands.hpp"
#include "sim/grasp_planner.hpp"
#include "sim/grasp_simulator.hpp"
#include "sim/reference_scene.hpp"

namespace glab {
namespace {

struct BenchArgs {
  int grasps = 100;
  int rounds = 3;
  std::string scenario = "all";
  std::string mujoco, ode;
  bool verbose = false;
  double implicit_step = 0;  // s; 0: the default step
  double explicit_step = 0;  // s; 0: the default (implicit) step
};

// The settings a scenario runs with: its own, or the step --implicit-step or --explicit-step asks for.
SimulationSettings bench_settings(SimulationSettings s, const BenchArgs& args) {
  if (args.implicit_step > 0) {
    s.implicit = true;
    s.step = args.implicit_step;
  } else if (args.explicit_step > 0) {
    s.implicit = false;
    s.step = args.explicit_step;
  }
  return s;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

double mean_ms(const std::vector<GraspRecord>& records) {
  double sum = 0;
  for (const auto& r : records) sum += r.wall_ms;
  return records.empty() ? 0 : sum / static_cast<double>(records.size());
}

// One line per scenario: outcomes, steps, creep and penetration of the batch (the same in every round: the
// simulation is deterministic), and the timing as the median over the rounds of each round's figure.
void report(const char* name, const std::vector<std::vector<GraspRecord>>& rounds) {
  const std::vector<GraspRecord>& records = rounds.front();
  std::vector<double> steps, creep;
  std::array<std::vector<double>, 4> success_phase_steps;
  std::map<std::string, int> outcomes;
  double penetration = 0;
  int success = 0;
  for (const auto& r : records) {
    steps.push_back(static_cast<double>(r.steps));
    outcomes[outcome_name(r.outcome)]++;
    if (r.outcome == Outcome::success) {
      ++success;
      creep.push_back(r.hold_creep);
      for (std::size_t p = 0; p < 4; ++p) success_phase_steps[p].push_back(static_cast<double>(r.phase_steps[p]));
    }
    if (r.outcome != Outcome::unstable) penetration = std::max(penetration, r.max_penetration);
  }
  std::vector<double> round_median, round_mean, round_hull;
  for (const auto& batch : rounds) {
    std::vector<double> ms, hull;
    for (std::size_t i = 0; i < batch.size(); ++i) {
      ms.push_back(batch[i].wall_ms);
      if (batch[i].outcome == Outcome::success) hull.push_back(batch[i].wrench_ms);
      if (batch[i].outcome != records[i].outcome || batch[i].steps != records[i].steps)
        std::fprintf(stderr, "warning: %s grasp %zu differs between rounds (%s, %zu steps, then %s, %zu steps)\n",
                     name, i, outcome_name(records[i].outcome), records[i].steps, outcome_name(batch[i].outcome),
                     batch[i].steps);
    }
    round_median.push_back(median(ms));
    round_mean.push_back(mean_ms(batch));
    round_hull.push_back(median(hull));
  }
  std::printf("scenario=%s ms_per_grasp_median=%.1f ms_per_grasp_mean=%.1f wrench_hull_ms_median=%.1f success=%d/%zu "
              "steps_median=%.0f success_steps_median=approach:%.0f,close:%.0f,lift:%.0f,hold:%.0f creep_max_mm=%.4f "
              "penetration_max_mm=%.3f rounds=%zu outcomes=",
              name, median(round_median), median(round_mean), median(round_hull), success, records.size(),
              median(steps), median(success_phase_steps[0]), median(success_phase_steps[1]),
              median(success_phase_steps[2]), median(success_phase_steps[3]),
              creep.empty() ? 0.0 : *std::max_element(creep.begin(), creep.end()) * 1e3, penetration * 1e3,
              rounds.size());
  bool first = true;
  for (const auto& [k, v] : outcomes) {
    std::printf("%s%s:%d", first ? "" : ",", k.c_str(), v);
    first = false;
  }
  std::printf("\n");
  std::fflush(stdout);
}

// Runs a peer program and reads its "mean_ms_per_grasp=X"; negative when it did not run.
double run_peer(const std::string& program, int grasps) {
  const std::string cmd = "'" + program + "' N=" + std::to_string(grasps) + " 2>&1";
  double ms = -1;
  if (FILE* pipe = popen(cmd.c_str(), "r")) {
    char line[4096];
    while (std::fgets(line, sizeof line, pipe))
      if (const char* at = std::strstr(line, "mean_ms_per_grasp=")) ms = std::atof(at + std::strlen("mean_ms_per_grasp="));
    if (pclose(pipe) != 0) ms = -1;
  }
  return ms;
}

void run(const BenchArgs& args) {
  const std::size_t rounds = static_cast<std::size_t>(args.rounds);
  const bool reference = args.scenario == "all" || args.scenario == "reference";
  const bool rotorcap = args.scenario == "all" || args.scenario == "rotorcap-side";
  // Each scenario's simulator is built (its fields computed) only when it runs.
  const ReferenceSetup ref = reference_setup();
  std::optional<GraspSimulator> ref_sim, rotorcap_sim;
  if (reference) ref_sim.emplace(ref.scene, ref.gripper, bench_settings(ref.settings, args), 10);
  const RotorcapSideSetup setup = rotorcap_side_setup();
  GraspPlan plan;
  if (rotorcap) {
    PlannerSettings ps;
    ps.target_count = static_cast<std::size_t>(args.grasps);
    plan = plan_grasps(setup.scene, setup.gripper, setup.task, ps);
    rotorcap_sim.emplace(setup.scene, setup.gripper, bench_settings(SimulationSettings{}, args),
                         setup.task.interference_limit);
  }
  const std::vector<std::pair<const char*, std::string>> peers = {{"mujoco", args.mujoco}, {"ode", args.ode}};
  std::vector<std::vector<GraspRecord>> ref_batches, rotorcap_batches;
  std::vector<std::vector<double>> peer_ms(peers.size());  // per peer, per round
  // Each round runs ours, each peer and the rotorcap batch in turn: this machine's speed drifts by tens of percent
  // within minutes, and a ratio is only fair between figures taken in the same minute.
  for (std::size_t round = 0; round < rounds; ++round) {
    const bool verbose = args.verbose && round == 0;
    if (reference) {
      std::mt19937 rng(1);
      std::uniform_real_distribution<double> u(-1, 1);
      std::vector<GraspRecord>& records = ref_batches.emplace_back();
      for (int k = 0; k < args.grasps; ++k) {
        const double dx = k ? 0.003 * u(rng) : 0, dy = k ? 0.003 * u(rng) : 0, dz = k ? 0.005 * u(rng) : 0;
        records.push_back(ref_sim->simulate(reference_grasp(dx, dy, 0.03 + dz)));
        if (verbose)
          std::printf("  grasp %d: %s (%s) t=%.3f steps=%zu ms=%.1f\n", k, outcome_name(records.back().outcome),
                      records.back().end_reason.c_str(), records.back().sim_time, records.back().steps,
                      records.back().wall_ms);
      }
      for (std::size_t p = 0; p < peers.size(); ++p)
        if (!peers[p].second.empty()) peer_ms[p].push_back(run_peer(peers[p].second, args.grasps));
    }
    if (rotorcap) {
      std::vector<GraspRecord>& records = rotorcap_batches.emplace_back();
      for (const auto& t : plan.filtered_targets) {
        records.push_back(rotorcap_sim->simulate(setup.scene.target.X_WO * t.X_OG));
        if (verbose)
          std::printf("  grasp %llu: %s (%s) close=%.3f lift=%.3f end=%.3f steps=%zu ms=%.1f\n",
                      static_cast<unsigned long long>(t.index), outcome_name(records.back().outcome),
                      records.back().end_reason.c_str(), records.back().close_start, records.back().lift_start,
                      records.back().sim_time, records.back().steps, records.back().wall_ms);
      }
    }
  }
  if (reference) {
    report("reference", ref_batches);
    for (std::size_t p = 0; p < peers.size(); ++p) {
      const auto& [name, program] = peers[p];
      if (program.empty()) continue;
      if (std::any_of(peer_ms[p].begin(), peer_ms[p].end(), [](double ms) { return !(ms > 0); })) {
        std::printf("peer=%s unavailable (%s did not run)\n", name, program.c_str());
        continue;
      }
      // The peers simulate only; ours also takes each success's wrench hull, so the like-for-like ratio leaves it out.
      std::vector<double> ratio, ratio_without_hull, ours;
      for (std::size_t r = 0; r < rounds; ++r) {
        double hull = 0;
        for (const auto& rec : ref_batches[r]) hull += rec.wrench_ms;
        const double mean = mean_ms(ref_batches[r]);
        ours.push_back(mean);
        ratio.push_back(mean / peer_ms[p][r]);
        ratio_without_hull.push_back((mean - hull / static_cast<double>(ref_batches[r].size())) / peer_ms[p][r]);
      }
      std::printf("peer=%s ms_per_grasp_mean=%.1f gripperlab_ms_per_grasp_mean=%.1f ratio=%.2f ratio_min=%.2f "
                  "ratio_max=%.2f ratio_without_wrench_hull=%.2f rounds=%zu\n",
                  name, median(peer_ms[p]), median(ours), median(ratio),
                  *std::min_element(ratio.begin(), ratio.end()), *std::max_element(ratio.begin(), ratio.end()),
                  median(ratio_without_hull), rounds);
      std::fflush(stdout);
    }
  }
  if (rotorcap) {
    report("rotorcap-side", rotorcap_batches);
    // Our own protocol on the rotorcap against MuJoCo's reference script, ratio of means within each round.
    const std::vector<double>& mujoco = peer_ms[0];
    if (reference && !args.mujoco.empty() &&
        std::all_of(mujoco.begin(), mujoco.end(), [](double ms) { return ms > 0; })) {
      std::vector<double> ratio;
      for (std::size_t r = 0; r < rounds; ++r) ratio.push_back(mean_ms(rotorcap_batches[r]) / mujoco[r]);
      std::printf("rotorcap-side/mujoco-reference ratio=%.2f ratio_min=%.2f ratio_max=%.2f rounds=%zu\n",
                  median(ratio), *std::min_element(ratio.begin(), ratio.end()),
                  *std::max_element(ratio.begin(), ratio.end()), rounds);
    }
  }
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand("bench", "Time the grasp simulation on one core; print one line per scenario");
  cmd->add_option("-n,--grasps", args->grasps, "Grasps per scenario")->check(CLI::Range(1, 100000))->capture_default_str();
  cmd->add_option("--rounds", args->rounds,
                  "Times each batch (and each peer) runs, in turn; timings are the median over the rounds")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd->add_option("--scenario", args->scenario, "all, reference or rotorcap-side")
      ->check(CLI::IsMember({"all", "reference", "rotorcap-side"}))
      ->capture_default_str();
  cmd->add_option("--mujoco", args->mujoco, "The MuJoCo peer program (grasp_mj) to run on the reference batch");
  cmd->add_option("--ode", args->ode, "The ODE peer program (grasp_ode) to run on the reference batch");
  cmd->add_flag("--verbose", args->verbose, "One line per grasp");
  auto* implicit = cmd->add_option("--implicit-step", args->implicit_step,
                                   "Run ours with the linearly implicit step at this step (s), instead of 1.5 ms")
                       ->check(CLI::Range(1e-5, 5e-3));
  cmd->add_option("--explicit-step", args->explicit_step,
                  "Run ours with the explicit step (semi-explicit Euler, sub-stepped) at this step (s), e.g. 5e-4 as "
                  "before gripperlab-sim-22")
      ->check(CLI::Range(1e-5, 5e-3))
      ->excludes(implicit);
  cmd->callback([args] { run(*args); });
}

}  // namespace glab
