# Paper Fig. 23: coverage optimisation on the pump housing (the built-in housing, a pump-housing-like part) picked
# from all directions: length, width, depth and TCP offset of the standard finger, eq. 17's weights, seeds accepted
# with C, zeta, V > 0 (the paper: G = 100, three runs).
name: fig23
seed: 1
grasps: 200
weights: S=0,R=0,A=0,C=1,W=0,zeta=0.01,V=0.01
stress_limit: 25e6
objects:
  housing: {object: housing}
tasks:
  all: {task: all, scene: auto}
designs:
  a-standard: {file: designs/a-standard.yaml}
studies:
  - kind: optimize
    params: [length, width, depth, tcp_offset]
    seed_designs: 100
    starts: 3
    max_evaluations: 40
