#!/usr/bin/env bash
# How often evolution takes the step that the first deliver benchmark's failing runs never took:
# from a tree that lifts and carries the loads but never lowers one at the nest
# (bench/data/plateau/*.xml, the best genomes of such runs), seeded runs of a configuration,
# GP seeds 1..S each, G generations; for each, the first generation whose best individual
# delivered at least 2 loads per training run (none: not within G). docs/evolution.md,
# "Evolving controllers that deliver", has the figures.
#
#   bench/gp_escape.sh --config examples/gp/deliver.xml --out runs/escape
#
# Runs already finished in OUT are kept (each is started with --resume).
set -euo pipefail

usage() {
  echo "usage: bench/gp_escape.sh --config FILE --out DIR [--generations G] [--gp-seeds S] [--threads T] [--swarmbt PATH]" >&2
  exit 2
}
config="" out="" generations=50 seeds=2 threads=0
swarmbt="$(dirname "$0")/../build/app/swarmbt"
trees="$(dirname "$0")/data/plateau"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --config) config="${2:-}"; shift 2 ;;
    --out) out="${2:-}"; shift 2 ;;
    --generations) generations="${2:-}"; shift 2 ;;
    --gp-seeds) seeds="${2:-}"; shift 2 ;;
    --threads) threads="${2:-}"; shift 2 ;;
    --swarmbt) swarmbt="${2:-}"; shift 2 ;;
    *) echo "gp_escape: unknown option $1" >&2; usage ;;
  esac
done
[[ -n "$config" && -n "$out" ]] || usage
[[ "$generations" =~ ^[1-9][0-9]*$ && "$seeds" =~ ^[1-9][0-9]*$ && "$threads" =~ ^[0-9]+$ ]] || usage
[[ -f "$config" ]] || { echo "gp_escape: $config: no such file" >&2; exit 1; }
[[ -x "$swarmbt" ]] || { echo "gp_escape: $swarmbt is not an executable (build first, or give --swarmbt)" >&2; exit 1; }
mkdir -p "$out"

{
  echo "configuration: $config; seeded from bench/data/plateau, $generations generations"
  printf '%-12s %-8s %-22s %s\n' tree "GP seed" "first gen delivering" "best fitness, delivered (last generation)"
  escaped=0 total=0
  for tree in "$trees"/*.xml; do
    name=$(basename "$tree" .xml)
    for ((s = 1; s <= seeds; s++)); do
      dir="$out/$name-gp$s"
      echo "gp_escape: $name, GP seed $s: evolving into $dir" >&2
      mkdir -p "$dir"
      "$swarmbt" evolve --config "$config" --seed-tree "$tree" --seed "$s" --out "$dir" --generations "$generations" \
        --threads "$threads" --resume 2> "$dir.log" > /dev/null ||
        { echo "gp_escape: the evolution failed; see $dir.log" >&2; exit 1; }
      first=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "best_delivered") c = i; next }
                       $c >= 2 { print $1; exit }' "$dir/generations.csv")
      last=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "best_delivered") c = i; next }
                      { v = $2 " " $c } END { print v }' "$dir/generations.csv")
      printf '%-12s %-8s %-22s %s\n' "$name" "$s" "${first:-none}" "$last"
      total=$((total + 1))
      [[ -n "$first" ]] && escaped=$((escaped + 1))
    done
  done
  echo "runs delivering within $generations generations: $escaped of $total"
} | tee "$out/table.txt"
