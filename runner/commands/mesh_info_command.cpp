// gripperlab mesh-info: what a mesh file (or built-in object) holds and what loading it repaired.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "geometry/mass_properties.hpp"
#include "geometry/mesh_io.hpp"
#include "geometry/objects.hpp"
#include "runner/commands/commands.hpp"

namespace glab {
namespace {

struct MeshInfoArgs {
  std::string object;
  std::string unit = "m";
  bool json = false;
};

void run(const MeshInfoArgs& args) {
  LoadOptions options;
  options.unit_scale = unit_scale_from_name(args.unit, "--unit");
  const ResolvedObject obj = resolve_object(args.object, options);
  const MassProperties mp = compute_mass_properties(obj.mesh);
  const Eigen::AlignedBox3d box = obj.mesh.bounding_box();
  const RepairReport& r = obj.report;
  if (args.json) {
    nlohmann::json j;
    j["object"] = obj.name;
    j["builtin"] = obj.builtin;
    j["triangles"] = obj.mesh.triangle_count();
    j["vertices"] = obj.mesh.vertices.size();
    j["input_triangles"] = r.input_triangles;
    j["bbox_min_m"] = {box.min().x(), box.min().y(), box.min().z()};
    j["bbox_max_m"] = {box.max().x(), box.max().y(), box.max().z()};
    j["closed"] = r.closed;
    j["manifold"] = r.manifold;
    j["volume_cm3"] = mp.volume * 1e6;
    j["volume_exact"] = r.closed && r.overlapping_shell_pairs == 0;
    j["overlapping_shell_pairs"] = r.overlapping_shell_pairs;
    j["area_cm2"] = obj.mesh.surface_area() * 1e4;
    j["centroid_m"] = {mp.centroid.x(), mp.centroid.y(), mp.centroid.z()};
    j["open_edges_found"] = r.open_edges_found;
    j["nonmanifold_edges_found"] = r.nonmanifold_edges_found;
    j["shells"] = r.shells;
    j["repairs"] = r.actions;
    j["warnings"] = r.warnings;
    std::cout << j.dump(2) << "\n";
  } else {
    const Eigen::Vector3d size = box.sizes();
    std::printf("object      %s%s\n", obj.name.c_str(), obj.builtin ? " (built-in)" : "");
    std::printf("triangles   %zu (file: %zu), vertices %zu, shells %zu\n", obj.mesh.triangle_count(),
                r.input_triangles, obj.mesh.vertices.size(), r.shells);
    std::printf("bounding    %.2f x %.2f x %.2f mm, from (%.2f, %.2f, %.2f) mm\n", size.x() * 1e3, size.y() * 1e3,
                size.z() * 1e3, box.min().x() * 1e3, box.min().y() * 1e3, box.min().z() * 1e3);
    std::printf("closed      %s\n", !r.closed ? "no" : r.manifold ? "yes" : "yes (watertight, not a 2-manifold)");
    std::printf("volume      %.3f cm^3%s\n", mp.volume * 1e6,
                !r.closed                    ? " (approximate: the mesh is open)"
                : r.overlapping_shell_pairs ? " (the shells' sum, not the solid's: they cross)"
                                            : "");
    std::printf("centroid    (%.3f, %.3f, %.3f) mm\n", mp.centroid.x() * 1e3, mp.centroid.y() * 1e3,
                mp.centroid.z() * 1e3);
    std::printf("found       %zu open edges, %zu non-manifold edges\n", r.open_edges_found, r.nonmanifold_edges_found);
    if (r.actions.empty()) std::printf("repairs     none\n");
    for (const auto& a : r.actions) std::printf("repaired    %s\n", a.c_str());
  }
  print_mesh_warnings(obj.name, r);
}

}  // namespace

void add_mesh_info_command(CLI::App& app) {
  auto args = std::make_shared<MeshInfoArgs>();
  CLI::App* cmd = app.add_subcommand("mesh-info", "Load a mesh file or built-in object (rotorcap, cylinder, box, "
                                                  "housing); print its size, volume, closedness and repairs.");
  cmd->add_option("object", args->object, "Built-in object name or mesh file path")->required();
  cmd->add_option("--unit", args->unit, "Unit of the file's coordinates: m, cm, mm, um, in")->capture_default_str();
  cmd->add_flag("--json", args->json, "Print one JSON object instead of text");
  cmd->callback([args] { run(*args); });
}

}  // namespace glab
