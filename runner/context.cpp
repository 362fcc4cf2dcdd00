#include "runner/context.hpp"

#include <cstdio>
#include <iostream>

#include "geometry/errors.hpp"
#include "geometry/molded_finger.hpp"
#include "geometry/objects.hpp"
#include "runner/context_io.hpp"
#include "runner/design_io.hpp"
#include "runner/detail/yaml_map.hpp"

namespace glab {

FingerDesign resolve_design(const DesignSpec& args) {
  FingerDesign design = design_with_overrides(args.file, args.overrides);
  validate(design);
  return design;
}

void print_mesh_warnings(const std::string& source, const RepairReport& report) {
  for (const auto& w : report.warnings) std::cerr << "warning: " << source << ": " << w << "\n";
}

std::vector<std::string> nominal_clearance_warnings(const LoadedContext& ctx) {
  std::vector<std::string> lines;
  const Eigen::Isometry3d X_WG = ctx.scene.target.X_WO * ctx.nominal_X_OG;
  for (const Clearance& c : gripper_clearances(ctx.scene, ctx.gripper, X_WG)) {
    if (c.distance >= kNominalClearance) continue;
    char mm[32];
    std::snprintf(mm, sizeof mm, "%.1f", c.distance * 1e3);
    lines.push_back("nominal grasp: the " + c.part + (c.part == "open fingers" ? " are " : " is ") + mm +
                    " mm from the " + c.body + " (under " + std::to_string(static_cast<int>(kNominalClearance * 1e3)) +
                    " mm: an offset or a tilt towards it strikes it early; teach the grasp with --grasp, or the "
                    "task's grasp:)");
  }
  return lines;
}

LoadedContext load_context(const ContextSpec& args) {
  LoadOptions mesh_options;
  mesh_options.unit_scale = unit_scale_from_name(args.unit, "the object's unit");
  const ResolvedObject obj = resolve_object(args.object, mesh_options);
  print_mesh_warnings(obj.name, obj.report);
  require_simulatable(obj);
  SceneObject target;
  target.name = obj.name;
  target.mesh = std::make_shared<const TriangleMesh>(obj.mesh);
  LoadedContext c;
  c.object_name = obj.name;
  c.scene = load_scene(args.scene, target, mesh_options);
  c.task = load_task(args.task);
  c.gripper.body = c.scene.gripper_body;
  c.gripper.design = resolve_design(args.design);
  validate(c.gripper);
  if (args.grasp.empty()) {
    // The original implementation's taught side grasp (gripperz data/tasks/the_grasp.rwtask.xml): R_WG = Rx(+90 deg),
    // closing along world x, y_G up, approaching along world -y.
    Eigen::Matrix3d R_WG;
    R_WG.col(0) = Eigen::Vector3d::UnitX();
    R_WG.col(1) = Eigen::Vector3d::UnitZ();
    R_WG.col(2) = -Eigen::Vector3d::UnitY();
    c.nominal_X_OG.linear() = c.scene.target.X_WO.linear().transpose() * R_WG;
    c.nominal_X_OG.translation() = c.scene.target.mesh->bounding_box().center();
  } else {
    if (args.grasp.size() != 6) throw InputError("the nominal grasp: " + std::to_string(args.grasp.size()) +
                       " numbers; rule: 6 numbers, x y z (m) roll pitch yaw (degrees)");
    c.nominal_X_OG = pose_from_xyz_rpy_degrees(args.grasp);
  }
  if (args.molded) {
    if (args.mould_opening < c.gripper.design.min_opening() || args.mould_opening > c.gripper.design.max_opening())
      throw InputError("the mould opening " + std::to_string(args.mould_opening) + " m is outside the jaw range [" +
                       std::to_string(c.gripper.design.min_opening()) + ", " +
                       std::to_string(c.gripper.design.max_opening()) + "] m");
    c.gripper.custom_fingers = std::make_shared<const CustomFingers>(
        molded_fingers(c.gripper.design, *c.scene.target.mesh, c.nominal_X_OG, args.mould_opening));
    c.gripper.design.name = "molded";
  }
  return c;
}

}  // namespace glab
