#!/bin/sh
# One shard of a graindrag sweep per task of a Slurm job array (docs/sweep.md, "On a Slurm cluster"):
#
#   sbatch --array=0-15 --cpus-per-task=8 sweep/slurm/sweep-array.sbatch SWEEP.toml DIR
#
# Task k of an array of N runs `graindrag sweep SWEEP.toml --dir DIR --shard k/N` on its CPUs: the shards
# are disjoint, whole beds each, and together the whole plan. DIR must be on a file system every node sees.
# Submitting the same array again resumes it (finished replicas are skipped, killed ones continue from
# their checkpoints), so a task killed by its time limit or a preemption loses at most one checkpoint
# interval. Aggregate afterwards with aggregate.sbatch; submit.sh submits both, with output in DIR/logs/.
# GRAINDRAG names the binary (default: graindrag on PATH); GRAINDRAG_SETUP is a shell line run first (a
# site's "module load ..."). The output is appended to, so that a requeued task keeps its earlier runs'.
#SBATCH --job-name=graindrag-sweep
#SBATCH --output=graindrag-sweep-%A_%a.out
#SBATCH --open-mode=append
#SBATCH --requeue
set -eu
if [ $# -ne 2 ] || [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "usage: sbatch --array=0-N sweep-array.sbatch SWEEP.toml DIR" >&2
  exit 2
fi
set +u  # module systems' scripts read unset variables
eval "${GRAINDRAG_SETUP:-}"
set -u
# The shard from the array's own range, so that --array=1-16 works as well as 0-15 (not with a step).
index=$((SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN))
count=$((SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1))
exec "${GRAINDRAG:-graindrag}" sweep "$1" --dir "$2" --shard "$index/$count" --threads "${SLURM_CPUS_PER_TASK:-1}"
