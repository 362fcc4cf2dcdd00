#include "sim/detail/contact_geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "geometry/errors.hpp"

namespace glab {

ContactGeometry ContactGeometry::make(const TriangleMesh& mesh, double spacing, double cell, bool with_field) {
  GLAB_ASSERT(spacing > 0 && !mesh.faces.empty());
  ContactGeometry g;
  std::vector<double> cdf;
  double area = 0;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) cdf.push_back(area += mesh.face_area(f));
  const std::size_t n = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(area / (spacing * spacing))));
  // The R3 low-discrepancy sequence (Roberts): evenly spread, deterministic, no clumps of pseudo-random points.
  const double phi = 1.2207440846057596, a1 = 1 / phi, a2 = a1 / phi, a3 = a2 / phi;
  for (std::size_t i = 0; i < n; ++i) {
    const double pick = std::fmod(0.5 + a1 * static_cast<double>(i), 1.0) * area;
    double u = std::fmod(0.5 + a2 * static_cast<double>(i), 1.0), v = std::fmod(0.5 + a3 * static_cast<double>(i), 1.0);
    const std::size_t f = std::min<std::size_t>(
        static_cast<std::size_t>(std::upper_bound(cdf.begin(), cdf.end(), pick) - cdf.begin()), mesh.faces.size() - 1);
    if (u + v > 1) {
      u = 1 - u;
      v = 1 - v;
    }
    const auto& t = mesh.faces[f];
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    g.points.push_back(a + u * (mesh.vertices[t[1]] - a) + v * (mesh.vertices[t[2]] - a));
  }
  g.point_area = area / static_cast<double>(n);
  const Eigen::AlignedBox3d box = mesh.bounding_box();
  g.box_min = box.min();
  g.box_max = box.max();
  // Clusters: the points binned on a grid of kClusterCell (a few tens of points each), in a stable order.
  constexpr double kClusterCell = 8e-3;
  auto cell_of = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d c = ((p - box.min()) / kClusterCell).array().floor();
    return std::array<long, 3>{static_cast<long>(c.z()), static_cast<long>(c.y()), static_cast<long>(c.x())};
  };
  std::vector<int> order(g.points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return cell_of(g.points[a]) < cell_of(g.points[b]); });
  std::vector<Eigen::Vector3d> sorted;
  for (int i : order) sorted.push_back(g.points[i]);
  g.points = std::move(sorted);
  for (std::size_t i = 0; i < g.points.size();) {
    std::size_t j = i;
    Eigen::AlignedBox3d cb;
    while (j < g.points.size() && cell_of(g.points[j]) == cell_of(g.points[i])) cb.extend(g.points[j++]);
    ContactGeometry::Cluster c{cb.center(), 0.0, static_cast<int>(i), static_cast<int>(j)};
    for (std::size_t k = i; k < j; ++k) c.radius = std::max(c.radius, (g.points[k] - c.centre).norm());
    g.clusters.push_back(c);
    i = j;
  }
  g.bound_centre = box.center();
  g.bound_radius = box.diagonal().norm() / 2;
  if (with_field) {
    // A part past about 118 mm gets a coarser field, so that memory stays bounded (signed_distance.hpp).
    const double fitted = SignedDistanceField::fitted_cell(box.sizes(), cell);
    g.field = SignedDistanceField::shared(mesh, fitted, SignedDistanceField::contact_band(fitted));
  }
  return g;
}

}  // namespace glab
