#include "sim/pose_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "geometry/errors.hpp"
#include "sim/random.hpp"

namespace glab {
namespace {

// One block of the pooled grasps: a scalar coordinate (its values, and their order for the sums in O(N)), or the
// orientations (the upper triangle of their distances: row i holds those to j > i).
struct Block {
  std::string name;
  std::vector<double> values;
  std::vector<std::size_t> sorted;
  std::vector<std::vector<double>> distances;
  double total = 0;  // the sum of every pooled pair's distance
};

Block scalar_block(std::string name, std::vector<double> values) {
  Block b;
  b.name = std::move(name);
  b.values = std::move(values);
  b.sorted.resize(b.values.size());
  std::iota(b.sorted.begin(), b.sorted.end(), std::size_t{0});
  std::stable_sort(b.sorted.begin(), b.sorted.end(), [&](std::size_t i, std::size_t j) { return b.values[i] < b.values[j]; });
  double below = 0;  // the sum of the values before position r in order
  for (std::size_t r = 0; r < b.sorted.size(); ++r) {
    const double v = b.values[b.sorted[r]];
    b.total += static_cast<double>(r) * v - below;
    below += v;
  }
  return b;
}

Block orientation_block(std::string name, const std::vector<Eigen::Matrix3d>& R, double angle_unit) {
  Block b;
  b.name = std::move(name);
  const std::size_t n = R.size();
  b.distances.resize(n > 0 ? n - 1 : 0);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    b.distances[i].resize(n - 1 - i);
    for (std::size_t j = i + 1; j < n; ++j) b.total += b.distances[i][j - i - 1] = (R[i] - R[j]).norm() / angle_unit;
  }
  return b;
}

// The sums of distances within each group of the labelling (`in_a`), A's and B's, over unordered pairs.
void within_sums(const Block& b, const std::vector<char>& in_a, double& aa, double& bb) {
  aa = bb = 0;
  if (!b.sorted.empty()) {
    double count[2] = {0, 0}, below[2] = {0, 0};
    for (std::size_t i : b.sorted) {
      const int g = in_a[i] ? 0 : 1;
      const double v = b.values[i];
      (g == 0 ? aa : bb) += count[g] * v - below[g];
      count[g] += 1;
      below[g] += v;
    }
    return;
  }
  for (std::size_t i = 0; i < b.distances.size(); ++i) {
    const std::vector<double>& row = b.distances[i];
    double same = 0;
    for (std::size_t j = 0; j < row.size(); ++j)
      if (in_a[i + 1 + j] == in_a[i]) same += row[j];
    (in_a[i] ? aa : bb) += same;
  }
}

double statistic_of(const Block& b, const std::vector<char>& in_a, std::size_t n, std::size_t m) {
  double aa = 0, bb = 0;
  within_sums(b, in_a, aa, bb);
  const double ab = b.total - aa - bb;
  const double nn = static_cast<double>(n), mm = static_cast<double>(m);
  return nn * mm / (nn + mm) * (2 * ab / (nn * mm) - 2 * aa / (nn * nn) - 2 * bb / (mm * mm));
}

// Every k-th of `poses` (k = ceil(n / max_poses)).
std::vector<Eigen::Isometry3d> thinned(const std::vector<Eigen::Isometry3d>& poses, std::size_t max_poses) {
  const std::size_t step = std::max<std::size_t>(1, (poses.size() + max_poses - 1) / std::max<std::size_t>(max_poses, 1));
  std::vector<Eigen::Isometry3d> out;
  for (std::size_t i = 0; i < poses.size(); i += step) out.push_back(poses[i]);
  return out;
}

// What each grasp did to the object, in the gripper frame: p_after - p_before, and R_after R_before^T.
std::vector<Eigen::Isometry3d> moves(const std::vector<Eigen::Isometry3d>& before,
                                     const std::vector<Eigen::Isometry3d>& after) {
  std::vector<Eigen::Isometry3d> out;
  for (std::size_t i = 0; i < after.size(); ++i) {
    Eigen::Isometry3d D = Eigen::Isometry3d::Identity();
    D.translation() = after[i].translation() - before[i].translation();
    D.linear() = after[i].linear() * before[i].linear().transpose();
    out.push_back(D);
  }
  return out;
}

// The four blocks of one pose per grasp, pooled: `a`'s grasps first.
void add_blocks(const std::string& which, const std::vector<Eigen::Isometry3d>& a,
                const std::vector<Eigen::Isometry3d>& b, const AlignmentSettings& kernel, std::vector<Block>& out) {
  std::vector<Eigen::Isometry3d> pooled = a;
  pooled.insert(pooled.end(), b.begin(), b.end());
  const char* axis[3] = {" x", " y", " z"};
  for (int k = 0; k < 3; ++k) {
    std::vector<double> v;
    for (const Eigen::Isometry3d& X : pooled) v.push_back(X.translation()[k] / kernel.position_tolerance);
    out.push_back(scalar_block(which + axis[k], std::move(v)));
  }
  std::vector<Eigen::Matrix3d> R;
  for (const Eigen::Isometry3d& X : pooled) R.push_back(X.linear());
  out.push_back(orientation_block(which + " orientation", R, std::sqrt(2.0) * kernel.angle_tolerance));
}

}  // namespace

