import json

import numpy as np
import pytest

from antpath_lite.grid import Grid
from antpath_lite.figures import random_obstacles
from antpath_lite.paths import check_path
from antpath_lite.rna import World, count_collisions, navigate_rna, predict_collisions
from antpath_lite.rna.navigator import OUTCOMES, _Track
from antpath_lite.scenes import DynamicObstacle, load_scene, random_scene

FREE = Grid(np.zeros((10, 10), bool))


def _world_case(k: int):
    rng = np.random.default_rng(1000 + k)
    size = int(rng.integers(20, 51))
    scene = random_scene(size, float(rng.uniform(0.05, 0.25)), seed=k)
    n = int(rng.integers(1, 7))
    obs = random_obstacles(scene.grid, n, seed=k, avoid=(scene.start, scene.goal), speeds=(0.5, 2.0))
    return scene, obs, int(rng.integers(2, 7)), ("msac", "wavefront")[k % 2]



@pytest.mark.parametrize("chunk", range(10))
def test_two_hundred_random_dynamic_worlds_never_collide(chunk):
    for k in range(chunk * 20, chunk * 20 + 20):
        scene, obs, r, planner = _world_case(k)
        res = navigate_rna(scene, obstacles=obs, sensing_range=r, planner=planner, seed=k,
                           max_steps=3 * scene.grid.n_cells, record=False)
        assert res.collisions == 0, f"world {k}"
        assert res.outcome in OUTCOMES
        if res.reached:
            moves_only = [c for i, c in enumerate(res.trajectory) if i == 0 or c != res.trajectory[i - 1]]
            check_path(scene.grid, moves_only, scene.start, scene.goal, "8")


def test_obstacle_moves_in_whole_cells_and_occupies_two_or_four_between_cells():
    w = World.create(FREE, [DynamicObstacle((5, 2), (0, 1), 0.5, (0, 0, 9, 9)),
                            DynamicObstacle((2, 2), (1, 1), 0.5, (0, 0, 9, 9))], seed=0)
    w.advance(1.0, set())
    a, b = w.obstacles
    assert a.occupied() == [(5, 2), (5, 3)]                       # half-way: two cells
    assert sorted(b.occupied()) == [(2, 2), (2, 3), (3, 2), (3, 3)]  # diagonal half-way: four
    w.advance(1.0, set())
    assert a.occupied() == [(5, 3)] and b.occupied() == [(3, 3)]  # whole cell reached


def test_obstacle_turns_at_its_rectangle_walls_and_the_robot():
    ob = DynamicObstacle((3, 3), (0, 1), 1.0, (3, 0, 3, 3))          # at the right edge of a 1-row rect
    w = World.create(FREE, [ob], seed=4)
    w.advance(1.0, set())
    live = w.obstacles[0]
    assert live.cell == (3, 2) and live.direction == (0, -1)         # the only way left inside the rect
    wall = Grid.from_ascii("....\n..#.\n....")
    w = World.create(wall, [DynamicObstacle((1, 1), (0, 1), 1.0, (0, 0, 2, 3))], seed=1)
    w.advance(1.0, set())
    assert w.obstacles[0].cell != (1, 2)                              # never into the wall
    w = World.create(FREE, [DynamicObstacle((5, 5), (0, 1), 1.0, (0, 0, 9, 9))], seed=2)
    w.advance(1.0, {(5, 6)})                                          # the robot stands there
    assert (5, 6) not in w.obstacles[0].occupied()


def test_lower_id_moves_first_and_the_higher_turns():
    w = World.create(FREE, [DynamicObstacle((4, 3), (0, 1), 1.0, (0, 0, 9, 9)),
                            DynamicObstacle((4, 5), (0, -1), 1.0, (0, 0, 9, 9))], seed=3)
    w.advance(1.0, set())
    first, second = w.obstacles
    assert first.cell == (4, 4)                                       # id 0 took the contested cell
    assert second.cell != (4, 4) and second.direction != (0, -1)      # id 1 turned away


def test_same_seed_same_world():
    obs = [DynamicObstacle((5, 5), (1, 0), 1.3, (0, 0, 9, 9))]
    a, b = World.create(FREE, obs, seed=9), World.create(FREE, obs, seed=9)
    for _ in range(30):
        a.advance(1.0, set())
        b.advance(1.0, set())
    assert a.obstacles[0].cell == b.obstacles[0].cell


def test_prediction_crossing_same_and_opposite_direction():
    path = [(5, c) for c in range(0, 6)]                              # robot heads east, 1 cell per unit
    crossing = _Track(centre=(2.0, 3.0), time=0.0, velocity=(1.0, 0.0))   # comes down column 3
    assert (5, 3) in predict_collisions(path, 0.0, [crossing])
    late = _Track(centre=(-6.0, 3.0), time=0.0, velocity=(1.0, 0.0))      # crosses long after the robot
    assert predict_collisions(path, 0.0, [late]) == []
    ahead_same = _Track(centre=(5.0, 2.0), time=0.0, velocity=(0.0, 0.5))  # slower, same direction
    assert predict_collisions(path, 0.0, [ahead_same])
    head_on = _Track(centre=(5.0, 8.0), time=0.0, velocity=(0.0, -1.0))    # opposite direction
    hits = predict_collisions(path, 0.0, [head_on])
    assert hits and hits[0] == (5, 4)                                 # they meet around t = 4
    static = _Track(centre=(5.0, 3.0), time=0.0)                      # first sighting: no velocity yet
    assert predict_collisions(path, 0.0, [static]) == []


