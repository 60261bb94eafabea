#!/usr/bin/env bash
# What a control step waits for memory at 16, 1,024 and 4,096 robots (issue 14): data-cache
# misses per robot and control step inside World::step of BM_SwarmSecondFree/N, counted by
# valgrind's cache simulator with this machine's L1d (48 KiB, 12-way) and L3 (32 MiB, 16-way)
# as its two levels. Unlike wall time, the counts do not drift with the machine's other load;
# an L3 miss costs a trip to memory (~100 ns), an L1 miss served by L2 or L3 ~5-50 cycles.
# About four minutes on 2 cores.
#   bench/swarm_cache_misses.sh [BUILD_DIR]
set -euo pipefail
build=${1:-build}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
count() {  # N ITERATIONS
  valgrind --tool=callgrind --cache-sim=yes --D1=49152,12,64 --LL=33554432,16,64 \
    --toggle-collect='swarmbt::sim::World::step*' --callgrind-out-file=/dev/null \
    "$build/bench/bench_simulation" --benchmark_filter="SwarmSecondFree/$1/" > "$work/$1.log" 2>&1
  # Events: Ir Dr Dw I1mr D1mr D1mw ILmr DLmr DLmw (130 control steps per iteration)
  grep -o 'Collected : [0-9 ]*' "$work/$1.log" | awk -v n="$1" -v k="$2" '{
    steps = n * k * 130
    printf "%5d robots: %6.0f instructions, %5.1f L1d misses, %5.3f L3 misses per robot and control step\n",
           n, $3 / steps, ($7 + $8) / steps, ($10 + $11) / steps }'
}
count 16 256 > "$work/s16" &
count 1024 4 > "$work/s1024"
wait
cat "$work/s16" "$work/s1024"
count 4096 2
