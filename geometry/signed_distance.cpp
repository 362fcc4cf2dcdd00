#include "geometry/signed_distance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <list>
#include <mutex>

#include "geometry/content_hash.hpp"
#include "geometry/errors.hpp"
#include "geometry/ray_caster.hpp"

namespace glab {

double point_triangle_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               const Eigen::Vector3d& c) {
  // Closest point by Voronoi regions of the triangle (vertices, edges, face).
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return ap.norm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bp.norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + ab * (d1 / (d1 - d3)))).norm();
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cp.norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + ac * (d2 / (d2 - d6)))).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return (p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))))).norm();
  const double denom = 1 / (va + vb + vc);
  return (p - (a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

namespace {

// Nodes per axis of a grid spanning `box_sizes` with a margin of band + cell on every side.
Eigen::Vector3d grid_dims(const Eigen::Vector3d& box_sizes, double cell, double band) {
  const Eigen::Vector3d span = box_sizes + Eigen::Vector3d::Constant(2 * (band + cell));
  return ((span / cell).array().ceil() + 1).matrix();
}

}  // namespace

std::size_t SignedDistanceField::grid_nodes(const Eigen::Vector3d& box_sizes, double cell, double band) {
  const Eigen::Vector3d d = grid_dims(box_sizes, cell, band);
  const double n = d.prod();
  return n < 1e18 ? static_cast<std::size_t>(n) : std::size_t{1} << 62;
}

double SignedDistanceField::fitted_cell(const Eigen::Vector3d& box_sizes, double cell) {
  GLAB_ASSERT(cell > 0 && box_sizes.allFinite());
  // Grown in steps of 2^(1/16) (4.4 %): deterministic, and within a step of the least fitting spacing.
  while (grid_nodes(box_sizes, cell, contact_band(cell)) > kMaxNodes) cell *= 1.0442737824274138;
  return cell;
}

namespace {

// The grid's nodes: node (i, j, k) at origin + cell (i, j, k), stored with x fastest.
struct Grid {
  Eigen::Vector3d origin;
  double cell = 0;
  Eigen::Vector3i dims;
  Eigen::Vector3d node(int i, int j, int k) const {  // a value, not an Eigen expression of a temporary
    return origin + cell * Eigen::Vector3d(static_cast<double>(i), static_cast<double>(j), static_cast<double>(k));
  }
  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * static_cast<std::size_t>(dims.y()) + static_cast<std::size_t>(j)) *
               static_cast<std::size_t>(dims.x()) + static_cast<std::size_t>(i);
  }
};

// Unsigned distance within the band, triangle by triangle over the nodes near it; `dist` starts at +band. A node is
// no nearer to a triangle than to its plane or to its bounding sphere, so along each grid row only the nodes inside
// both the plane's slab and the sphere, grown by the band, are visited, and a node whose plane distance is not below
// its current value is passed over (the exact distance is several times dearer than the plane's).
void band_distances(const TriangleMesh& mesh, const Grid& g, double band, std::vector<double>& dist) {
  for (const auto& t : mesh.faces) {
    const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const Eigen::Vector3d normal = (b - a).cross(c - a);
    const double twice_area = normal.norm();
    const Eigen::Vector3d unit_normal = twice_area > 0 ? Eigen::Vector3d(normal / twice_area) : Eigen::Vector3d::Zero();
    const Eigen::Vector3d centre = (a + b + c) / 3;
    const double reach = std::max({(a - centre).norm(), (b - centre).norm(), (c - centre).norm()}) + band;
    Eigen::Vector3d lo = a.cwiseMin(b), hi = a.cwiseMax(b);
    lo = lo.cwiseMin(c).array() - band;
    hi = hi.cwiseMax(c).array() + band;
    Eigen::Vector3i l, h;
    for (int d = 0; d < 3; ++d) {
      l[d] = std::max(0, static_cast<int>(std::floor((lo[d] - g.origin[d]) / g.cell)));
      h[d] = std::min(g.dims[d] - 1, static_cast<int>(std::ceil((hi[d] - g.origin[d]) / g.cell)));
    }
    for (int k = l.z(); k <= h.z(); ++k)
      for (int j = l.y(); j <= h.y(); ++j) {
        // The row x = origin.x + cell i: the sphere's chord, then the slab |n . (p - a)| < band.
        const Eigen::Vector3d row = g.node(0, j, k);
        const double dy = row.y() - centre.y(), dz = row.z() - centre.z();
        const double chord2 = reach * reach - dy * dy - dz * dz;
        if (chord2 <= 0) continue;
        const double half = std::sqrt(chord2);
        double x_lo = centre.x() - half, x_hi = centre.x() + half;
        const double s0 = unit_normal.dot(row - a);  // plane distance at x = row.x
        if (std::abs(unit_normal.x()) > 1e-12) {
          const double x1 = row.x() + (-band - s0) / unit_normal.x(), x2 = row.x() + (band - s0) / unit_normal.x();
          x_lo = std::max(x_lo, std::min(x1, x2));
          x_hi = std::min(x_hi, std::max(x1, x2));
        } else if (std::abs(s0) >= band) {
          continue;
        }
        const int i_lo = std::max(l.x(), static_cast<int>(std::floor((x_lo - g.origin.x()) / g.cell)));
        const int i_hi = std::min(h.x(), static_cast<int>(std::ceil((x_hi - g.origin.x()) / g.cell)));
        for (int i = i_lo; i <= i_hi; ++i) {
          double& d = dist[g.index(i, j, k)];
          const Eigen::Vector3d p = g.node(i, j, k);
          if (std::abs(unit_normal.dot(p - a)) >= d) continue;
          d = std::min(d, point_triangle_distance(p, a, b, c));
        }
      }
  }
}

// Sign by ray parity along each grid row in +x: inside between odd and even crossings. Rows are offset from the
// grid lines by a few percent of a cell (well above Embree's float resolution) so they never run in a face's plane
// (grid rows often fall exactly in a part's flat faces); a row with an odd count of crossings grazed an edge and is
// cast again at another offset.
void sign_inside(const TriangleMesh& mesh, const Grid& g, std::vector<double>& dist) {
  const RayCaster rays(mesh);
  const double offsets[4][2] = {{0.0123, 0.0177}, {-0.0211, 0.0093}, {0.0071, -0.0249}, {-0.0157, -0.0131}};
  std::vector<double> crossings;
  for (int k = 0; k < g.dims.z(); ++k)
    for (int j = 0; j < g.dims.y(); ++j) {
      for (const auto& off : offsets) {
        const Eigen::Vector3d start = g.node(0, j, k) + Eigen::Vector3d(-g.cell, off[0] * g.cell, off[1] * g.cell);
        crossings.clear();
        double t = 0;
        while (auto hit = rays.first_hit(start, Eigen::Vector3d::UnitX(), t)) {
          crossings.push_back(hit->distance);
          t = hit->distance + 2e-3 * g.cell;  // past the hit by more than Embree's float resolution
          if (crossings.size() > 100000) break;
        }
        if (crossings.size() % 2 == 0) break;
      }
      std::size_t next = 0;
      bool inside = false;
      for (int i = 0; i < g.dims.x(); ++i) {
        const double x = g.cell * (i + 1);  // distance of node i from the row's start
        while (next < crossings.size() && crossings[next] < x) {
          inside = !inside;
          ++next;
        }
        if (inside) dist[g.index(i, j, k)] = -dist[g.index(i, j, k)];
      }
    }
}

}  // namespace

