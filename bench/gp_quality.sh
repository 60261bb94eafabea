#!/usr/bin/env bash
# The quality benchmark of evolution (docs/evolution.md, "How good are evolved controllers"):
# K independent evolutions of one configuration (GP seeds 1..K), each best.xml then simulated
# on 20 seeds that no evolution used (1000..1019 unless --test-seed), and a table per GP seed:
# loads delivered per run, normalised F, the task objective, tree size, simulations used, wall
# time, and the figures that chose best.xml (its task objective and deliveries on the
# validation runs and, with final validation, on the final runs); then the mean, and the
# reference controller (and, with --seed-tree, the seed tree) on the same unseen seeds.
#
#   bench/gp_quality.sh --config examples/gp/deliver.xml --runs 10 --out runs/quality-deliver
#   bench/gp_quality.sh --config examples/gp/deliver.xml --seed-tree examples/gp/seed.xml \
#       --generations 60 --runs 5 --out runs/quality-seeded
#
# Runs already finished in OUT are kept (each evolution is started with --resume), so the
# command can be repeated after an interruption. The table goes to stdout and OUT/table.txt.
set -euo pipefail

usage() {
  echo "usage: bench/gp_quality.sh --config FILE --out DIR [--runs K] [--first-seed S] [--threads T] [--seed-tree FILE]" >&2
  echo "       [--generations G] [--test-seed S] [--reference TREE] [--swarmbt PATH]" >&2
  exit 2
}
config="" out="" runs=10 first=1 threads=0 tests=20 test_seed=1000 seed_tree="" generations=""
swarmbt="$(dirname "$0")/../build/app/swarmbt"
reference="$(dirname "$0")/../examples/controllers/transport.xml"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --config) config="${2:-}"; shift 2 ;;
    --out) out="${2:-}"; shift 2 ;;
    --runs) runs="${2:-}"; shift 2 ;;
    --first-seed) first="${2:-}"; shift 2 ;;
    --threads) threads="${2:-}"; shift 2 ;;
    --swarmbt) swarmbt="${2:-}"; shift 2 ;;
    --seed-tree) seed_tree="${2:-}"; shift 2 ;;
    --generations) generations="${2:-}"; shift 2 ;;
    --test-seed) test_seed="${2:-}"; shift 2 ;;
    --reference) reference="${2:-}"; shift 2 ;;
    *) echo "gp_quality: unknown option $1" >&2; usage ;;
  esac
done
[[ -n "$config" && -n "$out" ]] || usage
[[ "$runs" =~ ^[1-9][0-9]*$ && "$first" =~ ^[0-9]+$ && "$threads" =~ ^[0-9]+$ && "$test_seed" =~ ^[0-9]+$ ]] || usage
[[ -z "$generations" || "$generations" =~ ^[1-9][0-9]*$ ]] || usage
[[ -z "$seed_tree" || -f "$seed_tree" ]] || { echo "gp_quality: $seed_tree: no such file" >&2; exit 1; }
[[ -f "$reference" ]] || { echo "gp_quality: $reference: no such file" >&2; exit 1; }
extra=()
[[ -n "$seed_tree" ]] && extra+=(--seed-tree "$seed_tree")
[[ -n "$generations" ]] && extra+=(--generations "$generations")
[[ -f "$config" ]] || { echo "gp_quality: $config: no such file" >&2; exit 1; }
[[ -x "$swarmbt" ]] || { echo "gp_quality: $swarmbt is not an executable (build first, or give --swarmbt)" >&2; exit 1; }
mkdir -p "$out"

# A number from the "mean" object of `swarmbt simulate --json`.
mean_field() { sed -n 's/.*"mean":{\(.*\)}}/\1/p' "$1" | tr ',' '\n' | sed -n "s/^\"$2\"://p"; }
# The fitness and deliveries of best.xml's comment on the validation or final runs ("-" without).
chosen_by() {
  local f
  f=$(sed -n "s/.* $2 runs[^:]*: fitness \([0-9.-]*\) (normalised [0-9.-]*), \([0-9.]*\) loads.*/\1 \2/p" "$1" | head -1)
  echo "${f:-- -}"
}
# A column of the last row of generations.csv, by its header name.
last_column() {
  awk -F, -v name="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) c = i; next } { v = $c } END { print v }' "$1"
}

