# Paper Fig. 19: success space of the nominal side grasp offset by +-25 mm in x and z (5 mm steps, 121 grasps),
# for the molded baseline (the flat finger with the rotorcap moulded in) and the paper's optimised rotor3_10
# cutout, with the flat finger for reference. Classes: aligned, misaligned, or the failure mode.
name: fig19
seed: 1
objects:
  rotorcap: {object: rotorcap}
tasks:
  side: {task: side, scene: rotor}
designs:
  molded: {file: designs/a-standard.yaml, molded: true, mould_opening: 0.002}
  rotor3_10: {file: designs/a-standard.yaml, set: {cut_depth: 0.0196, cut_angle: 94, cut_tilt: 0}}
  a-standard: {file: designs/a-standard.yaml}
studies:
  - {kind: sweep, offsets: {x: [-0.025, 0.025, 0.005], z: [-0.025, 0.025, 0.005]}}
