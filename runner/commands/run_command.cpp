// gripperlab run | export | merge | migrate | report | compare | continuity: experiment batches and their results database.
#include <unistd.h>

#include <array>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <functional>
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "geometry/errors.hpp"
#include "geometry/output_file.hpp"
#include "results/results_db.hpp"
#include "results/results_export.hpp"
#include "report/compare.hpp"
#include "runner/continuity.hpp"
#include "runner/design_sheets.hpp"
#include "report/html_report.hpp"
#include "runner/batch.hpp"
#include "runner/commands/commands.hpp"
#include "runner/exit_codes.hpp"

namespace glab {
namespace {

struct RunArgs {
  std::string experiment, out, shard = "0/1";
  int threads = -1;
  bool dry_run = false, no_report = false;
};

// A database path, or an output folder holding results.sqlite.
std::filesystem::path database_of(const std::string& db_or_dir) {
  const std::filesystem::path p(db_or_dir);
  return std::filesystem::is_directory(p) ? results_path(p) : p;
}

// Runs a command that reads `databases`: a stored value of a shape no reader expected (a damaged file the column
// checks of ResultsDb did not catch) is bad input naming the files, never an internal error.
void reading(const std::string& databases, const std::function<void()>& read) {
  try {
    read();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(databases + ": a stored record lacks what gripperlab writes there (" + e.what() +
                     "); rule: a results database gripperlab wrote (the file is damaged: delete it, or restore it, "
                     "and run again)");
  }
}

// The same file, whether or not both exist yet.
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code ec;
  if (std::filesystem::equivalent(a, b, ec)) return true;
  return std::filesystem::weakly_canonical(a, ec) == std::filesystem::weakly_canonical(b, ec) && !ec;
}

void remove_database(const std::filesystem::path& p) {
  std::error_code ignored;
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) std::filesystem::remove(p.string() + suffix, ignored);
}

// Merges the shards into `out` all or nothing: every shard is checked first (a shard that is `out` itself, or no
// results database, is refused before anything is written), the merge goes into a copy beside `out`, and the copy
// replaces `out` only when every shard is in. Any failure leaves `out` as it was, or absent.
void merge_databases(const std::filesystem::path& out, const std::vector<std::string>& shards) {
  std::vector<std::filesystem::path> inputs;
  for (const std::string& s : shards) {
    const std::filesystem::path p = database_of(s);
    if (same_file(p, out))
      throw InputError(p.string() + ": a shard is the merge's own output; rule: merge OUT SHARD..., OUT not a shard");
    { const ResultsDb check(p, true); }  // names the file when it is missing, empty or not a results database
    inputs.push_back(p);
  }
  require_regular_output(out);
  std::error_code ec;
  if (!out.parent_path().empty()) std::filesystem::create_directories(out.parent_path(), ec);
  if (ec) throw IoError(out.parent_path().string() + ": cannot create the output folder (" + ec.message() + ")");
  const std::filesystem::path partial = out.string() + ".partial-" + std::to_string(::getpid());
  remove_database(partial);
  try {
    if (std::filesystem::exists(out)) ResultsDb(out).copy_to(partial);
    {
      ResultsDb db(partial);
      for (const auto& p : inputs) db.merge_from(p);
    }
    std::filesystem::rename(partial, out);
  } catch (...) {
    remove_database(partial);
    throw;
  }
}

int run(const RunArgs& args) {
  const Experiment e = load_experiment(args.experiment);
  BatchOptions o;
  o.out = args.out.empty() ? std::filesystem::path("out") / e.name : std::filesystem::path(args.out);
  o.threads = args.threads;
  std::tie(o.shard_index, o.shard_count) = parse_option("--shard", [&] { return parse_shard(args.shard); });
  if (args.dry_run) {
    std::cout << describe_batch(e, o);
    return kExitOk;
  }
  const BatchSummary s = run_batch(e, o);
  std::printf("%s: %zu cells (shard %d/%d: %zu): %zu run, %zu already in the database, %zu failed; %zu evaluations "
              "simulated, %zu read back; %zu grasps in %.1f s\n",
              e.name.c_str(), s.cells, o.shard_index, o.shard_count, s.cells_in_shard, s.cells_done, s.cells_cached,
              s.cells_failed, s.evaluations_simulated, s.evaluations_cached, s.grasps_simulated, s.seconds);
  for (const auto& f : s.failures) std::fprintf(stderr, "gripperlab: error: cell %s\n", f.c_str());
  std::printf("results %s\n", results_path(o.out).string().c_str());
  if (s.interrupted_by) {
    std::fprintf(stderr, "gripperlab: interrupted by %s after %zu of %zu cells; run it again to resume\n",
                 s.interrupted_by == SIGINT ? "SIGINT" : "SIGTERM", s.cells_done + s.cells_cached + s.cells_failed,
                 s.cells_in_shard);
    return s.interrupted_by == SIGINT ? kExitSigint : kExitSigterm;
  }
  if (!args.no_report) {
    const ResultsDb db(results_path(o.out), true);
    const std::filesystem::path report = o.out / "report.html";
    ReportOptions options;
    options.sheets = design_sheets(db, e.name);
    write_report(db, e.name, report, options);
    std::printf("report  %s\n", report.string().c_str());
  }
  return s.cells_failed ? kExitCellFailed : kExitOk;
}

