// Internal to runner: what the commands that evaluate designs share: their options, JSON of records and indices,
// and the progress line (on a terminal only; logs stay quiet).
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>

#include "report/results_db.hpp"  // the results' JSON formats (poses)
#include "runner/commands/commands.hpp"
#include "sim/evaluation.hpp"

namespace glab {

// --grasps, --seed, --threads, --weights, --stress-limit, --volume-limit (as the finger command has them), and
// --desired-pose / --desired-axis for the alignment index.
struct EvaluationArgs {
  std::size_t grasps = 100;
  std::uint64_t seed = 1;
  int threads = 0;
  std::string weights = "S=1,R=1,C=1,W=1,A=1,V=1,zeta=1";
  double stress_limit = FeasibilityLimits{}.stress_limit;
  double volume_limit_cm3 = FeasibilityLimits{}.max_volume * 1e6;
  std::vector<double> desired_pose;  // object in the gripper frame: x y z (m) roll pitch yaw (degrees)
  std::vector<double> desired_axis;  // in the gripper frame: the object may turn about it in the desired pose
};
void add_evaluation_options(CLI::App& cmd, EvaluationArgs& args, const std::string& default_weights = "");
EvaluationSettings evaluation_settings(const EvaluationArgs& args);  // throws InputError for bad weights
int resolve_threads(int requested);

// "done/total, rate/s, ETA" rewritten in place on stderr when it is a terminal; silent otherwise.
class Progress {
 public:
  explicit Progress(std::string what);
  void operator()(std::size_t done, std::size_t total);
  void finish();

 private:
  std::string what_;
  bool tty_;
  bool open_ = false;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_;
};

nlohmann::json record_to_json(const GraspRecord& r);
nlohmann::json indices_to_json(const Indices& x);
// The indices, the set sizes, the outcome counts and the feasibility; with `records`, every grasp too.
nlohmann::json evaluation_to_json(const Evaluation& e, bool records);
// The inverses, for results read back from the database: the fields the indices are computed from (outcome, poses,
// neighbour displacement, slip, wrench quality, end reason) and every scalar of the indices (not the pose models).
GraspRecord record_from_json(const nlohmann::json& j);
Indices indices_from_json(const nlohmann::json& j);
// A few lines for people: each index with its interval.
std::string indices_summary(const Indices& x);

}  // namespace glab
