# Design d (Fig. 14): chamfer and cutout together.
name: d-chamfered-cutout
length: 0.1
width: 0.025
depth: 0.02
chamfer_depth: 1
chamfer_angle: 45
cut_depth: 0.02
cut_angle: 90
