// The `gripperlab` command line: one subcommand per job.
#pragma once

namespace glab {

// Parses and runs; returns the process exit status (0 success, 1 usage error, 2 bad input).
int run_cli(int argc, char** argv);

}  // namespace glab
