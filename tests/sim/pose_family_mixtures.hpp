// Synthetic after-grasp poses drawn from known mixtures of pose families and a background, with their true
// alignment (eq. 9): for tests of the alignment index and its interval, without simulation.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "sim/random.hpp"

namespace glab::test {

constexpr double kDegree = 0.017453292519943295;

// A family: before-grasp poses scattered about its centre (sd per axis), after-grasp poses gathered about it.
struct Family {
  double share = 1;
  Eigen::Vector3d p_GO = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_GO = Eigen::Matrix3d::Identity();
  double before_mm = 3, before_deg = 3, after_mm = 0.3, after_deg = 0.3;
  // Its true a_j: distances to the centre in units of 1 mm and 1 deg, each of three Gaussian axes, so
  // rms = sqrt(3 mm^2 + 3 deg^2) before and after.
  double alignment() const {
    return 1 - std::hypot(after_mm, after_deg) / std::hypot(before_mm, before_deg);
  }
};

inline Eigen::Isometry3d scattered(const Eigen::Vector3d& p, const Eigen::Matrix3d& R, double mm, double deg,
                                   GraspRng& rng) {
  const Eigen::Vector3d dp(rng.normal(), rng.normal(), rng.normal());
  const Eigen::Vector3d w = Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()) * deg * kDegree;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = p + dp * mm * 1e-3;
  X.linear() = (w.norm() > 0 ? Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix()
                             : Eigen::Matrix3d::Identity()) * R;
  return X;
}

// Poses of `families` (shares summing to at most 1) and, for the rest, a background the grasp left where it was:
// uniform within +-15 mm and +-20 deg per axis, after = before.
struct Mixture {
  std::vector<Family> families;
  std::vector<Eigen::Isometry3d> before, after;
  std::vector<int> family_of;  // -1: background

  Mixture(std::vector<Family> f, std::size_t n, std::uint64_t seed) : families(std::move(f)) {
    GraspRng rng(seed, 0x4d6978ull);
    for (std::size_t i = 0; i < n; ++i) {
      double u = rng.uniform();
      int j = 0;
      while (j < static_cast<int>(families.size()) && u >= families[static_cast<std::size_t>(j)].share)
        u -= families[static_cast<std::size_t>(j++)].share;
      if (j == static_cast<int>(families.size())) {
        const Eigen::Vector3d p(rng.uniform(-15e-3, 15e-3), rng.uniform(-15e-3, 15e-3), rng.uniform(-15e-3, 15e-3));
        const Eigen::Vector3d w(rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(-20, 20));
        Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
        X.translation() = p;
        X.linear() = Eigen::AngleAxisd(w.norm() * kDegree, w.normalized()).toRotationMatrix();
        before.push_back(X);
        after.push_back(X);
        family_of.push_back(-1);
        continue;
      }
      const Family& fam = families[static_cast<std::size_t>(j)];
      before.push_back(scattered(fam.p_GO, fam.R_GO, fam.before_mm, fam.before_deg, rng));
      after.push_back(scattered(fam.p_GO, fam.R_GO, fam.after_mm, fam.after_deg, rng));
      family_of.push_back(j);
    }
  }
  // The population's A.
  double true_alignment() const {
    double a = 0;
    for (const Family& f : families) a += f.share * f.alignment();
    return a;
  }
  // The A of the families as drawn: their realised counts with their true a_j.
  double drawn_alignment() const {
    double a = 0;
    for (int j : family_of)
      if (j >= 0) a += families[static_cast<std::size_t>(j)].alignment();
    return a / static_cast<double>(family_of.size());
  }
};

// The three mixtures of the tests: one family, two families 8 mm apart, and a family in uniform scatter.
inline std::vector<Family> one_family() { return {Family{}}; }
inline std::vector<Family> two_families() {
  Family a, b;
  a.share = 0.6;
  a.after_mm = a.after_deg = 0.2;
  b.share = 0.4;
  b.p_GO = Eigen::Vector3d(8e-3, 0, 0);
  b.R_GO = Eigen::AngleAxisd(30 * kDegree, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  b.after_mm = b.after_deg = 0.5;
  return {a, b};
}
inline std::vector<Family> family_in_scatter() {
  Family a;
  a.share = 0.7;
  return {a};
}

}  // namespace glab::test
