"""The benchmark's correctness side (its speed is measured, never asserted)."""
from antpath_lite.benchmark import exact_cases, exact_table, slider_latency


def test_pathfinding_agrees_with_our_lengths_on_every_case():
    table = exact_table(repeats=1, max_scenarios=2)
    rows = [line for line in table.splitlines() if line.startswith("| ") and "scene" not in line]
    assert len(rows) == len(exact_cases(2)) == 7
    assert all("| yes (" in row for row in rows), table


def test_slider_latency_covers_every_explorer():
    rows = slider_latency(repeats=1)
    assert [r[0][:2] for r in rows] == ["00", "02", "03", "04", "05"]
    assert all(seconds > 0 for _, _, seconds in rows)
