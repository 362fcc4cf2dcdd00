#!/usr/bin/env bash
# The optimisers compared on the same studies (experiments/optimizers.yaml): per study and method, over its 3 seeds,
# the best Q with its interval (objective_interval: Q at the indices' interval ends) and the evaluations spent, as a
# Markdown table (docs/optimisation.md holds the last one). Needs python3 for the table.
# Usage: tests/bench/run_methods_bench.sh [BUILD_DIR=build] [OUT=BUILD_DIR/bench/methods]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
out=${2:-$build/bench/methods}
start=$(date +%s)
"$build/runner/gripperlab" run experiments/optimizers.yaml --out "$out" --no-report
echo "methods bench: $(($(date +%s) - start)) s on $(nproc) cores"
"$build/runner/gripperlab" export "$out" --csv "$out/csv" >/dev/null
python3 - "$out/csv/evaluations.csv" <<'PY'
import csv, statistics, sys
from collections import defaultdict
runs = defaultdict(list)  # (study, method) -> [(seed, rows)]
cells = defaultdict(list)
for row in csv.DictReader(open(sys.argv[1])):
    if row["kind"] == "optimize":
        cells[row["study"]].append(row)
full = None
for study, rows in cells.items():
    name, seed = study.rsplit("-", 1)
    kind, method = name.split("-", 1)
    full = max(int(r["point_grasps"]) for r in rows)
    best = max((r for r in rows if int(r["point_grasps"]) == full), key=lambda r: float(r["point_Q"]))
    seeds = [r for r in rows if r["point_phase"] == "seed"]
    start = max(seeds, key=lambda r: float(r["point_Q"])) if seeds else best
    runs[(kind, method)].append((int(seed), float(best["point_Q"]), float(best["point_Q_low"]),
                                 float(best["point_Q_high"]), len(rows) - len(seeds), float(start["point_Q"])))
print("| study | method | best Q, median of 3 seeds | per seed: best Q [interval] | gain over the best seed, median | evaluations a run, median |")
print("|---|---|---|---|---|---|")
for (kind, method), r in sorted(runs.items()):
    r.sort()
    per = "; ".join(f"{q:.4f} [{lo:.3f}, {hi:.3f}]" for _, q, lo, hi, _, _ in r)
    print(f"| {kind} | {method} | {statistics.median(x[1] for x in r):.4f} | {per} | "
          f"{statistics.median(x[1] - x[5] for x in r):+.4f} | {statistics.median(x[4] for x in r):.0f} |")
PY
