#!/usr/bin/env bash
# The MPI evaluation farm's cost (issue 13, docs/cluster.md): simulations per second of one
# evolution run as a single process with 1 and 2 threads and under mpirun with 1, 2 and 4
# ranks of one thread each, and the message volume per generation. On a 2-core machine the
# figure to read is "mpirun -n 2, 1 thread each" against "1 process, 2 threads".
#   bench/mpi_farm.sh [BUILD_DIR] [GENERATIONS]
set -euo pipefail
build=${1:-build}
generations=${2:-4}
exe="$build/app/swarmbt"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mpirun=(mpirun --oversubscribe)
if [[ $(id -u) -eq 0 ]]; then mpirun+=(--allow-run-as-root); fi

# measure LABEL THREADS [LAUNCHER...]
measure() {
  local label=$1 threads=$2
  shift 2
  local out="$work/run$RANDOM" start end sims kib
  start=$(date +%s.%N)
  "$@" "$exe" evolve --config examples/gp/thesis.xml --generations "$generations" --population 20 --evals 4 \
    --seed 11 --threads "$threads" --out "$out" 2> "$out.err" > /dev/null
  end=$(date +%s.%N)
  sims=$(grep -o 'sims [0-9]*' "$out.err" | tail -1 | cut -d' ' -f2)
  kib=$( (grep -o '[0-9.]* KiB of messages' "$out.err" || true) | awk '{s += $1; n++} END {if (n) printf "%.1f", s / n; else print "-"}')
  awk -v l="$label" -v s="$sims" -v a="$start" -v b="$end" -v k="$kib" \
    'BEGIN {printf "%-30s %5d simulations %7.2f s %7.1f simulations/s  %s KiB/generation\n", l, s, b - a, s / (b - a), k}'
}

measure "1 process, 1 thread" 1
measure "1 process, 2 threads" 2
measure "mpirun -n 1" 1 "${mpirun[@]}" -n 1
measure "mpirun -n 2, 1 thread each" 1 "${mpirun[@]}" -n 2
measure "mpirun -n 4, 1 thread each" 1 "${mpirun[@]}" -n 4
