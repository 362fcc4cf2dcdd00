# Design e (Fig. 14): a thin finger.
name: e-thin
length: 0.1
width: 0.01
depth: 0.01
