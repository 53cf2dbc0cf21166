#!/usr/bin/env python3
"""The README's "Where it stands" table: issue 9's targets over 3 training seeds and the six
held-out pair sets, from the suites tools/generalist_seeds.sh leaves in OUT_DIR:

    tools/targets_table.py OUT_DIR > OUT_DIR/targets.md

The guided rows are the shipped guided config's (its route repriced after the move), the pure rows
the pure model's. D* Lite and greedy ran on the same pairs (the same for every seed); the pair counts
and SPL differences pool the three seeds' episodes, each paired with D* Lite's on its pair."""
import os, statistics, sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from seed_stats import Paired, Pooled, charts, episodes, format_p, load_results, mean_ci
if len(sys.argv) != 2:
    sys.exit("usage: tools/targets_table.py OUT_DIR (the folder tools/generalist_seeds.sh wrote)")
out = sys.argv[1]
sets = [("seed-1 pairs", ""), ("new pairs", "_seed2"), ("UTM grids", "_utm"), ("fresh coasts", "_fresh"),
        ("outside check", "_outside"), ("fresh coasts II", "_fresh2")]
SEEDS = (1, 2, 3)
def cell(kind, tag, suffix, mode, what, yardstick="dstar_lite"):
    suite = lambda seed: f"{out}/{kind}/seed{seed}/suite{tag}{suffix}"
    runs = [load_results(suite(s)) for s in SEEDS]
    learned = [Pooled(r, mode, "learned") for r in runs]
    succ = [x.success_percent for x in learned]; path = [x.path_ratio for x in learned]
    dstar, greedy = Pooled(runs[0], mode, yardstick), Pooled(runs[0], mode, "greedy")
    names = charts(runs[0])
    # D* Lite is deterministic: its seed-1 episodes stand beside every seed's.
    theirs = episodes(suite(1), names, mode, yardstick)
    mine = sum((episodes(suite(s), names, mode, "learned") for s in SEEDS), [])
    pair = Paired(mine, theirs * len(SEEDS))
    m = statistics.mean
    if what == "success":
        return f"{m(succ):.1f} ± {statistics.stdev(succ):.1f} %"
    if what == "path":
        return f"{m(path):.3f} ± {statistics.stdev(path):.3f}"
    if what == "vs_dstar":
        return (f"{m(succ):.1f} against {dstar.success_percent:.1f} % "
                f"({pair.only_mine} / {pair.only_theirs}, p {format_p(pair.p)})")
    if what == "vs_greedy":
        return f"{m(succ):.1f} against {greedy.success_percent:.1f} %"
    if what == "spl":
        return "{:+.3f} ± {:.3f}".format(*mean_ci(pair.spl_differences))
    if what == "dstar_path":
        return f"{m(path):.3f} against {dstar.path_ratio:.3f}"
    if what == "both_path":
        # Each mean is over its own planner's successes above; here over the same pairs.
        both = [(x, y) for (a, x, _), (b, y, _) in zip(mine, theirs * len(SEEDS)) if a and b]
        return f"{m(x for x, _ in both):.4f} against {m(y for _, y in both):.4f}"
rows = [
    ("guided, known: success ≥ 99.5 %", "guided", "_route_defer_repricing", "known", "success"),
    ("guided, known: path ≤ 1.05 × optimum", "guided", "_route_defer_repricing", "known", "path"),
    ("guided, partial: success ≥ 99 %", "guided", "_route_defer_repricing", "partial", "success"),
    ("guided, partial: path ≤ 1.10 × optimum", "guided", "_route_defer_repricing", "partial", "path"),
    ("guided, partial: success ≥ D* Lite's (pairs only it / only D* Lite reached, McNemar p)", "guided", "_route_defer_repricing", "partial", "vs_dstar"),
    ("guided, partial: SPL minus D* Lite's (95 % CI)", "guided", "_route_defer_repricing", "partial", "spl"),
    ("pure, unknown: success above greedy's", "pure", "", "unknown", "vs_greedy"),
    ("pure, unknown: success ≥ D* Lite's (pairs only it / only D* Lite reached, McNemar p)", "pure", "", "unknown", "vs_dstar"),
    ("pure, unknown: path ≤ 1.15 × optimum (D* Lite's beside it)", "pure", "", "unknown", "dstar_path"),
    ("pure, unknown: path ÷ optimum on the pairs both it and D* Lite reached", "pure", "", "unknown", "both_path"),
    ("pure, unknown: SPL minus D* Lite's (95 % CI)", "pure", "", "unknown", "spl"),
]
# Beside the targets, the stronger classical yardstick when the suites ran it (generalist_seeds.sh's
# EXTRA_PLANNERS): D* Lite choosing among equally short moves the one headed nearest the goal.
bearing = "dstar_lite_bearing"
if any(r["planner"] == bearing for r in load_results(f"{out}/pure/seed1/suite")):
    rows += [
        ("guided, partial: success against D* Lite (goal bearing)'s (pairs only it / only D* Lite reached, McNemar p)", "guided", "_route_defer_repricing", "partial", "vs_dstar", bearing),
        ("guided, partial: SPL minus D* Lite (goal bearing)'s (95 % CI)", "guided", "_route_defer_repricing", "partial", "spl", bearing),
        ("pure, unknown: success against D* Lite (goal bearing)'s (pairs only it / only D* Lite reached, McNemar p)", "pure", "", "unknown", "vs_dstar", bearing),
        ("pure, unknown: path ÷ optimum against D* Lite (goal bearing)'s", "pure", "", "unknown", "dstar_path", bearing),
        ("pure, unknown: SPL minus D* Lite (goal bearing)'s (95 % CI)", "pure", "", "unknown", "spl", bearing),
    ]
print("| target (3 seeds, mean ± std) | " + " | ".join(s for s, _ in sets) + " |")
print("|---|" + "---|" * len(sets))
for label, kind, tag, mode, what, *yardstick in rows:
    print(f"| {label} | " + " | ".join(cell(kind, tag, suf, mode, what, *yardstick) for _, suf in sets) + " |")
