
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from antpath_lite.grid import Grid
from antpath_lite.paths import check_path
from antpath_lite.planners import plan_msac, plan_wavefront
from antpath_lite.planners.msac import default_max_steps
from antpath_lite.scenes import load_scene

from .strategies import check_against_optimum, grids_with_endpoints, moves_st

# A blind corridor (1, 2)-(1, 4) beside the start; the real route goes down and right.
DEAD_END = Grid.from_ascii("""
###########
#....######
#.#########
#.#########
#.#########
#.........#
###########
""")
DE_START, DE_GOAL = (1, 1), (5, 9)


@given(grids_with_endpoints(max_side=14), moves_st, st.sampled_from(["v1", "v2", "v3"]),
       st.integers(1, 5), st.integers(0, 1000))
def test_msac_paths_are_valid_never_short_and_reproducible(case, moves, tabu, m, seed):
    grid, start, goal = case
    kw = dict(m=m, max_iterations=2, tabu=tabu, moves=moves, seed=seed)
    r = plan_msac(grid, start, goal, **kw)
    optimum = check_against_optimum(grid, r, start, goal, moves)
    if not optimum.found:
        assert not r.found
    # bounded work: at most MAX * Smax steps of 2m ants
    assert r.ant_steps <= 2 * 2 * m * default_max_steps(grid)
    assert plan_msac(grid, start, goal, **kw).path == r.path


@given(grids_with_endpoints(max_side=14), moves_st, st.integers(1, 4), st.integers(0, 1000),
       st.booleans(), st.booleans())
def test_the_three_tabu_versions_return_the_same_path(case, moves, m, seed, carry, processing):
    grid, start, goal = case
    results = [plan_msac(grid, start, goal, m=m, tabu=v, moves=moves, seed=seed,
                         carry_dead_ends=carry, processing=processing) for v in ("v1", "v2", "v3")]
    assert results[0].path == results[1].path == results[2].path
    assert results[0].ant_steps == results[1].ant_steps == results[2].ant_steps


@pytest.mark.parametrize("name", ["free50", "open50", "closed50", "maze51", "rooms41"])
def test_versions_agree_on_the_scenes(name):
    s = load_scene(name)
    paths = {plan_msac(s.grid, s.start, s.goal, tabu=v, seed=3).path for v in ("v1", "v2", "v3")}
    assert len(paths) == 1


def test_free_scene_is_solved_optimally_as_in_the_thesis():
    s = load_scene("free50")   # thesis table 6.7: always 65.05
    for seed in range(3):
        assert plan_msac(s.grid, s.start, s.goal, seed=seed).length == pytest.approx(65.0538, abs=1e-4)


def test_first_step_goes_to_the_unvisited_cell_nearest_the_target():
    grid = Grid(np.zeros((3, 7), bool))
    seen = []
    plan_msac(grid, (1, 0), (1, 6), m=1, callback=lambda st: seen.append(st.cells()))
    assert seen[0] == [(1, 1), (1, 5)]


def test_second_ant_of_a_group_fans_out_because_the_first_took_the_best_cell():
    grid = Grid(np.zeros((5, 9), bool))
    seen = []
    plan_msac(grid, (2, 0), (2, 8), m=2, callback=lambda st: seen.append(st.cells()))
    a, b = seen[0][0], seen[0][1]
    assert a == (2, 1) and b != a and b in {(1, 1), (3, 1)}


def test_dead_end_next_to_the_start_is_marked_and_left():
    start, goal = DE_START, DE_GOAL
    r = plan_msac(DEAD_END, start, goal, m=1, max_iterations=1, processing=False)
    marks = r.extras["dead_ends"]
    # walled off from the blind end back to the corridor's mouth, which has a way on
    assert {(int(a), int(b)) for a, b in zip(*np.nonzero(marks))} == {(1, 3), (1, 4)}
    check_path(DEAD_END, r.path, start, goal)
    raw = r.extras["raw_path"]
    assert raw[:6] == ((1, 1), (1, 2), (1, 3), (1, 4), (1, 3), (1, 2))  # in, and backed out
    processed = plan_msac(DEAD_END, start, goal, m=1, max_iterations=1)
    assert processed.length == pytest.approx(plan_wavefront(DEAD_END, start, goal).length)


