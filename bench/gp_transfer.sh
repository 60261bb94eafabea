#!/usr/bin/env bash
# The transfer benchmark of evolution (docs/evolution.md, "Controllers that survive another
# world"): every best.xml of a quality-benchmark folder (bench/gp_quality.sh --out DIR) in the
# thesis' own simulator, beside its figures in swarmbt and the reference controller's.
#
#   bench/gp_transfer.sh --runs-dir runs/quality-deliver --eval-tree ../peers/thesis/eval_tree
#
# The thesis simulator stays outside the project: build its headless tool eval_tree from its
# repository (github.com/glegarda/collective-transport) with BehaviorTree.CPP 3.8.7, as the
# peer script shared/peers/thesis/build-thesis.sh does. Each tree is converted with
# `swarmbt groot --groot 1 --behaviours inline` (BehaviorTree.CPP 3's format, the behaviours
# written out) and run there on seeds 1..R (--thesis-runs R, default 10) of T seconds (--time,
# default 120); the thesis' loads come back when delivered, so its deliveries per run are
# counted without a bound. In swarmbt each tree runs on 20 seeds from --test-seed (default
# 1000) in the thesis scenario and in examples/scenarios/robust.xml. Columns:
#   swarmbt      deliveries per run in examples/scenarios/thesis.xml (of 3)
#   robust       deliveries per run in examples/scenarios/robust.xml (of 3)
#   thesis sim   deliveries per run in the thesis simulator, and its fitness
# The table goes to stdout and DIR/transfer.txt.
set -euo pipefail

usage() {
  echo "usage: bench/gp_transfer.sh --runs-dir DIR --eval-tree PATH [--thesis-runs R] [--time T] [--test-seed S]" >&2
  echo "       [--reference TREE] [--swarmbt PATH]" >&2
  exit 2
}
here="$(cd "$(dirname "$0")" && pwd)"
dir="" eval_tree="" thesis_runs=10 time_s=120 test_seed=1000 tests=20
swarmbt="$here/../build/app/swarmbt"
reference="$here/../examples/controllers/transport.xml"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --runs-dir) dir="${2:-}"; shift 2 ;;
    --eval-tree) eval_tree="${2:-}"; shift 2 ;;
    --thesis-runs) thesis_runs="${2:-}"; shift 2 ;;
    --time) time_s="${2:-}"; shift 2 ;;
    --test-seed) test_seed="${2:-}"; shift 2 ;;
    --reference) reference="${2:-}"; shift 2 ;;
    --swarmbt) swarmbt="${2:-}"; shift 2 ;;
    *) echo "gp_transfer: unknown option $1" >&2; usage ;;
  esac
done
[[ -n $dir && -n $eval_tree ]] || usage
[[ -d $dir ]] || { echo "gp_transfer: no folder $dir" >&2; exit 1; }
[[ -x $eval_tree ]] || { echo "gp_transfer: cannot run $eval_tree (build it with shared/peers/thesis/build-thesis.sh)" >&2; exit 1; }
[[ -x $swarmbt ]] || { echo "gp_transfer: cannot run $swarmbt (build the project first)" >&2; exit 1; }
scenarios="$here/../examples/scenarios"
work="$dir/transfer"
mkdir -p "$work"

# deliveries per run of TREE in swarmbt's SCENARIO on the unseen seeds
swarmbt_delivered() {
  "$swarmbt" simulate "$1" --scenario "$2" --seed "$test_seed" --runs "$tests" --json 2>/dev/null |
    python3 -c 'import json,sys; print("%.2f" % json.load(sys.stdin)["mean"]["delivered"])'
}
# "deliveries/run fitness" of TREE in the thesis simulator
thesis_figures() {
  local name="$1" tree="$2" converted="$work/$1.bt3.xml"
  "$swarmbt" groot "$tree" --groot 1 --behaviours inline -o "$converted"
  "$eval_tree" "$converted" --runs "$thesis_runs" --time "$time_s" > "$work/$name.thesis.txt"
  awk '/^mean/ { printf "%.2f %.3f", $5, $3 }' "$work/$name.thesis.txt"
}

{
  echo "runs: $dir; swarmbt: $tests seeds from $test_seed; thesis simulator: seeds 1..$thesis_runs of ${time_s} s"
  printf "%-10s %9s %9s %12s %13s\n" "GP seed" swarmbt robust "thesis sim" "thesis F"
} | tee "$work/../transfer.txt"
count=0 both=0
sum_s=0 sum_r=0 sum_t=0
for best in $(ls -d "$dir"/seed-*/ | sort -t- -k2 -n); do
  k=$(basename "$best"); k=${k#seed-}
  tree="$best/best.xml"
  [[ -f $tree ]] || { echo "gp_transfer: $tree missing (the evolution has not finished)" >&2; continue; }
  s=$(swarmbt_delivered "$tree" "$scenarios/thesis.xml")
  r=$(swarmbt_delivered "$tree" "$scenarios/robust.xml")
  read -r t f <<< "$(thesis_figures "seed-$k" "$tree")"
  printf "%-10s %9s %9s %12s %13s\n" "$k" "$s" "$r" "$t" "$f" | tee -a "$work/../transfer.txt"
  count=$((count + 1))
  sum_s=$(python3 -c "print($sum_s + $s)"); sum_r=$(python3 -c "print($sum_r + $r)"); sum_t=$(python3 -c "print($sum_t + $t)")
  if python3 -c "import sys; sys.exit(0 if $t >= 2.0 and $s >= 2.6 else 1)"; then both=$((both + 1)); fi
done
{
  if ((count > 0)); then
    printf "%-10s %9.2f %9.2f %12.2f\n" mean "$(python3 -c "print($sum_s / $count)")" \
      "$(python3 -c "print($sum_r / $count)")" "$(python3 -c "print($sum_t / $count)")"
  fi
  read -r t f <<< "$(thesis_figures reference "$reference")"
  printf "%-10s %9s %9s %12s %13s\n" reference "$(swarmbt_delivered "$reference" "$scenarios/thesis.xml")" \
    "$(swarmbt_delivered "$reference" "$scenarios/robust.xml")" "$t" "$f"
  echo "GP seeds whose best.xml delivers at least 2.0 per run in the thesis simulator and 2.6 in swarmbt: $both of $count"
} | tee -a "$work/../transfer.txt"
