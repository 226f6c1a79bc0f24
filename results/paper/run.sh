#!/bin/sh
# A campaign of the reproduction (issue 10) in slices that a session can finish: the sweep
# config/sweep-paper-NAME.toml runs in runs/NAME for at most HOURS (then it is killed: the sweep manager resumes
# after a kill), starting from the digests committed in results/paper/NAME/digests; then every finished result
# is digested there, the snapshot runs not made yet are made (figures only: results/paper/snapshots), and the
# tables, the figures and REPRODUCTION.md rebuilt (rebuild.sh). Commit results/ after each slice; run again to
# go on. NAME: figures (the paper's figures, default) or drag-size (drag against d_I, beyond the paper).
#   sh results/paper/run.sh [HOURS] [THREADS] [NAME]   (from nothing: the same command, slice after slice)
# GRAINDRAG names the sweep's binary (default build/graindrag): a frozen copy lets the tree be rebuilt meanwhile
# (the sweep keeps the base config it started with). The snapshots and tables after it read the tree's configs,
# so they use the tree's build/graindrag.
set -eu
cd "$(dirname "$0")/../.."
hours=${1:-2}
threads=${2:-$(nproc)}
name=${3:-figures}
[ -f "config/sweep-paper-$name.toml" ] || { echo "run.sh: no campaign $name (config/sweep-paper-$name.toml)" >&2; exit 2; }
mkdir -p "results/paper/$name/digests"
timeout --signal=KILL "${hours}h" "${GRAINDRAG:-build/graindrag}" sweep "config/sweep-paper-$name.toml" --dir "runs/$name" \
  --threads "$threads" --results-from "results/paper/$name/digests" || true
[ "$name" = figures ] && GRAINDRAG=build/graindrag /usr/bin/python3 results/paper/snapshots.py
GRAINDRAG=build/graindrag /usr/bin/python3 results/paper/collect.py "$name"
