#!/usr/bin/env bash
# Merges the shard databases of $OUT/shards/* into $OUT/results.sqlite and writes $OUT/report.html. submit.sh runs
# it after the whole array has succeeded (--dependency=afterok).
#SBATCH --job-name=gripperlab-merge
#SBATCH --cpus-per-task=1
#SBATCH --output=gripperlab-merge-%j.out
set -euo pipefail
: "${GRIPPERLAB:?set GRIPPERLAB}" "${OUT:?set OUT}"
shopt -s nullglob
shards=("$OUT"/shards/*/results.sqlite)
((${#shards[@]} > 0)) || { echo "gripperlab-merge: no shard databases under $OUT/shards" >&2; exit 1; }
"$GRIPPERLAB" merge "$OUT/results.sqlite" "${shards[@]}"
"$GRIPPERLAB" report "$OUT/results.sqlite" --out "$OUT/report.html"
