// Grows a results database to a given size without simulating, for the scale benchmark of the results database
// (tests/bench/run_results_scale_bench.sh): a copy of a template run's database with clones of its cells added
// through the database API (results_growth.hpp).
//
// Usage: results_scale_bench TEMPLATE OUT EVALUATIONS GRASPS [SHARD SHARDS] [VARIANT]
//   TEMPLATE     a results.sqlite written by `gripperlab run`
//   OUT          the database to write (replaced)
//   EVALUATIONS  evaluations to add, about (whole copies of the template's cells)
//   GRASPS       target records an evaluation
//   SHARD/SHARDS only copies k with k % SHARDS == SHARD (default 0 1: all)
//   VARIANT      shifts which template record each grasp takes (a second database for `compare`); default 0
// Prints one line: the copies, evaluations, grasps and cells written, the file's size and the time taken.
#include <sqlite3.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "results_growth.hpp"

using namespace glab;
using namespace glab::growth;

int main(int argc, char** argv) {
  if (argc != 5 && argc != 7 && argc != 8) {
    std::fprintf(stderr, "usage: %s TEMPLATE OUT EVALUATIONS GRASPS [SHARD SHARDS] [VARIANT]\n", argv[0]);
    return 2;
  }
  const std::filesystem::path template_file = argv[1], out_file = argv[2];
  const std::size_t evaluations = std::stoul(argv[3]), grasps = std::stoul(argv[4]);
  const std::size_t shard = argc >= 7 ? std::stoul(argv[5]) : 0, shards = argc >= 7 ? std::stoul(argv[6]) : 1;
  const std::size_t variant = argc == 8 ? std::stoul(argv[7]) : 0;
  if (shards == 0 || shard >= shards) {
    std::fprintf(stderr, "SHARD %zu of SHARDS %zu: rule: 0 <= SHARD < SHARDS\n", shard, shards);
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  copy_database(template_file, out_file);
  Written w;
  {
    ResultsDb db(out_file);
    w = grow(db, evaluations, grasps, shard, shards, variant);
  }  // closed: the WAL is checkpointed into the file
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("copies=%zu of %zu evaluations=%zu grasps=%zu cells=%zu bytes=%ju seconds=%.1f\n", w.copies, w.of,
              w.evaluations, w.grasps, w.cells, static_cast<std::uintmax_t>(std::filesystem::file_size(out_file)),
              seconds);
  return 0;
}
