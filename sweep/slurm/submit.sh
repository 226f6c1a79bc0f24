#!/bin/sh
# Submits a sweep to Slurm: a job array of TASKS shards, then the aggregate step once the array has ended
# (afterany: failed replicas do not stop the table). Extra arguments go to the array's sbatch.
#
#   sh sweep/slurm/submit.sh config/sweep-paper-full.toml runs/paper-full 16 --cpus-per-task=8 --time=24:00:00
#
# The sweep is checked (graindrag sweep --dry-run) before anything is queued. Prints the two job ids.
# GRAINDRAG names the binary (default: graindrag on PATH); the jobs inherit it.
set -eu
if [ $# -lt 3 ]; then
  echo "usage: sh submit.sh SWEEP.toml DIR TASKS [sbatch options for the array...]" >&2
  exit 2
fi
here=$(cd "$(dirname "$0")" && pwd)
sweep=$1 dir=$2 tasks=$3
shift 3
"${GRAINDRAG:-graindrag}" sweep "$sweep" --dir "$dir" --dry-run >/dev/null
array=$(sbatch --parsable --array="0-$((tasks - 1))" "$@" "$here/sweep-array.sbatch" "$sweep" "$dir")
array=${array%%;*}  # "id;cluster" on multi-cluster sites
aggregate=$(sbatch --parsable --dependency="afterany:$array" "$here/aggregate.sbatch" "$dir")
echo "array $array"
echo "aggregate ${aggregate%%;*}"
