#!/bin/sh
# Everything graindrag needs on a fresh Debian 12, as root: Debian packages, configure, build (Release).
# Idempotent: a second run only rebuilds what changed. Usage: sh scripts/setup.sh
set -eu
cd "$(dirname "$0")/.."
packages="build-essential cmake git pkg-config ca-certificates
  libeigen3-dev libtbb-dev libhdf5-dev libbenchmark-dev libgtest-dev
  libtomlplusplus-dev libcli11-dev libhwy-dev libfmt-dev
  python3 python3-numpy python3-h5py python3-matplotlib python3-meshio
  slurmctld slurmd slurm-client munge"
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  echo "setup: installing$missing"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  # shellcheck disable=SC2086
  apt-get install -y -qq --no-install-recommends $missing >/dev/null
fi
# `import graindrag` (python/graindrag) for Debian's python3.
site=$(/usr/bin/python3 -c 'import sysconfig; print(sysconfig.get_path("purelib", "posix_local"))' 2>/dev/null ||
       echo /usr/local/lib/python3/dist-packages)
mkdir -p "$site" && echo "$(pwd)/python" > "$site/graindrag.pth"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
