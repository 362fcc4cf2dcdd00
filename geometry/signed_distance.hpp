// A signed distance field of a closed mesh on a regular grid: negative inside, trilinear between nodes, with the
// analytic gradient of the interpolant. Exact (point-triangle) distances are computed within `band` of the surface;
// farther nodes hold +-band. Contact only ever asks near the surface.
#pragma once

#include <Eigen/Core>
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

  // Distance at p (mesh frame); outside the grid, +band. With `gradient`, also its gradient where the distance is
  // negative (zero elsewhere: contact needs directions inside only).
  double distance(const Eigen::Vector3d& p, Eigen::Vector3d* gradient = nullptr) const;

  double cell() const { return cell_; }
  double band() const { return band_; }
  const Eigen::Vector3d& origin() const { return origin_; }
  Eigen::Vector3i dims() const { return dims_; }
  static constexpr int brick_cells() { return kBrick; }  // cells per brick edge

 private:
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
  double scale_ = 0;
  std::vector<std::int32_t> brick_index_;  // per brick: its block in values_, or kAllOutside / kAllInside
  std::vector<std::int16_t> values_;
};

// Exact distance from p to triangle (a, b, c).
double point_triangle_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               const Eigen::Vector3d& c);

}  // namespace glab
