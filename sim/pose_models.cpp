#include "sim/pose_models.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/errors.hpp"
#include "sim/random.hpp"

namespace glab {
namespace {

// The background's log kernel: a family's kernel three widths from its centre.
constexpr double kLogBackground = -4.5;
// Two modes nearer than this (in kernel widths) are one: the kernel density of two poses has two modes only when they
// lie more than two kernel widths apart, and mean shift brings the seeds of one mode together (slowly at its top).
constexpr double kSameMode = 1.0;

double rotation_angle(const Eigen::Matrix3d& R) { return std::acos(std::clamp((R.trace() - 1) / 2, -1.0, 1.0)); }

struct Offsets {
  double position = 0, angle = 0;
};

// Pose X's offsets from model m: its distance from the centre (from the axis, for a turning model) and its angle to
// the centre's rotation (to the axis). Apart, so that a tolerance test takes the angle's acos only when it must.
double position_offset(const PoseModel& m, const Eigen::Isometry3d& X) {
  const Eigen::Vector3d dp = X.translation() - m.X_GO.translation();
  return m.free_turn ? (dp - dp.dot(m.axis_G) * m.axis_G).norm() : dp.norm();
}
double angle_offset(const PoseModel& m, const Eigen::Isometry3d& X) {
  if (m.free_turn) return std::acos(std::clamp((X.linear() * m.axis_O).dot(m.axis_G), -1.0, 1.0));
  return rotation_angle(X.linear() * m.X_GO.linear().transpose());
}
Offsets offsets_of(const PoseModel& m, const Eigen::Isometry3d& X) { return {position_offset(m, X), angle_offset(m, X)}; }

// The squared distance in units of the kernel's widths.
double tolerance_distance2(const PoseModel& m, const Eigen::Isometry3d& X, const AlignmentSettings& s) {
  const Offsets o = offsets_of(m, X);
  const double p = o.position / s.position_tolerance, a = o.angle / s.angle_tolerance;
  return p * p + a * a;
}

// The kernel: Gaussian, its widths position_tolerance and angle_tolerance.
double log_kernel(double distance2) { return -distance2 / 2; }

// The kernel of model m at pose X.
double kernel_at(const PoseModel& m, const Eigen::Isometry3d& X, const AlignmentSettings& s) {
  return std::exp(log_kernel(tolerance_distance2(m, X, s)));
}

// A model through after-pose i, turning with after-pose k (or the fixed pose i when they hardly differ in rotation).
PoseModel model_from(const Eigen::Isometry3d& Xi, const Eigen::Isometry3d& Xk, const AlignmentSettings& s) {
  PoseModel m;
  m.X_GO = Xi;
  const Eigen::AngleAxisd relative(Eigen::Matrix3d(Xi.linear().transpose() * Xk.linear()));
  if (std::abs(relative.angle()) < 2 * s.angle_tolerance) {
    m.free_turn = false;
    return m;
  }
  m.axis_O = relative.axis().normalized();
  m.axis_G = (Xi.linear() * m.axis_O).normalized();
  return m;
}

// Whether pose X lies within the tolerances of model m, the position checked first: most poses fail it, and then
// the angle's acos is not taken.
bool within_tolerances(const PoseModel& m, const Eigen::Isometry3d& X, const AlignmentSettings& s) {
  return position_offset(m, X) <= s.position_tolerance && angle_offset(m, X) <= s.angle_tolerance;
}

std::vector<std::size_t> inliers(const PoseModel& m, const std::vector<Eigen::Isometry3d>& after,
                                 const std::vector<std::size_t>& among, const AlignmentSettings& s) {
  std::vector<std::size_t> in;
  for (std::size_t i : among)
    if (within_tolerances(m, after[i], s)) in.push_back(i);
  return in;
}

// The model's centre (and axis) moved to the weighted mean of the poses: for a pose, the mean position and the
// rotation nearest the weighted sum of the rotations (the chordal mean); for an axis, the mean position and the mean
// direction the poses give the object's axis.
void move_to_mean(PoseModel& m, const std::vector<double>& weights, const std::vector<Eigen::Isometry3d>& after) {
  double total = 0;
  Eigen::Vector3d p = Eigen::Vector3d::Zero(), axis = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < after.size(); ++i) {
    const double w = weights[i];
    if (w == 0) continue;
    total += w;
    p += w * after[i].translation();
    if (m.free_turn) axis += w * (after[i].linear() * m.axis_O);
    else rotation += w * after[i].linear();
  }
  if (!(total > 0)) return;
  m.X_GO.translation() = p / total;
  if (m.free_turn) {
    if (axis.norm() > 0) m.axis_G = axis.normalized();
    return;
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(rotation, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d flip = Eigen::Matrix3d::Identity();
  flip(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
  m.X_GO.linear() = svd.matrixU() * flip * svd.matrixV().transpose();
}

// An axis model leaves the turn about it and the slide along it free, so it holds any tight family: it stands only
// when the pose that gave it its axis (b) is on it (a pair from two families is not) and most of its inliers lie
// beyond the kernel's widths from the pose at their mean (the object does turn or slide).
bool keeps_turning(const PoseModel& m, const std::vector<Eigen::Isometry3d>& after, std::size_t b,
                   const AlignmentSettings& s) {
  if (!within_tolerances(m, after[b], s)) return false;
  PoseModel fixed;
  fixed.free_turn = false;
  fixed.X_GO = after[m.members.front()];
  std::vector<double> w(after.size(), 0.0);
  for (std::size_t i : m.members) w[i] = 1;
  move_to_mean(fixed, w, after);
  return 2 * inliers(fixed, after, m.members, s).size() < m.members.size();
}

// Seeds: RANSAC, largest first, each one's inliers removed before the next is sought. Inliers are counted within
// half the kernel's widths (1 mm and 2 deg, the original's tolerances), so that a family gets several seeds rather
// than two near families one seed between them.
std::vector<PoseModel> seeds_of(const std::vector<Eigen::Isometry3d>& after, const AlignmentSettings& s) {
  AlignmentSettings narrow = s;
  narrow.position_tolerance /= 2;
  narrow.angle_tolerance /= 2;
  std::vector<PoseModel> seeds;
  std::vector<std::size_t> remaining(after.size());
  for (std::size_t i = 0; i < remaining.size(); ++i) remaining[i] = i;
  GraspRng rng(s.seed, 0x416c69676eull);  // "Align"
  while (remaining.size() >= 2) {
    PoseModel best;
    for (int t = 0; t < s.ransac_pairs; ++t) {
      const std::size_t a = remaining[rng.next() % remaining.size()];
      const std::size_t b = remaining[rng.next() % remaining.size()];
      if (a == b) continue;
      PoseModel m = model_from(after[a], after[b], narrow);
      m.members = inliers(m, after, remaining, narrow);
      if (m.free_turn && !keeps_turning(m, after, b, s)) {
        m = PoseModel{};
        m.free_turn = false;
        m.X_GO = after[a];
        m.members = inliers(m, after, remaining, narrow);
      }
      if (m.members.size() > best.members.size()) best = std::move(m);
    }
    if (best.members.size() < std::clamp<std::size_t>(s.min_members, 1, 2)) break;
    std::vector<std::size_t> rest;
    std::set_difference(remaining.begin(), remaining.end(), best.members.begin(), best.members.end(),
                        std::back_inserter(rest));
    remaining = std::move(rest);
    seeds.push_back(std::move(best));
  }
  return seeds;
}

// Mean shift: each model climbs the kernel density of the after-poses (every pose weighted by its kernel at the
// model and its multiplicity), `steps` times. The weights do not compete between models, so a model's path depends
// on the poses alone, not on which other models there are.
void mean_shift(std::vector<PoseModel>& models, const std::vector<Eigen::Isometry3d>& after,
                const std::vector<double>& multiplicity, const AlignmentSettings& s, int steps) {
  std::vector<double> w(after.size());
  for (PoseModel& m : models)
    for (int step = 0; step < steps; ++step) {
      for (std::size_t i = 0; i < after.size(); ++i)
        w[i] = multiplicity[i] == 0 ? 0.0 : multiplicity[i] * kernel_at(m, after[i], s);
      move_to_mean(m, w, after);
    }
}

// The kernel mass of the poses at a model.
double mass_at(const PoseModel& m, const std::vector<Eigen::Isometry3d>& after, const std::vector<double>& multiplicity,
               const AlignmentSettings& s) {
  double mass = 0;
  for (std::size_t i = 0; i < after.size(); ++i)
    if (multiplicity[i] != 0) mass += multiplicity[i] * kernel_at(m, after[i], s);
  return mass;
}

// Of the models at one mode, the one seeded by the most poses stays (seeds come largest first). An axis and a pose at
// one mode are one family too: the axis stays only when it holds twice the kernel mass of the pose (the object turns
// or slides about it), else the pose does (the axis held the pose's family and whatever lay along its line).
void merge_modes(std::vector<PoseModel>& models, const std::vector<Eigen::Isometry3d>& after,
                 const std::vector<double>& multiplicity, const AlignmentSettings& s) {
  std::vector<PoseModel> kept;
  for (PoseModel& m : models) {
    bool same = false;
    for (const PoseModel& k : kept)
      same = same || (k.free_turn == m.free_turn && tolerance_distance2(k, m.X_GO, s) < kSameMode * kSameMode);
    if (!same) kept.push_back(std::move(m));
  }
  std::vector<double> mass;
  for (const PoseModel& m : kept) mass.push_back(mass_at(m, after, multiplicity, s));
  std::vector<char> drop(kept.size(), 0);
  for (std::size_t f = 0; f < kept.size(); ++f)
    for (std::size_t x = 0; x < kept.size(); ++x) {
      if (!kept[f].free_turn || kept[x].free_turn || drop[f] || drop[x]) continue;
      if (tolerance_distance2(kept[f], kept[x].X_GO, s) >= kSameMode * kSameMode) continue;
      if (mass[f] >= 2 * mass[x]) drop[x] = 1;
      else drop[f] = 1;
    }
  models.clear();
  for (std::size_t j = 0; j < kept.size(); ++j)
    if (!drop[j]) models.push_back(std::move(kept[j]));
}

// Memberships r[j][i] (times the pose's multiplicity) of pose i in family j: the families' kernels and the
// background's, in proportion to their shares, which a few EM steps estimate. Sets each family's share and weight.
std::vector<std::vector<double>> memberships(std::vector<PoseModel>& models,
                                             const std::vector<Eigen::Isometry3d>& after,
                                             const std::vector<double>& multiplicity, const AlignmentSettings& s) {
  const std::size_t k = models.size();
  std::vector<std::vector<double>> kernels(k, std::vector<double>(after.size()));
  for (std::size_t j = 0; j < k; ++j)
    for (std::size_t i = 0; i < after.size(); ++i)
      kernels[j][i] = kernel_at(models[j], after[i], s);
  double n = 0;
  for (double m : multiplicity) n += m;
  std::vector<double> share(k + 1, 1.0 / static_cast<double>(k + 1));  // the last: the background's
  std::vector<std::vector<double>> r(k, std::vector<double>(after.size()));
  std::vector<double> p(k + 1);
  for (int step = 0; step < 10; ++step) {
    std::vector<double> next(k + 1, 0.0);
    for (std::size_t i = 0; i < after.size(); ++i) {
      double sum = p[k] = share[k] * std::exp(kLogBackground);
      for (std::size_t j = 0; j < k; ++j) sum += p[j] = share[j] * kernels[j][i];
      for (std::size_t j = 0; j <= k; ++j) {
        const double rij = sum > 0 ? multiplicity[i] * p[j] / sum : 0.0;
        if (j < k) r[j][i] = rij;
        next[j] += rij;
      }
    }
    for (std::size_t j = 0; j <= k; ++j) share[j] = next[j] / n;
  }
  for (std::size_t j = 0; j < k; ++j) {
    models[j].share = share[j];
    models[j].weight = 0;
    for (double rij : r[j]) models[j].weight += rij;
  }
  return r;
}

// A family's alignment from its summed membership W, and the summed squared distances of its members after (Sa) and
// before (Sb) the grasp: a_j = max(0, 1 - R), R = rms_after / rms_before. rms_after divides by W - 1: the centre is
// (near) the members' own mean after the grasp, which takes one degree of freedom from their scatter about it
// (Bessel); without it a family of n poses reads (1 - a_j) / 2n too well aligned. The before poses played no part
// in placing it. Also the derivatives of g = W a_j by W, Sa and Sb, for A's error.
struct FamilyScatter {
  double rms_before = 0, rms_after = 0, alignment = 0;
  double dg_dW = 0, dg_dSa = 0, dg_dSb = 0;
};

FamilyScatter family_scatter(double W, double Sa, double Sb) {
  FamilyScatter f;
  W = std::max(W, std::numeric_limits<double>::min());
  const bool bessel = W - 1 > W / 2;
  const double dof = bessel ? W - 1 : W / 2;
  f.rms_before = std::sqrt(Sb / W);
  f.rms_after = std::sqrt(Sa / dof);
  if (!(f.rms_before > 0)) return f;
  const double R = f.rms_after / f.rms_before;
  if (!(R < 1) || !(Sa > 0)) {  // a_j = 0 (clamped), or 1 with nothing to vary
    f.alignment = R < 1 ? 1.0 : 0.0;
    return f;
  }
  f.alignment = 1 - R;
  const double dR_dW = R * (1 / (2 * W) - 1 / (2 * (bessel ? dof : W)));
  f.dg_dW = (1 - R) - W * dR_dW;
  f.dg_dSa = -W * R / (2 * Sa);
  f.dg_dSb = W * R / (2 * Sb);
  return f;
}

// Mean shift from `models`, one model a mode, the memberships, each family's alignment, and A's standard error by
// the infinitesimal jackknife: with the centres and memberships held, u_i = dA/dm_i is pose i's influence on A, and
// the error is the spread of the u_i over the poses (counted by multiplicity). Families of a summed membership below
// min_members go.
PoseFit fit(std::vector<PoseModel> models, const std::vector<Eigen::Isometry3d>& before,
            const std::vector<Eigen::Isometry3d>& after, const std::vector<double>& multiplicity,
            const AlignmentSettings& s, int steps) {
  const bool desired = s.desired_X_GO.has_value();
  if (!desired) {
    mean_shift(models, after, multiplicity, s, steps);
    merge_modes(models, after, multiplicity, s);
  }
  std::vector<std::vector<double>> r = memberships(models, after, multiplicity, s);
  if (!desired) {
    std::vector<PoseModel> kept;
    for (PoseModel& m : models)
      if (m.weight >= static_cast<double>(s.min_members)) kept.push_back(std::move(m));
    if (kept.size() != models.size()) {
      models = std::move(kept);
      r = memberships(models, after, multiplicity, s);
    }
  }
  double n = 0;
  for (double m : multiplicity) n += m;
  std::vector<double> u(after.size(), 0.0), da2(after.size()), db2(after.size());
  for (std::size_t j = 0; j < models.size(); ++j) {
    PoseModel& m = models[j];
    double Sb = 0, Sa = 0;
    m.members.clear();
    for (std::size_t i = 0; i < after.size(); ++i) {
      const double w = r[j][i];
      if (w == 0) continue;
      db2[i] = std::pow(pose_model_distance(m, before[i], s), 2);
      da2[i] = std::pow(pose_model_distance(m, after[i], s), 2);
      Sb += w * db2[i];
      Sa += w * da2[i];
      if (w >= 0.5 * multiplicity[i]) m.members.push_back(i);
    }
    const FamilyScatter f = family_scatter(m.weight, Sa, Sb);
    m.rms_before = f.rms_before;
    m.rms_after = f.rms_after;
    m.alignment = f.alignment;
    for (std::size_t i = 0; i < after.size(); ++i)
      if (r[j][i] != 0) u[i] += r[j][i] / multiplicity[i] * (f.dg_dW + da2[i] * f.dg_dSa + db2[i] * f.dg_dSb);
  }
  std::stable_sort(models.begin(), models.end(),
                   [](const PoseModel& a, const PoseModel& b) { return a.weight > b.weight; });
  PoseFit result;
  result.alignment = alignment_index(models, n);
  // dA/dm_i = (sum_j dg_j/dm_i - A) / n; its spread over the resampled poses.
  double mean = 0, var = 0;
  for (std::size_t i = 0; i < u.size(); ++i) mean += multiplicity[i] * (u[i] - result.alignment) / n;
  for (std::size_t i = 0; i < u.size(); ++i)
    if (multiplicity[i] != 0) var += multiplicity[i] * std::pow((u[i] - result.alignment) / n - mean / n, 2);
  result.standard_error = std::sqrt(var);
  result.models = std::move(models);
  return result;
}

}  // namespace

double pose_model_distance(const PoseModel& m, const Eigen::Isometry3d& X, const AlignmentSettings& s) {
  const Offsets o = offsets_of(m, X);
  return std::hypot(o.position / s.position_scale, o.angle / s.angle_scale);
}

PoseFit find_pose_models(const std::vector<Eigen::Isometry3d>& before, const std::vector<Eigen::Isometry3d>& after,
                         const AlignmentSettings& s) {
  GLAB_ASSERT(before.size() == after.size());
  if (after.empty()) return {};
  std::vector<PoseModel> seeds;
  if (s.desired_X_GO) {
    PoseModel m;
    m.X_GO = *s.desired_X_GO;
    m.free_turn = s.desired_axis_G.norm() > 0;
    if (m.free_turn) {
      m.axis_G = s.desired_axis_G.normalized();
      m.axis_O = m.X_GO.linear().transpose() * m.axis_G;
    }
    seeds.push_back(m);
  } else {
    seeds = seeds_of(after, s);
  }
  return fit(std::move(seeds), before, after, std::vector<double>(after.size(), 1.0), s, s.fit_iterations);
}

PoseFit refit_pose_models(const std::vector<PoseModel>& fitted, const std::vector<Eigen::Isometry3d>& before,
                          const std::vector<Eigen::Isometry3d>& after, const std::vector<double>& multiplicity,
                          const AlignmentSettings& s) {
  GLAB_ASSERT(before.size() == after.size() && multiplicity.size() == after.size());
  return fit(fitted, before, after, multiplicity, s, s.refit_iterations);
}

double alignment_index(const std::vector<PoseModel>& models, double poses) {
  if (!(poses > 0)) return 0;
  double sum = 0;
  for (const PoseModel& m : models) sum += m.weight * m.alignment;
  return sum / poses;
}

namespace {

// A rotation's vector (axis times angle, rad), for offsets about a pose.
Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

// Beyond this squared distance in kernel widths a neighbour weighs under 1e-11: left out.
constexpr double kFarKernel2 = 50;

// A local family's sums over its neighbours, each counted by its weight times its multiplicity.
struct LocalSums {
  double W = 0, after2 = 0, before2 = 0;
  Eigen::Matrix<double, 6, 1> after = Eigen::Matrix<double, 6, 1>::Zero(), before = after;
};

// g = rho(W) a(W, Sa, Sb) and its derivatives by W, Sa and Sb.
struct LocalTerm {
  double g = 0, dW = 0, dSa = 0, dSb = 0;
};

LocalTerm local_term(double W, double Sa, double Sb, double min_members) {
  LocalTerm t;
  const double ramp = (W - min_members + 1) / 2;
  if (!(ramp > 0) || !(W > 1) || !(Sb > 0)) return t;
  const double rho = std::min(ramp, 1.0), drho = ramp < 1 ? 0.5 : 0.0;
  Sa = std::max(Sa, 0.0);
  const double R = std::sqrt(Sa * W / ((W - 1) * Sb));
  if (!(R < 1)) return t;
  t.g = rho * (1 - R);
  t.dW = drho * (1 - R) - rho * R / 2 * (1 / W - 1 / (W - 1));
  if (Sa > 0) t.dSa = -rho * R / (2 * Sa);
  t.dSb = rho * R / (2 * Sb);
  return t;
}

}  // namespace

LocalAlignment::LocalAlignment(const std::vector<PoseModel>& families, const std::vector<Eigen::Isometry3d>& before,
                               const std::vector<Eigen::Isometry3d>& after, const AlignmentSettings& s)
    : poses_(after.size()), min_members_(static_cast<double>(s.min_members)) {
  GLAB_ASSERT(before.size() == after.size());
  const std::size_t n = after.size();
  // Each pose's freedom: its nearest family's (in kernel widths), whether or not it is a member. In a continuum of end
  // poses (a cap turning on a flat face) most poses belong to no family fully, and the families come and go; their
  // freedom is the same everywhere along it.
  std::vector<const PoseModel*> family(n, nullptr);
  for (std::size_t i = 0; i < n; ++i) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const PoseModel& m : families)
      if (const double d2 = tolerance_distance2(m, after[i], s); d2 < nearest) {
        nearest = d2;
        family[i] = &m;
      }
  }
  const std::size_t every = std::max<std::size_t>(1, (n + s.max_centres - 1) / std::max<std::size_t>(s.max_centres, 1));
  is_centre_.assign(n, 0);
  for (std::size_t i = 0; i < n; i += every) {
    centres_.push_back(i);
    is_centre_[i] = 1;
  }
  first_.assign(centres_.size() + 1, 0);
  for (std::size_t c = 0; c < centres_.size(); ++c) {
    const std::size_t i = centres_[c];
    first_[c] = neighbours_.size();
    const Eigen::Isometry3d& Xi = after[i];
    const bool turns = family[i] && family[i]->free_turn;
    // A turning family's frame: its axis through pose i, and two directions across it.
    const Eigen::Vector3d axis_O = turns ? family[i]->axis_O : Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d a_G = (Xi.linear() * axis_O).normalized();
    const Eigen::Vector3d e1 = a_G.unitOrthogonal(), e2 = a_G.cross(e1);
    // Offsets of pose X from pose i: position (m) and angle (rad) vectors, and the kernel's squared distance.
    const double pt2 = s.position_tolerance * s.position_tolerance;
    const auto offsets = [&](const Eigen::Isometry3d& X, std::array<double, 6>& out, bool near_only) {
      const Eigen::Vector3d d = X.translation() - Xi.translation();
      out.fill(0);
      double p2 = 0, a2 = 0;
      if (near_only && (turns ? d.squaredNorm() - std::pow(d.dot(a_G), 2) : d.squaredNorm()) > kFarKernel2 * pt2)
        return kFarKernel2 + 1;  // too far in position alone
      if (turns) {
        const Eigen::Vector3d u = X.linear() * axis_O;
        const Eigen::Vector3d across(0, u.dot(e1), u.dot(e2));
        const double angle = std::acos(std::clamp(u.dot(a_G), -1.0, 1.0));
        const double len = across.norm();
        const Eigen::Vector3d v = len > 0 ? Eigen::Vector3d(angle * across / len) : Eigen::Vector3d::Zero();
        out = {d.dot(e1) / s.position_scale, d.dot(e2) / s.position_scale, v.y() / s.angle_scale,
               v.z() / s.angle_scale, 0, 0};
        p2 = std::pow(d.dot(e1), 2) + std::pow(d.dot(e2), 2);
        a2 = angle * angle;
      } else {
        const Eigen::Vector3d w = rotation_vector(X.linear() * Xi.linear().transpose());
        for (int axis = 0; axis < 3; ++axis) {
          out[static_cast<std::size_t>(axis)] = d[axis] / s.position_scale;
          out[static_cast<std::size_t>(axis) + 3] = w[axis] / s.angle_scale;
        }
        p2 = d.squaredNorm();
        a2 = w.squaredNorm();
      }
      return p2 / pt2 + a2 / (s.angle_tolerance * s.angle_tolerance);
    };
    for (std::size_t k = 0; k < n; ++k) {
      Neighbour nb;
      nb.k = k;
      const double d2 = offsets(after[k], nb.after, true);
      if (d2 > kFarKernel2) continue;
      nb.w = std::exp(log_kernel(d2));
      offsets(before[k], nb.before, false);
      neighbours_.push_back(nb);
    }
  }
  first_[centres_.size()] = neighbours_.size();
}

LocalAlignment::Estimate LocalAlignment::operator()(const std::vector<double>& multiplicity) const {
  const std::size_t n = poses();
  GLAB_ASSERT(multiplicity.size() == n);
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  const auto vec = [](const std::array<double, 6>& a) { return Eigen::Map<const Vec6>(a.data()); };
  // A = sum_c m_c g_c / N over the centres c, N = sum_c m_c; dA/dm_k = ([k a centre] (g_k - A) + sum_c m_c
  // dg_c/dm_k) / N, each g_c's derivatives through its W, Sa and Sb.
  double total = 0;
  for (std::size_t i : centres_) total += multiplicity[i];
  Estimate e;
  if (!(total > 0)) return e;
  std::vector<double> g(n, 0.0), influence(n, 0.0);
  for (std::size_t c = 0; c < centres_.size(); ++c) {
    const std::size_t i = centres_[c];
    if (multiplicity[i] == 0) continue;
    LocalSums sum;
    for (std::size_t at = first_[c]; at < first_[c + 1]; ++at) {
      const Neighbour& nb = neighbours_[at];
      // The centre counts once in its own family, however often a resample drew it: its copies lie exactly on it, and
      // as neighbours they would make a family of one pose with no scatter.
      const double w = nb.k == i ? nb.w : nb.w * multiplicity[nb.k];
      if (w == 0) continue;
      sum.W += w;
      sum.after += w * vec(nb.after);
      sum.before += w * vec(nb.before);
      sum.after2 += w * vec(nb.after).squaredNorm();
      sum.before2 += w * vec(nb.before).squaredNorm();
    }
    if (!(sum.W > 0)) continue;
    const Vec6 M = sum.after / sum.W, Mb = sum.before / sum.W;
    const double Sa = sum.after2 - sum.W * M.squaredNorm();
    const double Sb = sum.before2 - 2 * M.dot(sum.before) + sum.W * M.squaredNorm();
    const LocalTerm t = local_term(sum.W, Sa, Sb, min_members_);
    g[i] = t.g;
    e.alignment += multiplicity[i] * t.g;
    if (t.g == 0 && t.dW == 0) continue;
    for (std::size_t at = first_[c]; at < first_[c + 1]; ++at) {
      const Neighbour& nb = neighbours_[at];
      if (multiplicity[nb.k] == 0 || nb.k == i) continue;
      const Vec6 da = vec(nb.after) - M;
      const double dSa = da.squaredNorm();
      const double dSb = (vec(nb.before) - M).squaredNorm() + 2 * (M - Mb).dot(da);
      influence[nb.k] += multiplicity[i] * nb.w * (t.dW + t.dSa * dSa + t.dSb * dSb);
    }
  }
  e.alignment /= total;
  double mean = 0, var = 0;
  double counted = 0;
  for (std::size_t k = 0; k < n; ++k) {
    influence[k] = ((is_centre_[k] ? g[k] - e.alignment : 0.0) + influence[k]) / total;
    counted += multiplicity[k];
  }
  for (std::size_t k = 0; k < n; ++k) mean += multiplicity[k] * influence[k] / counted;
  for (std::size_t k = 0; k < n; ++k)
    if (multiplicity[k] != 0) var += multiplicity[k] * std::pow(influence[k] - mean, 2);
  e.standard_error = std::sqrt(var);
  return e;
}

}  // namespace glab
