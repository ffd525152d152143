#!/usr/bin/env bash
# Five seeds chosen before any tuning (101-105), the README's lean VDPPO command on the Mesa
# sample (N = 5, L = 3), from the best start and from random starts (docs/training.md, "Every
# seed"). Run from the repository root after a build:
#   docs/runs/seeds/run.sh WORK_DIR [best|random ...]
# ENV_STEPS sets the budget (default 8000000, the lean preset's); SEEDS the seeds (default
# "101 102 103 104 105"); the files go to docs/runs/seeds/LABEL/INIT/, LABEL by default the budget
# in M ("8m", "12m" for ENV_STEPS=12000000).
# Each training runs with --threads 1, two at a time: the same seed gives the same metrics file
# with --threads 1 and --threads 2 (the actor-critic split changes the wall time only), so the
# result is the README's 10-minute command's as long as that one finishes its budget inside
# the 10 minutes, which timing.jsonl of the --threads 2 check run shows. Each run's config.json,
# metrics.jsonl and timing.jsonl, and every evaluation's JSON, are copied next to this script.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
patrol="${PATROL:-$root/build/release/bin/patrol}"
work="${1:?usage: run.sh WORK_DIR [best|random ...]}"
shift
inits=("$@")
[ "${#inits[@]}" -gt 0 ] || inits=(best random)
read -r -a seeds <<< "${SEEDS:-101 102 103 104 105}"
steps="${ENV_STEPS:-8000000}"
label="${LABEL:-$((steps / 1000000))m}"
export OPENBLAS_NUM_THREADS=1
mkdir -p "$work"
cells="$work/mesa-cells.jsonl"
[ -f "$cells" ] || "$patrol" grid --streets "$root/data/samples/mesa/streets.shp" --crimes "$root/data/samples/mesa/crimes.shp" \
  --zone "$root/resources/samples/mesa/zone.geojson" --out "$cells"

train() { # init seed
  local run="$work/$1-$2"
  [ -f "$run/DONE" ] && return 0
  "$patrol" train --cells "$cells" --preset lean --agents 5 --los 3 --init "$1" --threads 1 --eval-every 10 \
    --env-steps "$steps" --seed "$2" --out "$run" $( [ -f "$run/checkpoint.pt" ] && echo --resume ) > "$run.log" 2>&1
  touch "$run/DONE"
}

# All the trainings first, two at a time (a pool over every init and seed), then the evaluations.
for init in "${inits[@]}"; do
  for seed in "${seeds[@]}"; do
    while [ "$(jobs -rp | wc -l)" -ge 2 ]; do wait -n; done
    train "$init" "$seed" &
  done
done
wait
for init in "${inits[@]}"; do
  out="$here/$label/$init"
  mkdir -p "$out"
  # Fresh episodes: evaluate's own seed (1), not the training evaluations' (derived from the run's seed).
  "$patrol" evaluate --cells "$cells" --policy greedy --agents 5 --los 3 --init "$init" --episodes 100 --json "$out/greedy.json" > /dev/null
  for seed in "${seeds[@]}"; do
    run="$work/$init-$seed"
    mkdir -p "$out/$seed"
    cp "$run/config.json" "$run/metrics.jsonl" "$run/timing.jsonl" "$out/$seed/"
    "$patrol" evaluate --cells "$cells" --policy "$run" --best --agents 5 --los 3 --init "$init" --episodes 100 \
      --json "$out/$seed/evaluate-best.json" > /dev/null
  done
done
