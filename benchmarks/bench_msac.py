"""MSAC: the three tabu versions beside thesis table 6.1, and length / optimum on three scenes.

Run: ``python benchmarks/bench_msac.py [--searches 100]``.
"""
from __future__ import annotations

import argparse
import statistics

from antpath_lite.benchmark import msac_table
from antpath_lite.planners import plan_msac
from antpath_lite.scenes import load_scene


def quality(searches: int = 20) -> str:
    lines = ["| scene | median length / optimum (MAX = 3, m = 4, 20 seeds) |", "|---|---|"]
    for name in ("free50", "open50", "closed50"):
        s = load_scene(name)
        ratios = [plan_msac(s.grid, s.start, s.goal, seed=k).length / s.optimal["8"] for k in range(searches)]
        lines.append(f"| {name} | {statistics.median(ratios):.4f} |")
    return "\n".join(lines)


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--searches", type=int, default=100)
    args = ap.parse_args()
    print(msac_table(args.searches))
    print()
    print(quality())
