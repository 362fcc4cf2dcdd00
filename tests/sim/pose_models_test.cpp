// The pose families behind the alignment index (sim/pose_models.hpp) on synthetic poses of known mixtures
// (tests/sim/pose_family_mixtures.hpp): A is their known alignment, and it does not jump when the poses move a little.
#include "sim/pose_models.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "pose_family_mixtures.hpp"

namespace glab {
namespace {

using test::Family;
using test::Mixture;

double alignment_of(const std::vector<Eigen::Isometry3d>& before, const std::vector<Eigen::Isometry3d>& after) {
  return find_pose_models(before, after, AlignmentSettings{}).alignment;
}

// The local alignment, the index itself (LocalAlignment).
double local_alignment_of(const std::vector<Eigen::Isometry3d>& before, const std::vector<Eigen::Isometry3d>& after) {
  const AlignmentSettings s;
  const LocalAlignment local(find_pose_models(before, after, s).models, before, after, s);
  return local(std::vector<double>(after.size(), 1.0)).alignment;
}

// Each pose moved 0.1 mm in a random direction and turned 0.1 deg about a random axis.
Eigen::Isometry3d nudged(const Eigen::Isometry3d& X, GraspRng& rng) {
  const Eigen::Vector3d d = Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized();
  const Eigen::Vector3d axis = Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized();
  Eigen::Isometry3d Y = X;
  Y.translation() += 0.1e-3 * d;
  Y.linear() = Eigen::AngleAxisd(0.1 * test::kDegree, axis).toRotationMatrix() * X.linear();
  return Y;
}

TEST(PoseModels, KnownMixturesGiveTheirKnownAlignment) {
  for (const auto& families : {test::one_family(), test::two_families(), test::family_in_scatter()}) {
    const Mixture m(families, 3000, 11);
    const PoseFit fit = find_pose_models(m.before, m.after, AlignmentSettings{});
    EXPECT_EQ(fit.models.size(), families.size());
    const double A = fit.alignment;
    EXPECT_DOUBLE_EQ(A, alignment_index(fit.models, 3000.0));
    EXPECT_NEAR(A, m.drawn_alignment(), 0.02) << families.size() << " families, share " << families[0].share;
    EXPECT_NEAR(A, m.true_alignment(), 0.03);
  }
}

// Where the hard tolerances used to split and merge families at random: two families 1.5 mm apart, each about as
// wide as the tolerance, beside the three mixtures above.
std::vector<Family> ambiguous() {
  Family a, b;
  a.share = b.share = 0.45;
  a.after_mm = b.after_mm = 0.6;
  a.after_deg = b.after_deg = 0.8;
  b.p_GO = Eigen::Vector3d(1.5e-3, 0, 0);
  return {a, b};
}

// The largest change of `alignment` when every pose of 300 from each mixture (seeds 1 to `seeds`) is moved 0.1 mm and
// turned 0.1 deg, `nudges` times.
template <class Alignment>
double largest_change_under_nudges(Alignment alignment, std::uint64_t seeds, std::uint64_t nudges) {
  double largest = 0;
  for (const auto& families : {test::one_family(), test::two_families(), test::family_in_scatter(), ambiguous()})
    for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
      const Mixture m(families, 300, seed);
      const double A = alignment(m.before, m.after);
      for (std::uint64_t nudge = 0; nudge < nudges; ++nudge) {
        GraspRng rng(seed, nudge);
        std::vector<Eigen::Isometry3d> before, after;
        for (std::size_t i = 0; i < m.after.size(); ++i) {
          before.push_back(nudged(m.before[i], rng));
          after.push_back(nudged(m.after[i], rng));
        }
        largest = std::max(largest, std::abs(alignment(before, after) - A));
      }
    }
  return largest;
}

TEST(PoseModels, PosesMoved0p1MillimetreAnd0p1DegreeMoveALessThan0p02) {
  EXPECT_LT(largest_change_under_nudges(alignment_of, 3, 10), 0.02);
}

// A bootstrap resample counted once each is the sample itself: the refit stays at the fit.
TEST(PoseModels, RefitToTheSampleItselfKeepsTheFit) {
  const Mixture m(test::two_families(), 400, 5);
  const PoseFit fitted = find_pose_models(m.before, m.after, AlignmentSettings{});
  const PoseFit refitted =
      refit_pose_models(fitted.models, m.before, m.after, std::vector<double>(400, 1.0), AlignmentSettings{});
  ASSERT_EQ(refitted.models.size(), fitted.models.size());
  EXPECT_NEAR(refitted.alignment, fitted.alignment, 1e-6);
  EXPECT_NEAR(refitted.standard_error, fitted.standard_error, 1e-6);
  for (std::size_t j = 0; j < fitted.models.size(); ++j)
    EXPECT_NEAR(refitted.models[j].weight, fitted.models[j].weight, 1e-3);
}

// Memberships are soft: a pose between two families shares itself between them, and no family claims more than
// the poses there are.
TEST(PoseModels, MembershipsSumToAtMostThePoses) {
  const Mixture m(ambiguous(), 300, 9);
  double total = 0;
  const PoseFit fit = find_pose_models(m.before, m.after, AlignmentSettings{});
  for (const PoseModel& f : fit.models) {
    EXPECT_GT(f.share, 0);
    EXPECT_GE(f.alignment, 0);
    EXPECT_LE(f.alignment, 1);
    total += f.weight;
  }
  EXPECT_LE(total, 300 + 1e-9);
  EXPECT_GT(total, 0.8 * 300);  // 90 % of the poses are in the two families
}

// The leave-one-out jackknife's error of `alignment` (of the poses' multiplicities), each of n poses left out in turn.
template <class Alignment>
double jackknife_error(std::size_t n, Alignment alignment) {
  std::vector<double> left_out;
  double mean = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> multiplicity(n, 1.0);
    multiplicity[i] = 0;
    left_out.push_back(alignment(multiplicity));
    mean += left_out.back() / static_cast<double>(n);
  }
  double sum2 = 0;
  for (double a : left_out) sum2 += (a - mean) * (a - mean);
  return std::sqrt(static_cast<double>(n - 1) / static_cast<double>(n) * sum2);
}

