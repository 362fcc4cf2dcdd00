// Design optimisation (paper Sections 3.4, 5.4): Nelder-Mead (NLopt's) over chosen finger parameters, each mapped
// to [0, 1] between its bounds (by default the paper's Table 1 search range).
//
// Seeding as in the paper: `seed_designs` random designs in the box (drawn from the optimiser's seed) are
// evaluated; those with S, zeta and V all > 0 are accepted, and Nelder-Mead starts from the best `starts` of them
// (from the base design when none is accepted). Each run stops when the simplex moves less than `xtol` in the
// normalised box or after `max_evaluations`. Every evaluation is reported to `on_trial` as it finishes, so a
// stopped run keeps what it did; a design already evaluated is not simulated again. An invalid design (finger.hpp's rules) scores 0 and is recorded with its reason.
// The objective should use common random numbers (one evaluation seed for all designs): see sim/evaluation.hpp.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "geometry/finger.hpp"
#include "sim/quality_indices.hpp"

namespace glab {

struct OptimizedParameter {
  const ParameterInfo* info = nullptr;
  double low = 0, high = 0;  // SI bounds
};
// "cut_depth,cut_angle,cut_tilt" with the Table 1 bounds. Throws InputError for an unknown or repeated name.
std::vector<OptimizedParameter> parse_parameter_list(const std::string& names);

// Searches `name` between low and high, given in user units (degrees for angles). Throws InputError, its message
// starting with `where`, when `name` is not among the parameters.
void set_bounds(std::vector<OptimizedParameter>& parameters, const std::string& name, double low, double high,
                const std::string& where);

struct OptimizerSettings {
  std::vector<OptimizedParameter> parameters;
  int seed_designs = 10;       // G
  int starts = 1;              // k
  int max_evaluations = 60;    // per Nelder-Mead run
  double initial_step = 0.1;   // of the normalised box
  double xtol = 1e-3;          // normalised
  std::uint64_t seed = 1;
};

struct Trial {
  int number = 0;
  std::string phase;  // "seed" or "start N"
  FingerDesign design;
  std::vector<double> x;  // normalised
  bool valid = true;
  std::string invalid_reason;
  double Q = 0;
  bool accepted = false;  // for seeds: S, zeta, V > 0
  int repeat_of = -1;     // the earlier trial of the same design, whose result this reuses (not re-simulated)
  Indices indices;
};

struct OptimizationResult {
  std::vector<Trial> trials;
  Trial best;       // over every trial
  Trial best_seed;  // the best starting point (the best seed, or the base design)
};

// The evaluation of one valid design: its indices (Q computed with the weights of the caller's choice).
using DesignEvaluator = std::function<Indices(const FingerDesign&)>;

OptimizationResult optimize_design(const FingerDesign& base, const OptimizerSettings& settings,
                                   const DesignEvaluator& evaluate,
                                   const std::function<void(const Trial&)>& on_trial = {});

// The design at normalised point x (parameters not optimised keep `base`'s values).
FingerDesign design_at(const FingerDesign& base, const std::vector<OptimizedParameter>& parameters,
                       const std::vector<double>& x);

}  // namespace glab
