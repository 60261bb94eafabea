#!/usr/bin/env bash
# Which of the thesis simulator's model differences break a controller (docs/evolution.md,
# "Controllers that survive another world"): each TREE on 20 seeds from 1000 in the thesis
# scenario with one `<Model>` setting at the thesis simulator's value at a time, then with the
# thesis simulator's layout (loads turned to point at the nest, no exploration phase, robots
# from x = 0.125), then with the first four settings together, the platform wait with the loads
# turned, every setting at the thesis simulator's value, and that with its layout too.
# Deliveries per run, one row per world, one column per tree.
#
#   bench/model_settings.sh examples/controllers/transport.xml runs/quality-deliver/seed-*/best.xml
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
swarmbt="${SWARMBT:-$here/../build/app/swarmbt}"
(($# > 0)) || { echo "usage: bench/model_settings.sh TREE..." >&2; exit 2; }
[[ -x $swarmbt ]] || { echo "model_settings: cannot run $swarmbt (build the project first)" >&2; exit 1; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
base="$here/../examples/scenarios/thesis.xml"

with_model() {  # NAME ATTRIBUTES: the thesis scenario with <Model ATTRIBUTES/>
  sed "s|  <Times|  <Model $2/>\n  <Times|" "$base" > "$work/$1.xml"
}
cp "$base" "$work/spec.xml"
with_model platform_wait 'platform_wait="1"'
with_model group 'group="exact"'
with_model home_offset 'home_offset="0.95"'
with_model lift_radius 'lift_radius="0.05"'
with_model camera 'camera_length="0.14" camera_width="0.2425"'
with_model heading 'heading="command"'
sed -e 's/angle="0"/angle="1.5707963267948966"/g' -e 's/explore="10"/explore="0"/' -e 's/xmin="0.5"/xmin="0.125"/' \
  "$base" > "$work/layout.xml"
with_model all_four 'platform_wait="1" group="exact" home_offset="0.95" lift_radius="0.05"'
with_model wait_turn 'platform_wait="1" load_turn="1.5707963267948966"'
with_model all 'platform_wait="1" group="exact" home_offset="0.95" lift_radius="0.05" camera_length="0.14" camera_width="0.2425" load_turn="1.5707963267948966" heading="command"'
sed -e 's/explore="10"/explore="0"/' -e 's/xmin="0.5"/xmin="0.125"/' "$work/all.xml" > "$work/all_layout.xml"

printf "%-14s" world
for t in "$@"; do printf " %8s" "$(basename "$(dirname "$t")")"; done
echo
for world in spec platform_wait group home_offset lift_radius camera heading layout all_four wait_turn all all_layout; do
  printf "%-14s" "$world"
  for t in "$@"; do
    d=$("$swarmbt" simulate "$t" --scenario "$work/$world.xml" --seed 1000 --runs 20 --json 2>/dev/null |
      python3 -c 'import json,sys; print("%.2f" % json.load(sys.stdin)["mean"]["delivered"])')
    printf " %8s" "$d"
  done
  echo
done
