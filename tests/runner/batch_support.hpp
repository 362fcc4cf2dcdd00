// What batch_test.cpp and batch_e2e_test.cpp share: the small experiment, and running it as the CLI's `run` does.
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "results/results_db.hpp"
#include "runner/batch.hpp"
#include "runner/experiment.hpp"

namespace glab::test {

// Every kind of study, small: 9 evaluations of 3 grasps, a 3-grasp sweep (tests/data/small.yaml, which the Slurm
// test runs too).
inline const std::string& small_experiment() {
  static const std::string text = [] {
    std::ifstream in(GRIPPERLAB_SOURCE_DIR "/tests/data/small.yaml");
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  return text;
}

inline Experiment write_experiment(const std::filesystem::path& dir, const std::string& text) {
  const auto path = dir / "small.yaml";
  std::ofstream(path) << text;
  return load_experiment(path);
}

inline BatchSummary run(const Experiment& e, const std::filesystem::path& out, int threads = 1, int shard = 0,
                        int shards = 1) {
  BatchOptions o;
  o.out = out;
  o.threads = threads;
  o.shard_index = shard;
  o.shard_count = shards;
  o.progress = false;
  return run_batch(e, o);
}

inline std::string digest(const std::filesystem::path& out) {
  return ResultsDb(results_path(out), true).results_digest();
}

}  // namespace glab::test
