"""SACO / SACOdm speed beside the thesis' tables 6.8 and 6.10, and the walker design measured.

Run: ``python benchmarks/bench_saco.py [--runs 10]``.
Median seconds per run over seeded runs, beside the thesis' MATLAB seconds
(Intel Core i3 330M: another machine and language) and the ratio. Then the
two ways to walk ants that we considered, on the same transition table:
table look-up + bisection per ant in Python (what ``plan_sacodm`` does), and
all ants in numpy lockstep.
"""
from __future__ import annotations

import argparse
import statistics
import time
from bisect import bisect_right

import numpy as np

from antpath_lite.benchmark import quality_table, saco_table
from antpath_lite.pheromone import cumulative_weights, goal_bias
from antpath_lite.scenes import load_scene

def _walk_python(cum, idx, s, g, rng, n_ants, cap):
    steps = 0
    for _ in range(n_ants):
        cur = s
        buf = rng.random(cap).tolist()
        for u in buf:
            if cur == g:
                break
            row = cum[cur]
            cur = idx[cur][bisect_right(row, u * row[-1])]
            steps += 1
    return steps


def _walk_lockstep(cum, idx, s, g, rng, n_ants, cap):
    cur = np.full(n_ants, s)
    active = np.ones(n_ants, bool)
    steps = 0
    for _ in range(cap):
        if not active.any():
            break
        rows = cum[cur]
        u = rng.random(n_ants) * rows[:, -1]
        k = (rows <= u[:, None]).sum(axis=1)
        nxt = idx[cur, np.minimum(k, idx.shape[1] - 1)]
        cur = np.where(active, nxt, cur)
        steps += int(active.sum())
        active &= cur != g
    return steps


def walker_comparison(n_ants: int = 3, repeats: int = 3) -> str:
    s = load_scene("free50")
    table = s.grid.neighbour_table("8")
    tau = np.full(s.grid.n_cells, 0.5)
    eta = goal_bias(s.grid.shape, s.goal, 0.0)
    cum_np = cumulative_weights(tau, eta, table.index, 2.0)
    idx_np = np.asarray(table.index)
    start, goal = s.grid.index(s.start), s.grid.index(s.goal)
    out = {}
    for name, fn, cum, idx in (("python table + bisect", _walk_python, cum_np.tolist(), table.index.tolist()),
                               ("numpy lockstep", _walk_lockstep, cum_np, idx_np)):
        rates = []
        for r in range(repeats):
            t0 = time.perf_counter()
            steps = fn(cum, idx, start, goal, np.random.default_rng(r), n_ants, 200_000)
            rates.append(steps / (time.perf_counter() - t0))
        out[name] = statistics.median(rates)
    base = out["numpy lockstep"]
    lines = [f"| walker ({n_ants} ants, SACO random walk on free50) | ant steps per second | vs lockstep |",
             "|---|---|---|"]
    lines += [f"| {k} | {v:,.0f} | {v / base:.1f}x |" for k, v in out.items()]
    return "\n".join(lines)


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=10)
    args = ap.parse_args()
    print(saco_table(args.runs))
    print()
    print(quality_table("sacodm", args.runs))
    print()
    print(walker_comparison())