const PoseBlockTest* PoseComparison::smallest() const {
  const PoseBlockTest* best = nullptr;
  for (const PoseBlockTest& b : blocks)
    if (!best || b.p_value < best->p_value) best = &b;
  return best;
}

PoseComparison compare_pose_samples(const GraspPoses& a, const GraspPoses& b, const AlignmentSettings& kernel,
                                    const PoseComparisonSettings& s) {
  GLAB_ASSERT(kernel.position_tolerance > 0 && kernel.angle_tolerance > 0 && s.permutations >= 0);
  GLAB_ASSERT(a.before.empty() || a.before.size() == a.after.size());
  GLAB_ASSERT(b.before.empty() || b.before.size() == b.after.size());
  PoseComparison r;
  const std::vector<Eigen::Isometry3d> after_a = thinned(a.after, s.max_poses), after_b = thinned(b.after, s.max_poses);
  r.poses_a = after_a.size();
  r.poses_b = after_b.size();
  if (r.poses_a == 0 || r.poses_b == 0) return r;
  std::vector<Block> blocks;
  add_blocks("after", after_a, after_b, kernel, blocks);
  if (!a.before.empty() && !b.before.empty()) {
    const std::vector<Eigen::Isometry3d> before_a = thinned(a.before, s.max_poses), before_b = thinned(b.before, s.max_poses);
    add_blocks("before", before_a, before_b, kernel, blocks);
    add_blocks("move", moves(before_a, after_a), moves(before_b, after_b), kernel, blocks);
  }
  const std::size_t total = r.poses_a + r.poses_b;
  std::vector<char> in_a(total, 0);
  std::fill(in_a.begin(), in_a.begin() + static_cast<std::ptrdiff_t>(r.poses_a), 1);
  // Every labelling's statistic in every block: the observed one first, then the relabellings.
  const std::size_t labellings = 1 + static_cast<std::size_t>(s.permutations);
  std::vector<std::vector<double>> t(blocks.size(), std::vector<double>(labellings));
  GraspRng rng(s.seed, 0x706f7365ull);  // "pose"
  for (std::size_t l = 0; l < labellings; ++l) {
    if (l > 0)
      for (std::size_t i = total - 1; i > 0; --i) std::swap(in_a[i], in_a[rng.next() % (i + 1)]);
    for (std::size_t k = 0; k < blocks.size(); ++k) t[k][l] = statistic_of(blocks[k], in_a, r.poses_a, r.poses_b);
  }
  // Each labelling's p-value in each block, the share of labellings at least as extreme (a labelling that only
  // reorders another's sums must not lose to rounding), and its smallest over the blocks.
  std::vector<double> min_p(labellings, 1.0);
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    std::vector<double> sorted = t[k];
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t l = 0; l < labellings; ++l) {
      const double at_least = t[k][l] - 1e-9 * std::max(1.0, std::abs(t[k][l]));
      const auto first = std::lower_bound(sorted.begin(), sorted.end(), at_least);
      const double p = static_cast<double>(sorted.end() - first) / static_cast<double>(labellings);
      min_p[l] = std::min(min_p[l], p);
      if (l == 0) r.blocks.push_back({blocks[k].name, t[k][0], p});
    }
  }
  // The observed smallest p-value against its distribution over the labellings (Westfall and Young's min-p).
  std::size_t as_small = 0;
  for (double p : min_p) as_small += p <= min_p[0] * (1 + 1e-12);
  r.p_value = static_cast<double>(as_small) / static_cast<double>(labellings);
  return r;
}

}  // namespace glab
