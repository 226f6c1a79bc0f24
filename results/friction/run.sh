#!/usr/bin/env bash
# The friction-regularisation measurements behind docs/model.md ("Choice of eta", "Consequence for the
# bed?"): columns settled from the same random bed (seed 1) under each model and eta. Writes one trace per
# run (a line every 0.175 s of simulated time) and summary.md with the last line of each.
#   results/friction/run.sh [BUILD_DIR]      (default build; needs the study_settle_rest target)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../build}
cmake --build "$build" --target study_settle_rest -j2 >/dev/null
study=$build/studies/study_settle_rest

runs=()
for eta in 0.1 0.2 0.25 0.3 0.4 0.5 1.0; do runs+=("300 0.06 slip-cap $eta 3.5"); done
for eta in 0.1 0.2 0.3; do runs+=("3000 0.1 slip-cap $eta 7"); done
runs+=("3000 0.1 sign 0 7")

tmp=$(mktemp -d)
{
  echo "# Settling columns under each friction regularisation"
  echo
  echo "Command: \`results/friction/run.sh\` (commit $(git -C "$here" rev-parse --short HEAD), $(date -u +%F))."
  echo "Each row is the last line of the trace named in its first column: the state at the end of the run;"
  echo "\"at rest from\" is the first time after which every line meets the replica's settle criterion"
  echo "(KE per grain < 1e-10 J, median speed < 1e-4 m/s, max speed < 1e-2 m/s; docs/model.md), \"never\" if the last fails."
  echo
  echo "| trace | grains | width (m) | model | eta | t (s) | KE/grain (J) | median speed (m/s) | max speed (m/s) | spinning | phi | at rest from (s) |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
} > "$tmp/summary.md"
for r in "${runs[@]}"; do
  set -- $r
  name="$3-$1-eta$4.txt"
  "$study" "$@" > "$tmp/$name"
  # columns: t ke/grain median max moved floor/W spinning phi
  awk -v n="$name" -v g="$1" -v w="$2" -v m="$3" -v e="$4" '
    /^#/ { next }
    { rest = $2 < 1e-10 && $3 < 1e-4 && $4 < 1e-2; if (!rest) since = ""; else if (since == "") since = $1; last = $0 }
    END { split(last, f, " ");
          printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n",
                 n, g, w, m, e, f[1], f[2], f[3], f[4], f[7], f[8], since == "" ? "never" : since }' \
    "$tmp/$name" >> "$tmp/summary.md"
done
for f in "$tmp"/*; do mv "$f" "$here/$(basename "$f").tmp" && mv "$here/$(basename "$f").tmp" "$here/$(basename "$f")"; done
rmdir "$tmp"
