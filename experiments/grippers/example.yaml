# The README's example gripper: a body of two parts, 50 mm of jaw travel, and the plate each printed finger bolts
# onto its jaw with. Lengths in metres; the body in the jaw frame (origin on the jaws' mounting plane, z towards the
# fingertips, x the closing axis); the mount in the finger's frame (x from its base, y across its face, z through
# it). docs/inputs.md has every key. Replace the numbers with your gripper's.
body:                                  # or {mesh: housing.stl, unit: mm}, the housing's CAD export
  - {box: [0.09, 0.06, 0.08], position: [0, 0, -0.04]}
  - {cylinder: {radius: 0.03, length: 0.03}, position: [0, 0, -0.09]}
max_stroke: 0.05                       # both jaws together
mount:
  thickness: 0.006
  footprint: [0.044, 0.035]            # along y and z, centred under the finger
  holes: {diameter: 0.0045, pattern: {count: 2, spacing: 0.032, axis: y}, counterbore: {diameter: 0.008, depth: 0.003}}
  step: {height: 0.002, footprint: [0.01, 0.02]}   # locates in the jaw's slot
