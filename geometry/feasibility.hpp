// Design feasibility (paper Section 4.6): the volume index V (eq. 11) and the stress index zeta (eqs. 12-14).
//
// Stress: the worst case of the paper, the full closing force at the very tip, perpendicular to the grasping face,
// bending the finger as a cantilever clamped at its base. At each station x the section of the real finger mesh
// (exact plane slice: chamfer, cutout and tilt included) gives sigma(x) = M(x) c / I, with M = F (length - x), I the
// section's second moment about its centroidal axis parallel to y, and c its largest distance from that axis; for a
// rectangular section this is the paper's 6 M / (b h^2). Stations run every length/400 from the base plus at every
// mesh vertex's x, and stop 1 mm short of the tip: under a tip load a knife-edge tip has unbounded stress at the tip
// itself, and the original implementation sampled every 1 mm.
#pragma once

#include <vector>

#include "geometry/finger.hpp"
#include "geometry/mesh.hpp"

namespace glab {

// Design-context limits. Vmax is the paper's 100 cm^3 (Section 5.1.1). sigma_limit is the 25 MPa of printed plastic
// that the original implementation's tasks and the paper's experiments use: at the paper's stated 100 kPa every
// real finger (the standard one carries 1.2 MPa at 25 N) scores zeta = 0.
struct FeasibilityLimits {
  double max_volume = 100e-6;  // m^3 (one finger)
  double stress_limit = 25e6;  // Pa
};

struct Section {
  double area = 0;           // m^2
  double centroid_z = 0;     // m
  double second_moment = 0;  // m^4, about the centroidal axis parallel to y
  double extreme_fibre = 0;  // m, largest |z - centroid_z|
};

// Section of a closed, outward mesh in frame F by the plane x = const.
Section section_at(const TriangleMesh& finger_F, double x);

struct StressProfile {
  std::vector<double> x, sigma;  // m, Pa
  double max_stress = 0;         // Pa
  double x_at_max = 0;           // m
};
StressProfile stress_profile(const TriangleMesh& finger_F, double length, double tip_force);

double volume_index(double volume, double max_volume);  // eq. 11
double stress_index(double max_stress, double limit);   // eq. 14

struct Feasibility {
  double volume = 0;      // m^3, one finger
  double max_stress = 0;  // Pa
  double x_at_max = 0;    // m from the base
  double V = 0, zeta = 0;
};
// `extra_volume` (m^3) is printed with the finger and counted in V: its mount (finger_mount.hpp). The stress is the
// finger's own, from its base section (where it meets a mount) to the tip.
Feasibility evaluate_feasibility(const FingerDesign& design, const TriangleMesh& finger_F,
                                 const FeasibilityLimits& limits = {}, double extra_volume = 0);

}  // namespace glab
