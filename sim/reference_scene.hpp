// The reference grasp of the physics measurements (shared/reference/physics-measurements.md) and the peer programs:
// a 48-segment cylinder (r 20 mm, h 60 mm, 0.1 kg) standing on the table, box fingers 100 x 20 x 25 mm closing at
// 30 N from a 60 mm opening, a side grasp at mid-height, and the fixed 1.517 s script (settle 0.05 s, approach 0.2 s,
// dwell 0.05 s, close 0.3 s, lift 0.1 m at 0.24 m/s, hold 0.5 s). Used by the benchmark and the physics tests.
#pragma once

#include "geometry/scene.hpp"
#include "sim/grasp_simulator.hpp"

namespace glab {

struct ReferenceSetup {
  Scene scene;
  Gripper gripper;
  SimulationSettings settings;
};
ReferenceSetup reference_setup();

// The benchmark's second scenario, GripperLab's own protocol: the rotorcap in the paper's rotor scene, the side task
// and the default finger. Used by the benchmark and by tests that need a realistic cluttered scene.
struct RotorcapSideSetup {
  Scene scene;
  Gripper gripper;
  Task task;
};
RotorcapSideSetup rotorcap_side_setup();

// The side grasp: approach along +x, closing along y, TCP on the cylinder's axis at height z, offset by (dx, dy, 0).
Eigen::Isometry3d reference_grasp(double dx = 0, double dy = 0, double z = 0.03);

}  // namespace glab
