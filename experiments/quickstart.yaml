# The quickstart: three of the paper's hand-picked designs (Fig. 14 a, c, d) on the rotorcap side task: every index
# with its 95 % interval, and Q. About a minute on 2 cores.
#   build/runner/gripperlab run experiments/quickstart.yaml     -> out/quickstart/results.sqlite, report.html
name: quickstart
seed: 1
grasps: 100
weights: S=1,R=1,C=1,W=1,A=1,V=1,zeta=1
stress_limit: 25e6   # Pa: the original's printed plastic (at the paper's 100 kPa every finger has zeta = 0)
objects:
  rotorcap: {object: rotorcap}
tasks:
  side: {task: side, scene: rotor}
designs:
  a-standard: {file: designs/a-standard.yaml}
  c-cutout: {file: designs/c-cutout.yaml}
  d-chamfered-cutout: {file: designs/d-chamfered-cutout.yaml}
studies:
  - {kind: evaluate}
