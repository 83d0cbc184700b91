"""The true world of an RNA run: static scene plus moving obstacles (thesis sec. 6.2).

A dynamic obstacle is one cell in size and moves in a straight line at a
constant speed (relative to the robot's speed of 1) inside its bounding
rectangle. Motion is in whole-cell steps: an obstacle carries a fractional
``progress`` towards the next cell, and while it is between cells it
occupies two cells (orthogonal direction: one coordinate fractional) or four
(diagonal: both). A step that would hit a static obstacle, the robot, another
obstacle or the edge of its rectangle makes it pick a new random direction
from the world's seeded generator. Obstacles move in id order, so when two
moves cross the lower id goes first and the higher id turns.

Time advances by the robot's step: 1 for a straight step, sqrt(2) for a
diagonal, 1 for a wait. The world is sampled when the robot completes a step.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..grid import OFFSETS_8, Cell, Grid
from ..scenes import DynamicObstacle


@dataclass
class MovingObstacle:
    """The live state of one dynamic obstacle."""

    id: int
    cell: Cell
    direction: Cell
    speed: float
    rect: tuple[int, int, int, int]
    progress: float = 0.0          # fraction of the way to cell + direction, in [0, 1)

    @property
    def position(self) -> tuple[float, float]:
        """Continuous position (row, col)."""
        return (self.cell[0] + self.progress * self.direction[0],
                self.cell[1] + self.progress * self.direction[1])

    def occupied(self) -> list[Cell]:
        """One cell at rest on a cell; 2 or 4 while between cells."""
        if self.progress <= 0.0:
            return [self.cell]
        r, c = self.cell
        dr, dc = self.direction
        if dr and dc:
            return [(r, c), (r + dr, c), (r, c + dc), (r + dr, c + dc)]
        return [(r, c), (r + dr, c + dc)]

    def in_rect(self, cell: Cell) -> bool:
        r0, c0, r1, c1 = self.rect
        return r0 <= cell[0] <= r1 and c0 <= cell[1] <= c1


@dataclass
class World:
    """Static grid, moving obstacles, and the clock.

    Parameters
    ----------
    grid : Grid
        The true static scene (the robot does not know it).
    obstacles : sequence of DynamicObstacle
        Their definitions; validated against the grid.
    seed : int, optional
        Seeds the obstacles' random turns.
    """

    grid: Grid
    obstacles: list[MovingObstacle]
    rng: np.random.Generator
    time: float = 0.0
    history: list = field(default_factory=list)   # (time, [occupied cells per obstacle], robot swept cells)

    @classmethod
    def create(cls, grid: Grid, obstacles, seed: int | None = None) -> "World":
        live = []
        for k, ob in enumerate(obstacles):
            if not isinstance(ob, DynamicObstacle):
                raise TypeError("obstacles must be DynamicObstacle definitions (see antpath_lite.scenes)")
            ob.check_on(grid)
            live.append(MovingObstacle(k, ob.start, ob.direction, ob.speed, ob.rect))
        world = cls(grid, live, np.random.default_rng(seed))
        world.history.append((0.0, [o.occupied() for o in live], ()))
        return world

    def occupied(self) -> set[Cell]:
        """Every cell a moving obstacle covers now."""
        return {c for o in self.obstacles for c in o.occupied()}

    def _move_ok(self, ob: MovingObstacle, d: Cell, blocked: set[Cell]) -> bool:
        """Can ``ob`` head in direction ``d``? Every cell it will cover on the way must be free.

        Between cells a diagonal mover covers four cells, so the two
        orthogonal cells count as well as the target.
        """
        r, c = ob.cell
        cells = [(r + d[0], c + d[1])]
        if d[0] and d[1]:
            cells += [(r + d[0], c), (r, c + d[1])]
        others = [o.occupied() for o in self.obstacles if o is not ob]
        return all(ob.in_rect(x) and self.grid.is_free(x) and x not in blocked
                   and not any(x in occ for occ in others) for x in cells)

    def _turn(self, ob: MovingObstacle, blocked: set[Cell]) -> None:
        """A new random direction whose way is free; stay put if there is none."""
        options = [d for d in OFFSETS_8 if d != ob.direction and self._move_ok(ob, d, blocked)]
        ob.progress = 0.0
        if options:
            ob.direction = options[int(self.rng.integers(len(options)))]

    def advance(self, dt: float, robot_cells: set[Cell]) -> None:
        """Move every obstacle for ``dt`` time units; ``robot_cells`` (the robot's swept cells) are walls.

        Called after the robot has committed its move, so no obstacle can
        enter a cell the robot is in or passing through.
        """
        self.time += dt
        for ob in self.obstacles:                      # id order: the lower id moves first
            travel = ob.speed * dt
            for _ in range(64):                        # bounded: at most a few cells per sample
                if not self._move_ok(ob, ob.direction, robot_cells):
                    self._turn(ob, robot_cells)
                    if not self._move_ok(ob, ob.direction, robot_cells):
                        break                          # boxed in: it waits
                nxt = (ob.cell[0] + ob.direction[0], ob.cell[1] + ob.direction[1])
                room = 1.0 - ob.progress
                if travel < room - 1e-12:
                    ob.progress += travel
                    break
                travel -= room
                ob.cell, ob.progress = nxt, 0.0
                if travel <= 1e-12:
                    break
        self.history.append((self.time, [o.occupied() for o in self.obstacles], tuple(robot_cells)))


def count_collisions(trajectory: list[Cell], history: list) -> int:
    """Independent check of a run against the obstacles' true motion.

    A collision is: the robot's cell covered by an obstacle at a sample; a
    cell the robot swept during a move (old, new and, for a diagonal, the two
    orthogonal cells) covered by an obstacle before or after that move; or a
    swap, the robot and an obstacle exchanging cells. ``history[k]`` is the
    world after the robot's k-th move or wait, ``trajectory[k]`` the robot's
    cell then.
    """
    collisions = 0
    for k, cell in enumerate(trajectory):
        now = {c for cells in history[k][1] for c in cells}
        if cell in now:
            collisions += 1
            continue
        if k == 0:
            continue
        before = {c for cells in history[k - 1][1] for c in cells}
        prev = trajectory[k - 1]
        swept = {prev, cell}
        if prev[0] != cell[0] and prev[1] != cell[1]:
            swept |= {(prev[0], cell[1]), (cell[0], prev[1])}
        if swept & before - {prev} or swept & now:
            collisions += 1
    return collisions