SignedDistanceField SignedDistanceField::build(const TriangleMesh& mesh, double cell, double band) {
  GLAB_ASSERT(cell > 0 && band >= cell && !mesh.faces.empty());
  const Eigen::AlignedBox3d box = mesh.bounding_box();
  // Callers fit the spacing to the part (fitted_cell); past this, building would take unbounded memory.
  GLAB_ASSERT(grid_nodes(box.sizes(), cell, band) <= kMaxNodes);
  SignedDistanceField f;
  f.cell_ = cell;
  f.band_ = band;
  const double margin = band + cell;
  f.origin_ = box.min() - Eigen::Vector3d::Constant(margin);
  const Eigen::Vector3d dims = grid_dims(box.sizes(), cell, band);
  for (int a = 0; a < 3; ++a) f.dims_[a] = static_cast<int>(dims[a]);
  const Grid g{f.origin_, cell, f.dims_};
  std::vector<double> dist(static_cast<std::size_t>(f.dims_.x()) * f.dims_.y() * f.dims_.z(), band);
  band_distances(mesh, g, band, dist);
  sign_inside(mesh, g, dist);
  f.scale_ = band / kBandUnits;
  f.inverse_cell_ = 1 / cell;
  for (int a = 0; a < 3; ++a) f.last_cell_[a] = f.dims_[a] - 1;
  f.store_bricks(dist);
  return f;
}

