#!/usr/bin/env python3
"""The README's "Where it stands" table: issue 9's targets over 3 training seeds and the five
held-out pair sets, from the suites tools/generalist_seeds.sh leaves in OUT_DIR:

    tools/targets_table.py OUT_DIR > OUT_DIR/targets.md

The guided rows are the shipped guided config's (its route repriced after the move), the pure rows
the pure model's. D* Lite and greedy ran on the same pairs (the same for every seed); the pair counts
and SPL differences pool the three seeds' episodes, each paired with D* Lite's on its pair."""
import json, math, statistics, sys
if len(sys.argv) != 2:
    sys.exit("usage: tools/targets_table.py OUT_DIR (the folder tools/generalist_seeds.sh wrote)")
out = sys.argv[1]
sets = [("seed-1 pairs", ""), ("new pairs", "_seed2"), ("UTM grids", "_utm"), ("fresh coasts", "_fresh"),
        ("outside check", "_outside")]
def load(kind, tag, suffix, seed):
    return json.load(open(f"{out}/{kind}/seed{seed}/suite{tag}{suffix}/results.json"))
def pooled(rows, mode, planner):
    sel = [r for r in rows if r["knowledge"] == mode and r["planner"] == planner]
    n = sum(r["episodes"] for r in sel)
    goals = sum(round(r["success_rate"] * r["episodes"]) for r in sel)
    ratio = sum(r["mean_path_length_ratio"] * round(r["success_rate"] * r["episodes"]) for r in sel)
    return 100.0 * goals / n, ratio / goals, sum(r["spl"] * r["episodes"] for r in sel) / n
def episodes(kind, tag, suffix, seed, mode, planner, charts):
    eps = []
    for chart in charts:
        run = json.load(open(f"{out}/{kind}/seed{seed}/suite{tag}{suffix}/runs/{chart}_{mode}_{planner}.json"))
        for e in run["episodes"]:
            ok = e["outcome"] == "goal"
            eps.append((ok, e["optimal_length_m"] / max(e["path_length_m"], e["optimal_length_m"]) if ok else 0.0))
    return eps
def mcnemar(b, c):
    n, k = b + c, min(b, c)
    return 1.0 if n == 0 else min(1.0, 2 * sum(math.comb(n, i) for i in range(k + 1)) / 2 ** n)
def cell(kind, tag, suffix, mode, what):
    runs = [load(kind, tag, suffix, s) for s in (1, 2, 3)]
    stats = [pooled(r, mode, "learned") for r in runs]
    succ = [x[0] for x in stats]; path = [x[1] for x in stats]
    d_s, d_p, _ = pooled(runs[0], mode, "dstar_lite")
    g_s, _, _ = pooled(runs[0], mode, "greedy")
    charts = sorted({r["chart"] for r in runs[0]})
    theirs = episodes(kind, tag, suffix, 1, mode, "dstar_lite", charts)
    mine = sum((episodes(kind, tag, suffix, s, mode, "learned", charts) for s in (1, 2, 3)), [])
    theirs3 = theirs * 3
    only_m = sum(a and not b for (a, _), (b, _) in zip(mine, theirs3))
    only_t = sum(b and not a for (a, _), (b, _) in zip(mine, theirs3))
    d = [x - y for (_, x), (_, y) in zip(mine, theirs3)]
    spl_ci = 1.96 * statistics.stdev(d) / math.sqrt(len(d))
    m = statistics.mean
    if what == "success":
        return f"{m(succ):.1f} ± {statistics.stdev(succ):.1f} %"
    if what == "path":
        return f"{m(path):.3f} ± {statistics.stdev(path):.3f}"
    if what == "vs_dstar":
        p = mcnemar(only_m, only_t)
        return f"{m(succ):.1f} against {d_s:.1f} % ({only_m} / {only_t}, p {'< 0.001' if p < 0.001 else f'{p:.2f}'})"
    if what == "vs_greedy":
        return f"{m(succ):.1f} against {g_s:.1f} %"
    if what == "spl":
        return f"{m(d):+.3f} ± {spl_ci:.3f}"
    if what == "dstar_path":
        return f"{m(path):.3f} against {d_p:.3f}"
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
    ("pure, unknown: SPL minus D* Lite's (95 % CI)", "pure", "", "unknown", "spl"),
]
print("| target (3 seeds, mean ± std) | " + " | ".join(s for s, _ in sets) + " |")
print("|---|" + "---|" * len(sets))
for label, kind, tag, mode, what in rows:
    print(f"| {label} | " + " | ".join(cell(kind, tag, suf, mode, what) for _, suf in sets) + " |")
