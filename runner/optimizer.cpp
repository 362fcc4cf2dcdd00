#include "runner/optimizer.hpp"

#include <algorithm>
#include <nlopt.hpp>
#include <sstream>

#include "geometry/errors.hpp"
#include "runner/design_io.hpp"
#include "sim/random.hpp"

namespace glab {

std::vector<OptimizedParameter> parse_parameter_list(const std::string& names) {
  std::vector<OptimizedParameter> out;
  std::stringstream in(names);
  std::string name;
  while (std::getline(in, name, ',')) {
    if (name.empty()) continue;
    const ParameterInfo* p = find_finger_parameter(name);
    if (!p) throw InputError("--params: unknown parameter '" + name + "' (see `gripperlab finger --help`)");
    for (const auto& q : out)
      if (q.info == p) throw InputError("--params: '" + name + "' is listed twice");
    out.push_back({p, p->search_min, p->search_max});
  }
  if (out.empty()) throw InputError("--params: name at least one parameter, e.g. cut_depth,cut_angle,cut_tilt");
  return out;
}

void set_bounds(std::vector<OptimizedParameter>& parameters, const std::string& name, double low, double high,
                const std::string& where) {
  auto it = std::find_if(parameters.begin(), parameters.end(),
                         [&](const OptimizedParameter& p) { return name == p.info->name; });
  if (it == parameters.end()) throw InputError(where + ": '" + name + "' is not among the optimised parameters");
  if (!(low < high)) throw InputError(where + ": the bounds of '" + name + "' need LOW < HIGH");
  FingerDesign probe;
  set_user_value(probe, *it->info, low);
  it->low = probe.*(it->info->field);
  set_user_value(probe, *it->info, high);
  it->high = probe.*(it->info->field);
}

FingerDesign design_at(const FingerDesign& base, const std::vector<OptimizedParameter>& parameters,
                       const std::vector<double>& x) {
  GLAB_ASSERT(x.size() == parameters.size());
  FingerDesign d = base;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const OptimizedParameter& p = parameters[i];
    d.*(p.info->field) = p.low + std::clamp(x[i], 0.0, 1.0) * (p.high - p.low);
  }
  return d;
}

OptimizationResult optimize_design(const FingerDesign& base, const OptimizerSettings& s,
                                   const DesignEvaluator& evaluate, const std::function<void(const Trial&)>& on_trial) {
  GLAB_ASSERT(!s.parameters.empty() && s.starts >= 1 && s.max_evaluations >= 1);
  OptimizationResult result;
  const std::size_t dims = s.parameters.size();
  auto run_trial = [&](const std::vector<double>& x, const std::string& phase) -> const Trial& {
    Trial t;
    t.number = static_cast<int>(result.trials.size());
    t.phase = phase;
    t.x = x;
    t.design = design_at(base, s.parameters, x);
    // With common random numbers the same design gives the same result: Nelder-Mead's first call repeats its start.
    for (const Trial& old : result.trials)
      if (old.x == x) {
        t.valid = old.valid;
        t.invalid_reason = old.invalid_reason;
        t.indices = old.indices;
        t.Q = old.Q;
        t.accepted = old.accepted;
        t.repeat_of = old.number;
        break;
      }
    if (t.repeat_of < 0) try {
        validate(t.design);
      } catch (const InputError& e) {
        t.valid = false;
        t.invalid_reason = e.what();
      }
    if (t.valid && t.repeat_of < 0) {
      t.indices = evaluate(t.design);
      t.Q = t.indices.Q;
      t.accepted = t.indices.S.value > 0 && t.indices.zeta > 0 && t.indices.V > 0;
    }
    if (on_trial) on_trial(t);
    if (result.trials.empty() || t.Q > result.best.Q) result.best = t;
    result.trials.push_back(std::move(t));
    return result.trials.back();
  };

  // Seeds.
  std::vector<Trial> starts;
  GraspRng rng(s.seed, 0x5365656473ull);  // "Seeds"
  for (int g = 0; g < s.seed_designs; ++g) {
    std::vector<double> x(dims);
    for (double& v : x) v = rng.uniform();
    const Trial& t = run_trial(x, "seed");
    if (t.accepted) starts.push_back(t);
  }
  std::stable_sort(starts.begin(), starts.end(), [](const Trial& a, const Trial& b) { return a.Q > b.Q; });
  if (starts.size() > static_cast<std::size_t>(s.starts)) starts.resize(static_cast<std::size_t>(s.starts));
  if (starts.empty()) {  // no accepted seed: start from the base design itself
    std::vector<double> x(dims);
    for (std::size_t i = 0; i < dims; ++i) {
      const OptimizedParameter& p = s.parameters[i];
      x[i] = p.high > p.low ? std::clamp((base.*(p.info->field) - p.low) / (p.high - p.low), 0.0, 1.0) : 0.0;
    }
    starts.push_back(run_trial(x, "base"));
  }
  result.best_seed = starts.front();

  // Nelder-Mead from each start.
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const std::string phase = "start " + std::to_string(k + 1);
    nlopt::opt opt(nlopt::LN_NELDERMEAD, static_cast<unsigned>(dims));
    opt.set_lower_bounds(std::vector<double>(dims, 0.0));
    opt.set_upper_bounds(std::vector<double>(dims, 1.0));
    opt.set_initial_step(s.initial_step);
    opt.set_xtol_abs(s.xtol);
    opt.set_maxeval(s.max_evaluations);
    struct Context {
      decltype(run_trial)* run;
      const std::string* phase;
    } ctx{&run_trial, &phase};
    opt.set_max_objective(
        [](const std::vector<double>& x, std::vector<double>&, void* data) {
          auto* c = static_cast<Context*>(data);
          return (*c->run)(x, *c->phase).Q;
        },
        &ctx);
    std::vector<double> x = starts[k].x;
    double q = 0;
    try {
      opt.optimize(x, q);
    } catch (const nlopt::roundoff_limited&) {
      // converged as far as floating point allows: the trials hold the result
    }
  }
  return result;
}

}  // namespace glab
