#!/usr/bin/env python3
"""tools/seed_stats.py and tools/targets_table.py on suite folders written here, in the layout
`usv suite --out` writes, with episodes chosen so that every figure can be worked out by hand."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

TOOLS = sys.argv.pop(1) if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "../../tools")
sys.path.insert(0, TOOLS)
import seed_stats  # noqa: E402

MODES = ("known", "partial", "unknown")


def episode(reached, optimal=1000.0, ratio=1.0):
    return {"outcome": "goal" if reached else "timeout", "optimal_length_m": optimal,
            "path_length_m": optimal * ratio}


def write_json(path, value):
    with open(path, "w") as f:
        json.dump(value, f)


def write_suite(folder, planners):
    """planners: {(chart, mode, planner): [episode, ...]}; results.json rows are made from them."""
    os.makedirs(f"{folder}/runs", exist_ok=True)
    rows = []
    for (chart, mode, planner), eps in planners.items():
        write_json(f"{folder}/runs/{chart}_{mode}_{planner}.json", {"episodes": eps})
        goals = [e for e in eps if e["outcome"] == "goal"]
        rows.append({
            "chart": chart, "knowledge": mode, "planner": planner, "episodes": len(eps),
            "success_rate": len(goals) / len(eps),
            "mean_path_length_ratio": (sum(e["path_length_m"] / e["optimal_length_m"] for e in goals) / len(goals)
                                       if goals else 0.0),
            "spl": sum(e["optimal_length_m"] / max(e["path_length_m"], e["optimal_length_m"]) for e in goals) / len(eps),
            "collisions": 0, "timeouts": len(eps) - len(goals)})
    write_json(f"{folder}/results.json", rows)


class SeedStats(unittest.TestCase):
    def test_mcnemar_is_the_exact_two_sided_binomial(self):
        self.assertEqual(seed_stats.mcnemar(0, 0), 1.0)
        self.assertAlmostEqual(seed_stats.mcnemar(0, 6), 2 / 64)
        self.assertAlmostEqual(seed_stats.mcnemar(3, 7), 2 * (1 + 10 + 45 + 120) / 1024)
        self.assertEqual(seed_stats.mcnemar(5, 5), 1.0)  # capped, not 2 * 0.62

    def test_small_p_values_keep_a_significant_digit(self):
        self.assertEqual(seed_stats.format_p(seed_stats.mcnemar(0, 9)), "0.004")
        self.assertEqual(seed_stats.format_p(0.0004), "< 0.001")
        self.assertEqual(seed_stats.format_p(0.34), "0.34")

    def test_pooled_path_ratio_weights_each_chart_by_its_goals(self):
        with tempfile.TemporaryDirectory() as d:
            # chart a: 1 of 2 reached at 1.2; chart b: 2 of 2 at 1.0 -> (1.2 + 2 * 1.0) / 3
            write_suite(d, {("a", "unknown", "p"): [episode(True, ratio=1.2), episode(False)],
                            ("b", "unknown", "p"): [episode(True), episode(True)]})
            x = seed_stats.Pooled(seed_stats.load_results(d), "unknown", "p")
            self.assertAlmostEqual(x.success_percent, 75.0)
            self.assertAlmostEqual(x.path_ratio, 3.2 / 3)
            self.assertAlmostEqual(x.spl, (1 / 1.2 + 2) / 4)
            self.assertEqual(x.timeouts, 1)

    def test_paired_counts_the_pairs_only_one_reached(self):
        mine = [(True, 1.1, 0.9), (False, 0.0, 0.0), (True, 1.0, 1.0)]
        theirs = [(False, 0.0, 0.0), (True, 1.0, 1.0), (True, 1.2, 0.8)]
        p = seed_stats.Paired(mine, theirs)
        self.assertEqual((p.only_mine, p.only_theirs), (1, 1))
        self.assertEqual(p.path_differences, [1.0 - 1.2])
        self.assertEqual(p.spl_differences, [0.9, -1.0, 1.0 - 0.8])

    def test_episodes_follow_the_chart_order_given(self):
        with tempfile.TemporaryDirectory() as d:
            write_suite(d, {("b", "known", "p"): [episode(False)], ("a", "known", "p"): [episode(True, ratio=2.0)]})
            names = seed_stats.charts(seed_stats.load_results(d))
            self.assertEqual(names, ["a", "b"])
            self.assertEqual(seed_stats.episodes(d, names, "known", "p"), [(True, 2.0, 0.5), (False, 0.0, 0.0)])


class TargetsTable(unittest.TestCase):
    """Two charts of 10 pairs. D* Lite misses pair 9 of chart a in every mode; the learner of seed s
    misses pair s - 1 of chart a in unknown mode (seed 1 also pair 9) and sails 1.1 x the optimum,
    2 x on pair a/9 in unknown mode."""

    def test_the_targets_of_three_made_up_seeds(self):
        sets = ("", "_seed2", "_utm", "_fresh", "_outside", "_fresh2")
        with tempfile.TemporaryDirectory() as out:
            for kind, tag in (("guided", "_route_defer_repricing"), ("pure", "")):
                for seed in (1, 2, 3):
                    for suffix in sets:
                        planners = {}
                        for chart in ("a", "b"):
                            for mode in MODES:
                                planners[(chart, mode, "dstar_lite")] = [
                                    episode(not (chart == "a" and i == 9)) for i in range(10)]
                                planners[(chart, mode, "greedy")] = [episode(i < 8, ratio=1.5) for i in range(10)]
                                missed = {seed - 1, 9} if seed == 1 else {seed - 1}
                                # Pair a/9 in unknown mode, which D* Lite misses, the learner sails at 2 x the optimum.
                                planners[(chart, mode, "learned")] = [
                                    episode(not (chart == "a" and mode == "unknown" and i in missed),
                                            ratio=2.0 if (chart, mode, i) == ("a", "unknown", 9) else 1.1)
                                    for i in range(10)]
                        write_suite(f"{out}/{kind}/seed{seed}/suite{tag}{suffix}", planners)
            table = subprocess.run([sys.executable, f"{TOOLS}/targets_table.py", out], check=True,
                                   capture_output=True, text=True).stdout.splitlines()
        rows = {line.split(" | ")[0].lstrip("| "): line.split(" | ")[1] for line in table[2:]}
        self.assertEqual(len(table), 2 + 11)
        self.assertEqual(rows["guided, known: success ≥ 99.5 %"], "100.0 ± 0.0 %")
        self.assertEqual(rows["guided, known: path ≤ 1.05 × optimum"], "1.100 ± 0.000")
        # Pure, unknown: seeds reach 18, 19, 19 of 20 (90, 95, 95 %); D* Lite 19 of 20 (95 %).
        # Pooled over the seeds: only the learner reached pair a/9 for seeds 2 and 3 (2), only D* Lite
        # pairs a/0, a/1, a/2 (3): McNemar p = 2 * (1 + 5 + 10) / 32 = 1.
        self.assertEqual(rows["pure, unknown: success above greedy's"], "93.3 against 80.0 %")
        self.assertEqual(rows["pure, unknown: success ≥ D* Lite's (pairs only it / only D* Lite reached, McNemar p)"],
                         "93.3 against 95.0 % (2 / 3, p 1.00)")
        # Each over its own successes: seed 1 18 pairs at 1.1; seeds 2 and 3 also a/9 at 2.0, (18 * 1.1 + 2) / 19.
        self.assertEqual(rows["pure, unknown: path ≤ 1.15 × optimum (D* Lite's beside it)"], "1.132 against 1.000")
        # On the pairs both reached, a/9 left out: the learner 1.1 on each, D* Lite 1.0.
        self.assertEqual(rows["pure, unknown: path ÷ optimum on the pairs both it and D* Lite reached"],
                         "1.1000 against 1.0000")


class PooledTable(unittest.TestCase):
    """tools/pooled_table.py, what the tuning tools print: two charts of 4 pairs, unknown mode."""

    def suite(self, d):
        write_suite(d, {("a", "unknown", "x"): [episode(True, ratio=1.25), episode(True), episode(False), episode(True)],
                        ("a", "unknown", "y"): [episode(True), episode(True), episode(True), episode(True)],
                        ("b", "unknown", "x"): [episode(True)] * 4,
                        ("b", "unknown", "y"): [episode(True, ratio=2.0)] + [episode(True)] * 3})

    def run_tool(self, *args):
        return subprocess.run([sys.executable, f"{TOOLS}/pooled_table.py", *args], capture_output=True, text=True)

    def test_pairs_each_planner_with_another_pair_by_pair(self):
        with tempfile.TemporaryDirectory() as d:
            self.suite(d)
            out = self.run_tool(f"{d}/results.json", "x=y")
        self.assertEqual(out.returncode, 0, out.stderr)
        lines = out.stdout.splitlines()
        # Pooled: x reaches 7 of 8, path (1.25 + 6) / 7, SPL (0.8 + 6) / 8; y 8 of 8, (2 + 7) / 8, (0.5 + 7) / 8.
        self.assertIn("| x | 87.5 % / 1.036 / 0.8500 (1) |", lines)
        self.assertIn("| y | 100.0 % / 1.125 / 0.9375 (0) |", lines)
        # Paired SPL differences: -0.2, 0, -1, 0 on a and +0.5, 0, 0, 0 on b: mean -0.0875, and x
        # reached no pair that y missed, y one (a/2): McNemar p 1.
        row = next(line for line in lines if line.startswith("| x | y |"))
        self.assertTrue(row.startswith("| x | y | -0.0875 ± "), row)
        self.assertTrue(row.endswith(", 0 / 1 (p 1.00) |"), row)

    def test_refuses_a_planner_the_suite_does_not_have_or_a_pair_without_an_equals_sign(self):
        with tempfile.TemporaryDirectory() as d:
            self.suite(d)
            unknown = self.run_tool(f"{d}/results.json", "x=z")
            malformed = self.run_tool(f"{d}/results.json", "x")
        self.assertNotEqual(unknown.returncode, 0)
        self.assertIn("z is not a planner of", unknown.stderr)
        self.assertIn("(it has x, y)", unknown.stderr)
        self.assertEqual(unknown.stdout, "")  # no half table
        self.assertNotEqual(malformed.returncode, 0)
        self.assertIn("usage: tools/pooled_table.py RESULTS_JSON [PLANNER=AGAINST ...]", malformed.stderr)


if __name__ == "__main__":
    unittest.main()
