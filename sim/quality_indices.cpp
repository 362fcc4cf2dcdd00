#include "sim/quality_indices.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "geometry/errors.hpp"
#include "sim/parallel.hpp"
#include "sim/random.hpp"

namespace glab {
namespace {

constexpr double kZ95 = 1.959963984540054;  // the standard normal's 97.5 % quantile

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(at));
  const std::size_t hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (at - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

// A's standard error from random halves, each refitted from its own poses (families, freedoms and local families):
// for two disjoint halves of n poses, E[(A_1 - A_2)^2] / 4 is A's sampling variance at n poses, whatever the halves'
// own bias. The bootstrap holds each pose's freedom at the sample's fit; the halves carry that discrete choice too
// (docs/indices.md, "The freedom's share of the interval"). The halves are drawn in order from `rng` and refitted on
// any thread, each into its own slot.
double half_sample_error(const std::vector<Eigen::Isometry3d>& before, const std::vector<Eigen::Isometry3d>& after,
                         const AlignmentSettings& s, GraspRng& rng, int threads) {
  const std::size_t n = after.size(), splits = static_cast<std::size_t>(std::max(s.half_splits, 0));
  if (splits == 0 || n < 2 * s.min_members) return 0;
  std::vector<std::vector<std::size_t>> order(splits, std::vector<std::size_t>(n));
  for (std::vector<std::size_t>& o : order) {
    for (std::size_t i = 0; i < n; ++i) o[i] = i;
    for (std::size_t i = n - 1; i > 0; --i) std::swap(o[i], o[rng.next() % (i + 1)]);
  }
  std::vector<double> squared(splits);
  parallel_for(splits, threads, [&](std::size_t k) {
    double a[2];
    for (std::size_t h = 0; h < 2; ++h) {
      std::vector<Eigen::Isometry3d> b, e;
      for (std::size_t i = h; i < n; i += 2) {
        b.push_back(before[order[k][i]]);
        e.push_back(after[order[k][i]]);
      }
      const PoseFit fit = find_pose_models(b, e, s);
      a[h] = LocalAlignment(fit.models, b, e, s)(std::vector<double>(e.size(), 1.0)).alignment;
    }
    squared[k] = (a[0] - a[1]) * (a[0] - a[1]) / 4;
  });
  double sum = 0;
  for (double v : squared) sum += v;
  return std::sqrt(sum / static_cast<double>(splits));
}

// A and its interval, the studentised bootstrap (bootstrap-t): each resample's A is divided by its own
// infinitesimal-jackknife error, and the quantiles of that ratio, times the sample's error, bound A. The percentile
// interval of a ratio of scatters is too narrow at a few hundred poses (docs/indices.md, "Coverage"). A is the mean
// of the poses' local alignments (LocalAlignment), each pose's freedom taken from the families fitted to the sample;
// with a desired pose it is that one family's (refitted in each resample: its memberships). Without a desired pose the
// interval is widened to at least A +- z SE of refitted random halves (half_sample_error). Draws the resamples, then
// the halves, from `rng`.
void alignment_index_of(const IndexInputs& in, GraspRng& rng, Indices& x) {
  std::vector<Eigen::Isometry3d> before, after;
  for (const auto& r : in.grasps)
    if (r.outcome == Outcome::success || r.outcome == Outcome::interference) {
      before.push_back(r.X_GO_before);
      after.push_back(r.X_GO_after);
    }
  const PoseFit fitted = find_pose_models(before, after, in.alignment);
  x.pose_models = fitted.models;
  const std::size_t n = before.size();
  x.A.n = n;
  if (n == 0) return;
  const bool desired = in.alignment.desired_X_GO.has_value();
  std::optional<LocalAlignment> local;
  if (!desired) local.emplace(fitted.models, before, after, in.alignment);
  const auto estimate = [&](const std::vector<double>& multiplicity) {
    if (local) return (*local)(multiplicity);
    const PoseFit refitted = refit_pose_models(fitted.models, before, after, multiplicity, in.alignment);
    return LocalAlignment::Estimate{refitted.alignment, refitted.standard_error};
  };
  const LocalAlignment::Estimate sample =
      local ? (*local)(std::vector<double>(n, 1.0)) : LocalAlignment::Estimate{fitted.alignment, fitted.standard_error};
  x.A.value = sample.alignment;
  // The resamples are drawn in order from one generator, a few per thread at a time, and estimated on any thread,
  // each into its own slot, so the interval does not depend on the thread count.
  const std::size_t resamples = static_cast<std::size_t>(std::max(in.bootstrap, 0));
  const std::size_t batch = 4 * static_cast<std::size_t>(std::max(in.threads, 1));
  std::vector<double> values(resamples), errors(resamples);
  std::vector<std::vector<double>> multiplicity(std::min(batch, resamples), std::vector<double>(n));
  for (std::size_t first = 0; first < resamples; first += batch) {
    const std::size_t count = std::min(batch, resamples - first);
    for (std::size_t b = 0; b < count; ++b) {
      std::fill(multiplicity[b].begin(), multiplicity[b].end(), 0.0);
      for (std::size_t k = 0; k < n; ++k) multiplicity[b][rng.next() % n] += 1;
    }
    parallel_for(count, in.threads, [&](std::size_t b) {
      const LocalAlignment::Estimate e = estimate(multiplicity[b]);
      values[first + b] = e.alignment;
      errors[first + b] = e.standard_error;
    });
  }
  std::vector<double> pivots;
  for (std::size_t b = 0; b < resamples; ++b)
    if (errors[b] > 0) pivots.push_back((values[b] - x.A.value) / errors[b]);
  // A resample without an error (no family, or every family's a_j clamped at 0) has no pivot. When more than the
  // tail a bound reads from lack one, or the sample has none, the pivots would mislead: the percentiles then.
  const double error = sample.standard_error;
  const bool studentised = error > 0 && !values.empty() && 40 * pivots.size() >= 39 * values.size();
  const double low = studentised ? x.A.value - error * percentile(pivots, 0.975) : percentile(values, 0.025);
  const double high = studentised ? x.A.value - error * percentile(pivots, 0.025) : percentile(values, 0.975);
  // At least A +- z SE of the refitted halves: the bootstrap does not carry the freedom's choice.
  const double halves = local ? kZ95 * half_sample_error(before, after, in.alignment, rng, in.threads) : 0.0;
  x.A.low = std::clamp(std::min(low, x.A.value - halves), 0.0, x.A.value);
  x.A.high = std::clamp(std::max(high, x.A.value + halves), x.A.value, 1.0);
}

}  // namespace

Interval wilson_interval(std::size_t k, std::size_t n) {
  Interval r;
  r.n = n;
  if (n == 0) return r;
  GLAB_ASSERT(k <= n);
  const double z = kZ95, nn = static_cast<double>(n), p = static_cast<double>(k) / nn;
  const double denom = 1 + z * z / nn;
  const double centre = (p + z * z / (2 * nn)) / denom;
  const double half = z * std::sqrt(p * (1 - p) / nn + z * z / (4 * nn * nn)) / denom;
  r.value = p;
  // The closed form is exact at k = 0 and k = n (low 0, high 1); rounding would put them 1e-17 off.
  r.low = k == 0 ? 0.0 : std::clamp(centre - half, 0.0, p);
  r.high = k == n ? 1.0 : std::clamp(centre + half, p, 1.0);
  return r;
}

Weights parse_weights(const std::string& text, Weights w) {
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.empty()) continue;
    const auto eq = item.find('=');
    const std::string key = item.substr(0, eq);
    double* target = key == "S" ? &w.S : key == "R" ? &w.R : key == "C" ? &w.C : key == "W" ? &w.W
                   : key == "A" ? &w.A : key == "V" ? &w.V : key == "zeta" ? &w.zeta : nullptr;
    if (!target)
      throw InputError("weights '" + text + "': unknown index '" + key + "' (the indices are S, R, C, W, A, V, zeta)");
    if (eq == std::string::npos) throw InputError("weights '" + text + "': '" + item + "' needs a value: " + key + "=NUMBER");
    const std::string value = item.substr(eq + 1);
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !std::isfinite(v))
      throw InputError("weights '" + text + "': " + key + "='" + value + "' is not a number");
    if (v < 0) throw InputError("weights '" + text + "': " + key + "=" + value + " is negative (weights must be >= 0)");
    *target = v;
  }
  if (w.S + w.R + w.C + w.W + w.A + w.V + w.zeta <= 0)
    throw InputError("weights '" + text + "': every weight is 0; at least one index must count");
  return w;
}

