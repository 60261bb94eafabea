#!/usr/bin/env bash
# The MPI farm's work per simulation in instructions (issue 13, docs/cluster.md): one short
# evolution as one process of 2 threads and as mpirun -n 2 of 1 thread each, both under
# valgrind's cachegrind, which counts every instruction executed. Unlike wall time, the counts
# do not depend on what else the machine runs. Prints both totals and the farm's overhead.
# About 1.5 minutes on 2 cores (valgrind runs ~50x slower).
#   bench/mpi_instructions.sh [BUILD_DIR] [GENERATIONS]
set -euo pipefail
build=${1:-build}
generations=${2:-4}
exe="$build/app/swarmbt"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mpirun=(mpirun --oversubscribe --bind-to none)
if [[ $(id -u) -eq 0 ]]; then mpirun+=(--allow-run-as-root); fi
grind=(valgrind --tool=cachegrind --cache-sim=no --cachegrind-out-file=/dev/null)
run=(evolve --config examples/gp/thesis.xml --generations "$generations" --population 20 --evals 4 --seed 11)

"${grind[@]}" --log-file="$work/threads.%p.log" "$exe" "${run[@]}" --threads 2 --out "$work/threads" 2> "$work/threads.err" > /dev/null &
"${mpirun[@]}" -n 2 "${grind[@]}" --log-file="$work/mpi.%p.log" "$exe" "${run[@]}" --threads 1 --out "$work/mpi" \
  2> "$work/mpi.err" > /dev/null
wait
refs() { cat "$work"/$1.*.log | grep -o 'I *refs: *[0-9,]*' | tr -d ', ' | cut -d: -f2 | awk '{s += $1} END {print s}'; }
sims=$(grep -o 'sims [0-9]*' "$work/threads.err" | tail -1 | cut -d' ' -f2)
threads=$(refs threads) mpi=$(refs mpi)
awk -v t="$threads" -v m="$mpi" -v s="$sims" 'BEGIN {
  printf "1 process, 2 threads: %.3f G instructions (%.1f M per simulation, %d simulations)\n", t / 1e9, t / s / 1e6, s
  printf "mpirun -n 2:          %.3f G instructions (%.1f M per simulation)\n", m / 1e9, m / s / 1e6
  printf "MPI overhead: %.2f %% of the instructions\n", 100 * (m - t) / t }'
