#!/usr/bin/env bash
# Runs the benchmark suites in Release and writes results/bench/<cpu-model>.json and .md: the medians of
# repeated runs, the CPU model, the commit, the machine's load, and this command.
#   bench/run.sh [repetitions]        (environment: BUILD_DIR, default build-bench; MAX_WAIT seconds for a
#                                      quiet machine, default 600; FILTER, a Google Benchmark filter)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build-bench}
reps=${1:-5}
max_wait=${MAX_WAIT:-600}
filter=${FILTER:-.}

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target bench_step bench_kernels -j2

# The 2 cores may be shared: wait (a bounded time) for the 1-minute load to fall below 0.5.
waited=0
while awk '{exit !($1 >= 0.5)}' /proc/loadavg && [ "$waited" -lt "$max_wait" ]; do sleep 10; waited=$((waited + 10)); done
load_before=$(cut -d' ' -f1-3 /proc/loadavg)

out=$(mktemp -d)
for suite in bench_kernels bench_step; do
  (cd "$build/bench" && "./$suite" --benchmark_filter="$filter" --benchmark_repetitions="$reps" \
     --benchmark_out="$out/$suite.json" --benchmark_out_format=json >/dev/null)
done
load_after=$(cut -d' ' -f1-3 /proc/loadavg)

python3 "$root/bench/summarise.py" --out "$root/results/bench" --commit "$(git -C "$root" rev-parse --short HEAD)$(git -C "$root" diff --quiet || echo -dirty)" \
  --command "bench/run.sh $reps" --load "$load_before" "$load_after" "$out/bench_kernels.json" "$out/bench_step.json"
rm -rf "$out"
