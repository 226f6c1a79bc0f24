#!/bin/sh
# Submits a sweep to Slurm: a job array of TASKS shards, then the aggregate step once the array has ended
# (afterany: failed replicas do not stop the table). The sbatch options after TASKS go to both jobs, so that
# a site's --account, --partition, --qos or --time reach the aggregate step as well.
#
#   sh sweep/slurm/submit.sh config/sweep-paper-full.toml runs/paper-full 16 --cpus-per-task=8 --time=24:00:00
#
# The sweep is checked (graindrag sweep --dry-run) before anything is queued. Prints the two job ids. The jobs
# write their output to DIR/logs/. Submitting the same command again resumes the sweep: a shard killed by its
# time limit or a preemption continues from its checkpoints, a finished one ends at once.
# Environment (the jobs inherit it): GRAINDRAG names the binary (default: graindrag on PATH); GRAINDRAG_SETUP
# is a shell line run before graindrag here and in every job, e.g. a site's "module load hdf5 onetbb".
set -eu
usage="usage: sh submit.sh SWEEP.toml DIR TASKS [sbatch options for both jobs...]"
if [ $# -lt 3 ]; then
  echo "$usage" >&2
  exit 2
fi
here=$(cd "$(dirname "$0")" && pwd)
sweep=$1 dir=$2 tasks=$3
shift 3
case $tasks in
  '' | *[!0-9]* | 0*) echo "submit.sh: TASKS = '$tasks': must be a whole number from 1 ($usage)" >&2; exit 2 ;;
esac
for option in "$@"; do
  case $option in
    --array* | -a*) echo "submit.sh: $option: the array is TASKS ($usage)" >&2; exit 2 ;;
  esac
done
# Absolute paths: the jobs may start in another directory (--chdir), and the logs' paths are made from DIR.
absolute() { case $1 in /*) printf '%s\n' "$1" ;; *) printf '%s\n' "$PWD/$1" ;; esac; }
sweep=$(absolute "$sweep") dir=$(absolute "$dir")
(
  set +u  # module systems' scripts read unset variables
  eval "${GRAINDRAG_SETUP:-}"
  "${GRAINDRAG:-graindrag}" sweep "$sweep" --dir "$dir" --dry-run >/dev/null
)
# Slurm opens the output files before a job starts: the directory must exist (a sweep directory may hold
# logs/). A % in DIR is doubled: sbatch reads --output as a pattern (%j, %A, ...).
mkdir -p "$dir/logs"
logs=$(printf '%s\n' "$dir/logs" | sed 's/%/%%/g')
array=$(sbatch --parsable --output="$logs/graindrag-sweep-%A_%a.out" "$@" --array="0-$((tasks - 1))" \
  "$here/sweep-array.sbatch" "$sweep" "$dir")
array=${array%%;*}  # "id;cluster" on multi-cluster sites
# The dependency after the user's options: one of theirs would otherwise replace it (the array has it too).
aggregate=$(sbatch --parsable --output="$logs/graindrag-aggregate-%j.out" "$@" --dependency="afterany:$array" \
  "$here/aggregate.sbatch" "$dir")
echo "array $array"
echo "aggregate ${aggregate%%;*}"
