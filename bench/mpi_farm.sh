#!/usr/bin/env bash
# The MPI evaluation farm's cost (issue 13, docs/cluster.md): one evolution run as a single
# process with 1 and 2 threads and under mpirun with 1, 2 and 4 ranks of one thread each. For
# each: simulations per second (wall clock) and CPU seconds per simulation (user + system of
# every process, so a loaded machine changes it little), and the message volume per
# generation. The farm's overhead is the CPU per simulation under mpirun against one process.
#   bench/mpi_farm.sh [BUILD_DIR] [GENERATIONS]
set -euo pipefail
build=${1:-build}
generations=${2:-4}
exe="$build/app/swarmbt"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# --bind-to none: Open MPI binds each rank to one core by default, which keeps rank 0's
# simulation thread and its message loop on one core (110 instead of 129 simulations/s here).
mpirun=(mpirun --oversubscribe --bind-to none)
if [[ $(id -u) -eq 0 ]]; then mpirun+=(--allow-run-as-root); fi

# measure LABEL THREADS [LAUNCHER...]
measure() {
  local label=$1 threads=$2
  shift 2
  local out="$work/run$RANDOM" times sims kib
  TIMEFORMAT='%R %U %S'
  times=$( { time "$@" "$exe" evolve --config examples/gp/thesis.xml --generations "$generations" --population 20 \
    --evals 4 --seed 11 --threads "$threads" --out "$out" 2> "$out.err" > /dev/null; } 2>&1 )
  sims=$(grep -o 'sims [0-9]*' "$out.err" | tail -1 | cut -d' ' -f2)
  kib=$( (grep -o '[0-9.]* KiB of messages' "$out.err" || true) | awk '{s += $1; n++} END {if (n) printf "%.1f", s / n; else print "-"}')
  # Steady rate: simulations after generation 0 over the wall time after it (generations.csv's
  # cumulative evaluations and seconds), so the ranks' start-up does not count.
  steady=$(awk -F, 'NR == 2 {e0 = $9; s0 = $10} NR > 2 {e = $9; s = $10} END {if (s > s0) printf "%.1f", (e - e0) / (s - s0); else print "-"}' "$out/generations.csv")
  echo "$times" | awk -v l="$label" -v s="$sims" -v k="$kib" -v r="$steady" \
    '{printf "%-28s %5d simulations %7.2f s %7.1f simulations/s (after generation 0: %s) %8.2f ms CPU/simulation  %s KiB/generation\n", l, s, $1, s / $1, r, 1000 * ($2 + $3) / s, k}'
}

measure "1 process, 1 thread" 1
measure "1 process, 2 threads" 2
measure "mpirun -n 1" 1 "${mpirun[@]}" -n 1
measure "mpirun -n 2, 1 thread each" 1 "${mpirun[@]}" -n 2
measure "mpirun -n 4, 1 thread each" 1 "${mpirun[@]}" -n 4
