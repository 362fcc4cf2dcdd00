// A signed distance field of a closed mesh on a regular grid: negative inside, trilinear between nodes, with the
// analytic gradient of the interpolant. Exact (point-triangle) distances are computed within `band` of the surface;
// farther nodes hold +-band. Contact only ever asks near the surface.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "geometry/mesh.hpp"

namespace glab {

class SignedDistanceField {
 public:
  SignedDistanceField() = default;
  // `cell` the node spacing (m), `band` the half-width of the exact zone (m). The mesh must be watertight.
  static SignedDistanceField build(const TriangleMesh& mesh, double cell, double band);
  // The same field, from a process-wide cache of the last kCacheSize built (keyed by the mesh's vertices and faces,
  // compared whole, and the two spacings): a batch evaluates many designs on one object, and a design's fingers
  // across tasks, and building is the dear part of setting a simulation up. Thread-safe; a field is immutable.
  static std::shared_ptr<const SignedDistanceField> shared(const TriangleMesh& mesh, double cell, double band);
  static constexpr std::size_t kCacheSize = 32;
  static constexpr std::size_t kCacheBytes = std::size_t{512} << 20;  // and at most this much held by the cache

  // A grid holds at most kMaxNodes nodes: building one takes 8 bytes a node for a moment (134 MB), so memory is
  // bounded whatever the part's size. 256^3: a 118 mm cube at 0.5 mm spacing.
  static constexpr std::size_t kMaxNodes = std::size_t{1} << 24;
  // The band a field of spacing `cell` gets for contact: 4 cells, and at least 4 mm (the deepest contact expected).
  static double contact_band(double cell) { return std::max(4e-3, 4 * cell); }
  // The least spacing >= `cell` at which the field of a mesh with bounding box sizes `box_sizes` and band
  // contact_band(spacing) fits in kMaxNodes; `cell` itself for any part up to about 118 mm at 0.5 mm.
  static double fitted_cell(const Eigen::Vector3d& box_sizes, double cell);
  // Nodes of the grid build() lays out for a mesh of bounding box sizes `box_sizes`.
  static std::size_t grid_nodes(const Eigen::Vector3d& box_sizes, double cell, double band);
  std::size_t bytes() const { return values_.size() * sizeof(values_[0]) + brick_index_.size() * sizeof(brick_index_[0]); }

  // Distance at p (mesh frame); outside the grid, +band. With `gradient`, also its gradient where the distance is
  // negative (zero elsewhere: contact needs directions inside only).
  // Inline: it is the inner loop of every contact evaluation, which lives in another library.
  double distance(const Eigen::Vector3d& p, Eigen::Vector3d* gradient = nullptr) const;

  double cell() const { return cell_; }
  double band() const { return band_; }
  const Eigen::Vector3d& origin() const { return origin_; }
  Eigen::Vector3i dims() const { return dims_; }
  static constexpr int brick_cells() { return kBrick; }  // cells per brick edge

