#include "geometry/mass_properties.hpp"

namespace glab {
namespace {

// Polynomial sub-expressions of the face integrals over one triangle (the standard polyhedral mass-property
// recurrences; w0..w2 are one coordinate at the three corners).
struct Sub {
  double f1, f2, f3, g0, g1, g2;
};
Sub subexpressions(double w0, double w1, double w2) {
  const double t0 = w0 + w1;
  const double t1 = w0 * w0;
  const double t2 = t1 + w1 * t0;
  Sub s{};
  s.f1 = t0 + w2;
  s.f2 = t2 + w2 * s.f1;
  s.f3 = w0 * t1 + w1 * t2 + w2 * s.f2;
  s.g0 = s.f2 + w0 * (s.f1 + w0);
  s.g1 = s.f2 + w1 * (s.f1 + w1);
  s.g2 = s.f2 + w2 * (s.f1 + w2);
  return s;
}

Eigen::Vector3d reference_point(const TriangleMesh& mesh) {
  // Integrating about a point inside the bounding box keeps the sums well conditioned for meshes far from the origin.
  if (mesh.vertices.empty()) return Eigen::Vector3d::Zero();
  return mesh.bounding_box().center();
}

}  // namespace

MassProperties compute_mass_properties(const TriangleMesh& mesh) {
  const Eigen::Vector3d origin = reference_point(mesh);
  // Integrals of 1, x, y, z, x^2, y^2, z^2, xy, yz, zx over the volume, relative to `origin`.
  double in[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  for (const auto& t : mesh.faces) {
    const Eigen::Vector3d p0 = mesh.vertices[t[0]] - origin;
    const Eigen::Vector3d p1 = mesh.vertices[t[1]] - origin;
    const Eigen::Vector3d p2 = mesh.vertices[t[2]] - origin;
    const Eigen::Vector3d d = (p1 - p0).cross(p2 - p0);
    const Sub x = subexpressions(p0.x(), p1.x(), p2.x());
    const Sub y = subexpressions(p0.y(), p1.y(), p2.y());
    const Sub z = subexpressions(p0.z(), p1.z(), p2.z());
    in[0] += d.x() * x.f1;
    in[1] += d.x() * x.f2;
    in[2] += d.y() * y.f2;
    in[3] += d.z() * z.f2;
    in[4] += d.x() * x.f3;
    in[5] += d.y() * y.f3;
    in[6] += d.z() * z.f3;
    in[7] += d.x() * (p0.y() * x.g0 + p1.y() * x.g1 + p2.y() * x.g2);
    in[8] += d.y() * (p0.z() * y.g0 + p1.z() * y.g1 + p2.z() * y.g2);
    in[9] += d.z() * (p0.x() * z.g0 + p1.x() * z.g1 + p2.x() * z.g2);
  }
  const double scale[10] = {1.0 / 6, 1.0 / 24, 1.0 / 24, 1.0 / 24, 1.0 / 60,
                            1.0 / 60, 1.0 / 60, 1.0 / 120, 1.0 / 120, 1.0 / 120};
  for (int i = 0; i < 10; ++i) in[i] *= scale[i];

  MassProperties props;
  props.volume = in[0];
  if (props.volume == 0) return props;
  const Eigen::Vector3d c(in[1] / in[0], in[2] / in[0], in[3] / in[0]);
  props.centroid = origin + c;
  // Second moments about `origin`, then shifted to the centroid (parallel-axis theorem).
  const double v = in[0];
  const double xx = in[4] - v * c.x() * c.x(), yy = in[5] - v * c.y() * c.y(), zz = in[6] - v * c.z() * c.z();
  const double xy = in[7] - v * c.x() * c.y(), yz = in[8] - v * c.y() * c.z(), zx = in[9] - v * c.z() * c.x();
  props.inertia_per_density << yy + zz, -xy, -zx,  //
      -xy, zz + xx, -yz,                           //
      -zx, -yz, xx + yy;
  return props;
}

double signed_volume(const TriangleMesh& mesh) {
  const Eigen::Vector3d origin = reference_point(mesh);
  double six_v = 0;
  for (const auto& t : mesh.faces) {
    six_v += (mesh.vertices[t[0]] - origin).dot((mesh.vertices[t[1]] - origin).cross(mesh.vertices[t[2]] - origin));
  }
  return six_v / 6.0;
}

}  // namespace glab
