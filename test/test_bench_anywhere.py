"""The pure helpers of bench/replay_anywhere.py (bench/anywhere.py): no data, no filter."""

import numpy as np
import pytest

from pednav.bench.anywhere import cell, leave_one_out, slice_steps, start_error, start_indices, summarise
from pednav.core.traces.model import Steps


def test_starts_every_n_steps_from_the_reference_start_leaving_enough_steps():
    t = np.arange(100.0)
    assert start_indices(t, 20, 30) == [0, 20, 40, 60]  # 60 leaves 40 steps, 80 only 20
    assert start_indices(t, 20, 30, since=15.5) == [16, 36, 56]
    assert start_indices(t, 20, 200) == []


def test_starts_leave_enough_landmarks():
    t = np.arange(100.0)
    landmarks = np.array([5.0, 30.0, 50.0, 90.0])
    # a start needs 2 landmarks after it: 0 (4), 20 (3), 40 (2) qualify, 60 (1) does not
    assert start_indices(t, 20, 30, eval_times=landmarks, min_eval=2) == [0, 20, 40]


def test_slice_steps_cuts_every_per_step_array_and_keeps_the_rest():
    n = 10
    steps = Steps(t=np.arange(n, dtype=float), length=np.full(n, 0.7), frequency=np.full(n, 1.8),
                  heading=np.linspace(0, 1, n), height=np.zeros(n), level_change=np.eye(1, n, 7).ravel(),
                  sigma_heading=0.1, meta={"vertical_segments": [{"t_start": 6.5, "t_end": 7.5}]})
    cut = slice_steps(steps, 4)
    assert len(cut) == 6 and cut.t[0] == 4.0 and cut.heading[0] == pytest.approx(4 / 9)
    assert cut.level_change.tolist() == [0, 0, 0, 1, 0, 0] and cut.sigma_heading == 0.1
    assert cut.meta == steps.meta and cut.meta is not steps.meta
    assert len(steps) == n  # the original is untouched


def test_start_error_is_seeded_per_seed_and_start_with_the_stated_sigma():
    assert start_error(3, 40, 2.0) == start_error(3, 40, 2.0)
    assert start_error(3, 40, 2.0) != start_error(3, 60, 2.0) != start_error(4, 40, 2.0)
    assert start_error(1, 0, 0.0) == (0.0, 0.0)
    draws = np.array([start_error(s, i, 2.0) for s in range(50) for i in range(0, 400, 20)])
    assert draws.std() == pytest.approx(2.0, rel=0.1) and abs(draws.mean()) < 0.2


def test_summary_over_starts_and_seeds():
    # 3 starts × 2 seeds; the worst start is the one with the largest mean over its seeds
    e = np.array([[1.0, 3.0], [2.0, 2.0], [6.0, np.nan]])
    s = summarise(e)
    assert s["mean"] == pytest.approx(14 / 5) and s["worst"] == 6.0 and s["runs"] == 5
    assert s["p75"] == pytest.approx(np.percentile([1, 3, 2, 2, 6], 75))
    assert cell(s) == "2.80 / 3.00 / 6.00"
    assert summarise(np.full((2, 2), np.nan))["mean"] is None and cell(summarise(np.full((1, 1), np.nan))) == "–"
    with pytest.raises(ValueError, match="starts, seeds"):
        summarise(np.ones(3))


def test_leave_one_out_chooses_on_the_other_walks_only():
    # walk "c" alone prefers 10; the others prefer 3: held out, c is reported at 3, not at its own best
    scores = {"a": {3: 1.0, 10: 2.0}, "b": {3: 1.5, 10: 2.5}, "c": {3: 9.0, 10: 1.0}}
    loo = leave_one_out(scores)
    assert loo["c"] == {"chosen": 3, "held_out": 9.0, "best": 10, "best_score": 1.0}
    # held out a: mean over b, c is 5.25 at 3 and 1.75 at 10 → 10
    assert loo["a"]["chosen"] == 10 and loo["a"]["held_out"] == 2.0
    with pytest.raises(ValueError, match="two walks"):
        leave_one_out({"a": {3: 1.0}})
