#!/usr/bin/env python3
"""The table of docs/randomised-planner.md "Held-out zones", from the JSON files beside this script."""
import json
import os

here = os.path.dirname(os.path.abspath(__file__))
print("| zone | |C| | policy | W3 | W5 | W10 | W20 | positional predictability | route overlap | entropy (§6.3) |")
print("|---|---:|---|---:|---:|---:|---:|---:|---:|---:|")
for zone in ["mesa", "north", "south", "west", "east"]:
    d = os.path.join(here, zone)
    audit = json.load(open(os.path.join(d, "audit.json")))["policies"]
    greedy = json.load(open(os.path.join(d, "greedy.json")))
    trained = json.load(open(os.path.join(d, "trained.json")))
    mixed = json.load(open(os.path.join(d, "randomised.json")))
    zone_nodes = json.load(open(os.path.join(d, "grid-stats.json")))["zone_nodes"]
    rows = [("greedy", greedy["W_raw"], greedy["entropy"], audit[0]),
            ("trained VDPPO (best.pt)", trained["W_raw"], trained["entropy"], audit[1]),
            ("randomised planner, target 0.95", mixed["coverage"]["W_raw"], mixed["coverage"]["entropy"], audit[2])]
    for name, w, entropy, a in rows:
        overlap = a["route_overlap"]
        print("| %s | %s | %s | %s | %.3f | %s | %.2f |" % (
            zone, zone_nodes, name, " | ".join("%.3f" % w[k] if w.get(k) is not None else "n/a" for k in ["3", "5", "10", "20"]),
            a["positional_predictability"], "%.3f" % overlap if overlap is not None else "n/a", entropy))
