// Internal to runner: each subcommand registers its options and its action on the top-level app.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include <vector>

#include "geometry/finger.hpp"
#include "geometry/mesh_repair.hpp"
#include "geometry/scene.hpp"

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

// --design FILE and --set NAME=VALUE, shared by every command that takes a finger design.
struct DesignArgs {
  std::string file;
  std::vector<std::string> overrides;
};
void add_design_options(CLI::App& cmd, DesignArgs& args);
FingerDesign resolve_design(const DesignArgs& args);  // validated

// --object, --unit, --task, --scene and the design options: a task context, shared by plan and simulate.
struct ContextArgs {
  std::string object, unit = "m", task = "all", scene = "auto";
  DesignArgs design;
};
struct LoadedContext {
  std::string object_name;
  Scene scene;
  Task task;
  Gripper gripper;
};
void add_context_options(CLI::App& cmd, ContextArgs& args);
LoadedContext load_context(const ContextArgs& args);  // throws InputError

// Prints "warning: SOURCE: ..." lines for a repair report, on stderr.
void print_mesh_warnings(const std::string& source, const RepairReport& report);

}  // namespace glab
