// The `gripperlab` command line: one subcommand per job.
#pragma once

namespace glab {

// Parses and runs; returns the process exit status (runner/exit_codes.hpp). Never throws.
int run_cli(int argc, char** argv);

}  // namespace glab
