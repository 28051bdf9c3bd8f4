#!/usr/bin/env python3
"""Solve rate and median solve time of strategies x inner planners over experiment files, with `ompl-semantic plan`.

    scripts/inner_planner_sweep.py --cli build/bin/ompl-semantic --seeds 3 --time 10 config/generality/*.yaml

Each (action, strategy, inner planner, seed) is one `plan` run; time is the planner's solve time (model, knowledge
and query construction excluded), unsolved runs counted at the limit. Prints a Markdown table, and with --steps
the median number of steps that ran the inner planner."""
import argparse
import json
import statistics
import subprocess
import sys

try:
    import yaml  # python3-yaml; without it every file counts as one action
except ImportError:
    yaml = None


def actions_of(path):
    try:
        with open(path) as f:
            return len(yaml.safe_load(f)["actions"])
    except Exception:
        return 1


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", required=True)
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--time", type=float, default=10.0)
    ap.add_argument("--strategies", default="GTO,GO")
    ap.add_argument("--planners", default="RRT,RRTConnect")
    ap.add_argument("--out", default="/tmp/inner_planner_sweep")
    ap.add_argument("experiments", nargs="+")
    a = ap.parse_args()
    strategies, planners = a.strategies.split(","), a.planners.split(",")
    print("| experiment | action | " + " | ".join(f"{s}/{p}" for s in strategies for p in planners) + " |")
    print("|---|---|" + "---|" * (len(strategies) * len(planners)))
    for exp in a.experiments:
        for k in range(1, actions_of(exp) + 1):
            cells, name = [], "?"
            for s in strategies:
                for p in planners:
                    times, solved, inner = [], 0, []
                    for seed in range(1, a.seeds + 1):
                        r = subprocess.run([a.cli, "plan", exp, "--action", str(k), "--strategy", s, "--planner", p,
                                            "--seed", str(seed), "--time", str(a.time), "--json", "--out", a.out],
                                           capture_output=True, text=True)
                        if r.returncode == 2:
                            cells.append("bad input")
                            break
                        d = json.loads(r.stdout)
                        name = d["action"]
                        ok = d["solved"] and d.get("revalidated", False)
                        solved += ok
                        times.append(d["time"] if ok else a.time)
                        inner.append(int(d.get("properties", {}).get("inner planner steps INTEGER", "0")))
                    else:
                        cells.append(f"{solved}/{a.seeds}, {statistics.median(times):.3f} s, inner {statistics.median(inner):g}")
            print(f"| {exp.split('/')[-1]} | {name} | " + " | ".join(cells) + " |", flush=True)


if __name__ == "__main__":
    sys.exit(main())
