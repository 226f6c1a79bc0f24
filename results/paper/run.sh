#!/bin/sh
# The paper's figures (issue 10) in slices that a session can finish: the sweep config/sweep-paper-figures.toml
# runs in runs/figures for at most HOURS (then it is killed: the sweep manager resumes after a kill), starting
# from the digests committed in results/paper/digests; then every finished result is digested there, the snapshot
# runs not made yet are made (results/paper/snapshots), and the table, the figures and REPRODUCTION.md rebuilt
# (rebuild.sh). Commit results/ after each slice; run again to go on.
#   sh results/paper/run.sh [HOURS] [THREADS]        (from nothing: the same command, slice after slice)
set -eu
cd "$(dirname "$0")/../.."
hours=${1:-2}
threads=${2:-$(nproc)}
mkdir -p results/paper/digests
timeout --signal=KILL "${hours}h" build/graindrag sweep config/sweep-paper-figures.toml --dir runs/figures \
  --threads "$threads" --results-from results/paper/digests || true
/usr/bin/python3 results/paper/snapshots.py
/usr/bin/python3 results/paper/collect.py runs/figures
