#!/bin/sh
# The last step of a sweep on Slurm: the results table from every shard's results, then where the sweep
# stands (failures with their messages). Submitted by submit.sh to run after the whole array:
#
#   sbatch --dependency=afterany:ARRAY_JOB_ID sweep/slurm/aggregate.sbatch DIR
#
# GRAINDRAG names the binary (default: graindrag on PATH); GRAINDRAG_SETUP is a shell line run first.
#SBATCH --job-name=graindrag-aggregate
#SBATCH --output=graindrag-aggregate-%j.out
set -eu
if [ $# -ne 1 ]; then
  echo "usage: sbatch aggregate.sbatch DIR" >&2
  exit 2
fi
set +u  # module systems' scripts read unset variables
eval "${GRAINDRAG_SETUP:-}"
set -u
"${GRAINDRAG:-graindrag}" aggregate "$1"
"${GRAINDRAG:-graindrag}" status "$1"
