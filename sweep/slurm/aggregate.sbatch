#!/bin/sh
# The last step of a sweep on Slurm: the results table from every shard's results, then where the sweep
# stands (failures with their messages). Submitted by submit.sh to run after the whole array:
#
#   sbatch --dependency=afterany:ARRAY_JOB_ID sweep/slurm/aggregate.sbatch DIR
#SBATCH --job-name=graindrag-aggregate
#SBATCH --output=graindrag-aggregate-%j.out
set -eu
if [ $# -ne 1 ]; then
  echo "usage: sbatch aggregate.sbatch DIR" >&2
  exit 2
fi
"${GRAINDRAG:-graindrag}" aggregate "$1"
"${GRAINDRAG:-graindrag}" status "$1"