// gripperlab continuity: the neighbouring slice points of a stored run whose A intervals are disjoint, and why.
void add_continuity_command(CLI::App& app) {
  struct ContinuityArgs {
    std::string db, experiment;
    ContinuityOptions options;
    bool all = false;
  };
  auto ct = std::make_shared<ContinuityArgs>();
  CLI::App* cn = app.add_subcommand("continuity", "Whether A jumps along the slices of a results database: "
                                                  "neighbouring points with disjoint A intervals, and why");
  cn->add_option("database", ct->db, "results.sqlite, or an output folder")->required();
  cn->add_option("--experiment", ct->experiment, "The experiment, when the database holds several");
  cn->add_option("--alpha", ct->options.alpha, "The pose test's level (default 0.01)")
      ->check(CLI::Range(1e-6, 0.5));
  cn->add_option("--permutations", ct->options.poses.permutations, "The pose test's relabellings (default 999)")
      ->check(CLI::Range(19, 100000));
  cn->add_flag("--all", ct->all, "Every neighbouring pair, with its pose test");
  cn->callback([ct] {
    const std::filesystem::path path = database_of(ct->db);
    reading(path.string(), [&] {
      const ResultsDb db(path, true);
      ct->options.every_pair = ct->all;
      const std::vector<NeighbourPair> pairs = slice_continuity(db, db.experiment_named(ct->experiment), ct->options);
      std::printf("%s", continuity_text(pairs, ct->options, ct->all).c_str());
    });
  });
}

}  // namespace

