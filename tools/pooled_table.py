#!/usr/bin/env python3
"""A usv suite's results pooled over its charts, one row per planner and a column per knowledge
mode: success, mean path / optimum (over the episodes that reached the goal), SPL and timeouts.
What the tuning tools print (tune_policy_setting.sh, tune_unseen_land_cost.sh,
tune_unknown_cost.sh), so that their tables read alike.

    tools/pooled_table.py RESULTS_JSON
"""
import json
import sys


def main(path):
    rows = json.load(open(path))
    modes = list(dict.fromkeys(r["knowledge"] for r in rows))
    print("| planner | " + " | ".join(f"{m}: success / path ÷ opt / SPL (timeouts)" for m in modes) + " |")
    print("|---|" + "---|" * len(modes))
    for planner in dict.fromkeys(r["planner"] for r in rows):
        cells = []
        for mode in modes:
            sel = [r for r in rows if r["planner"] == planner and r["knowledge"] == mode]
            n = sum(r["episodes"] for r in sel)
            ok = sum(r["success_rate"] * r["episodes"] for r in sel)
            path = sum(r["mean_path_length_ratio"] * r["success_rate"] * r["episodes"] for r in sel) / ok if ok else float("nan")
            spl = sum(r["spl"] * r["episodes"] for r in sel) / n
            cells.append(f"{100 * ok / n:.1f} % / {path:.3f} / {spl:.4f} ({sum(r['timeouts'] for r in sel)})")
        print(f"| {planner} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: tools/pooled_table.py RESULTS_JSON")
    main(sys.argv[1])
