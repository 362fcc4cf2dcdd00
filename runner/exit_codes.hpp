// The exit status of `gripperlab`, one meaning each (the README's "Exit codes"; tests/runner/cli_test.cpp checks
// every one).
#pragma once

namespace glab {

enum ExitCode : int {
  kExitOk = 0,
  kExitUsage = 1,          // the command line: an unknown command or option, a missing or malformed argument
  kExitBadInput = 2,       // a file, field or value that breaks a rule (one line names them)
  kExitCellFailed = 3,     // `run`: every cell ran, and at least one failed (its error is printed); results are kept
  kExitIoError = 4,        // the environment: a file or database that cannot be written or read, out of memory
  kExitSigint = 130,       // `run` stopped by SIGINT after its current cell (128 + 2, as a shell reports it)
  kExitSigterm = 143,      // ... by SIGTERM (128 + 15)
};

}  // namespace glab
