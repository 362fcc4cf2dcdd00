#include "geometry/convex_hull.hpp"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "geometry/errors.hpp"

namespace glab {

ConvexHull convex_hull(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 4) throw InputError("convex hull of " + std::to_string(points.size()) +
                                          " points; rule: at least 4 points that span a volume");
  std::vector<coordT> coords;
  coords.reserve(points.size() * 3);
  for (const auto& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, stderr);
  char options[] = "qhull Qt";  // triangulated output; coplanar triangles are merged below
  FILE* quiet = std::fopen("/dev/null", "w");
  const int code = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False, options, quiet, quiet);
  ConvexHull hull;
  if (code == 0) {
    facetT* facet;
    FORALLfacets {
      HullFacet f;
      f.normal = Eigen::Vector3d(facet->normal[0], facet->normal[1], facet->normal[2]);
      f.offset = facet->offset;
      vertexT *vertex, **vertexp;
      FOREACHvertex_(facet->vertices) f.vertices.push_back(qh_pointid(qh, vertex->point));
      hull.facets.push_back(std::move(f));
    }
    qh_getarea(qh, qh->facet_list);
    hull.volume = qh->totvol;
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  if (quiet) std::fclose(quiet);
  if (code != 0 || hull.facets.empty())
    throw InputError("convex hull: the " + std::to_string(points.size()) +
                     " points span no volume (coplanar or repeated); rule: a solid object");

  // Merge triangles that share a plane into one polygon facet.
  std::vector<HullFacet> merged;
  const double scale = [&] {
    double s = 0;
    for (const auto& p : points) s = std::max(s, p.cwiseAbs().maxCoeff());
    return std::max(s, 1e-12);
  }();
  for (auto& f : hull.facets) {
    auto same = std::find_if(merged.begin(), merged.end(), [&](const HullFacet& m) {
      return m.normal.dot(f.normal) > 1 - 1e-9 && std::abs(m.offset - f.offset) < 1e-9 * scale;
    });
    if (same == merged.end()) {
      merged.push_back(std::move(f));
    } else {
      for (int v : f.vertices)
        if (std::find(same->vertices.begin(), same->vertices.end(), v) == same->vertices.end())
          same->vertices.push_back(v);
    }
  }
  // Order each facet's vertices counter-clockwise about its normal.
  for (auto& f : merged) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int v : f.vertices) c += points[v];
    c /= static_cast<double>(f.vertices.size());
    const Eigen::Vector3d u = f.normal.unitOrthogonal(), w = f.normal.cross(u);
    std::sort(f.vertices.begin(), f.vertices.end(), [&](int a, int b) {
      const Eigen::Vector3d ra = points[a] - c, rb = points[b] - c;
      return std::atan2(ra.dot(w), ra.dot(u)) < std::atan2(rb.dot(w), rb.dot(u));
    });
  }
  hull.facets = std::move(merged);
  return hull;
}

}  // namespace glab
