# Design c (Fig. 14): a prismatic 90 deg cutout 20 mm deep at the TCP.
name: c-cutout
length: 0.1
width: 0.025
depth: 0.02
cut_depth: 0.02
cut_angle: 90
