#!/usr/bin/env python3
"""A usv suite's results pooled over its charts, one row per planner and a column per knowledge
mode: success, mean path / optimum (over the episodes that reached the goal), SPL and timeouts.
What the tuning tools print (tune_policy_setting.sh, tune_unseen_land_cost.sh,
tune_unknown_cost.sh), so that their tables read alike.

    tools/pooled_table.py RESULTS_JSON [A=B ...]

Each A=B adds a row to a second table: planner A against planner B pair by pair over the same
pairs (the suite's runs/CHART_MODE_PLANNER.json files beside RESULTS_JSON, tools/seed_stats.py
as the 3-seed tables pair them): the mean SPL difference A - B with its 95 % interval, and the
pairs only A and only B reached with McNemar's p. Differences of a few thousandths decide
settings; whether the interval holds zero says if one can tell.
"""
import json
import os
import sys

import seed_stats  # beside this file: the pooling and pairing the 3-seed tables use


def pooled(rows, modes):
    print("| planner | " + " | ".join(f"{m}: success / path ÷ opt / SPL (timeouts)" for m in modes) + " |")
    print("|---|" + "---|" * len(modes))
    for planner in dict.fromkeys(r["planner"] for r in rows):
        cells = []
        for mode in modes:
            x = seed_stats.Pooled(rows, mode, planner)
            cells.append(f"{x.success_percent:.1f} % / {x.path_ratio:.3f} / {x.spl:.4f} ({x.timeouts})")
        print(f"| {planner} | " + " | ".join(cells) + " |")


def paired(rows, modes, suite_dir, pairs):
    print()
    print("| planner | against | " + " | ".join(f"{m}: SPL difference (95 % CI), pairs only it / only the other reached (McNemar p)" for m in modes) + " |")
    print("|---|---|" + "---|" * len(modes))
    names = seed_stats.charts(rows)
    for a, b in pairs:
        cells = []
        for mode in modes:
            mine = seed_stats.episodes(suite_dir, names, mode, a)
            theirs = seed_stats.episodes(suite_dir, names, mode, b)
            x = seed_stats.Paired(mine, theirs)
            mean, ci = seed_stats.mean_ci(x.spl_differences)
            cells.append(f"{mean:+.4f} ± {ci:.4f}, {x.only_mine} / {x.only_theirs} (p {seed_stats.format_p(x.p)})")
        print(f"| {a} | {b} | " + " | ".join(cells) + " |")


def main(args):
    if not args or any("=" not in p for p in args[1:]):
        sys.exit("usage: tools/pooled_table.py RESULTS_JSON [PLANNER=AGAINST ...]")
    rows = json.load(open(args[0]))
    modes = list(dict.fromkeys(r["knowledge"] for r in rows))
    pairs = [tuple(p.split("=", 1)) for p in args[1:]]
    planners = {r["planner"] for r in rows}
    for name in (n for pair in pairs for n in pair):
        if name not in planners:
            sys.exit(f"pooled_table: {name} is not a planner of {args[0]} (it has {', '.join(sorted(planners))})")
    pooled(rows, modes)
    if pairs:
        paired(rows, modes, os.path.dirname(os.path.abspath(args[0])), pairs)


if __name__ == "__main__":
    main(sys.argv[1:])
