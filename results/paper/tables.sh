#!/bin/sh
# results/paper-figures.{csv,h5} from the committed digests alone (nothing runs), in a scratch sweep directory.
set -eu
cd "$(dirname "$0")/../.."
rm -rf runs/figures-from-digests
build/graindrag sweep config/sweep-paper-figures.toml --dir runs/figures-from-digests --no-run \
  --results-from results/paper/digests
cp runs/figures-from-digests/results.csv results/paper-figures.csv.tmp && mv results/paper-figures.csv.tmp results/paper-figures.csv
cp runs/figures-from-digests/results.h5 results/paper-figures.h5.tmp && mv results/paper-figures.h5.tmp results/paper-figures.h5
