// Every exit code of runner/exit_codes.hpp, each caused the way a user meets it, with its one line on stderr. The
// I/O error and the failed cell are made by strace's fault injection (a full disk at a database write; a thread the
// cell cannot start); those two skip without strace.
#include "runner/exit_codes.hpp"

#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <fstream>

#include "../results/schema3.hpp"
#include "../test_support.hpp"
#include "gripperlab_process.hpp"

namespace glab {
namespace {


TEST(ExitCodes, OkUsageAndBadInput) {
  EXPECT_EQ(run_gripperlab("finger").status, kExitOk);
  EXPECT_EQ(run_gripperlab("finger --help").status, kExitOk);
  // Each usage error is the one documented line, "gripperlab: error: ...", as every other error is.
  for (const char* usage : {"", "finger --bogus", "frobnicate", "simulate", "optimize --object cylinder --stages 0"}) {
    const CommandResult r = run_gripperlab(usage);
    EXPECT_EQ(r.status, kExitUsage) << usage << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1u) << usage << ": " << r.err;
    EXPECT_EQ(r.err.rfind("gripperlab: error: ", 0), 0u) << usage << ": " << r.err;
  }
  const CommandResult bad = run_gripperlab("mesh-info /nonexistent/part.stl");
  EXPECT_EQ(bad.status, kExitBadInput);
  EXPECT_EQ(lines(bad.err), 1u) << bad.err;
}

TEST(ExitCodes, AFolderThatCannotBeMadeIsAnIoError) {
  const auto dir = test::temp_dir();
  const std::string exp = tiny_experiment(dir);
  std::ofstream(dir / "plain-file") << "x";
  const CommandResult r = run_gripperlab(cat("run ", exp, " --out ", (dir / "plain-file" / "out").string()));
  EXPECT_EQ(r.status, kExitIoError) << r.err;
  EXPECT_NE(r.err.find("plain-file/out: cannot create the output folder"), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  const CommandResult stl = run_gripperlab(cat("finger --export ", (dir / "plain-file" / "f").string()));
  EXPECT_EQ(stl.status, kExitIoError) << stl.err;
}

// An older database read by a command that only reads (exit 2, one line saying how to migrate it), then migrated
// (exit 0) and read; `migrate` of a missing file or of a file that is no database is bad input too.
TEST(ExitCodes, ASchema3DatabaseIsRefusedReadOnlyUntilMigrated) {
  const auto dir = test::temp_dir();
  const std::string exp = tiny_experiment(dir);
  ASSERT_EQ(run_gripperlab(cat("run ", exp, " --no-report --out ", (dir / "new").string())).status, kExitOk);
  const auto old = dir / "old.sqlite";
  test::write_schema3_copy(dir / "new" / "results.sqlite", old);
  for (const char* reader : {"export %s --digest", "report %s --out r.html", "compare %s %s", "continuity %s"}) {
    std::string args = reader;
    for (std::size_t at; (at = args.find("%s")) != std::string::npos;) args.replace(at, 2, old.string());
    const CommandResult r = run_gripperlab(args);
    EXPECT_EQ(r.status, kExitBadInput) << args << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find("schema 3 (grasp records as JSON text)"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("gripperlab migrate " + old.string()), std::string::npos) << r.err;
  }
  const CommandResult m = run_gripperlab(cat("migrate ", old.string()));
  EXPECT_EQ(m.status, kExitOk) << m.err;
  EXPECT_NE(m.out.find("schema 4"), std::string::npos) << m.out;
  EXPECT_EQ(run_gripperlab(cat("export ", old.string(), " --digest")).out,
            run_gripperlab(cat("export ", (dir / "new").string(), " --digest")).out);
  std::ofstream(dir / "text.sqlite") << "not a database, but long enough to be read as one's header...........\n";
  for (const auto& bad : {dir / "missing.sqlite", dir / "text.sqlite"}) {
    const CommandResult r = run_gripperlab(cat("migrate ", bad.string()));
    EXPECT_EQ(r.status, kExitBadInput) << r.err;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find(bad.string()), std::string::npos) << r.err;
  }
}

// A full disk at a database write, half-way through: exit 4 naming the database, and what was committed is kept, so
// the next run resumes to the results of one never stopped.
TEST(ExitCodes, ADiskFullAtADatabaseWriteIsAnIoErrorAndLosesNothing) {
  if (!have_strace()) GTEST_SKIP() << "strace is not installed";
  const auto dir = test::temp_dir();
  const std::string exp = tiny_experiment(dir);
  const auto reference = dir / "reference";
  ASSERT_EQ(run_gripperlab(cat("run ", exp, " --no-report --out ", reference.string())).status, kExitOk);
  const std::string expected = run_gripperlab(cat("export ", reference.string(), " --digest")).out;
  const auto out = dir / "full";
  const std::string args = cat("run ", exp, " --no-report --out ", out.string());
  const CommandResult full =
      run_gripperlab(args, strace("-f -o /dev/null -e trace=pwrite64 -e inject=pwrite64:error=ENOSPC:when=12"));
  EXPECT_EQ(full.status, kExitIoError) << full.err;
  EXPECT_NE(full.err.find("results.sqlite: "), std::string::npos) << full.err;
  EXPECT_NE(full.err.find("full"), std::string::npos) << full.err;  // SQLite's "database or disk is full"
  EXPECT_EQ(lines(full.err), 1u) << full.err;
  ASSERT_EQ(run_gripperlab(args).status, kExitOk);
  EXPECT_EQ(run_gripperlab(cat("export ", out.string(), " --digest")).out, expected);
}

// A cell that fails while it runs (no thread can be started for it, as at the system's thread limit): the batch goes
// on, prints the cell's error, keeps what it made, and exits 3. Its input files were read before any cell ran
// (geometry/input_files.hpp), so the failure is made at the threads the cell starts.
TEST(ExitCodes, ACellThatFailsIsExitThreeAndTheBatchGoesOn) {
  if (!have_strace()) GTEST_SKIP() << "strace is not installed";
  const auto dir = test::temp_dir();
  const std::string exp = tiny_experiment(dir);
  // The threads started before any cell runs: those of a dry run, which checks the same inputs.
  const auto trace = dir / "trace";
  ASSERT_EQ(std::system(cat(strace(""), "-f -o ", trace.string(), " -e trace=clone,clone3 ", GRIPPERLAB_EXE, " run ",
                            exp, " --dry-run >/dev/null 2>&1")
                            .c_str()),
            0);
  std::ifstream in(trace);
  int started = 0;
  for (std::string line; std::getline(in, line);)
    started += line.find("clone3(") != std::string::npos && line.find("resumed") == std::string::npos;
  const CommandResult r = run_gripperlab(
      cat("run ", exp, " --threads 2 --out ", (dir / "out").string()),
      strace(cat("-f -o /dev/null -e trace=clone3 -e inject=clone3:error=EAGAIN:when=", started + 1, "+")));
  EXPECT_EQ(r.status, kExitCellFailed) << r.err;
  EXPECT_NE(r.err.find("gripperlab: error: cell evaluate/cyl/side/flat: cannot start worker thread 2 of 2"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.out.find("1 failed"), std::string::npos) << r.out;
}

TEST(ExitCodes, InterruptedRunsExitAsAShellReportsTheSignal) {
  // The signal's own run is tested in cli_test.cpp (RunStoppedBySigtermOrSigintSaysSoAndResumes); here the codes.
  EXPECT_EQ(kExitSigint, 128 + SIGINT);
  EXPECT_EQ(kExitSigterm, 128 + SIGTERM);
}

}  // namespace
}  // namespace glab
