#!/usr/bin/env bash
# The sweep behind docs/screenshot-sweep-curves.png and the local-sweep figure of docs/benchmarks.md:
# VDPPO and IPPO x seeds 201-203 (not tuned on), lean preset, Mesa, N 5, L 3, best start, 1 M env
# steps each, two runs at a time. Usage: run.sh WORK_DIR (from the repository root, after scripts/test).
set -euo pipefail
work="$1"; mkdir -p "$work"
P=build/release/bin/patrol
$P grid --streets data/samples/mesa/streets.shp --crimes data/samples/mesa/crimes.shp \
    --zone resources/samples/mesa/zone.geojson --out "$work/mesa-cells.jsonl"
cp docs/runs/sweep-mesa-vdppo-ippo/spec.json "$work/spec.json"
$P sweep plan "$work/spec.json" -o "$work/mesa-sweep"
time OPENBLAS_NUM_THREADS=1 $P sweep run "$work/mesa-sweep" --jobs 2
$P sweep merge "$work/mesa-sweep"