def test_dead_end_marks_are_carried_to_the_next_search():
    start, goal = DE_START, DE_GOAL
    visited_corridor = {0: False, 1: False}

    def watch(state):
        if (1, 3) in state.cells():
            visited_corridor[state.iteration] = True

    plan_msac(DEAD_END, start, goal, m=1, max_iterations=2, carry_dead_ends=True, callback=watch)
    assert visited_corridor == {0: True, 1: False}
    visited_corridor.update({0: False, 1: False})
    plan_msac(DEAD_END, start, goal, m=1, max_iterations=2, carry_dead_ends=False, callback=watch)
    assert visited_corridor == {0: True, 1: True}


def test_adjacent_start_and_goal_meet_at_once():
    grid = Grid(np.zeros((3, 3), bool))
    r = plan_msac(grid, (1, 1), (1, 2))
    assert r.path == ((1, 1), (1, 2)) and r.ant_steps == 0
    assert plan_msac(grid, (1, 1), (1, 1)).path == ((1, 1),)


def test_unreachable_goal_and_too_small_cap_give_no_path():
    grid = Grid.from_ascii("..#..\n..#..\n..#..")
    r = plan_msac(grid, (0, 0), (0, 4))
    assert not r.found and "never met" in r.message
    s = load_scene("maze51")
    r = plan_msac(s.grid, s.start, s.goal, max_steps=10, max_iterations=1)
    assert not r.found and "raise max_steps" in r.message


def test_territory_and_meeting_are_reported():
    s = load_scene("open50")
    r = plan_msac(s.grid, s.start, s.goal, seed=0)
    terr = r.extras["territory"]
    assert terr[s.start] == 1 and terr[s.goal] == 2
    assert set(np.unique(terr)) == {0, 1, 2}
    assert 1 <= r.extras["territory_ant"].max() <= 4
    assert r.extras["meeting"] in r.extras["raw_path"]
    assert len(r.history_best) == 3 and r.history_best[-1] == r.length


def test_processing_helps_on_the_closed_scene():
    # thesis table 6.3: mean 1018.16 without processing, 149.12 with it
    s = load_scene("closed50")
    on = np.mean([plan_msac(s.grid, s.start, s.goal, seed=k).length for k in range(3)])
    off = np.mean([plan_msac(s.grid, s.start, s.goal, seed=k, processing=False).length for k in range(3)])
    assert off > on


def test_different_seeds_can_differ_where_ants_must_choose_at_random():
    s = load_scene("closed50")
    lengths = {round(plan_msac(s.grid, s.start, s.goal, seed=k).length, 6) for k in range(10)}
    assert len(lengths) > 1


@pytest.mark.parametrize("kwargs,fragment", [
    (dict(m=0), "m (ants per group) must be in [1, inf)"),
    (dict(m=-3), "m (ants per group) must be in [1, inf)"),
    (dict(m=2.5), "must be a whole number"),
    (dict(m=128, tabu="v3"), "at most 127 ants per group"),
    (dict(max_iterations=0), "max_iterations (MAX) must be in [1, inf)"),
    (dict(max_steps=0), "max_steps (Smax) must be in [1, inf)"),
    (dict(tabu="v4"), "unknown tabu version 'v4'"),
    (dict(moves="hex"), "unknown move rule"),
])
def test_bad_parameters_raise_clear_errors(kwargs, fragment):
    grid = Grid(np.zeros((4, 4), bool))
    with pytest.raises(ValueError) as err:
        plan_msac(grid, (0, 0), (3, 3), **kwargs)
    assert fragment in str(err.value)


def test_many_ants_work_with_v2():
    grid = Grid(np.zeros((6, 6), bool))
    assert plan_msac(grid, (0, 0), (5, 5), m=130, tabu="v2", max_iterations=1).found
