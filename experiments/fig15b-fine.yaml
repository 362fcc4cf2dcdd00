# fig15b (paper Fig. 15b: Q(cut_depth), rotorcap from the side) between 4 and 6 mm at 0.5 mm steps: the set-up of
# experiments/fig15.yaml's fig15b (its design, task, seed and n = 500), so its 4 and 6 mm points are fig15b's own
# (the same grasps: one seeded generator per grasp index). `gripperlab continuity` over it tells a steep, continuous
# rise of A from a jump (docs/indices.md, "Continuity along a slice"). 5 evaluations, about 70 s on 2 cores.
name: fig15b-fine
seed: 1
grasps: 500
weights: S=1,R=1,C=1,W=1,A=1,V=1,zeta=1
stress_limit: 25e6
objects:
  rotorcap: {object: rotorcap}
tasks:
  side: {task: tasks/rotor-side.yaml, scene: rotor}
designs:
  cut-90: {file: designs/a-standard.yaml, set: {cut_angle: 90}}
studies:
  - {name: fig15b, kind: slice, tasks: [side], designs: [cut-90], param: cut_depth, from: 0.004, to: 0.006, steps: 5}
