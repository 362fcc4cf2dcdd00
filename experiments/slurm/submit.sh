#!/usr/bin/env bash
# Runs a GripperLab experiment on a Slurm cluster: N shards as a job array, then the merge (and report) as a job
# that waits for the whole array to succeed.
#   experiments/slurm/submit.sh EXPERIMENT.yaml OUT N [extra sbatch options, e.g. --partition=cpu]
# Prints the two job ids ("ARRAY_ID MERGE_ID"). The results land in OUT/results.sqlite and OUT/report.html; the
# shards' own databases stay in OUT/shards/I/. GRIPPERLAB names the executable (default: build/runner/gripperlab
# of this checkout). OUT must be on a filesystem every node sees.
set -euo pipefail
if (($# < 3)); then sed -n '2,8p' "$0" >&2; exit 2; fi
here=$(cd "$(dirname "$0")" && pwd)
experiment=$(realpath "$1") out=$(realpath -m "$2") shards=$3
shift 3
[[ -f "$experiment" ]] || { echo "submit.sh: $experiment: no such experiment file" >&2; exit 2; }
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || { echo "submit.sh: N = '$shards'; rule: a whole number >= 1" >&2; exit 2; }
gripperlab=$(realpath "${GRIPPERLAB:-$here/../../build/runner/gripperlab}")
[[ -x "$gripperlab" ]] || { echo "submit.sh: $gripperlab is not an executable; build first or set GRIPPERLAB" >&2; exit 2; }
"$gripperlab" run "$experiment" --dry-run --out "$out" >/dev/null  # a malformed experiment fails here, not on the cluster
mkdir -p "$out/logs"
env=(--export="ALL,GRIPPERLAB=$gripperlab,EXPERIMENT=$experiment,OUT=$out")
array=$(sbatch --parsable "${env[@]}" --array="0-$((shards - 1))" --chdir="$out/logs" "$@" "$here/gripperlab-shard.sbatch")
array=${array%%;*}
merge=$(sbatch --parsable "${env[@]}" --dependency="afterok:$array" --chdir="$out/logs" "$@" "$here/gripperlab-merge.sbatch")
echo "${array} ${merge%%;*}"
