"""A* with the octile (8-connected) or Manhattan (4-connected) heuristic.

Both heuristics are the exact length on an empty grid, hence admissible and
consistent, so A* returns a shortest path and expands every cell at most
once. Ties on f go to the larger g (the node nearer the goal), which keeps
the frontier narrow on open maps.
"""
from __future__ import annotations

import heapq
import math
import time

import numpy as np

from ..grid import SQRT2, Cell, Grid, Moves
from ..paths import path_length
from ..results import PlanResult
from ._common import prepare


def plan_astar(grid: Grid, start: Cell, goal: Cell, *, moves: "Moves | str" = Moves.EIGHT,
               seed: int | None = None, callback=None) -> PlanResult:
    """Exact shortest path by A* search.

    Parameters
    ----------
    grid : Grid
    start, goal : (row, col)
    moves : Moves or str
        ``"4"``, ``"8"`` (default) or ``"8-no-cut"``.
    seed, callback
        Accepted for the common planner signature; A* is deterministic.

    Returns
    -------
    PlanResult
        ``field`` holds the g-value (cost from the start) of every expanded
        or reached cell, ``nan`` elsewhere; ``expanded`` counts expansions.

    Examples
    --------
    >>> from antpath_lite.grid import Grid
    >>> g = Grid.from_ascii('....\\n.##.\\n....')
    >>> round(plan_astar(g, (1, 0), (1, 3)).length, 3)
    3.828
    """
    grid, start, goal, moves = prepare(grid, start, goal, moves)
    t0 = time.perf_counter()
    adjacency = grid.neighbour_table(moves).adjacency
    # The heuristic of every cell at once (numpy), so the inner loop only indexes a list.
    rows, cols = np.divmod(np.arange(grid.n_cells), grid.width)
    dr, dc = np.abs(rows - goal[0]), np.abs(cols - goal[1])
    if moves is Moves.FOUR:
        h = (dr + dc).astype(float).tolist()
    else:
        h = (dr + dc + (SQRT2 - 2.0) * np.minimum(dr, dc)).tolist()

    n = grid.n_cells
    s, g = grid.index(start), grid.index(goal)
    gval = [math.inf] * n
    parent = [-1] * n
    closed = bytearray(n)
    gval[s] = 0.0
    heap = [(h[s], 0.0, s)]
    expanded = 0
    push, pop = heapq.heappush, heapq.heappop
    while heap:
        _, neg_g, i = pop(heap)
        if closed[i]:
            continue
        closed[i] = 1
        expanded += 1
        if i == g:
            break
        gi = -neg_g
        for j, c in adjacency[i]:
            ng = gi + c
            if ng < gval[j]:
                gval[j] = ng
                parent[j] = i
                push(heap, (ng + h[j], -ng, j))
    path = None
    if closed[g]:
        cells = [g]
        while cells[-1] != s:
            cells.append(parent[cells[-1]])
        path = tuple(grid.cell(k) for k in reversed(cells))
    seconds = time.perf_counter() - t0
    length = path_length(path)
    field = np.array(gval).reshape(grid.shape)
    field[~np.isfinite(field)] = np.nan
    message = (f"shortest path of length {length:.2f} after {expanded} expansions" if path is not None
               else f"no path: the goal {goal} cannot be reached from the start {start} under the {moves.label} rule")
    return PlanResult(
        planner="astar", path=path, length=length, params={"moves": moves},
        field=field, field_name="cost from start (g)", iterations=1,
        expanded=expanded, seconds=seconds, message=message,
    )
