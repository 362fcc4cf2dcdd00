// A design sheet: one printable A4 page for the print shop and the engineer who checks a finger against the jaw.
// Three orthographic views of the finger with its mount, dimensioned (SVG, millimetres, 1:1 where it fits), the
// mount's hole pattern, the 12 parameters, volume and mass, the peak stress and where it sits, and what made it.
//
// Each dimension is drawn as <g class="dim" data-name=NAME data-from=A data-to=B data-scale=S>, A and B its ends
// along the measured direction in the view's units and S those units per millimetre, its label the value in mm: a
// reader (or a test) can check that the drawing and the label both say the design's number.
#pragma once

#include <string>

#include "geometry/feasibility.hpp"
#include "geometry/finger.hpp"
#include "geometry/finger_mount.hpp"

namespace glab {

struct DesignSheet {
  FingerDesign design;
  FingerMount mount;         // drawn and dimensioned when present
  Feasibility feasibility;   // of the finger with its mount (volume per finger, peak stress, V, zeta)
  FeasibilityLimits limits;  // the ones V and zeta were computed against
  double density = 1240;     // kg/m^3 of the printed material: PLA's by default
  std::string material = "PLA";
  std::string made_by;       // the program and version, the simulation version; a results digest when from a run
  // What the simulation says of the design, as HTML: every index with its interval per task, and the success space
  // where a sweep ran (the report fills it in). Empty: the sheet says where to get them.
  std::string results;
};

// The page, one self-contained HTML file (no scripts, no external files), sized for A4 in print.
std::string design_sheet_html(const DesignSheet& sheet);

}  // namespace glab
