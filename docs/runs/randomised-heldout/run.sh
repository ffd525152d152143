#!/usr/bin/env bash
# The randomised planner against a trained VDPPO policy on zones the policy was not trained on
# (docs/randomised-planner.md, "Held-out zones"). Run from the repository root after a build:
#   docs/runs/randomised-heldout/run.sh WORK_DIR
# WORK_DIR gets the cells, the training run and every runs file; the small JSON outputs behind the
# table are copied next to this script.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
patrol="${PATROL:-$root/build/release/bin/patrol}"
work="${1:?usage: run.sh WORK_DIR}"
mkdir -p "$work"
streets="$root/data/samples/mesa/streets.shp" crimes="$root/data/samples/mesa/crimes.shp"
seed=1001 # the evaluation episodes: fresh, not the training's

# The training zone: the Mesa sample's own zone. Lean VDPPO, N = 5, L = 3, best start, seed 1.
mkdir -p "$here/mesa"
"$patrol" grid --streets "$streets" --crimes "$crimes" --zone "$root/resources/samples/mesa/zone.geojson" --out "$work/mesa-cells.jsonl" \
  --stats "$here/mesa/grid-stats.json"
if [ ! -f "$work/run-mesa/best.pt" ]; then
  "$patrol" train --cells "$work/mesa-cells.jsonl" --preset lean --agents 5 --los 3 --init best --env-steps 2000000 \
    --threads 1 --seed 1 --eval-every 10 --out "$work/run-mesa"
fi
mkdir -p "$here/run-mesa"
cp "$work/run-mesa/config.json" "$work/run-mesa/metrics.jsonl" "$work/run-mesa/timing.jsonl" "$here/run-mesa/"

for zone in mesa north south west east; do
  if [ "$zone" = mesa ]; then cells="$work/mesa-cells.jsonl"; force=(); else
    cells="$work/$zone-cells.jsonl"; force=(--force)
    mkdir -p "$here/$zone"
    "$patrol" grid --streets "$streets" --crimes "$crimes" --zone "$here/zones/$zone.geojson" --out "$cells" --stats "$here/$zone/grid-stats.json"
  fi
  out="$here/$zone"
  "$patrol" evaluate --cells "$cells" --policy "$work/run-mesa" --best "${force[@]}" --agents 5 --los 3 --init best \
    --episodes 100 --seed "$seed" --json "$out/trained.json" --runs "$work/$zone-trained-runs.json"
  "$patrol" evaluate --cells "$cells" --policy greedy --agents 5 --init best --json "$out/greedy.json" --runs "$work/$zone-greedy-runs.json"
  "$patrol" plan --randomised --cells "$cells" --agents 5 --init best --episodes 100 --seed "$seed" --target 0.95 \
    --runs "$work/$zone-randomised-runs.json" --json "$out/randomised.json"
  "$patrol" audit --cells "$cells" --runs "$work/$zone-greedy-runs.json" --runs "$work/$zone-trained-runs.json" \
    --runs "$work/$zone-randomised-runs.json" --json "$out/audit.json"
done
