"""Evaluation statistics and the HTML report on known answers."""

import numpy as np
import pytest

from pednav.core.errors import InputError
from pednav.core.report import TraceReport, html_report
from pednav.core.traces.model import Reference
from pednav.core.trajectory_evaluation import MetricReference, error_stats, evaluate, evaluate_runs

UTM = "EPSG:32632"


def track(kind="track", level=None):
    t = np.arange(0.0, 101.0)
    return Reference(t=t, x=500000.0 + t, y=np.full(t.size, 5930000.0),
                     level=np.zeros(t.size) if level is None else level, crs=UTM, kind=kind)


def test_constant_offset_gives_known_statistics():
    ref = MetricReference.from_reference(track(), UTM)
    t = np.arange(10.0, 60.0, 0.5)
    x, y = 500000.0 + t, np.full(t.size, 5930000.0 + 3.0)
    s = error_stats(evaluate(t, x, y, np.zeros(t.size), ref))
    assert s["n"] == t.size
    for key in ("mean", "median", "rmse", "p75", "p95", "max", "ipin_score"):
        assert s[key] == pytest.approx(3.0)
    assert s["wrong_floor"] == 0


def test_percentiles_and_ipin_floor_penalty():
    ref = MetricReference.from_reference(track(), UTM)
    t = np.arange(0.0, 100.0)
    err = np.arange(100.0) / 10.0  # 0.0 … 9.9 m
    level = np.where(t >= 90, 1.0, 0.0)  # the last 10 points on the wrong floor
    s = error_stats(evaluate(t, 500000.0 + t, 5930000.0 + err, level, ref))
    assert s["mean"] == pytest.approx(4.95)
    assert s["p75"] == pytest.approx(np.percentile(err, 75))
    assert s["max"] == pytest.approx(9.9)
    assert s["rmse"] == pytest.approx(np.sqrt(np.mean(err ** 2)))
    assert s["wrong_floor"] == 10
    assert s["ipin_score"] == pytest.approx(np.percentile(err + 15.0 * (t >= 90), 75))


def test_landmarks_matched_at_their_times():
    ref = MetricReference.from_reference(Reference(t=np.array([5.0, 15.0, 500.0]), x=np.array([0.0, 10.0, 0.0]),
                                                   y=np.zeros(3), level=np.full(3, np.nan), crs=UTM,
                                                   kind="landmarks"), UTM)
    t = np.arange(0.0, 20.0)
    series = evaluate(t, t + 1.0, np.zeros(t.size), np.zeros(t.size), ref)  # walker at x = t + 1
    np.testing.assert_allclose(series.t, [5.0, 15.0, 500.0])
    np.testing.assert_allclose(series.error[:2], [6.0, 6.0])  # trajectory at t=5 is x=6 vs 0; t=15: 16 vs 10
    assert np.isnan(series.error[2])  # outside the trajectory's time span
    assert error_stats(series)["n"] == 2


def test_no_time_overlap_is_an_input_error():
    ref = MetricReference.from_reference(track(), UTM)
    with pytest.raises(InputError, match="no time overlap"):
        evaluate(np.array([1000.0, 1001.0]), np.zeros(2), np.zeros(2), np.zeros(2), ref)


def test_reference_reprojected_into_the_working_crs():
    lonlat = Reference(t=np.array([0.0, 1.0]), x=np.array([9.0, 9.001]), y=np.array([53.5, 53.5]),
                       level=np.zeros(2), crs="EPSG:4326")
    ref = MetricReference.from_reference(lonlat, UTM)
    assert 400000 < ref.x[0] < 600000 and ref.x[1] - ref.x[0] == pytest.approx(66.3, abs=0.5)


def test_html_report_embeds_plots():
    ref = MetricReference.from_reference(track(), UTM)
    t = np.arange(0.0, 50.0)
    runs = {"graph": (t, 500000.0 + t, np.full(t.size, 5930001.0), np.zeros(t.size)),
            "pdr": (t, 500000.0 + t, np.full(t.size, 5930004.0), np.zeros(t.size))}
    ev = evaluate_runs(runs, ref)
    tr = TraceReport("walk", runs, {r: (s.t, s.error) for r, (s, _) in ev.items()},
                     {r: st for r, (_, st) in ev.items()}, {"k": (t, np.ones(t.size))}, (ref.x, ref.y))
    text = html_report([tr])
    assert text.count("data:image/png;base64,") >= 5
    assert "<td>graph</td>" in text and "<td>4.00</td>" in text