 private:
  // Packs the grid's node distances (x fastest, clamped to the band) into bricks; origin_, dims_, band_ and scale_
  // set.
  void store_bricks(const std::vector<double>& dist);
  // Node values in units of band/32767 (0.12 um for a 4 mm band): half the memory of floats, so fewer cache misses
  // in contact lookups, at a resolution far below any contact depth.
  // Stored in bricks of kBrick^3 cells, each holding its (kBrick+1)^3 nodes (the shared faces repeated), so the eight
  // corners of any cell lie in one brick, within two cache lines: a lookup in a row-major grid touched four lines,
  // mostly missing the cache (whole grasps ran 1.1x faster). A brick whose nodes are all +band or all -band (away
  // from the surface) is not stored: its index says which.
  static constexpr int kBrick = 4, kBrickNodes = kBrick + 1;
  static constexpr int kBrickStride = 128;  // int16 per stored brick: 125 nodes, padded to 256 bytes
  static constexpr std::int32_t kAllOutside = -1, kAllInside = -2;
  static constexpr std::int16_t kBandUnits = 32767;  // a node value of +band
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  Eigen::Vector3i dims_ = Eigen::Vector3i::Zero();    // nodes per axis
  Eigen::Vector3i bricks_ = Eigen::Vector3i::Zero();  // bricks per axis
  double cell_ = 0, band_ = 0;
  double inverse_cell_ = 0;  // lookups multiply: three divisions were a few percent of a contact evaluation
  std::array<double, 3> last_cell_{};  // dims_ - 1 per axis, as doubles: a lookup's bounds test without conversions
  double scale_ = 0;
  std::vector<std::int32_t> brick_index_;  // per brick: its block in values_, or kAllOutside / kAllInside
  std::vector<std::int16_t> values_;
};

inline double SignedDistanceField::distance(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const {
  const double gx = (p.x() - origin_.x()) * inverse_cell_, gy = (p.y() - origin_.y()) * inverse_cell_,
               gz = (p.z() - origin_.z()) * inverse_cell_;
  // Outside the grid (or NaN): compared as doubles, so the truncations below are floors of in-range values.
  if (!(gx >= 0 && gy >= 0 && gz >= 0 && gx < last_cell_[0] && gy < last_cell_[1] && gz < last_cell_[2])) {
    if (gradient) gradient->setZero();
    return band_;
  }
  // Unsigned, so that the divisions and remainders by the brick size are shifts and masks.
  const unsigned i = static_cast<unsigned>(gx), j = static_cast<unsigned>(gy), k = static_cast<unsigned>(gz);
  constexpr unsigned brick = kBrick;
  const std::int32_t block =
      brick_index_[(static_cast<std::size_t>(k / brick) * bricks_.y() + j / brick) * bricks_.x() + i / brick];
  if (block < 0) {  // all nodes of the cell at one value: the interpolant is that value, flat
    if (gradient) gradient->setZero();
    return scale_ * (block == kAllOutside ? kBandUnits : -kBandUnits);
  }
  const std::int16_t* v = values_.data() + static_cast<std::size_t>(block) * kBrickStride +
                          ((k % brick) * kBrickNodes + j % brick) * kBrickNodes + i % brick;
  constexpr int dy = kBrickNodes, dz = kBrickNodes * kBrickNodes;
  const double u = gx - i, w_y = gy - j, w = gz - k;
  const double c000 = scale_ * v[0], c100 = scale_ * v[1], c010 = scale_ * v[dy], c110 = scale_ * v[dy + 1];
  const double c001 = scale_ * v[dz], c101 = scale_ * v[dz + 1], c011 = scale_ * v[dz + dy],
               c111 = scale_ * v[dz + dy + 1];
  const double c00 = c000 + u * (c100 - c000), c10 = c010 + u * (c110 - c010);
  const double c01 = c001 + u * (c101 - c001), c11 = c011 + u * (c111 - c011);
  const double c0 = c00 + w_y * (c10 - c00), c1 = c01 + w_y * (c11 - c01);
  const double d = c0 + w * (c1 - c0);
  if (gradient && d >= 0) {
    gradient->setZero();  // callers need the direction only inside; skipping it outside halves a lookup's cost
  } else if (gradient) {
    const double dx0 = (c100 - c000) + w_y * ((c110 - c010) - (c100 - c000));
    const double dx1 = (c101 - c001) + w_y * ((c111 - c011) - (c101 - c001));
    const double dy0 = c10 - c00, dy1 = c11 - c01;
    *gradient = Eigen::Vector3d(dx0 + w * (dx1 - dx0), dy0 + w * (dy1 - dy0), c1 - c0) * inverse_cell_;
  }
  return d;
}

// Exact distance from p to triangle (a, b, c).
double point_triangle_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               const Eigen::Vector3d& c);

}  // namespace glab
