#include "runner/cli.hpp"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "geometry/errors.hpp"
#include "runner/commands/commands.hpp"
#include "runner/design_io.hpp"

namespace glab {

void add_design_options(CLI::App& cmd, DesignArgs& args) {
  cmd.add_option("--design", args.file, "Design YAML (lengths in m, angles in degrees, force in N)");
  cmd.add_option("--set", args.overrides, "Override a parameter: NAME=VALUE (repeatable; degrees for angles)");
}

FingerDesign resolve_design(const DesignArgs& args) {
  FingerDesign design = args.file.empty() ? FingerDesign{} : load_design_file(args.file);
  for (const auto& o : args.overrides) apply_override(design, o);
  validate(design);
  return design;
}

std::ofstream open_output_file(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  if (ec) throw InputError(path + ": cannot create its folder " + parent.string() + " (" + ec.message() + ")");
  std::ofstream file(path);
  if (!file) throw InputError(path + ": cannot open for writing");
  return file;
}

void print_mesh_warnings(const std::string& source, const RepairReport& report) {
  for (const auto& w : report.warnings) std::cerr << "warning: " << source << ": " << w << "\n";
}

int run_cli(int argc, char** argv) {
  CLI::App app{"GripperLab: designs parallel-jaw gripper fingers for an object and task by simulating grasps."};
  app.name("gripperlab");
  app.require_subcommand(1);
  app.set_version_flag("--version", "gripperlab " GRIPPERLAB_VERSION);
  add_finger_command(app);
  add_mesh_info_command(app);
  add_plan_command(app);
  add_simulate_command(app);
  add_evaluate_command(app);
  add_optimize_command(app);
  add_slice_command(app);
  add_sweep_command(app);
  add_bench_command(app);
  int exit_code = 0;
  add_run_commands(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  } catch (const InputError& e) {
    std::cerr << "gripperlab: error: " << e.what() << "\n";
    return 2;
  }
  return exit_code;
}

}  // namespace glab
