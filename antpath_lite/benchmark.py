"""Speed measurements, in one run and as ratios (never asserted in tests).

``python -m antpath_lite bench`` prints every table as Markdown:

* our exact planners against the ``pathfinding`` package's A* (what a Python
  user would pick instead; its ``only_when_no_obstacle`` diagonal rule is our
  ``8-no-cut``), on our scenes and on a map in the Moving AI format, checking
  that the lengths are identical;
* MSAC's three tabu versions and SACO / SACOdm against the thesis' published
  times (MATLAB on an Intel Core i3 330M: another machine and language);
* the notebooks' slider latency: from a control's new value to the redrawn
  figure rendered as PNG, at the defaults, for every explorer.
"""
from __future__ import annotations

import io
import math
import statistics
import time
from pathlib import Path
from typing import Callable

from .grid import Moves
from .paths import path_length
from .planners import plan_astar, plan_msac, plan_sacodm, plan_wavefront
from .scenes import load_scene, read_movingai_map, read_movingai_scen

BENCH_DATA = Path(__file__).resolve().parent.parent / "benchmarks" / "data"
THESIS_MSAC_S = {"v1": 0.586, "v2": 0.130, "v3": 0.104}
SACO_SETTINGS = [
    ("6.8", "free50", "SACO, beta = 0", dict(n_ants=3, n_iterations=10, rho=0.2, alpha=2, beta=0, gamma=0), 109.97),
    ("6.8", "free50", "SACOdm, beta = 1", dict(n_ants=3, n_iterations=10, rho=0.2, alpha=2, beta=1, gamma=0), 15.79),
    ("6.10", "open50", "SACOdm, gamma = 1 first", dict(n_ants=3, n_iterations=5, rho=0.2, alpha=2, beta=1, gamma=1,
                                                       gamma_type="first"), 10.89),
    ("6.10", "open50", "SACOdm, gamma = 1 rolling", dict(n_ants=3, n_iterations=5, rho=0.2, alpha=2, beta=1, gamma=1,
                                                         gamma_type="rolling"), 9.26),
]


