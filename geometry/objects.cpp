#include "geometry/objects.hpp"

#include <filesystem>

#include <cmath>
#include <numbers>

#include "geometry/errors.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/shapes.hpp"

namespace glab {
namespace {

TriangleMesh rotorcap() {
  const double mm = 1e-3;
  const std::vector<Eigen::Vector2d> profile = {{22.5 * mm, 0.0},       {22.5 * mm, 2.5 * mm}, {17.5 * mm, 7.5 * mm},
                                                {17.5 * mm, 20.0 * mm}, {15.0 * mm, 35.0 * mm}, {15.0 * mm, 115.0 * mm}};
  return make_revolved(profile, 64);
}

TriangleMesh housing() {
  const double mm = 1e-3, R = 40 * mm, port_half = 12 * mm, port_end = 66 * mm, lug_half = 6 * mm, lug_end = 52 * mm;
  std::vector<Eigen::Vector2d> outline;
  auto arc = [&](double from, double to) {  // counter-clockwise, both ends included
    const int n = std::max(2, static_cast<int>(std::ceil((to - from) / (std::numbers::pi / 24))));
    for (int i = 0; i <= n; ++i) {
      const double a = from + (to - from) * i / n;
      outline.emplace_back(R * std::cos(a), R * std::sin(a));
    }
  };
  const double port_a = std::asin(port_half / R), lug_a = std::asin(lug_half / R), pi = std::numbers::pi;
  arc(port_a, pi / 2 - lug_a);
  outline.emplace_back(lug_half, lug_end);
  outline.emplace_back(-lug_half, lug_end);
  arc(pi / 2 + lug_a, 3 * pi / 2 - lug_a);
  outline.emplace_back(-lug_half, -lug_end);
  outline.emplace_back(lug_half, -lug_end);
  arc(3 * pi / 2 + lug_a, 2 * pi - port_a);
  outline.emplace_back(port_end, -port_half);
  outline.emplace_back(port_end, port_half);
  return make_extruded(outline, 0.0, 40 * mm);
}

TriangleMesh on_table(TriangleMesh mesh) {
  const double zmin = mesh.bounding_box().min().z();
  for (auto& v : mesh.vertices) v.z() -= zmin;
  return mesh;
}

}  // namespace

std::vector<std::string> builtin_object_names() { return {"rotorcap", "cylinder", "box", "housing"}; }

std::optional<TriangleMesh> builtin_object(const std::string& name) {
  if (name == "rotorcap") return rotorcap();
  if (name == "cylinder") return make_revolved({{0.02, 0.0}, {0.02, 0.06}}, 48);
  if (name == "box") return on_table(make_box({0.04, 0.03, 0.06}));
  if (name == "housing") return housing();
  return std::nullopt;
}

ResolvedObject resolve_object(const std::string& name_or_path, const LoadOptions& options) {
  ResolvedObject out;
  out.name = name_or_path;
  if (auto mesh = builtin_object(name_or_path)) {
    out.builtin = true;
    out.mesh = std::move(*mesh);
    out.report.input_vertices = out.mesh.vertices.size();
    out.report.input_triangles = out.mesh.faces.size();
    out.report.final_edges = count_edges(out.mesh);
    out.report.closed = out.report.final_edges.watertight();
    out.report.manifold = out.report.final_edges.closed_manifold();
    out.report.shells = 1;
    GLAB_ASSERT(out.report.manifold);
    return out;
  }
  std::error_code ec;
  if (std::filesystem::is_directory(name_or_path, ec))
    throw InputError(name_or_path + ": is a folder; rule: the object is a mesh file (STL, OBJ, PLY, ...) or a "
                     "built-in name");
  const bool looks_like_path = name_or_path.find('/') != std::string::npos || name_or_path.find('.') != std::string::npos;
  if (!looks_like_path) {
    std::string names;
    for (const auto& n : builtin_object_names()) names += (names.empty() ? "" : ", ") + n;
    throw InputError("object '" + name_or_path + "' is neither a built-in object nor a file path; rule: one of " +
                     names + ", or a mesh file");
  }
  LoadedMesh loaded = load_mesh_file(name_or_path, options);
  out.mesh = std::move(loaded.mesh);
  out.report = std::move(loaded.report);
  return out;
}

void require_simulatable(const ResolvedObject& obj, const std::string& role) {
  const std::string who = role + " " + obj.name;
  if (!obj.report.closed)
    throw InputError(who + ": the mesh is not closed after repair; rule: simulation needs a closed surface");
  if (obj.report.overlapping_shell_pairs)
    throw InputError(who + ": " + std::to_string(obj.report.overlapping_shell_pairs) +
                     " pairs of its shells cross each other; rule: shells apart or nested (merge them into one "
                     "solid)");
  char msg[320];
  if (const double v = signed_volume(obj.mesh); !(v > kMinPartVolume)) {
    std::snprintf(msg, sizeof msg, ": the mesh encloses %.3g m^3 (%.3g mm^3); rule: a solid of more than %g m^3 "
                  "(%g mm^3), its faces facing out", v, v * 1e9, kMinPartVolume, kMinPartVolume * 1e9);
    throw InputError(who + msg);
  }
  const Eigen::Vector3d size = obj.mesh.bounding_box().sizes();
  if (!(size.maxCoeff() <= kMaxPartSize)) {
    std::snprintf(msg, sizeof msg, ": the part measures %.4g x %.4g x %.4g m; rule: at most %g m on each side",
                  size.x(), size.y(), size.z(), kMaxPartSize);
    throw InputError(who + msg);
  }
}

}  // namespace glab
