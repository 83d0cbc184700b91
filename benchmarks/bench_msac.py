"""MSAC speed and quality: the three tabu versions, beside the thesis' table 6.1.

Run: ``python benchmarks/bench_msac.py [--searches 100] [--markdown]``.
Our open scene (re-creation of scene 1), MAX = 3, m = 4, Smax = 1250, the
same seeds for every version. Times are medians over the searches, in one
run, so the ratios between versions are what to read; the thesis' seconds
are MATLAB on an Intel Core i3 330M (another machine and language).
"""
from __future__ import annotations

import argparse
import statistics
import time

from antpath_lite.planners import plan_msac
from antpath_lite.scenes import load_scene

THESIS_SECONDS = {"v1": 0.586, "v2": 0.130, "v3": 0.104}
ZHU_CLAIM_S = 0.01


def time_versions(searches: int = 100, scene: str = "open50") -> dict[str, float]:
    s = load_scene(scene)
    plan_msac(s.grid, s.start, s.goal)  # build the neighbour table outside the timing
    medians = {}
    for version in ("v1", "v2", "v3"):
        times = []
        for seed in range(searches):
            t0 = time.perf_counter()
            plan_msac(s.grid, s.start, s.goal, m=4, max_iterations=3, max_steps=1250, tabu=version, seed=seed)
            times.append(time.perf_counter() - t0)
        medians[version] = statistics.median(times)
    return medians


def quality(searches: int = 20) -> dict[str, float]:
    out = {}
    for name in ("free50", "open50", "closed50"):
        s = load_scene(name)
        ratios = [plan_msac(s.grid, s.start, s.goal, seed=k).length / s.optimal["8"] for k in range(searches)]
        out[name] = statistics.median(ratios)
    return out


def table(searches: int = 100) -> str:
    med = time_versions(searches)
    lines = ["| tabu version | our median ms/search | ratio to v3 | thesis s/search (MATLAB) | thesis ratio to v3 | thesis / ours |",
             "|---|---|---|---|---|---|"]
    for v, t in med.items():
        lines.append(f"| {v} | {t * 1000:.2f} | {t / med['v3']:.2f} | {THESIS_SECONDS[v]:.3f} | "
                     f"{THESIS_SECONDS[v] / THESIS_SECONDS['v3']:.2f} | {THESIS_SECONDS[v] / t:.0f}x |")
    lines.append(f"\nZhu et al. (2011) claim under {ZHU_CLAIM_S * 1000:.0f} ms for grids under 50 x 50; "
                 f"our v3 median is {med['v3'] * 1000:.2f} ms ({'under' if med['v3'] < ZHU_CLAIM_S else 'over'} it).")
    q = quality()
    lines.append("\n| scene | median length / optimum (MAX=3, m=4, 20 seeds) |\n|---|---|")
    lines += [f"| {k} | {v:.4f} |" for k, v in q.items()]
    return "\n".join(lines)


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--searches", type=int, default=100)
    args = ap.parse_args()
    print(table(args.searches))
