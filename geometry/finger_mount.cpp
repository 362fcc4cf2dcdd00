#include "geometry/finger_mount.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "geometry/errors.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/mesh_boolean.hpp"
#include "geometry/shapes.hpp"

namespace glab {
namespace {

constexpr double kWall = 1e-3;  // m of material kept around holes and the step

std::string mm(double metres) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g mm", metres * 1e3);
  return buf;
}

[[noreturn]] void refuse(const std::string& field, const std::string& value, const std::string& rule) {
  throw InputError("mount " + field + " = " + value + "; rule: " + rule);
}

// A box in F spanning x in [x0, x1], centred at (y, z) with the given extents.
TriangleMesh block(double x0, double x1, const Eigen::Vector2d& centre, const Eigen::Vector2d& extent) {
  TriangleMesh m = make_box(Eigen::Vector3d(x1 - x0, extent.x(), extent.y()));
  for (Eigen::Vector3d& v : m.vertices) v += Eigen::Vector3d((x0 + x1) / 2, centre.x(), centre.y());
  return m;
}

// A solid of revolution about an axis along x through (y, z): `profile` holds (inscribed radius, x) from the back to
// the front, as make_revolved takes it, each ring a 32-gon circumscribing its circle. A hole and its counterbore are
// one such cutter, and it has a ring at each plane of the part it crosses: the part's faces then meet it at its own
// vertices, never inside one of its faces, so rounding the solid's coordinates keeps every face where it was.
TriangleMesh revolved_along_x(std::vector<Eigen::Vector2d> profile, const Eigen::Vector2d& centre) {
  for (Eigen::Vector2d& p : profile) p.x() /= std::cos(std::numbers::pi / kHoleSegments);
  TriangleMesh m = make_revolved(profile, kHoleSegments);  // about z: turned onto x below
  for (Eigen::Vector3d& v : m.vertices) v = Eigen::Vector3d(v.z(), centre.x() + v.y(), centre.y() + v.x());
  // (x, y, z) -> (z, y, x) is a reflection: the faces turn inside out unless reversed.
  for (auto& f : m.faces) std::swap(f[1], f[2]);
  return m;
}

}  // namespace

Eigen::Vector2d FingerMount::centre_for(const FingerDesign& d) const {
  return centre.allFinite() ? centre : Eigen::Vector2d(0, d.width / 2);
}

nlohmann::json mount_to_json(const FingerMount& m) {
  auto pair = [](const Eigen::Vector2d& v) { return nlohmann::json::array({v.x(), v.y()}); };
  nlohmann::json holes = nlohmann::json::array();
  for (const Eigen::Vector2d& h : m.holes) holes.push_back(pair(h));
  return {{"thickness", m.thickness},
          {"footprint", pair(m.footprint)},
          {"centre", m.centre.allFinite() ? pair(m.centre) : nlohmann::json()},
          {"hole_diameter", m.hole_diameter},
          {"holes", holes},
          {"counterbore_diameter", m.counterbore_diameter},
          {"counterbore_depth", m.counterbore_depth},
          {"step_height", m.step_height},
          {"step_footprint", pair(m.step_footprint)}};
}

FingerMount mount_from_json(const nlohmann::json& j) {
  auto pair = [](const nlohmann::json& v) { return Eigen::Vector2d(v.at(0).get<double>(), v.at(1).get<double>()); };
  FingerMount m;
  m.thickness = j.at("thickness").get<double>();
  m.footprint = pair(j.at("footprint"));
  if (!j.at("centre").is_null()) m.centre = pair(j.at("centre"));
  m.hole_diameter = j.at("hole_diameter").get<double>();
  for (const nlohmann::json& h : j.at("holes")) m.holes.push_back(pair(h));
  m.counterbore_diameter = j.at("counterbore_diameter").get<double>();
  m.counterbore_depth = j.at("counterbore_depth").get<double>();
  m.step_height = j.at("step_height").get<double>();
  m.step_footprint = pair(j.at("step_footprint"));
  return m;
}

