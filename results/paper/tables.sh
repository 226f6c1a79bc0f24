#!/bin/sh
# results/paper-NAME.{csv,h5} from the committed digests of campaign NAME alone (nothing runs), in a scratch
# sweep directory; every campaign that has digests when NAME is not given.
#   sh results/paper/tables.sh [NAME]
set -eu
cd "$(dirname "$0")/../.."
for name in ${1:-$(ls results/paper | while read -r d; do [ -d "results/paper/$d/digests" ] && echo "$d"; done)}; do
  scratch="runs/$name-from-digests"
  rm -rf "$scratch"
  "${GRAINDRAG:-build/graindrag}" sweep "config/sweep-paper-$name.toml" --dir "$scratch" --no-run \
    --results-from "results/paper/$name/digests"
  for ext in csv h5; do
    cp "$scratch/results.$ext" "results/paper-$name.$ext.tmp" && mv "results/paper-$name.$ext.tmp" "results/paper-$name.$ext"
  done
done
