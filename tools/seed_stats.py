"""Statistics over the suites of several training seeds, shared by the 3-seed tables
(tools/zero_shot_seeds.sh) and the issue's targets (tools/targets_table.py), so that both
pool, pair and test in one way.

A suite folder is what `usv suite --out DIR` writes: DIR/results.json (a row per chart,
knowledge mode and planner) and DIR/runs/{chart}_{mode}_{planner}.json (every episode).
The seeds' suites run the same pairs, so episode i of a chart in one is episode i in another."""
import json
import math
import statistics


def read_json(path):
    with open(path) as f:
        return json.load(f)


def load_results(suite_dir):
    return read_json(f"{suite_dir}/results.json")


def charts(rows):
    """The suite's charts in the one order every pairing below uses."""
    return sorted({r["chart"] for r in rows})


class Pooled:
    """A planner's figures in one knowledge mode, pooled over a suite's charts."""

    def __init__(self, rows, mode, planner):
        sel = [r for r in rows if r["knowledge"] == mode and r["planner"] == planner]
        n = sum(r["episodes"] for r in sel)
        goals = sum(round(r["success_rate"] * r["episodes"]) for r in sel)
        # The mean path / optimum is over the episodes that reached the goal, so weight by those.
        ratio = sum(r["mean_path_length_ratio"] * round(r["success_rate"] * r["episodes"]) for r in sel)
        self.success_percent = 100.0 * goals / n
        self.path_ratio = ratio / goals if goals else float("nan")
        self.collisions = sum(r["collisions"] for r in sel)
        self.timeouts = sum(r["timeouts"] for r in sel)
        self.spl = sum(r["spl"] * r["episodes"] for r in sel) / n


def episodes(suite_dir, chart_names, mode, planner):
    """(reached, path / optimum, SPL term) per episode, the charts in the order given."""
    out = []
    for chart in chart_names:
        run = read_json(f"{suite_dir}/runs/{chart}_{mode}_{planner}.json")
        for e in run["episodes"]:
            reached = e["outcome"] == "goal" and e["optimal_length_m"] > 0
            out.append((reached, e["path_length_m"] / e["optimal_length_m"] if reached else 0.0,
                        e["optimal_length_m"] / max(e["path_length_m"], e["optimal_length_m"]) if reached else 0.0))
    return out


def mcnemar(b, c):
    """McNemar's exact two-sided p for b pairs only one planner reached and c only the other."""
    n, k = b + c, min(b, c)
    return 1.0 if n == 0 else min(1.0, 2 * sum(math.comb(n, i) for i in range(k + 1)) / 2 ** n)


def format_p(p):
    """Two decimals, three below 0.01 (0 / 9 pairs is p = 0.0039: "0.00" would read as none)."""
    if p < 0.001:
        return "< 0.001"
    return f"{p:.3f}" if p < 0.01 else f"{p:.2f}"


def mean_ci(d):
    """Mean and 95 % half-width (normal approximation) of paired differences."""
    ci = 1.96 * statistics.stdev(d) / math.sqrt(len(d)) if len(d) > 1 else 0.0
    return statistics.mean(d), ci


class Paired:
    """Two planners' episodes on the same pairs: who reached what, and the differences."""

    def __init__(self, mine, theirs):
        self.only_mine = sum(a and not b for (a, _, _), (b, _, _) in zip(mine, theirs))
        self.only_theirs = sum(b and not a for (a, _, _), (b, _, _) in zip(mine, theirs))
        self.p = mcnemar(self.only_mine, self.only_theirs)
        self.path_differences = [x - y for (a, x, _), (b, y, _) in zip(mine, theirs) if a and b]
        self.spl_differences = [x - y for (_, _, x), (_, _, y) in zip(mine, theirs)]
