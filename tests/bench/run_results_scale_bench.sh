#!/usr/bin/env bash
# The results database at scale, without simulating (issue 27): a small real run of every study kind on the rotorcap
# is the template; results_scale_bench grows it to EVALUATIONS evaluations of GRASPS target records (perturbed and
# swept records in the template's proportions), once whole, once shifted (for `compare`) and as 8 shards (for
# `merge`). Then the commands a user runs on it are timed, each its own process. Prints one line per step: its wall
# time, its peak resident memory, and for the files their size.
# Usage: tests/bench/run_results_scale_bench.sh [BUILD_DIR=build] [EVALUATIONS=2000] [GRASPS=500]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
evaluations=${2:-2000}
grasps=${3:-500}
exe=$build/runner/gripperlab
grow=$build/tests/results_scale_bench
out=$build/bench/results-scale
mkdir -p "$out/template"  # schema 4: a template of an older schema is made again
[[ -f $out/template/schema4 ]] || rm -rf "$out/template/out"

cat >"$out/template/scale.yaml" <<'YAML'
name: scale
seed: 1
grasps: 20
weights: S=1,R=1,C=1,W=1,A=1,V=1,zeta=1
stress_limit: 25e6
objects:
  rotorcap: {object: rotorcap}
tasks:
  side: {task: side, scene: rotor}
designs:
  standard: {}
  cut: {set: {cut_depth: 0.02, cut_angle: 90}}
studies:
  - {kind: evaluate}
  - {kind: slice, designs: [cut], param: cut_depth, from: 0.01, to: 0.02, steps: 3}
  - {kind: sweep, designs: [standard], offsets: {x: [-0.01, 0.01, 0.001]}}
YAML
template=$out/template/out/results.sqlite
[[ -f $template ]] || "$exe" run "$out/template/scale.yaml" --out "$out/template/out" --no-report >/dev/null 2>&1
touch "$out/template/schema4"

# step NAME COMMAND...: one line with the wall time and the peak RSS of COMMAND.
step() {
  local name=$1
  shift
  /usr/bin/time -f "%e %M" -o "$out/time.txt" "$@" >"$out/$name.log" 2>&1 || {
    echo "step=$name failed:" >&2
    tail -5 "$out/$name.log" >&2
    exit 1
  }
  read -r seconds kib <"$out/time.txt"
  printf "step=%s seconds=%s peak_rss_mib=%d\n" "$name" "$seconds" $((kib / 1024))
}
size() { printf 'file=%s bytes=%d\n' "$1" "$(stat -c %s "$1")"; }

rm -rf "$out"/*.sqlite* "$out/csv" "$out/report.html"
step grow "$grow" "$template" "$out/full.sqlite" "$evaluations" "$grasps"
sed 's/^/  /' "$out/grow.log"
size "$out/full.sqlite"
step grow-shifted "$grow" "$template" "$out/shifted.sqlite" "$evaluations" "$grasps" 0 1 1
for shard in 0 1 2 3 4 5 6 7; do
  "$grow" "$template" "$out/shard$shard.sqlite" "$evaluations" "$grasps" "$shard" 8 >/dev/null
done
step report "$exe" report "$out/full.sqlite" --out "$out/report.html"
size "$out/report.html"
step export "$exe" export "$out/full.sqlite" --csv "$out/csv"
size "$out/csv/grasps.csv"
step compare "$exe" compare "$out/full.sqlite" "$out/shifted.sqlite"
step merge "$exe" merge "$out/merged.sqlite" "$out"/shard?.sqlite
size "$out/merged.sqlite"
step digest-full "$exe" export "$out/full.sqlite" --digest
step digest-merged "$exe" export "$out/merged.sqlite" --digest
if cmp -s "$out/digest-full.log" "$out/digest-merged.log"; then echo "merged=whole (equal digests)"; else
  echo "merged differs from whole" >&2
  exit 1
fi