def test_diagonal_step_needs_its_orthogonal_cells():
    path = [(0, 0), (1, 1)]
    side = _Track(centre=(0.0, 1.0), time=0.0, velocity=(0.0, 0.001))  # sits on (0, 1)
    assert predict_collisions(path, 0.0, [side]) == [(1, 1)]


def test_robot_waits_or_replans_for_a_head_on_obstacle_and_never_collides():
    s = load_scene("dynamic_corridor")
    for planner in ("msac", "wavefront"):
        res = navigate_rna(s, sensing_range=6, planner=planner, seed=0)
        assert res.reached and res.collisions == 0
    assert any(navigate_rna(s, sensing_range=6, seed=k).replans for k in range(3))


def test_collision_checker_catches_a_bad_trajectory():
    w = World.create(FREE, [DynamicObstacle((0, 5), (0, -1), 1.0, (0, 0, 9, 9))], seed=0)
    for _ in range(5):
        w.advance(1.0, set())
    traj = [(0, 0), (0, 1), (0, 2), (0, 3), (0, 4), (0, 5)]          # walks straight into it
    assert count_collisions(traj, w.history) > 0


def test_unreachable_goal_ends_with_the_no_path_outcome():
    g = Grid.from_ascii("""
    ..........
    ......###.
    ......#.#.
    ......###.
    ..........
    """)
    res = navigate_rna(g, (0, 0), (2, 7), sensing_range=3, seed=0)
    assert res.outcome == "unreachable" and "cannot be reached" in res.message


def test_u_trap_is_escaped_with_oscillation_marks():
    s = load_scene("utrap30")
    res = navigate_rna(s, sensing_range=4, seed=0)
    assert res.reached and res.steps[-1].oscillation_marks
    prev = navigate_rna(s, sensing_range=4, oscillation="previous", seed=0, max_steps=600)
    assert prev.outcome in OUTCOMES and prev.collisions == 0


def test_step_cap_ends_the_run():
    res = navigate_rna(load_scene("maze51"), sensing_range=2, seed=0, max_steps=30)
    assert res.outcome == "step_cap" and len(res.trajectory) == 31


def test_same_seed_same_run():
    s = load_scene("dynamic_warehouse")
    a = navigate_rna(s, sensing_range=5, seed=7, record=False)
    b = navigate_rna(s, sensing_range=5, seed=7, record=False)
    assert a.trajectory == b.trajectory


@pytest.mark.parametrize("kwargs,error,fragment", [
    (dict(sensing_range=0), ValueError, "sensing_range (r) must be in [1, inf)"),
    (dict(planner="dstar"), ValueError, "unknown local planner"),
    (dict(oscillation="never"), ValueError, "unknown oscillation type"),
    (dict(max_waits=0), ValueError, "max_waits must be in [1, inf)"),
    (dict(max_replans=-1), ValueError, "max_replans must be in [0, inf)"),
])
def test_bad_inputs_raise_clear_errors(kwargs, error, fragment):
    with pytest.raises(error) as err:
        navigate_rna(FREE, (0, 0), (9, 9), **kwargs)
    assert fragment in str(err.value)


def test_bad_obstacles_raise_clear_errors():
    wall = Grid.from_ascii("...\n.#.\n...")
    with pytest.raises(ValueError, match="inside a wall"):
        navigate_rna(wall, (0, 0), (2, 2), obstacles=[DynamicObstacle((1, 1), (0, 1), 1, (0, 0, 2, 2))])
    with pytest.raises(ValueError, match="outside its rectangle"):
        DynamicObstacle((0, 0), (0, 1), 1, (1, 1, 2, 2))
    with pytest.raises(ValueError, match="speed must be > 0"):
        DynamicObstacle((0, 0), (0, 1), 0, (0, 0, 2, 2))
    with pytest.raises(ValueError, match="starts on the robot's start"):
        navigate_rna(wall, (0, 0), (2, 2), obstacles=[DynamicObstacle((0, 0), (0, 1), 1, (0, 0, 2, 2))])


def test_navigate_command_line_json(capsys):
    from antpath_lite.cli import main

    assert main(["navigate", "--scene", "dynamic_crossing", "--range", "5", "--obstacles", "2", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert {"outcome", "reached", "steps", "length", "collisions", "replans", "waits", "seconds", "trajectory"} <= set(d)
    assert d["collisions"] == 0 and d["moving_obstacles"] == 5 and d["steps"] == len(d["trajectory"]) - 1
    assert main(["navigate", "--scene", "free50", "--range", "0"]) == 2
    assert "sensing_range (r) must be in [1, inf)" in capsys.readouterr().err


def test_navigate_writes_a_gif(tmp_path, capsys):
    from antpath_lite.cli import main

    out = tmp_path / "run.gif"
    assert main(["navigate", "--scene", "dynamic_corridor", "--range", "5", "--out", str(out)]) == 0
    from PIL import Image
    with Image.open(out) as im:
        assert im.n_frames > 5
