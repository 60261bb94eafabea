#!/usr/bin/env bash
# The work of one 130 s run of examples/scenarios/swarm1024.xml (1,024 robots, the reference
# controller) in instructions, with free flight (the file's <Physics free="direct"/>) and with
# every robot stepped by Box2D (the same file without that line), both under valgrind's
# cachegrind, which counts every instruction executed: unlike wall time, the counts do not
# depend on what else the machine runs (issue 14, docs/simulator.md "Free robots"). Checks
# that both runs give the same JSON. Then the instructions per robot and control step inside
# World::step of BM_SwarmSecondFree/N (the same density at every N) for N = 16, 1,024 and
# 4,096: what the step's work costs apart from the memory it waits for. A few minutes on 2
# cores (valgrind runs some 50 times slower).
#   bench/swarm_instructions.sh [BUILD_DIR]
set -euo pipefail
build=${1:-build}
exe="$build/app/swarmbt"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
grep -v '<Physics' examples/scenarios/swarm1024.xml > "$work/box2d.xml"
grind=(valgrind --tool=cachegrind --cache-sim=no --cachegrind-out-file=/dev/null)
run() {  # NAME SCENARIO
  "${grind[@]}" --log-file="$work/$1.log" "$exe" simulate examples/controllers/transport.xml --scenario "$2" \
    --threads 1 --json > "$work/$1.json" 2> /dev/null
}
run free examples/scenarios/swarm1024.xml &
run box2d "$work/box2d.xml"
wait
refs() { grep -o 'I *refs: *[0-9,]*' "$work/$1.log" | tr -d ', ' | cut -d: -f2; }
cmp -s "$work/free.json" "$work/box2d.json" && same="the same results" || same="DIFFERENT results"
awk -v f="$(refs free)" -v b="$(refs box2d)" -v same="$same" 'BEGIN {
  steps = 1024 * 1300
  printf "every robot in Box2D: %.3f G instructions (%.0f per robot and control step)\n", b / 1e9, b / steps
  printf "free flight:          %.3f G instructions (%.0f per robot and control step)\n", f / 1e9, f / steps
  printf "free flight saves %.1f %%, with %s\n", 100 * (b - f) / b, same }'

# Swarm size: instructions inside World::step only (the benchmark's set-up steps included: 130
# control steps per iteration, 256 / 4 / 2 iterations at 16 / 1,024 / 4,096 robots).
size() {  # N ITERATIONS
  valgrind --tool=callgrind --toggle-collect='swarmbt::sim::World::step*' --callgrind-out-file=/dev/null \
    "$build/bench/bench_simulation" --benchmark_filter="SwarmSecondFree/$1/" > "$work/size$1.log" 2>&1
  local refs
  refs=$(grep -o 'Collected : [0-9]*' "$work/size$1.log" | cut -d' ' -f3)
  awk -v n="$1" -v k="$2" -v r="$refs" 'BEGIN { printf "%5d robots: %.0f instructions per robot and control step in World::step\n", n, r / (n * k * 130) }'
}
size 16 256 > "$work/s16" &
size 1024 4 > "$work/s1024"
wait
cat "$work/s16" "$work/s1024"
size 4096 2
