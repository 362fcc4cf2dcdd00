# Every kind of study, small: the experiment of tests/runner/batch_test.cpp and tests/slurm/slurm_cluster_test.sh.
name: small
grasps: 3
weights: S=1,W=1
stress_limit: 25e6
objects:
  cyl: {object: cylinder}
tasks:
  side: {task: side}
designs:
  flat: {}
  cut: {set: {cut_depth: 0.01, cut_angle: 90}}
studies:
  - {kind: evaluate}
  - {kind: slice, designs: [cut], param: cut_depth, from: 0.005, to: 0.015, steps: 2}
  - {kind: sweep, designs: [flat], offsets: {x: [-0.01, 0.01, 0.01]}}
  - {kind: optimize, designs: [flat], params: [cut_depth, cut_angle], seed_designs: 2, max_evaluations: 3}
