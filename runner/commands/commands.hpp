// Internal to runner: each subcommand registers its options and its action on the top-level app.
#pragma once

#include <CLI/CLI.hpp>
#include <fstream>
#include <string>

#include <vector>

#include "geometry/finger.hpp"
#include "geometry/mesh_repair.hpp"
#include "geometry/scene.hpp"
#include "sim/grasp_planner.hpp"

namespace glab {

void add_finger_command(CLI::App& app);
void add_mesh_info_command(CLI::App& app);
void add_plan_command(CLI::App& app);
void add_simulate_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_evaluate_command(CLI::App& app);
void add_optimize_command(CLI::App& app);
void add_slice_command(CLI::App& app);
void add_sweep_command(CLI::App& app);
// run, export, merge, report, compare; `exit_code` receives run's status (1 when a cell failed).
void add_run_commands(CLI::App& app, int& exit_code);

// --design FILE and --set NAME=VALUE, shared by every command that takes a finger design.
struct DesignArgs {
  std::string file;
  std::vector<std::string> overrides;
};
void add_design_options(CLI::App& cmd, DesignArgs& args);
FingerDesign resolve_design(const DesignArgs& args);  // validated

// --object, --unit, --task, --scene, the design options, the nominal grasp and the molded baseline: a task context,
// shared by every command that plans or simulates.
struct ContextArgs {
  std::string object, unit = "m", task = "all", scene = "auto";
  DesignArgs design;
  std::vector<double> grasp;  // nominal TCP in the object frame: x y z (m) roll pitch yaw (degrees)
  bool molded = false;
  double mould_opening = 0.002;  // m
};
struct LoadedContext {
  std::string object_name;
  Scene scene;
  Task task;
  Gripper gripper;  // with the molded fingers when asked
  // The nominal grasp (TCP in the object frame): --grasp, or on the object's bounding-box centre, approaching along
  // world +y and closing along world x.
  Eigen::Isometry3d nominal_X_OG = Eigen::Isometry3d::Identity();
};
void add_context_options(CLI::App& cmd, ContextArgs& args);
LoadedContext load_context(const ContextArgs& args);  // throws InputError

// When the planner ran out of tries before `requested` filtered targets: one warning line on stderr saying how many it
// found and why most candidates were rejected (plan and simulate).
void warn_if_plan_short(const PlanStats& s, std::size_t requested, const Gripper& gripper);

// An output file opened for writing, its folder made first (as `run` makes its --out folder); InputError naming the
// path when it cannot be.
std::ofstream open_output_file(const std::string& path);

// Prints "warning: SOURCE: ..." lines for a repair report, on stderr.
void print_mesh_warnings(const std::string& source, const RepairReport& report);

}  // namespace glab
