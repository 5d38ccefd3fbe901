"""The pilot comparison of the sweep report: seeds aggregated per airframe × track × pilot."""

import math

from racemj.batch.pilots_report import _cell_text, _stats, group_runs, limit_over_optimal


def _row(a, t, p, seed, lap, status="completed"):
    return {"airframe": a, "track": t, "pilot": p, "seed": seed, "laps": 1, "gains": "", "lap_time_s": lap,
            "status": status}


def test_seeds_are_aggregated_per_pilot():
    rows = [_row("SY250", "square", "paper", 0, 9.5), _row("SY250", "square", "paper", 1, 9.7),
            _row("SY250", "square", "limit", 0, 7.5), _row("SY250", "square", "limit", 1, None, "crash_pole")]
    g = group_runs(rows)
    assert set(g) == {("SY250", "square", "paper"), ("SY250", "square", "limit")}
    mean, std, n = _stats([r["lap_time_s"] for r in g[("SY250", "square", "paper")]])
    assert (mean, n) == (9.6, 2) and math.isclose(std, 0.1)
    assert _cell_text(mean, std, n, 2) == "9.60 ± 0.10 (2/2)"
    assert _cell_text(*_stats([7.5, None]), 2) == "7.50 ± 0.00 (1/2)"  # one seed crashed: n says so
    assert _cell_text(9.5, 0.0, 1, 1) == "9.50"  # one seed: no spread shown


def test_limit_over_optimal_compares_only_cells_both_completed():
    laps = {("SY250", "square", "limit"): (6.5, 0.0, 1), ("SY250", "square", "optimal"): (4.3, 0.0, 1),
            ("SY250", "e", "limit"): (14.0, 0.0, 1), ("SY250", "e", "optimal"): (math.nan, math.nan, 0),
            ("HS200", "square", "limit"): (6.4, 0.0, 1)}
    rows, ratios = limit_over_optimal(laps, ["SY250", "HS200"], ["square", "e"])
    assert ratios == [6.5 / 4.3]  # e: the optimal pilot did not complete; HS200: never flown by it
    assert rows == [["SY250", "1.51", "—"]]
