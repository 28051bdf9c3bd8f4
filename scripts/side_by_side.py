#!/usr/bin/env python3
"""Solve time of two ompl-semantic binaries on the same actions and seeds, interleaved in one session (old, new,
old, new, ...), so that both see the same machine load. Prints one Markdown row per action: the medians of
`plan --json`'s solve phase (solve time only: model, knowledge, query and re-validation excluded), their ratio and
the new binary's first step. Usage:

    scripts/side_by_side.py OLD_BINARY NEW_BINARY SEEDS EXPERIMENT:ACTION [EXPERIMENT:ACTION ...]
"""
import json
import statistics
import subprocess
import sys
import tempfile


def solve_time(binary, experiment, action, seed):
    with tempfile.TemporaryDirectory() as out:
        r = subprocess.run([binary, "plan", experiment, "--action", str(action), "--seed", str(seed), "--time", "60",
                            "--json", "--out", out], capture_output=True, text=True)
    d = json.loads(r.stdout)
    return d["phases"]["solve"] if d.get("solved") else float("nan"), d.get("steps", [""])[0]


def main():
    old, new, seeds = sys.argv[1], sys.argv[2], int(sys.argv[3])
    print("| action | old: median solve (s) | new: median solve (s) | old / new | new's first step |")
    print("|---|---|---|---|---|")
    for item in sys.argv[4:]:
        experiment, action = item.rsplit(":", 1)
        a, b, step = [], [], ""
        for seed in range(1, seeds + 1):
            a.append(solve_time(old, experiment, action, seed)[0])
            t, step = solve_time(new, experiment, action, seed)
            b.append(t)
        ma, mb = statistics.median(a), statistics.median(b)
        print(f"| {experiment.split('/')[-1][:-5]} {action} | {ma:.4f} | {mb:.4f} | {ma / mb:.1f} | {step[:90]} |",
              flush=True)


if __name__ == "__main__":
    main()
