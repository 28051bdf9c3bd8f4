#!/usr/bin/env python3
"""One side-by-side table per campaign from the run records of several `ompl-semantic bench` output directories.

Campaigns measured in parts (GTO at 20 x 60 s in one directory, the other planners at a shorter limit in another)
are joined by campaign name: each DIR holds one sub-directory per campaign (CAMPAIGN/runs/ACTION/PLANNER/RUN.json,
as bench writes them). When several DIRs hold runs of one planner on one action, the last DIR given wins (a
re-run at a longer limit replaces the earlier runs). Every figure is solve time only (Benchmark's "time REAL"); an unsolved run is counted at
its own time limit, so a median of a planner that solved at most half its runs is a lower bound, and so is a
speed-up over it (marked >=). The best stock planner has the lowest median; a tie goes to the one that solved
more runs, then to the lower mean time (unsolved runs at their limit); planners still tied with it are counted
beside its name. GTO's inner-planner and corridor steps are given as the median and the maximum over its runs.
Usage:

    scripts/results_table.py DIR [DIR ...] > table.md
"""
import json
import pathlib
import statistics
import sys
from collections import defaultdict


STRATEGIES = {"G", "GT", "GTS", "GO", "GTO"}  # the library's own; the others are stock OMPL planners


def is_strategy(name):
    """G, GT, ..., and their named variants (GTO_no_corridor)."""
    return name in STRATEGIES or name.split("_")[0] in STRATEGIES


def load(dirs):
    """campaign -> action -> planner -> list of (solved, time, limit, reason, (inner-planner steps, corridor steps))"""
    data = defaultdict(lambda: defaultdict(lambda: defaultdict(list)))
    oracle = {}
    gto_oracle = set()
    for d in dirs:
        seen = set()  # (campaign, action, planner) of this DIR: they replace what earlier DIRs had
        for campaign in sorted(p for p in pathlib.Path(d).iterdir() if (p / "runs").is_dir()):
            for rec_file in sorted((campaign / "runs").glob("*/*/*.json")):
                rec = json.loads(rec_file.read_text())
                props = rec["properties"]
                solved = props.get("solved BOOLEAN") == "1" and props.get("approximate solution BOOLEAN", "0") != "1"
                limit = float(rec["time_limit"])
                t = float(props["time REAL"]) if solved else limit
                if solved:
                    reason = ""
                elif float(props["time REAL"]) >= 0.99 * limit:
                    reason = "time"
                else:
                    reason = "early"
                key = (campaign.name, rec["action"], rec["planner"])
                if key not in seen:
                    seen.add(key)
                    data[campaign.name][rec["action"]][rec["planner"]] = []
                steps = (int(props.get("inner planner steps INTEGER", "0")), int(props.get("corridor steps INTEGER", "0")))
                data[campaign.name][rec["action"]][rec["planner"]].append((solved, t, limit, reason, steps))
            # The oracle measured beside GTO's runs (the first directory that has them), else the first one found.
            has_gto = (campaign / "runs").glob("*/GTO/*.json")
            for o in (campaign / "oracle").glob("*.json") if (campaign / "oracle").is_dir() else []:
                key = (campaign.name, o.stem)
                if key not in oracle or next(has_gto, None) is not None and key not in gto_oracle:
                    oracle[key] = json.loads(o.read_text()).get("seconds")
                    if (campaign / "runs" / o.stem / "GTO").is_dir():
                        gto_oracle.add(key)
    return data, oracle


def cell_time(runs):
    med = statistics.median(t for _, t, *_ in runs)
    censored = 2 * sum(1 for s, *_ in runs if not s) >= len(runs)
    return med, censored


def stock_rank(runs):
    """What orders stock planners, best first: median time, then solved runs (more first), then mean time."""
    return (cell_time(runs)[0], -sum(1 for s, *_ in runs if s), statistics.mean(t for _, t, *_ in runs))


def best_stock(planners):
    """(name, number of other stock planners ranked equal to it) of the best stock planner; (None, 0) if none."""
    ranked = sorted((stock_rank(runs), name) for name, runs in planners.items() if not is_strategy(name))
    if not ranked:
        return None, 0
    return ranked[0][1], sum(1 for rank, _ in ranked[1:] if rank == ranked[0][0])


def steps_cell(runs, pick):
    """GTO's inner-planner / corridor steps over its runs, reduced by pick (the median or the maximum)."""
    return f"{pick([r[4][0] for r in runs]):g} / {pick([r[4][1] for r in runs]):g}"


def main():
    data, oracle = load(sys.argv[1:])
    print("| campaign | action | GTO solved | GTO median (s) | x oracle | GTO median inner-planner / corridor steps "
          "| GTO max inner-planner / corridor steps | GTO without corridor: solved, median (s) | GO solved (limit) "
          "| GO median (s) | best stock planner | its solved (limit) | its median (s) | GTO speed-up over best stock "
          "| unsolved runs of the others: out of time / stopped early |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for campaign in sorted(data):
        for action in sorted(data[campaign]):
            planners = data[campaign][action]
            if "GTO" not in planners:
                continue
            gto = planners["GTO"]
            gmed, gcens = cell_time(gto)
            gsolved = sum(1 for s, *_ in gto if s)
            out_of_time = early = 0
            for name, runs in planners.items():
                if name == "GTO":
                    continue
                out_of_time += sum(1 for *_, r, _ in runs if r == "time")
                early += sum(1 for *_, r, _ in runs if r == "early")
            best, tied = best_stock(planners)
            go = planners.get("GO")
            if go:
                go_cell = f"{sum(1 for s, *_ in go if s)}/{len(go)} ({'/'.join(f'{lim:g}' for lim in sorted({r[2] for r in go}))} s)"
                go_med = f"{cell_time(go)[0]:.3f}"
            else:
                go_cell, go_med = "-", "-"
            o = oracle.get((campaign, action))
            xo = f"{gmed / o:.1f}" if o else "-"
            steps = f"{steps_cell(gto, statistics.median)} | {steps_cell(gto, max)}"
            nc = planners.get("GTO_no_corridor")
            nc_cell = f"{sum(1 for s, *_ in nc if s)}/{len(nc)}, {cell_time(nc)[0]:.3f}" if nc else "-"
            head = f"| {campaign} | {action} | {gsolved}/{len(gto)} | {gmed:.4f} | {xo} | {steps} | {nc_cell} | {go_cell} | {go_med}"
            if best is None:
                print(f"{head} | - | - | - | - | - |")
                continue
            runs = planners[best]
            bmed, bcens = cell_time(runs)
            bsolved = sum(1 for s, *_ in runs if s)
            limits = sorted({r[2] for r in runs})
            speed = ("≥" if bcens and not gcens else "") + f"{bmed / gmed:.0f}"
            name = f"{best} (tied with {tied})" if tied else best
            print(f"{head} | {name} | {bsolved}/{len(runs)} "
                  f"({'/'.join(f'{lim:g}' for lim in limits)} s) | {bmed:.3f} | {speed} | {out_of_time} / {early} |")


if __name__ == "__main__":
    main()
