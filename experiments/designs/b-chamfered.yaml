# Design b (Fig. 14): chamfered over the whole width at 45 deg, tapering to the tip.
name: b-chamfered
length: 0.1
width: 0.025
depth: 0.02
chamfer_depth: 1
chamfer_angle: 45
