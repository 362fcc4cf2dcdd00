#!/usr/bin/env bash
# One shard of a GripperLab experiment, as one task of a Slurm job array. submit.sh submits it; by hand:
#   sbatch --array=0-7 --export=ALL,GRIPPERLAB=/path/to/gripperlab,EXPERIMENT=exp.yaml,OUT=out/exp \
#          gripperlab-shard.sbatch
# Task I of N runs the cells whose position is I modulo N into $OUT/shards/I/results.sqlite. A task that is killed
# or requeued resumes where it stopped (finished evaluations are kept in its database).
#SBATCH --job-name=gripperlab-shard
#SBATCH --cpus-per-task=2
#SBATCH --output=gripperlab-shard-%A_%a.out
set -euo pipefail
: "${GRIPPERLAB:?set GRIPPERLAB to the gripperlab executable}" "${EXPERIMENT:?set EXPERIMENT}" "${OUT:?set OUT}"
: "${SLURM_ARRAY_TASK_ID:?run this as a job array: sbatch --array=0-(N-1)}"
count=${SLURM_ARRAY_TASK_COUNT:?}
exec "$GRIPPERLAB" run "$EXPERIMENT" --out "$OUT/shards/$SLURM_ARRAY_TASK_ID" \
  --shard "$SLURM_ARRAY_TASK_ID/$count" --threads "${SLURM_CPUS_PER_TASK:-0}" --no-report