void add_run_commands(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run an experiment file (objects x tasks x designs x studies) into a "
                                            "results database, skipping work already done, then write its report");
  cmd->add_option("experiment", args->experiment, "Experiment YAML (see experiments/)")->required();
  cmd->add_option("--out", args->out, "Output folder (default out/NAME): results.sqlite and report.html");
  cmd->add_option("--threads", args->threads, "Worker threads (0: one per core; default: the file's); results "
                                              "do not depend on it")
      ->check(CLI::Range(0, 256));
  cmd->add_option("--shard", args->shard, "Run shard I of N (0-based): the cells whose position is I modulo N")
      ->capture_default_str();
  cmd->add_flag("--dry-run", args->dry_run, "List the expanded cells and the grasps they plan; simulate nothing");
  cmd->add_flag("--no-report", args->no_report, "Do not write report.html");
  cmd->callback([args, &exit_code] { exit_code = run(*args); });

  auto export_db = std::make_shared<std::string>();
  auto csv_dir = std::make_shared<std::string>();
  auto digest = std::make_shared<bool>(false);
  auto keyframes_cell = std::make_shared<std::string>();
  CLI::App* ex = app.add_subcommand("export", "Export a results database as CSV (one row per evaluation and per "
                                               "grasp), print a cell's keyframes as JSON, or print its results digest");
  ex->add_option("database", *export_db, "results.sqlite, or an output folder")->required();
  ex->add_option("--csv", *csv_dir, "Folder for evaluations.csv and grasps.csv");
  ex->add_flag("--digest", *digest, "Print a hash of every result (timings left out): equal digests, equal results");
  ex->add_option("--keyframes", *keyframes_cell,
                 "Print the keyframes of a cell's representative grasps as JSON (the cell's key, or its name "
                 "study/object/task/design)");
  ex->callback([export_db, csv_dir, digest, keyframes_cell] {
    const int asked = !csv_dir->empty() + *digest + !keyframes_cell->empty();
    if (asked == 0) throw CLI::ValidationError("export: give --csv DIR, --keyframes CELL or --digest");  // exit 1
    reading(database_of(*export_db).string(), [&] {
      const ResultsDb db(database_of(*export_db), true);
      if (*digest) std::printf("%s\n", db.results_digest().c_str());
      if (!keyframes_cell->empty()) std::printf("%s\n", keyframes_json(db, *keyframes_cell).dump(1).c_str());
      if (!csv_dir->empty()) {
        db.export_csv(*csv_dir);
        std::printf("wrote %s/evaluations.csv, %s/grasps.csv\n", csv_dir->c_str(), csv_dir->c_str());
      }
    });
  });

  auto merge_out = std::make_shared<std::string>();
  auto merge_in = std::make_shared<std::vector<std::string>>();
  CLI::App* mg = app.add_subcommand("merge", "Merge shard databases into one (the same results as one machine's run)");
  mg->add_option("out", *merge_out, "The merged results.sqlite, or a folder for it (created when missing)")->required();
  mg->add_option("shards", *merge_in, "Shard databases or output folders")->required();
  mg->callback([merge_out, merge_in] {
    std::filesystem::path out(*merge_out);
    if (out.extension() != ".sqlite") out = results_path(out);
    merge_databases(out, *merge_in);
    std::printf("merged %zu databases into %s\n", merge_in->size(), out.string().c_str());
  });

  auto migrate_db = std::make_shared<std::string>();
  CLI::App* mi = app.add_subcommand("migrate", "Convert an older gripperlab's results database to this one's format, "
                                               "in place (one transaction: a killed migration leaves it as it was)");
  mi->add_option("database", *migrate_db, "results.sqlite, or an output folder")->required();
  mi->callback([migrate_db] {
    const std::filesystem::path path = database_of(*migrate_db);
    if (!std::filesystem::exists(path)) throw InputError(path.string() + ": no such results database");
    std::error_code ec;
    if (std::filesystem::file_size(path, ec) == 0 && !ec)  // as export refuses it: there is nothing to migrate
      throw InputError(path.string() + ": the results database is empty; rule: a results database gripperlab wrote");
    const ResultsDb db(path);  // opening it for writing migrates it
    std::printf("%s: schema %d\n", path.string().c_str(), results_schema_version());
  });

  auto cmp = std::make_shared<std::array<std::string, 4>>();  // old, new, experiment, html out
  CLI::App* cp = app.add_subcommand("compare", "What changed between two runs: indices that moved beyond their "
                                               "intervals first");
  cp->add_option("old", (*cmp)[0], "The older results.sqlite, or its output folder")->required();
  cp->add_option("new", (*cmp)[1], "The newer one")->required();
  cp->add_option("--experiment", (*cmp)[2], "The experiment, when the new database holds several");
  cp->add_option("--out", (*cmp)[3], "Also write the comparison as HTML");
  cp->callback([cmp] {
    reading(database_of((*cmp)[0]).string() + ", " + database_of((*cmp)[1]).string(), [&] {
      const ResultsDb a(database_of((*cmp)[0]), true), b(database_of((*cmp)[1]), true);
      const Comparison c = compare_results(a, b, (*cmp)[2]);
      std::printf("%s", comparison_text(c).c_str());
      if (!(*cmp)[3].empty()) {
        OutputFile file((*cmp)[3]);
        file << comparison_html(c, (*cmp)[0], (*cmp)[1]);
        file.commit();
        std::printf("wrote %s\n", (*cmp)[3].c_str());
      }
    });
  });

  add_continuity_command(app);

  auto report_db = std::make_shared<std::string>();
  auto report_out = std::make_shared<std::string>();
  auto report_experiment = std::make_shared<std::string>();
  CLI::App* rp = app.add_subcommand("report", "Write the HTML report of a results database (never simulates)");
  rp->add_option("database", *report_db, "results.sqlite, or an output folder")->required();
  rp->add_option("--out", *report_out, "HTML file (default: report.html beside the database)");
  rp->add_option("--experiment", *report_experiment, "The experiment, when the database holds several");
  rp->callback([report_db, report_out, report_experiment] {
    const std::filesystem::path path = database_of(*report_db);
    reading(path.string(), [&] {
      const ResultsDb db(path, true);
      const std::string name = db.experiment_named(*report_experiment);
      const std::filesystem::path out =
          report_out->empty() ? path.parent_path() / "report.html" : std::filesystem::path(*report_out);
      ReportOptions options;
      options.sheets = design_sheets(db, name);
      write_report(db, name, out, options);
      std::printf("wrote %s\n", out.string().c_str());
    });
  });
}

}  // namespace glab
