#!/usr/bin/env bash
# Evolving with and without noise (issue 11, docs/evolution.md "Evolving under noise"): GP seeds
# 1..K of examples/gp/deliver.xml (no noise) and of examples/gp/deliver_noisy.xml (every
# simulation on examples/scenarios/noisy.xml), each with --resume, so an interrupted benchmark
# continues and finished runs are reused. Each best.xml is then simulated on 40 seeds that no
# evolution used (1001..1040, checked against every run's training and validation seeds), in
# four worlds: no noise, noisy.xml, noisy.xml with 50 % message loss, and 2 failing robots.
# Prints a table per run and the means per group, and writes OUT/robustness-loss.svg, the
# robustness plot of every best.xml against message loss.
#   bench/gp_noise.sh --out DIR [--runs K] [--threads T] [--swarmbt PATH]
set -euo pipefail
out="" runs=4 threads=1 swarmbt=build/app/swarmbt
while [[ $# -gt 0 ]]; do
  case $1 in
    --out) out="${2:-}"; shift 2 ;;
    --runs) runs="${2:-}"; shift 2 ;;
    --threads) threads="${2:-}"; shift 2 ;;
    --swarmbt) swarmbt="${2:-}"; shift 2 ;;
    *) echo "gp_noise: unknown argument $1" >&2; echo "usage: bench/gp_noise.sh --out DIR [--runs K] [--threads T] [--swarmbt PATH]" >&2; exit 1 ;;
  esac
done
[[ -n $out ]] || { echo "usage: bench/gp_noise.sh --out DIR [--runs K] [--threads T] [--swarmbt PATH]" >&2; exit 1; }
test_seed=1001 tests=40
mkdir -p "$out"
hard="$out/noisy-loss-0.5.xml"
sed 's|loss="0.1"|loss="0.5"|' examples/scenarios/noisy.xml > "$hard"

delivered() {  # TREE SCENARIO: mean loads delivered on the unseen seeds
  "$swarmbt" simulate "$1" --scenario "$2" --seed "$test_seed" --runs "$tests" --threads "$threads" 2> /dev/null |
    tail -1 | grep -o 'delivered [0-9.]*' | cut -d' ' -f2
}

trees=()
table="$out/table.txt"
printf '%-6s %-8s %9s %9s %11s %9s\n' group "GP seed" "no noise" noisy "loss 0.5" failures > "$table"
for group in clean noisy; do
  config=examples/gp/deliver.xml
  [[ $group == noisy ]] && config=examples/gp/deliver_noisy.xml
  for ((s = 1; s <= runs; ++s)); do
    dir="$out/deliver-$group/seed-$s"
    mkdir -p "$out/deliver-$group"
    echo "gp_noise: $group GP seed $s: evolving into $dir" >&2
    "$swarmbt" evolve --config "$config" --seed "$s" --out "$dir" --threads "$threads" --resume 2> "$dir.log" ||
      { echo "gp_noise: the evolution failed; see $dir.log" >&2; exit 1; }
    if cat "$dir"/population/gen-*.xml | grep -o 'seeds="[^"]*"' | tr -d 'a-z_="' | tr ' ' '\n' |
       awk -v lo="$test_seed" -v hi="$((test_seed + tests - 1))" '$1 >= lo && $1 <= hi { found = 1 } END { exit !found }'; then
      echo "gp_noise: the run in $dir used one of the test seeds" >&2
      exit 1
    fi
    trees+=("$dir/best.xml")
    printf '%-6s %-8s %9s %9s %11s %9s\n' "$group" "$s" \
      "$(delivered "$dir/best.xml" examples/scenarios/thesis.xml)" "$(delivered "$dir/best.xml" examples/scenarios/noisy.xml)" \
      "$(delivered "$dir/best.xml" "$hard")" "$(delivered "$dir/best.xml" examples/scenarios/failures.xml)" >> "$table"
  done
done
awk 'NR > 1 { for (c = 3; c <= 6; ++c) sum[$1, c] += $c; n[$1]++ }
     END { for (g in n) printf "%-6s %-8s %9.2f %9.2f %11.2f %9.2f\n", g, "mean", sum[g, 3] / n[g], sum[g, 4] / n[g], sum[g, 5] / n[g], sum[g, 6] / n[g] }' \
  "$table" | sort >> "$table"
echo "loads delivered per run (of 3), seeds $test_seed..$((test_seed + tests - 1)):"
cat "$table"
"$swarmbt" robustness "${trees[@]}" --axis loss --values 0,0.1,0.2,0.3,0.4,0.5,0.6 --scenario examples/scenarios/noisy.xml \
  --runs "$tests" --seed "$test_seed" --threads "$threads" --svg "$out/robustness-loss.svg" > "$out/robustness-loss.txt"
echo "robustness to loss: $out/robustness-loss.txt and $out/robustness-loss.svg"
