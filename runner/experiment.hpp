// Experiment files: one YAML describes a study matrix, objects x tasks x designs, and the kinds of study run over it.
// Paths inside are relative to the file's folder. Lengths in m, angles in degrees, force in N, stress in Pa,
// volume in cm^3, as everywhere at the user boundary.
//
//   name: quickstart                  # required; names the output folder and the database's experiment
//   seed: 1                           # defaults for every study (each study may override grasps, seed, weights)
//   grasps: 40                        # filtered targets simulated per evaluation
//   threads: 0                        # 0: one per core (results never depend on it)
//   weights: S=1,R=1,C=1,W=1,A=1,V=1,zeta=1
//   stress_limit: 25e6                # Pa, sigma_limit of zeta
//   volume_limit: 100                 # cm^3 per finger, Vmax of V
//   objects:                          # name -> {object: built-in name or mesh file, unit: m|cm|mm|um|in}
//     rotorcap: {object: rotorcap}
//   tasks:                            # name -> {task: all|top|side|FILE, scene: auto|rotor|belt|table|FILE,
//     side: {task: side, scene: rotor}  #          grasp: [x, y, z, roll, pitch, yaw] the nominal grasp}
//   designs:                          # name -> {file: DESIGN.yaml, set: {param: value}, molded: bool,
//     standard: {}                    #          mould_opening: m}; no file: the default design
//     cutout: {file: designs/c-cutout.yaml, set: {cut_depth: 0.015}}
//   studies:                          # each over all objects, tasks and designs unless it lists some
//     - {kind: evaluate}
//     - {kind: slice, designs: [cutout], param: cut_depth, from: 0, to: 0.03, steps: 7}
//     - {kind: slice2d, param: cut_angle, from: 0, to: 180, steps: 5, param2: cut_depth, from2: 0, to2: 0.03, steps2: 4}
//     - {kind: sweep, offsets: {x: [-0.025, 0.025, 0.005], z: [-0.025, 0.025, 0.005]}}   # [from, to, step]
//     - {kind: sweep, offsets: {x: [0, 0.035, 0.00025]}, expect: [0.027, 0.0325]}   # where the first offset that
//                                     #   is not an aligned success should fall (a one-axis sweep; shown in the report)
//     - {kind: optimize, params: [cut_depth, cut_angle, cut_tilt], bounds: {cut_angle: [0, 180]},
//        seed_designs: 10, starts: 1, max_evaluations: 40, xtol: 0.001, method: nelder-mead,
//        seed_grasps: 0, stages: 1}      # seed_grasps > 0: successive halving; stages > 1: coarse to fine
//     - {kind: optimize, objects: [a, b], tasks: [side], combine: geomean,   # one design for a part family
//        cell_weights: {a/side: 2}, floors: {a/side: {S: 0.7}}}
//
// A cell is one study applied to one object, task and design; the expansion order (studies, then objects, tasks,
// designs as written) is the cells' ordinal, which shards and reports use.
#pragma once

#include "geometry/feasibility.hpp"
#include "geometry/input_files.hpp"
#include "results/study_kind.hpp"
#include "runner/optimizer.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace glab {

struct ObjectDef {
  std::string name, object, unit = "m";
};
struct TaskDef {
  std::string name, task = "all", scene = "auto";
  std::vector<double> grasp;  // nominal grasp, x y z (m) roll pitch yaw (deg); empty: the default one
};
struct DesignDef {
  std::string name, file;               // file: resolved path, or empty for the default design
  std::vector<std::string> overrides;   // NAME=VALUE, user units
  bool molded = false;
  double mould_opening = 0.002;         // m
};
struct StudyAxis {
  std::string param;
  double from = 0, to = 0;
  int steps = 1;
};
struct OffsetAxis {
  std::string axis;  // x, y, z (m), roll, yaw (deg)
  double from = 0, to = 0, step = 0;
};
// The values a slice axis visits: `steps` evenly from `from` to `to` (just `from` for one step).
std::vector<double> axis_values(const StudyAxis& a);
// The offsets a sweep axis visits: from, from + step, ... up to `to` (within a nanostep).
std::vector<double> offset_values(const OffsetAxis& a);