void SignedDistanceField::store_bricks(const std::vector<double>& dist) {
  const Grid g{origin_, cell_, dims_};
  for (int a = 0; a < 3; ++a) bricks_[a] = (dims_[a] - 1 + kBrick - 1) / kBrick;
  brick_index_.assign(static_cast<std::size_t>(bricks_.x()) * bricks_.y() * bricks_.z(), kAllOutside);
  std::array<std::int16_t, kBrickStride> block;
  const std::size_t used = kBrickNodes * kBrickNodes * kBrickNodes;
  for (int bk = 0; bk < bricks_.z(); ++bk)
    for (int bj = 0; bj < bricks_.y(); ++bj)
      for (int bi = 0; bi < bricks_.x(); ++bi) {
        block.fill(kBandUnits);  // nodes past the grid's end are never read; +band keeps the brick constant if it is
        for (int lk = 0; lk < kBrickNodes; ++lk)
          for (int lj = 0; lj < kBrickNodes; ++lj)
            for (int li = 0; li < kBrickNodes; ++li) {
              const int i = bi * kBrick + li, j = bj * kBrick + lj, k = bk * kBrick + lk;
              if (i >= dims_.x() || j >= dims_.y() || k >= dims_.z()) continue;
              block[static_cast<std::size_t>((lk * kBrickNodes + lj) * kBrickNodes + li)] =
                  static_cast<std::int16_t>(std::lround(std::clamp(dist[g.index(i, j, k)], -band_, band_) / scale_));
            }
        const bool all_out = std::all_of(block.begin(), block.begin() + used, [](std::int16_t v) { return v == kBandUnits; });
        const bool all_in = std::all_of(block.begin(), block.begin() + used, [](std::int16_t v) { return v == -kBandUnits; });
        std::int32_t& index = brick_index_[(static_cast<std::size_t>(bk) * bricks_.y() + bj) * bricks_.x() + bi];
        if (all_out) {
          index = kAllOutside;
        } else if (all_in) {
          index = kAllInside;
        } else {
          index = static_cast<std::int32_t>(values_.size() / kBrickStride);
          values_.insert(values_.end(), block.begin(), block.end());
        }
      }
  values_.shrink_to_fit();
}

namespace {

struct CachedField {
  Hash128 key;
  double cell, band;
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> faces;
  std::shared_ptr<const SignedDistanceField> field;
};

}  // namespace

std::shared_ptr<const SignedDistanceField> SignedDistanceField::shared(const TriangleMesh& mesh, double cell,
                                                                       double band) {
  static std::mutex mutex;
  static std::list<CachedField> cache;  // most recently used first
  const Hash128 key = mesh_hash(mesh);
  auto same = [&](const CachedField& c) {
    return c.key == key && c.cell == cell && c.band == band && c.vertices == mesh.vertices && c.faces == mesh.faces;
  };
  {
    const std::lock_guard<std::mutex> lock(mutex);
    for (auto it = cache.begin(); it != cache.end(); ++it)
      if (same(*it)) {
        cache.splice(cache.begin(), cache, it);
        return it->field;
      }
  }
  // Built outside the lock: two threads asking for a new field at once both build it (the same one).
  auto field = std::make_shared<const SignedDistanceField>(build(mesh, cell, band));
  const std::lock_guard<std::mutex> lock(mutex);
  for (const auto& c : cache)
    if (same(c)) return c.field;
  cache.push_front({key, cell, band, mesh.vertices, mesh.faces, field});
  std::size_t bytes = 0;
  for (const auto& c : cache) bytes += c.field->bytes() + c.vertices.size() * sizeof(c.vertices[0]);
  while (cache.size() > 1 && (cache.size() > kCacheSize || bytes > kCacheBytes)) {
    bytes -= cache.back().field->bytes() + cache.back().vertices.size() * sizeof(cache.back().vertices[0]);
    cache.pop_back();
  }
  return field;
}

}  // namespace glab