OutcomeCounts count_outcomes(const std::vector<GraspRecord>& records) {
  OutcomeCounts c;
  for (const auto& r : records) switch (r.outcome) {
      case Outcome::success: ++c.success; break;
      case Outcome::missed: ++c.missed; break;
      case Outcome::dropped: ++c.dropped; break;
      case Outcome::slipped: ++c.slipped; break;
      case Outcome::collision: ++c.collision; break;
      case Outcome::interference: ++c.interference; break;
      case Outcome::unstable: ++c.unstable; break;
    }
  return c;
}

double objective(const double (&q)[7], const double (&w)[7]) {
  double log_sum = 0, weight_sum = 0;
  for (int i = 0; i < 7; ++i) {
    GLAB_ASSERT(w[i] >= 0);
    if (w[i] == 0) continue;
    if (!(q[i] > 0)) return 0;
    log_sum += w[i] * std::log(q[i]);
    weight_sum += w[i];
  }
  GLAB_ASSERT(weight_sum > 0);
  return std::exp(log_sum / weight_sum);
}

double objective(const Indices& x, const Weights& w) {
  const double q[7] = {x.S.value, x.R.value, x.C.value, x.W.value, x.A.value, x.V, x.zeta};
  const double wt[7] = {w.S, w.R, w.C, w.W, w.A, w.V, w.zeta};
  return objective(q, wt);
}