struct StudyDef {
  std::string name;
  StudyKind kind = StudyKind::evaluate;
  std::vector<std::string> objects, tasks, designs;  // the names it runs over
  std::size_t grasps = 0;
  std::uint64_t seed = 0;
  std::string weights;
  StudyAxis first, second;           // slice, slice2d
  std::vector<OffsetAxis> offsets;   // sweep
  // A one-axis sweep's expected transition: where the first offset that is not an aligned success should fall, in
  // the offset's units (the paper's measured range, Table 2); the report shows it beside the simulated one.
  std::optional<std::pair<double, double>> expect;
  std::vector<std::string> params;   // optimize
  std::vector<std::pair<std::string, std::pair<double, double>>> bounds;  // optimize, user units
  int seed_designs = 10, starts = 1, max_evaluations = 40;
  double xtol = 1e-3;
  std::string method = "nelder-mead";  // runner/optimizer.hpp's names
  std::size_t seed_grasps = 0;         // successive halving of the seeds from this many grasps; 0: off
  int stages = 1;                      // coarse-to-fine stages a run
  // A family (combine given): one cell over all the study's objects x tasks, its objective the combination of each
  // member's Q: geomean (weighted geometric mean), min, or weighted (weighted arithmetic mean).
  std::string combine;
  std::vector<std::pair<std::string, double>> cell_weights;  // "object/task" -> weight (1 unless given)
  struct Floor {
    std::string member, index;  // "object/task"; S, R, C, W, A, V, zeta or Q
    double value = 0;
  };
  std::vector<Floor> floors;  // a design with an index below its floor is infeasible (Q 0)
  bool family() const { return !combine.empty(); }
};
// An optimize study's optimiser settings, each evaluation of `grasps` grasps.
OptimizerSettings optimizer_settings(const StudyDef& study, std::size_t grasps);
struct Experiment {
  std::string name;
  std::filesystem::path source;  // the file
  std::string text;              // its contents
  std::uint64_t seed = 1;
  std::size_t grasps = 100;
  int threads = 0;
  std::string weights = "S=1,R=1,C=1,W=1,A=1,V=1,zeta=1";
  double stress_limit = FeasibilityLimits{}.stress_limit;            // Pa
  double volume_limit_cm3 = FeasibilityLimits{}.max_volume * 1e6;  // cm^3
  std::vector<ObjectDef> objects;
  std::vector<TaskDef> tasks;
  std::vector<DesignDef> designs;
  std::vector<StudyDef> studies;
  // The bytes of every file it names, each read once: by load_experiment's checks, then by the run's keys and loaders
  // (run_batch reads through it; geometry/input_files.hpp).
  std::shared_ptr<InputFiles> inputs = std::make_shared<InputFiles>();
};

struct Cell {
  struct Member {
    const ObjectDef* object = nullptr;
    const TaskDef* task = nullptr;
    std::string name() const { return object->name + "/" + task->name; }
  };
  int ordinal = 0;
  const StudyDef* study = nullptr;
  const ObjectDef* object = nullptr;  // a family's first member's
  const TaskDef* task = nullptr;
  const DesignDef* design = nullptr;
  std::vector<Member> members;  // a family's (object, task) pairs; empty otherwise
  // "study/object/task/design"; a family's object and task are its members' names joined by '+'.
  std::string label() const;
  std::string object_name() const;
  std::string task_name() const;
  // Evaluations (or, for a sweep, swept grasps) it plans: an upper bound for optimisations.
  std::size_t planned_evaluations() const;
  std::size_t planned_grasps() const;
};

// Throws InputError naming the file, line, key and rule for anything malformed, unknown or out of range.
Experiment load_experiment(const std::filesystem::path& file);
Experiment parse_experiment(const std::string& text, const std::filesystem::path& source);

std::vector<Cell> expand_cells(const Experiment& e);

// "I/N" with 0 <= I < N; throws InputError otherwise, naming the text (the caller adds where it came from).
std::pair<int, int> parse_shard(const std::string& text);

}  // namespace glab
