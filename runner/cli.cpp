#include "runner/cli.hpp"

#include <CLI/CLI.hpp>
#include <iostream>

#include "geometry/errors.hpp"
#include "runner/commands/commands.hpp"

namespace glab {

void print_mesh_warnings(const std::string& source, const RepairReport& report) {
  for (const auto& w : report.warnings) std::cerr << "warning: " << source << ": " << w << "\n";
}

int run_cli(int argc, char** argv) {
  CLI::App app{"GripperLab: designs parallel-jaw gripper fingers for an object and task by simulating grasps."};
  app.name("gripperlab");
  app.require_subcommand(1);
  app.set_version_flag("--version", "gripperlab 0.1.0");
  add_finger_command(app);
  add_mesh_info_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  } catch (const InputError& e) {
    std::cerr << "gripperlab: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

}  // namespace glab