rows=()
for ((s = first; s < first + runs; s++)); do
  dir="$out/seed-$s"
  echo "gp_quality: GP seed $s: evolving into $dir" >&2
  "$swarmbt" evolve --config "$config" "${extra[@]}" --seed "$s" --out "$dir" --threads "$threads" --resume 2> "$dir.log" ||
    { echo "gp_quality: the evolution of seed $s failed; see $dir.log" >&2; exit 1; }
  # The unseen seeds must be unseen: no training or validation seed of the run among them.
  if cat "$dir"/population/gen-*.xml | grep -o 'seeds="[^"]*"' | tr -d 'a-z_="' | tr ' ' '\n' |
     awk -v lo="$test_seed" -v hi="$((test_seed + tests - 1))" '$1 >= lo && $1 <= hi { found = 1 } END { exit !found }'; then
    echo "gp_quality: the run of seed $s used one of the test seeds $test_seed..$((test_seed + tests - 1))" >&2
    exit 1
  fi
  "$swarmbt" simulate "$dir/best.xml" --scenario "$dir/scenario.xml" --seed "$test_seed" --runs "$tests" \
    --threads "$threads" --json > "$dir/unseen.json" 2> /dev/null
  size=$(sed -n 's/.*, \([0-9]*\) nodes\{0,1\} without the frame.*/\1/p' "$dir/best.xml")
  sims=$(( $(last_column "$dir/generations.csv" evaluations) + $(last_column "$dir/generations.csv" validation_evaluations) ))
  rows+=("$s $(mean_field "$dir/unseen.json" delivered) $(mean_field "$dir/unseen.json" normalised) $(mean_field "$dir/unseen.json" task) $size $sims $(last_column "$dir/generations.csv" seconds) $(chosen_by "$dir/best.xml" "[0-9][0-9]* validation") $(chosen_by "$dir/best.xml" "[0-9][0-9]* final")")
done

# The baselines on the same unseen seeds: the reference controller and the seed tree.
baseline() {
  "$swarmbt" simulate "$2" --scenario "$out/seed-$first/scenario.xml" --seed "$test_seed" --runs "$tests" \
    --threads "$threads" --json > "$out/$1.json" 2> /dev/null
  echo "$1 $(mean_field "$out/$1.json" delivered) $(mean_field "$out/$1.json" normalised) $(mean_field "$out/$1.json" task)"
}
baselines=("$(baseline reference "$reference")")
[[ -n "$seed_tree" ]] && baselines+=("$(baseline seed-tree "$seed_tree")")

{
  echo "configuration: $config${seed_tree:+, from $seed_tree}${generations:+, $generations generations}; best.xml of each GP seed simulated on seeds $test_seed..$((test_seed + tests - 1))"
  echo "(chosen on: best.xml's task objective / deliveries on the validation runs and on the final runs, as its comment says)"
  printf '%-10s %10s %11s %7s %5s %12s %9s %15s %15s\n' "GP seed" "delivered" "normalised" "task" "size" "simulations" \
    "wall (s)" "validation" "final"
  printf '%s\n' "${rows[@]}" | awk -v seed_row="${baselines[1]:-}" '
    function pair(t, d) { return t == "-" ? "-" : sprintf("%.3f/%.2f", t, d) }
    BEGIN { split(seed_row, sr, " "); seeded = seed_row != "" }
    { printf "%-10s %7.2f/3 %11.3f %7.3f %5d %12d %9.0f %15s %15s\n", $1, $2, $3, $4, $5, $6, $7, pair($8, $9), pair($10, $11)
      d += $2; n += $3; t += $4; z += $5; m += $6; w += $7; k++; if ($2 >= 2.5) good++
      if (seeded && $2 > sr[2] + 1e-9) more++; if (seeded && $2 < sr[2] - 1e-9) fewer++ }
    END { printf "%-10s %7.2f/3 %11.3f %7.3f %5.1f %12.0f %9.0f\n", "mean", d/k, n/k, t/k, z/k, m/k, w/k
          printf "GP seeds whose best.xml delivers at least 2.5 of 3 loads per run: %d of %d\n", good, k
          if (seeded) printf "GP seeds whose best.xml delivers more than the seed tree: %d of %d (fewer: %d)\n", more, k, fewer }'
  printf '%s\n' "${baselines[@]}" | awk '{ printf "%-10s %7.2f/3 %11.3f %7.3f\n", $1, $2, $3, $4 }'
} | tee "$out/table.txt"
