// Internal to runner: each subcommand registers its options and its action on the top-level app.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "geometry/mesh_repair.hpp"

namespace glab {

void add_finger_command(CLI::App& app);
void add_mesh_info_command(CLI::App& app);

// Prints "warning: SOURCE: ..." lines for a repair report, on stderr.
void print_mesh_warnings(const std::string& source, const RepairReport& report);

}  // namespace glab