Interval objective_interval(const Indices& x, const Weights& w) {
  const double wt[7] = {w.S, w.R, w.C, w.W, w.A, w.V, w.zeta};
  const double lo[7] = {std::min(x.S.low, x.S.value), std::min(x.R.low, x.R.value), std::min(x.C.low, x.C.value),
                        std::min(x.W.low, x.W.value), std::min(x.A.low, x.A.value), x.V, x.zeta};
  const double hi[7] = {std::max(x.S.high, x.S.value), std::max(x.R.high, x.R.value), std::max(x.C.high, x.C.value),
                        std::max(x.W.high, x.W.value), std::max(x.A.high, x.A.value), x.V, x.zeta};
  return {objective(x, w), objective(lo, wt), objective(hi, wt)};
}

Indices compute_indices(const IndexInputs& in, const Weights& weights) {
  Indices x;
  x.outcomes = count_outcomes(in.grasps);
  x.perturbed_outcomes = count_outcomes(in.perturbed);
  x.filtered_samples = in.filtered_samples;
  x.S = wilson_interval(x.outcomes.success, in.grasps.size() - x.outcomes.unstable);
  x.R = wilson_interval(x.perturbed_outcomes.success, in.perturbed.size() - x.perturbed_outcomes.unstable);
  x.C = wilson_interval(std::min(in.filtered_samples, x.outcomes.success + x.outcomes.interference),
                        in.filtered_samples);
  x.V = in.V;
  x.zeta = in.zeta;

  // W: the mean normalised epsilon of the successes, with a bootstrap interval.
  std::vector<double> w;
  for (const auto& r : in.grasps)
    if (r.outcome == Outcome::success) w.push_back(std::min(1.0, r.wrench.epsilon / in.friction));
  GraspRng rng(in.seed, 0x426f6f74ull);  // "Boot"
  auto mean = [](const std::vector<double>& v) {
    double s = 0;
    for (double e : v) s += e;
    return v.empty() ? 0.0 : s / static_cast<double>(v.size());
  };
  x.W.value = mean(w);
  x.W.n = w.size();
  if (!w.empty()) {
    std::vector<double> means;
    std::vector<double> resample(w.size());
    for (int b = 0; b < in.bootstrap; ++b) {
      for (double& e : resample) e = w[rng.next() % w.size()];
      means.push_back(mean(resample));
    }
    x.W.low = percentile(means, 0.025);
    x.W.high = percentile(means, 0.975);
  }

  // A: pose families of the grasps that ended in success or interference.
  alignment_index_of(in, rng, x);
  x.Q = objective(x, weights);
  return x;
}

}  // namespace glab