// A's infinitesimal-jackknife error agrees with the jackknife's, which refits the families with each pose left out
// in turn (centres and memberships free): the two estimate one spread, and differ by O(1/n) where A is smooth.
TEST(PoseModels, StandardErrorAgreesWithTheJackknife) {
  for (const auto& families : {test::one_family(), test::two_families(), test::family_in_scatter()}) {
    const std::size_t n = 80;
    const Mixture m(families, n, 13);
    const AlignmentSettings s;
    const PoseFit fitted = find_pose_models(m.before, m.after, s);
    const double error = fitted.standard_error;
    const double jackknife = jackknife_error(n, [&](const std::vector<double>& multiplicity) {
      return refit_pose_models(fitted.models, m.before, m.after, multiplicity, s).alignment;
    });
    EXPECT_GT(error, 0);
    EXPECT_NEAR(error / jackknife, 1.0, 0.05) << families.size() << " families, share " << families[0].share
                                             << ": jackknife " << jackknife << ", infinitesimal " << error;
  }
}


// Tight families a few kernel widths apart: each pose's neighbours are its family's, so the mean of the local
// alignments is the mixture's alignment.
TEST(LocalAlignment, KnownMixturesGiveTheirKnownAlignment) {
  for (const auto& families : {test::one_family(), test::two_families(), test::family_in_scatter()}) {
    const Mixture m(families, 3000, 11);
    EXPECT_NEAR(local_alignment_of(m.before, m.after), m.true_alignment(), 0.03)
        << families.size() << " families, share " << families[0].share;
  }
}

TEST(LocalAlignment, PosesMoved0p1MillimetreAnd0p1DegreeMoveALessThan0p02) {
  EXPECT_LT(largest_change_under_nudges(local_alignment_of, 2, 5), 0.02);
}

