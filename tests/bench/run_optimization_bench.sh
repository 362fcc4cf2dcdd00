#!/usr/bin/env bash
# The optimisation benchmark of the paper's Section 5.4: the rotorcap, the side task, the three cutout parameters,
# eq. 16's weights, 200 grasps per evaluation, on every core. Prints one line with the time and the gain in Q.
# cut_angle is searched over 0-180 deg as the paper's own results (94-164 deg, Fig. 18) need, not Table 1's 0-90;
# sigma_limit is the original implementation's 25 MPa for printed plastic (at the paper's 100 kPa every finger has
# zeta = 0 and so Q = 0).
# Usage: tests/bench/run_optimization_bench.sh [BUILD_DIR=build] [GRASPS=200] [SEEDS=10] [MAX_EVALUATIONS=40]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
grasps=${2:-200}
seeds=${3:-10}
max_evaluations=${4:-40}
out=$build/bench/optimize-rotorcap-side
mkdir -p "$out"
start=$(date +%s.%N)
"$build/runner/gripperlab" optimize --object rotorcap --task side -n "$grasps" \
  --params cut_depth,cut_angle,cut_tilt --bounds cut_angle=0:180 \
  --weights S=0,R=0,A=1,C=0,W=1,zeta=0.01,V=0.01 --stress-limit 25e6 \
  --seed-designs "$seeds" --starts 1 --max-evaluations "$max_evaluations" --out "$out" --json >"$out/stdout.json"
end=$(date +%s.%N)
python3 - "$out/summary.json" "$start" "$end" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
seconds = float(sys.argv[3]) - float(sys.argv[2])
b, st = s["best"], s["start"]
d = b["design"]
print(f"scenario=optimize-rotorcap-side evaluations={s['evaluations']} grasps_per_evaluation={s['grasps_per_evaluation']} "
      f"threads={s['threads']} seconds={seconds:.0f} seconds_per_evaluation={seconds / s['evaluations']:.1f} "
      f"Q_start={st['Q']:.4f} Q_best={b['Q']:.4f} improvement={b['Q'] - st['Q']:.4f} "
      f"A_best={b['indices']['A']['value']:.3f} W_best={b['indices']['W']['value']:.3f} "
      f"cut_depth={d['cut_depth']:.4f} cut_angle={d['cut_angle']:.1f} cut_tilt={d['cut_tilt']:.1f}")
PY
