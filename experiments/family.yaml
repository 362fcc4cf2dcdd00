# One pair of fingers for a part family: the rotorcap and the housing, each picked from the side and from all
# directions, with one cutout (depth, angle, tilt) for all of them, their Q (S, W, zeta, V) combined by the weighted
# geometric mean, the rotorcap's side grasps held to S >= 0.5. The housing from the side scores 0 with these fingers
# (no side grasp of it succeeds; see its own optimisation below), which would make every geometric mean 0: its weight
# 0 keeps it in the report but out of the objective. Beside it, the same optimisation for each member alone (same
# seed: their seed designs are the family's, read from the cache), so the report shows what the compromise costs.
name: family
seed: 1
grasps: 30
weights: S=1,W=1,zeta=0.01,V=0.01
stress_limit: 25e6
objects:
  rotorcap: {object: rotorcap}
  housing: {object: housing}
tasks:
  side: {task: side}
  all: {task: all}
designs:
  a-standard: {file: designs/a-standard.yaml}
studies:
  - kind: optimize
    name: family
    params: [cut_depth, cut_angle, cut_tilt]
    bounds: {cut_angle: [0, 180]}
    seed_designs: 6
    max_evaluations: 12
    seed_grasps: 8
    combine: geomean
    cell_weights: {housing/side: 0}
    floors: {rotorcap/side: {S: 0.5}}
  - kind: optimize
    name: alone
    params: [cut_depth, cut_angle, cut_tilt]
    bounds: {cut_angle: [0, 180]}
    seed_designs: 6
    max_evaluations: 12
    seed_grasps: 8
