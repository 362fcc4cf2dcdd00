#include "sim/grasp_quality.hpp"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "geometry/errors.hpp"

namespace glab {

std::vector<Eigen::Matrix<double, 6, 1>> contact_wrenches(const std::vector<Eigen::Vector3d>& points,
                                                          const std::vector<Eigen::Vector3d>& normals_in,
                                                          const Eigen::Vector3d& c, double mu, double r,
                                                          int cone_edges) {
  GLAB_ASSERT(points.size() == normals_in.size() && r > 0 && cone_edges >= 3);
  std::vector<Eigen::Matrix<double, 6, 1>> w;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d n = normals_in[i].normalized();
    const Eigen::Vector3d t1 = n.unitOrthogonal(), t2 = n.cross(t1);
    for (int k = 0; k < cone_edges; ++k) {
      const double a = 2 * 3.14159265358979323846 * k / cone_edges;
      const Eigen::Vector3d f = n + mu * (std::cos(a) * t1 + std::sin(a) * t2);
      Eigen::Matrix<double, 6, 1> wi;
      wi << f, (points[i] - c).cross(f) / r;
      w.push_back(wi);
    }
  }
  return w;
}

WrenchQuality grasp_wrench_quality(const std::vector<Eigen::Vector3d>& points,
                                   const std::vector<Eigen::Vector3d>& normals_in, const Eigen::Vector3d& c, double mu,
                                   double r, int cone_edges) {
  WrenchQuality q;
  if (points.empty()) return q;
  const auto w = contact_wrenches(points, normals_in, c, mu, r, cone_edges);
  std::vector<coordT> coords(6, 0.0);  // the origin
  for (const auto& wi : w)
    for (int k = 0; k < 6; ++k) coords.push_back(wi[k]);
  const int n = static_cast<int>(coords.size() / 6);
  if (n < 7) return q;
  // Without merging (Q0) Qhull is about 3x faster on these 6-D hulls of ~60 points and exact when it succeeds; it
  // stops with a precision error on near-degenerate input (coplanar contacts), which is then hulled again with
  // exact pre-merging (Qx).
  FILE* quiet = std::fopen("/dev/null", "w");
  for (const char* opt : {"qhull Qt Q0", "qhull Qt Qx"}) {
    qhT qh_storage;
    qhT* qh = &qh_storage;
    qh_zero(qh, stderr);
    char options[32];
    std::snprintf(options, sizeof options, "%s", opt);
    const int code = qh_new_qhull(qh, 6, n, coords.data(), False, options, quiet, quiet);
    if (code == 0) {
      // The origin is a hull point; it is inside a ball of radius epsilon only if it lies inside the hull of the
      // wrenches themselves. Distance from the origin to each facet plane: -offset (offset < 0 for interior points).
      double eps = INFINITY;
      facetT* facet;
      FORALLfacets { eps = std::min(eps, -facet->offset); }
      q.epsilon = std::max(0.0, eps);
      qh_getarea(qh, qh->facet_list);
      q.volume = qh->totvol;
    }
    qh_freeqhull(qh, !qh_ALL);
    int curlong = 0, totlong = 0;
    qh_memfreeshort(qh, &curlong, &totlong);
    if (code == 0) break;
  }
  if (quiet) std::fclose(quiet);
  // Degenerate (flat in 6-D: the grasp cannot resist some wrench) leaves both at 0.
  return q;
}

std::vector<std::size_t> farthest_point_sample(const std::vector<Eigen::Vector3d>& points, std::size_t most) {
  std::vector<std::size_t> left(points.size()), chosen;
  for (std::size_t i = 0; i < left.size(); ++i) left[i] = i;
  while (!left.empty() && chosen.size() < most) {
    std::size_t best = 0;
    double best_d = -1;
    for (std::size_t k = 0; k < left.size(); ++k) {
      double d = chosen.empty() ? -static_cast<double>(k) : INFINITY;  // first: the first listed
      for (std::size_t c : chosen) d = std::min(d, (points[left[k]] - points[c]).norm());
      if (d > best_d) {
        best_d = d;
        best = k;
      }
    }
    chosen.push_back(left[best]);
    left.erase(left.begin() + static_cast<std::ptrdiff_t>(best));
  }
  return chosen;
}

}  // namespace glab
