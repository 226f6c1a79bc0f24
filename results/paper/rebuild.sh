#!/bin/sh
# Everything of the reproduction from what is committed, nothing run: the tables results/paper-NAME.{csv,h5}
# from the digests, the figures results/figures/*.png from the tables, digests and snapshots, and the
# claim-by-claim report results/REPRODUCTION.md.
#   sh results/paper/rebuild.sh
set -eu
cd "$(dirname "$0")/../.."
sh results/paper/tables.sh
/usr/bin/python3 results/paper/figures.py
/usr/bin/python3 results/paper/claims.py
