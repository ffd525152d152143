#!/usr/bin/env python3
"""The five-seed tables of docs/training.md ("Every seed"), from the JSON files next to this script.

   summary.py LABEL [INIT ...]    LABEL: a folder here (8m, the default; 12m; explore-301); INIT: best, random
"""
import json
import statistics
import sys
from pathlib import Path

here = Path(__file__).resolve().parent
psis = ["3", "5", "10", "20"]


def table(label, init):
    folder = here / label / init
    if not (folder / "greedy.json").exists():
        return
    greedy = json.loads((folder / "greedy.json").read_text())["W"]
    print(f"### {init} start\n")
    print("| seed | W3 | W5 | W10 | W20 | best training evaluation (iteration) | W3 ≥ 0.9 | beats the greedy on every ψ |")
    print("|---|---|---|---|---|---|---|---|")
    rows = []
    for seed_dir in sorted(p for p in folder.iterdir() if p.is_dir()):
        w = json.loads((seed_dir / "evaluate-best.json").read_text())["W"]
        best = None
        for line in (seed_dir / "metrics.jsonl").read_text().splitlines():
            r = json.loads(line)
            if r.get("type") == "evaluation" and (best is None or [r["w" + p] for p in psis] > [best["w" + p] for p in psis]):
                best = r
        meets = w["3"] >= 0.9
        beats = all(w[p] > greedy[p] for p in psis)
        rows.append((seed_dir.name, w, meets, beats))
        print(f"| {seed_dir.name} | " + " | ".join(f"{w[p]:.3f}" for p in psis)
              + f" | {best['w3']:.3f} ({best['iteration']}) | {'yes' if meets else 'no'} | {'yes' if beats else 'no'} |")
    print("| greedy | " + " | ".join(f"{greedy[p]:.3f}" for p in psis) + " | | | |")
    w3 = [r[1]["3"] for r in rows]
    print(f"\nW3 median {statistics.median(w3):.3f}, worst {min(w3):.3f}; "
          f"W3 ≥ 0.9 and beating the greedy on every ψ: {sum(1 for r in rows if r[2] and r[3])} of {len(rows)}\n")


label = sys.argv[1] if len(sys.argv) > 1 else "8m"
for init in (sys.argv[2:] or ["best", "random"]):
    table(label, init)