void validate(const FingerMount& m, const FingerDesign& d) {
  if (!m.present()) return;
  if (!(m.thickness <= 0.05)) refuse("thickness", mm(m.thickness), "0 < thickness <= 50 mm");
  if (!(m.footprint.array() > 0).all() || !(m.footprint.array() <= 0.2).all())
    refuse("footprint", mm(m.footprint.x()) + " x " + mm(m.footprint.y()), "each side in (0, 200] mm");
  const Eigen::Vector2d c = m.centre_for(d), half = m.footprint / 2;
  // The finger's base must stand on the plate.
  if (c.x() - half.x() > -d.depth / 2 + 1e-12 || c.x() + half.x() < d.depth / 2 - 1e-12 ||
      c.y() - half.y() > 1e-12 || c.y() + half.y() < d.width - 1e-12)
    refuse("footprint", mm(m.footprint.x()) + " x " + mm(m.footprint.y()),
           "it covers the finger's base, " + mm(d.depth) + " x " + mm(d.width));
  if (!m.holes.empty() && !(m.hole_diameter > 0)) refuse("hole diameter", mm(m.hole_diameter), "positive");
  const double bore = m.counterbore_diameter > 0 ? m.counterbore_diameter : m.hole_diameter;
  if (m.counterbore_diameter > 0) {
    if (!(m.counterbore_diameter > m.hole_diameter))
      refuse("counterbore diameter", mm(m.counterbore_diameter), "wider than the hole, " + mm(m.hole_diameter));
    if (!(m.counterbore_depth > 0 && m.counterbore_depth <= m.thickness - kWall))
      refuse("counterbore depth", mm(m.counterbore_depth),
             "positive, leaving 1 mm of the " + mm(m.thickness) + " plate under the bolt's head");
  }
  for (std::size_t i = 0; i < m.holes.size(); ++i) {
    const Eigen::Vector2d p = c + m.holes[i];
    const std::string name = "hole " + std::to_string(i + 1) + " at (" + mm(m.holes[i].x()) + ", " +
                             mm(m.holes[i].y()) + ")";
    const double r = bore / 2;
    if ((p - c).cwiseAbs().x() + r + kWall > half.x() + 1e-12 || (p - c).cwiseAbs().y() + r + kWall > half.y() + 1e-12)
      refuse(name, "diameter " + mm(bore), "inside the footprint with 1 mm of wall");
    // Clear of the finger's base rectangle |y| <= depth/2, 0 <= z <= width.
    const double dy = std::max(0.0, std::abs(p.x()) - d.depth / 2);
    const double dz = std::max({0.0, -p.y(), p.y() - d.width});
    if (std::hypot(dy, dz) < r + 1e-12)
      refuse(name, "diameter " + mm(bore), "clear of the finger's base, where the bolt could not pass");
  }
  // Two bores must keep a wall between them: holes that run into each other are one slot no bolt pattern has.
  for (std::size_t i = 0; i < m.holes.size(); ++i)
    for (std::size_t j = i + 1; j < m.holes.size(); ++j) {
      const double apart = (m.holes[i] - m.holes[j]).norm();
      if (apart < bore + kWall)
        refuse("holes " + std::to_string(i + 1) + " and " + std::to_string(j + 1), mm(apart) + " apart",
               "bores of " + mm(bore) + " at least " + mm(bore + kWall) + " apart (1 mm of wall between them)");
    }
  if (m.step_height > 0) {
    if (!(m.step_height <= 0.02)) refuse("step height", mm(m.step_height), "at most 20 mm");
    if (!(m.step_footprint.array() > 0).all() || !(m.step_footprint.array() <= m.footprint.array()).all())
      refuse("step footprint", mm(m.step_footprint.x()) + " x " + mm(m.step_footprint.y()),
             "positive and within the plate's footprint");
  }
}

TriangleMesh make_mounted_finger(const FingerDesign& d, const FingerMount& m, const FingerMeshOptions& options) {
  if (!m.present()) return make_finger_mesh(d, options);
  validate(m, d);
  // The finger reaches half the plate's thickness into it (the same finger, measured from the tip, with a longer
  // base), so that no face of one lies in a face of the other: the solid's new vertices then keep two exact
  // coordinates each, and rounding them to doubles cannot make faces cross.
  FingerDesign into_plate = d;
  into_plate.length += m.thickness / 2;
  TriangleMesh finger = make_finger_mesh(into_plate, options);
  for (Eigen::Vector3d& v : finger.vertices) v.x() -= m.thickness / 2;
  const Eigen::Vector2d c = m.centre_for(d);
  std::vector<TriangleMesh> add = {block(-m.thickness, 0, c, m.footprint)}, cut;
  if (m.step_height > 0) add.push_back(block(-m.thickness - m.step_height, -m.thickness, c, m.step_footprint));
  // Each cutter overshoots the part by 1 mm at both ends, with a ring at the step's and the plate's back faces, the
  // counterbore's floor (where it widens) and the plate's front face.
  const double r = m.hole_diameter / 2, back = -m.thickness - m.step_height;
  std::vector<Eigen::Vector2d> profile = {{r, back - 1e-3}};
  if (m.step_height > 0) profile.emplace_back(r, back);
  profile.emplace_back(r, -m.thickness);
  if (m.counterbore_diameter > 0)
    profile.insert(profile.end(), {{r, -m.counterbore_depth}, {m.counterbore_diameter / 2, -m.counterbore_depth},
                                   {m.counterbore_diameter / 2, 0.0}, {m.counterbore_diameter / 2, 1e-3}});
  else
    profile.insert(profile.end(), {{r, 0.0}, {r, 1e-3}});
  for (const Eigen::Vector2d& h : m.holes) cut.push_back(revolved_along_x(profile, c + h));
  TriangleMesh solid = mesh_csg(finger, add, cut);
  // Checked as a slicer would take it.
  const EdgeCounts edges = count_edges(solid);
  if (!edges.closed_manifold() || !(signed_volume(solid) > 0) || self_intersects(solid))
    throw InputError("design '" + d.name + "' with its mount is not one printable solid (" +
                     std::to_string(edges.boundary_edges) + " open, " + std::to_string(edges.nonmanifold_edges) +
                     " non-manifold edges); rule: a mount whose holes, counterbores and step leave closed walls");
  return solid;
}

FingerPair make_mounted_pair(const FingerDesign& d, const FingerMount& m, double opening,
                             const FingerMeshOptions& options) {
  if (!m.present()) return make_finger_pair(d, opening, options);
  CustomFingers fingers;
  fingers.name = d.name + " (mounted)";
  fingers.right_F = make_mounted_finger(d, m, options);
  fingers.left_L = transformed(fingers.right_F, Eigen::Affine3d(Eigen::Scaling(1.0, -1.0, 1.0)));
  return make_finger_pair(d, opening, fingers);
}

double mount_volume(const FingerDesign& d, const FingerMount& m, const FingerMeshOptions& options) {
  if (!m.present()) return 0;
  return signed_volume(make_mounted_finger(d, m, options)) - signed_volume(make_finger_mesh(d, options));
}

}  // namespace glab