def _median_time(fn: Callable[[], object], repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def _pathfinding_astar(grid, start, goal):
    """The pathfinding package's A*; returns (length, seconds) or None if it is not installed."""
    try:
        from pathfinding.core.diagonal_movement import DiagonalMovement
        from pathfinding.core.grid import Grid as PFGrid
        from pathfinding.finder.a_star import AStarFinder
    except ImportError:
        return None
    matrix = (~grid.occupancy).astype(int).tolist()      # pathfinding: 1 walkable, 0 blocked; x = column
    t0 = time.perf_counter()
    pf = PFGrid(matrix=matrix)
    finder = AStarFinder(diagonal_movement=DiagonalMovement.only_when_no_obstacle)
    nodes, _ = finder.find_path(pf.node(start[1], start[0]), pf.node(goal[1], goal[0]), pf)
    seconds = time.perf_counter() - t0
    path = [(n.y, n.x) for n in nodes]
    return (path_length(path) if path else math.inf), seconds


def exact_cases(max_scenarios: int = 5):
    """(label, grid, start, goal) for our scenes and the Moving AI format map."""
    cases = []
    for name in ("free50", "open50", "closed50", "maze51", "rooms41"):
        s = load_scene(name)
        cases.append((name, s.grid, s.start, s.goal))
    scen = BENCH_DATA / "random256.map.scen"
    if scen.exists():
        grid = read_movingai_map(BENCH_DATA / "random256.map")
        for k, sc in enumerate(read_movingai_scen(scen)[:max_scenarios]):
            cases.append((f"random256.map #{k}", grid, sc.start, sc.goal))
    return cases


def exact_table(repeats: int = 3, max_scenarios: int = 5) -> str:
    """Our wavefront and A* against pathfinding's A*, same scenes, no corner cutting."""
    lines = ["| scene | our A* ms | our wavefront ms | pathfinding A* ms | pathfinding / our A* | lengths identical |",
             "|---|---|---|---|---|---|"]
    ratios = []
    for label, grid, start, goal in exact_cases(max_scenarios):
        grid.neighbour_table(Moves.EIGHT_NO_CUT)          # built once per grid, outside the timing
        ours = plan_astar(grid, start, goal, moves="8-no-cut")
        t_astar = _median_time(lambda: plan_astar(grid, start, goal, moves="8-no-cut"), repeats)
        t_wave = _median_time(lambda: plan_wavefront(grid, start, goal, moves="8-no-cut", full_field=False), repeats)
        wf_len = plan_wavefront(grid, start, goal, moves="8-no-cut").length
        pf = _pathfinding_astar(grid, start, goal)
        if pf is None:
            lines.append(f"| {label} | {t_astar * 1e3:.2f} | {t_wave * 1e3:.2f} | not installed | - | - |")
            continue
        pf_len, _ = pf
        t_pf = statistics.median([_pathfinding_astar(grid, start, goal)[1] for _ in range(repeats)])
        same = math.isclose(pf_len, ours.length, abs_tol=1e-9) and math.isclose(wf_len, ours.length, abs_tol=1e-9)
        ratios.append(t_pf / t_astar)
        lines.append(f"| {label} | {t_astar * 1e3:.2f} | {t_wave * 1e3:.2f} | {t_pf * 1e3:.2f} | "
                     f"{t_pf / t_astar:.1f}x | {'yes' if same else 'NO'} ({ours.length:.4f}) |")
    if ratios:
        lines.append(f"\nOur A* is {min(ratios):.1f}x to {max(ratios):.1f}x faster than pathfinding's A* "
                     f"(median {statistics.median(ratios):.1f}x), at identical lengths. pathfinding's time includes "
                     "building its node grid, which it needs afresh (or cleaned) for every search; ours builds its "
                     "neighbour table once per grid and reuses it.")
    return "\n".join(lines)


def msac_table(searches: int = 100) -> str:
    """MSAC tabu versions on open50 (MAX = 3, m = 4, Smax = 1250) beside thesis table 6.1."""
    s = load_scene("open50")
    plan_msac(s.grid, s.start, s.goal)
    med = {}
    for v in ("v1", "v2", "v3"):
        times = [plan_msac(s.grid, s.start, s.goal, m=4, max_iterations=3, max_steps=1250, tabu=v, seed=k).seconds
                 for k in range(searches)]
        med[v] = statistics.median(times)
    lines = ["| MSAC tabu version | our median ms | ratio to v3 | thesis s (MATLAB) | thesis ratio to v3 | thesis / ours |",
             "|---|---|---|---|---|---|"]
    for v, t in med.items():
        lines.append(f"| {v} | {t * 1e3:.2f} | {t / med['v3']:.2f} | {THESIS_MSAC_S[v]:.3f} | "
                     f"{THESIS_MSAC_S[v] / THESIS_MSAC_S['v3']:.2f} | {THESIS_MSAC_S[v] / t:.0f}x |")
    lines.append(f"\nZhu et al. (2011) claim under 10 ms for grids under 50 x 50: our v3 takes {med['v3'] * 1e3:.2f} ms.")
    return "\n".join(lines)


def saco_table(runs: int = 10) -> str:
    """SACO / SACOdm at the settings of thesis tables 6.8 and 6.10, beside its seconds."""
    lines = ["| table | scene | setting | our median s/run | thesis s/run (MATLAB) | thesis / ours |",
             "|---|---|---|---|---|---|"]
    for tid, scene, label, params, thesis_s in SACO_SETTINGS:
        s = load_scene(scene)
        med = statistics.median(plan_sacodm(s.grid, s.start, s.goal, seed=k, **params).seconds for k in range(runs))
        lines.append(f"| {tid} | {scene} | {label} | {med:.3f} | {thesis_s:.2f} | {thesis_s / med:.0f}x |")
    return "\n".join(lines)


def quality_table(planner: str, runs: int = 20, scenes=("free50", "open50", "closed50"), **params) -> str:
    """Median length / optimum of a planner over ``runs`` seeds on each scene (8-connected)."""
    from .planners import get_planner

    fn = get_planner(planner)
    lines = [f"| scene | {planner}: median length / optimum over {runs} seeds |", "|---|---|"]
    for name in scenes:
        s = load_scene(name)
        ratios = [fn(s.grid, s.start, s.goal, seed=k, **params).length / s.optimal["8"] for k in range(runs)]
        lines.append(f"| {name} | {statistics.median(ratios):.4f} |")
    return "\n".join(lines)


def _explorers():
    from . import widgets

    return [
        ("00/01 scene explorer", widgets.scene_explorer, "radius", 1.0),
        ("02 double bridge", widgets.bridge_explorer, "alpha", 2.25),
        ("03 SACOdm", widgets.sacodm_explorer, "alpha", 2.25),
        ("04 MSAC", widgets.msac_explorer, "m", 5),
        ("05 RNA", widgets.rna_explorer, "sensing_range", 7),
    ]


def slider_latency(repeats: int = 3) -> list[tuple[str, str, float]]:
    """Seconds from a control's new value to the figure rendered as PNG, per explorer (median)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    import contextlib

    rows = []
    for label, make, control, value in _explorers():
        with contextlib.redirect_stdout(io.StringIO()):   # an explorer prints its summary
            ex = make()
        default = ex.controls[control].value
        times = []
        for k in range(repeats):
            values = ex.values()
            values[control] = value if k % 2 == 0 else default
            t0 = time.perf_counter()
            fig, _ = ex.draw(**values)
            fig.savefig(io.BytesIO(), format="png")     # what the inline backend sends to the browser
            times.append(time.perf_counter() - t0)
            plt.close(fig)
        rows.append((label, control, statistics.median(times)))
        plt.close("all")
    return rows


def latency_table(repeats: int = 3) -> str:
    rows = slider_latency(repeats)
    lines = ["| explorer | control moved | median s to redrawn figure |", "|---|---|---|"]
    lines += [f"| {label} | {control} | {s:.3f} |" for label, control, s in rows]
    worst = max(rows, key=lambda r: r[2])
    lines.append(f"\nSlowest: {worst[0]} ({worst[1]}), {worst[2]:.3f} s.")
    return "\n".join(lines)


def bench_markdown(quick: bool = False) -> str:
    """Every benchmark table, as Markdown."""
    reps = 1 if quick else 3
    parts = ["# antpath_lite benchmarks", "",
             "Measured in one run on this machine; read the ratios. Thesis times are MATLAB on an Intel Core "
             "i3 330M (another machine and language).", "",
             "## Exact search against the pathfinding package (8-connected, no corner cutting)", "",
             exact_table(reps, 3 if quick else 5), "",
             "## MSAC tabu versions (thesis table 6.1)", "", msac_table(20 if quick else 100), "",
             "## SACO and SACOdm (thesis tables 6.8 and 6.10)", "", saco_table(3 if quick else 10), "",
             "## Slider latency", "", latency_table(1 if quick else 3), ""]
    return "\n".join(parts)