// Two families drawn apart from one place to 5 mm, the same draws at every separation: the fitted families go from
// one to two on the way (a hard switch), and A moves by little at each 0.25 mm step.
TEST(LocalAlignment, FamiliesThatSplitDoNotMakeAJump) {
  Family a, b;
  a.share = b.share = 0.5;
  a.after_mm = b.after_mm = 0.5;
  a.after_deg = b.after_deg = 0.8;
  const Mixture m({a, b}, 300, 21);
  std::set<std::size_t> counts;
  double previous = -1, largest = 0;
  for (double mm = 0; mm <= 5.0 + 1e-9; mm += 0.25) {
    std::vector<Eigen::Isometry3d> after = m.after, before = m.before;
    for (std::size_t i = 0; i < after.size(); ++i)
      if (m.family_of[i] == 1) {
        after[i].translation().x() += mm * 1e-3;
        before[i].translation().x() += mm * 1e-3;
      }
    counts.insert(find_pose_models(before, after, AlignmentSettings{}).models.size());
    const double A = local_alignment_of(before, after);
    if (previous >= 0) largest = std::max(largest, std::abs(A - previous));
    previous = A;
  }
  EXPECT_GE(counts.size(), 2u) << "the fitted family count never changed: the test crosses no switch";
  EXPECT_LT(largest, 0.02);  // the families' own A (alignment_index) steps 0.051 where the count changes
}

// A resample may draw a pose several times; its copies lie exactly on it and would make a family of their own with
// no scatter after the grasp (a = 1). The centre counts once in its own family: poses 50 mm apart, each moved 3 mm by
// the grasp, have no neighbours, and one drawn five times is still no family.
TEST(LocalAlignment, APoseDrawnOftenIsNoFamilyOfItsCopies) {
  std::vector<Eigen::Isometry3d> before, after;
  for (int i = 0; i < 20; ++i) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Vector3d(0.05 * i, 0, 0);
    after.push_back(X);
    X.translation().y() += 3e-3;
    before.push_back(X);
  }
  const AlignmentSettings s;
  const LocalAlignment local(find_pose_models(before, after, s).models, before, after, s);
  std::vector<double> multiplicity(20, 1.0);
  EXPECT_EQ(local(multiplicity).alignment, 0.0);
  multiplicity[3] = 5;
  EXPECT_EQ(local(multiplicity).alignment, 0.0);
  // Five distinct poses there, each 0.1 mm from the next, are a family, and the grasp aligned them.
  for (int k = 1; k < 5; ++k) {
    Eigen::Isometry3d X = after[3];
    X.translation().z() += 1e-4 * k;
    after.push_back(X);
    X.translation().y() += 3e-3 + 1e-4 * k;
    before.push_back(X);
  }
  const LocalAlignment five(find_pose_models(before, after, s).models, before, after, s);
  EXPECT_GT(five(std::vector<double>(24, 1.0)).alignment, 4.0 / 24);
}

// The infinitesimal jackknife's error agrees with the jackknife's (each pose left out in turn).
TEST(LocalAlignment, StandardErrorAgreesWithTheJackknife) {
  for (const auto& families : {test::one_family(), test::two_families(), test::family_in_scatter()}) {
    const std::size_t n = 120;
    const Mixture m(families, n, 13);
    const AlignmentSettings s;
    const LocalAlignment local(find_pose_models(m.before, m.after, s).models, m.before, m.after, s);
    const double error = local(std::vector<double>(n, 1.0)).standard_error;
    const double jackknife =
        jackknife_error(n, [&](const std::vector<double>& multiplicity) { return local(multiplicity).alignment; });
    EXPECT_GT(error, 0);
    EXPECT_NEAR(error / jackknife, 1.0, 0.1) << families.size() << " families, share " << families[0].share
                                            << ": jackknife " << jackknife << ", infinitesimal " << error;
  }
}

}  // namespace
}  // namespace glab
