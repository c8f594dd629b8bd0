"""Motion recognition: channels, descriptors, selection, evaluation, labels, model files."""

import numpy as np
import pytest
import shapely
from shapely.geometry import Point, box

from pednav.core.errors import InputError
from pednav.core.motion import descriptors as feat
from pednav.core.motion.datasets import LabelledTrace
from pednav.core.motion.labels import (
    LabelSegment,
    derive_labels,
    read_labels_csv,
    resolve_overlaps,
    write_labels_csv,
)
from pednav.core.motion.samples import build_samples, choose_channels
from pednav.core.motion.selection import DropConstantDuplicates, FisherSelector, PCASelector, fisher_scores
from pednav.core.motion.validation import merge_classes, score
from pednav.core.traces.model import Reference, SensorSeries, Trace

RATE = 100.0


def make_trace(duration=20.0, f_step=2.0, amp=2.0, pressure_slope=0.0, mag=True, name="t"):
    """A constructed trace: acc norm = g + amp·sin(2π f t) along z, gyro 0.1 rad/s, linear pressure."""
    t = np.arange(0, duration, 1 / RATE)
    acc = np.zeros((len(t), 3))
    acc[:, 2] = 9.81 + amp * np.sin(2 * np.pi * f_step * t)
    gyro = np.tile([0.0, 0.0, 0.1], (len(t), 1))
    tr = Trace(name=name, source="constructed", acc=SensorSeries(t, acc, "m/s2"), gyro=SensorSeries(t, gyro, "rad/s"),
               pressure=SensorSeries(t, 1000.0 + pressure_slope * t, "hPa"))
    if mag:
        tr.mag = SensorSeries(t, np.tile([20.0, 0.0, 40.0], (len(t), 1)), "uT")
    return tr


def test_window_descriptors_known_answers():
    tr = make_trace(f_step=2.0, amp=2.0, pressure_slope=-0.05)
    ch = feat.compute_channels(tr)
    assert ch.rate == pytest.approx(RATE)
    starts = np.array([2.0, 5.0, 9.0])
    X, ok = feat.window_features(ch, starts, starts + 1.5)
    assert ok.all() and X.shape == (3, 80)
    col = {c: i for i, c in enumerate(feat.FeatureDefinition().columns())}
    assert X[:, col["Acc_Moy"]] == pytest.approx(9.81, abs=0.01)
    assert X[:, col["Acc_Height"]] == pytest.approx(4.0, abs=0.02)
    assert X[:, col["Acc_Var"]] == pytest.approx(2.0, rel=0.02)  # amp² / 2
    assert X[:, col["Acc_Fr"]] == pytest.approx(2.0, abs=100 / 256)  # FFT resolution of the zero-padded window
    assert X[:, col["Acc_A"]] == pytest.approx(2.0, rel=0.15)
    assert X[:, col["Acc_Time"]] == pytest.approx(1.5)
    assert X[:, col["Gyro_Moy"]] == pytest.approx(0.1)
    assert X[:, col["Mag_Moy"]] == pytest.approx(np.hypot(20, 40), rel=1e-3)
    assert X[:, col["Grad_Pres_Moy"]] == pytest.approx(-0.05, rel=0.02)  # hPa/s of the ramp
    # upper envelope of a pure sine: its crest, flat
    assert X[:, col["AccUpEnv_Moy"]] == pytest.approx(11.81, abs=0.1)
    assert np.all(X[:, col["AccUpEnv_Var"]] < 0.05)


def test_window_features_vectorised_equals_one_by_one_and_flags_bad_windows():
    tr = make_trace(duration=12.0, f_step=1.7)
    ch = feat.compute_channels(tr)
    s = np.array([0.5, 3.0, 3.3, 10.0, 11.5, -1.0])
    e = s + np.array([1.5, 1.5, 2.2, 1.5, 1.5, 1.5])
    X, ok = feat.window_features(ch, s, e)
    assert ok.tolist() == [True, True, True, True, False, False]  # past the end; before the start
    assert np.isnan(X[~ok]).all()
    for i in np.flatnonzero(ok):
        Xi, _ = feat.window_features(ch, s[i:i + 1], e[i:i + 1])
        np.testing.assert_allclose(Xi[0], X[i])


def test_gap_in_a_sensor_invalidates_windows():
    tr = make_trace(duration=10.0)
    keep = (tr.acc.t < 4.0) | (tr.acc.t > 6.0)
    tr.acc = SensorSeries(tr.acc.t[keep], tr.acc.values[keep], "m/s2")
    ch = feat.compute_channels(tr)
    _, ok = feat.window_features(ch, np.array([1.0, 4.2, 7.0]), np.array([2.5, 5.7, 8.5]))
    assert ok.tolist() == [True, False, True]


def test_missing_sensor_is_an_input_error_and_channels_follow_sensors():
    tr = make_trace(mag=False)
    with pytest.raises(InputError, match="no mag"):
        feat.compute_channels(tr)
    assert "Mag" not in feat.available_channels(tr) and "Pres" in feat.available_channels(tr)
    ch = feat.compute_channels(tr, feat.FeatureDefinition().for_channels(feat.available_channels(tr)))
    assert ch.data.shape[0] == len(ch.rows)


def test_mixed_sets_use_common_channels_never_zeros():
    a = LabelledTrace(make_trace(name="a"), [LabelSegment("a", 1, 10, "NW")], "g1", "x")
    b = LabelledTrace(make_trace(mag=False, name="b"), [LabelSegment("b", 1, 10, "US")], "g2", "x")
    channels, kept, notes = choose_channels([a, b])
    assert "Mag" not in channels and len(kept) == 2 and "Mag" in notes[0]
    _, kept, notes_explicit = choose_channels([a, b], ["Acc", "Mag"])
    assert [lt.trace.name for lt in kept] == ["a"] and "b: left out" in notes_explicit[0]
    S = build_samples([a, b])
    assert len(S.columns) == S.X.shape[1] == 10 * len(channels) and np.isfinite(S.X).all()
    assert S.mean_durations() == {"US": pytest.approx(1.5), "NW": pytest.approx(1.5)}


def test_segment_windows_policy():
    segs = [LabelSegment("t", 0, 4.6, "NW"), LabelSegment("t", 5, 6.8, "Co"), LabelSegment("t", 7, 8, "US")]
    w = feat.segment_windows(segs)
    assert list(w["label"]) == ["NW", "NW", "NW", "Co"]  # 3 × 1.5 s, one variable Co, US too short
    assert w["t_end"][3] - w["t_start"][3] == pytest.approx(1.8)
    assert feat.TABLE7_WINDOWS["EU"] == 1.0 and feat.DEFAULT_WINDOWS["EU"] == 1.5


def test_drop_constant_and_duplicates():
    rng = np.random.default_rng(0)
    a = rng.normal(size=50)
    X = np.column_stack([a, np.ones(50), a, np.abs(a), a.copy()])
    sel = DropConstantDuplicates().fit(X)
    assert sel.get_support().tolist() == [True, False, False, True, False]


def test_fisher_score_known_answer_and_median_rule():
    X = np.array([[0.0, 1.0], [2.0, 5.0], [10.0, 1.0], [12.0, 5.0]])
    y = np.array(["a", "a", "b", "b"])
    # feature 0: class means 1, 11, overall 6 → I_B = 25, I_W = 1 → 25; feature 1: I_B = 0
    np.testing.assert_allclose(fisher_scores(X, y), [25.0, 0.0])
    rng = np.random.default_rng(1)
    y = np.repeat(["a", "b"], 100)
    X = np.column_stack([np.where(y == "a", 0, 5) + rng.normal(size=200), rng.normal(size=(200, 3))])
    assert FisherSelector().fit(X, y).get_support()[0]


def test_pca_selector_prunes_correlated_features():
    rng = np.random.default_rng(2)
    a, b = rng.normal(size=300), rng.normal(size=300)
    X = np.column_stack([a, a + 0.01 * rng.normal(size=300), b, rng.normal(size=300) * 0.01 + b])
    support = PCASelector(variance=0.95, loading_threshold=0.3).fit(X).get_support()
    assert support[:2].sum() == 1 and support[2:].sum() == 1


def test_scores_known_confusion():
    y_true = ["NW"] * 4 + ["US"] * 2 + ["EU", "ED"]
    y_pred = ["NW", "NW", "NW", "US", "US", "NW", "ED", "ED"]
    s = score(y_true, y_pred)
    assert s.classes == ["US", "NW", "EU", "ED"]
    assert s.confusion[s.classes.index("NW"), s.classes.index("US")] == 1  # rows predicted, columns true
    assert s.oa == pytest.approx(5 / 8)
    assert s.sensitivity == {"US": 0.5, "NW": 0.75, "EU": 0.0, "ED": 1.0}
    assert s.precision["ED"] == 0.5 and s.precision["EU"] is None  # EU never predicted: ND
    assert s.mavg_sensitivity == 0.0 and s.mavg_precision is None
    m = score(merge_classes(y_true), merge_classes(y_pred))
    assert m.sensitivity["E"] == 1.0 and m.precision["E"] == 1.0
    s2 = score(["a", "a", "b"], ["a", "b", "b"])
    assert s2.mavg_sensitivity == pytest.approx(np.sqrt(0.5 * 1.0))
    assert s2.mavg_precision == pytest.approx(np.sqrt(1.0 * 0.5))


def test_labels_csv_roundtrip_and_errors(tmp_path):
    segs = [LabelSegment("w1", 0.0, 2.5, "NW"), LabelSegment("w1", 2.5, 4.0, "Do_Entry", True, "simulator")]
    path = tmp_path / "labels.csv"
    write_labels_csv(segs, path)
    back = read_labels_csv(path)
    assert [(s.trace_id, s.t_start, s.t_end, s.label, s.simulated) for s in back] == \
        [("w1", 0.0, 2.5, "NW", False), ("w1", 2.5, 4.0, "Do_Entry", True)]
    bad = tmp_path / "bad.csv"
    bad.write_text("trace_id,t_start,t_end,class\nw,0,1,NW\nw,1,2,Walk\n")
    with pytest.raises(InputError, match="line 3.*'class' is 'Walk'"):
        read_labels_csv(bad)
    bad.write_text("trace_id,t_start,t_end,class\nw,3,1,NW\n")
    with pytest.raises(InputError, match="line 2.*t_end > t_start"):
        read_labels_csv(bad)
    bad.write_text("trace,start\n")
    with pytest.raises(InputError, match="missing column"):
        read_labels_csv(bad)


def test_resolve_overlaps_cuts_the_longer_segment():
    segs = [LabelSegment("t", 0, 10, "US"), LabelSegment("t", 4, 6, "Co")]
    out = resolve_overlaps(segs)
    assert [s.label for s in out] == ["US", "Co", "US"]
    assert out[1].t_start == pytest.approx(4.0) and out[1].t_end == pytest.approx(6.0, abs=0.06)


def _walk_trace(points_speed_level, pressure=None, rate=10.0):
    """A reference walking through (x, y, level) waypoints at the given speeds, plus stops."""
    ts, xs, ys, ls = [0.0], [points_speed_level[0][0]], [points_speed_level[0][1]], [points_speed_level[0][3]]
    for x, y, speed, level in points_speed_level[1:]:
        d = np.hypot(x - xs[-1], y - ys[-1])
        ts.append(ts[-1] + (d / speed if speed > 0 else 5.0))
        xs.append(x)
        ys.append(y)
        ls.append(level)
    t = np.arange(0, ts[-1], 1 / rate)
    ref = Reference(t=t, x=np.interp(t, ts, xs), y=np.interp(t, ts, ys),
                    level=np.array(ls, float)[np.clip(np.searchsorted(ts, t, side="right") - 1, 0, None)],
                    crs="EPSG:32632")
    tr = Trace(name="walk", source="constructed", reference=ref)
    if pressure is not None:
        tr.pressure = SensorSeries(t, pressure(t), "hPa")
    return tr, np.array(ts)


def test_derive_labels_corner_stop_door_and_undecided():
    # outside → through a door into a building → corner → stop; then out through a wall
    x0, y0 = 500000.0, 5000000.0
    pts = [(x0, y0, 0, 0), (x0 + 20, y0, 1.2, 0), (x0 + 20, y0 + 20, 1.2, 0), (x0 + 20, y0 + 20, 0, 0),
           (x0 + 20, y0 + 40, 1.2, 0)]
    tr, ts = _walk_trace(pts)
    building = box(x0 + 10, y0 - 5, x0 + 30, y0 + 30)
    door = Point(x0 + 10, y0)
    segs, report = derive_labels(tr, [building], [door])
    labels = {s.label for s in segs}
    assert {"NW", "Co", "Static", "Do_Entry"} <= labels
    entry = next(s for s in segs if s.label == "Do_Entry")
    t_door = ts[0] + 10 / 1.2
    assert entry.t_start < t_door < entry.t_end and entry.duration == pytest.approx(3.5, abs=0.2)
    co = next(s for s in segs if s.label == "Co")
    assert co.t_start < ts[1] < co.t_end
    stop = next(s for s in segs if s.label == "Static")
    assert stop.t_start <= ts[2] + 0.6 and stop.t_end >= ts[3] - 0.6
    assert any("away from any door" in r for _, _, r in report.undecided)  # the exit through the wall
    assert report.counts["Do_Entry"][0] == 1 and "Do_Exit" not in report.counts


@pytest.mark.parametrize("vertical_speed, horizontal, expected", [(0.35, True, "US"), (1.5, False, "EU")])
def test_derive_labels_stairs_versus_lift(vertical_speed, horizontal, expected):
    x0, y0 = 500000.0, 5000000.0
    climb = 4.0 / vertical_speed
    second = (x0 + 10 + (climb * 0.6 if horizontal else 0.0), y0, 0.6 if horizontal else 0.0, 1)
    pts = [(x0, y0, 0, 0), (x0 + 10, y0, 1.2, 0), second, (second[0] + 10, y0, 1.2, 1)]
    t_start = 10 / 1.2

    def pressure(t):  # 0.12 hPa per metre of height, climbing between t_start and t_start + climb
        return 1000.0 - 0.12 * vertical_speed * np.clip(t - t_start, 0, climb)

    tr, _ = _walk_trace(pts, pressure)
    if not horizontal:  # a lift: the reference waits in place during the ride
        tr, _ = _walk_trace([(x0, y0, 0, 0), (x0 + 10, y0, 1.2, 0), (x0 + 10, y0, 0, 1), (x0 + 10, y0, 0, 1),
                             (x0 + 20, y0, 1.2, 1)], pressure)
    segs, report = derive_labels(tr)
    found = [s for s in segs if s.label == expected]
    assert len(found) == 1, report.summary()
    assert found[0].t_start == pytest.approx(t_start, abs=1.5)
    assert found[0].t_end == pytest.approx(t_start + climb, abs=1.5)


def test_derive_labels_needs_a_reference():
    with pytest.raises(InputError, match="no reference"):
        derive_labels(make_trace())


def test_derive_labels_reprojects_a_geographic_map():
    tr, ts = _walk_trace([(500000.0, 5000000.0, 0, 0), (500030.0, 5000000.0, 1.2, 0)])
    from pyproj import Transformer

    to_geo = Transformer.from_crs("EPSG:32632", "EPSG:4326", always_xy=True)
    building = shapely.transform(box(500010, 4999990, 500040, 5000010),
                                 lambda xy: np.column_stack(to_geo.transform(xy[:, 0], xy[:, 1])))
    door = shapely.transform(Point(500010, 5000000),
                             lambda xy: np.column_stack(to_geo.transform(xy[:, 0], xy[:, 1])))
    segs, _ = derive_labels(tr, [building], [door], map_crs="EPSG:4326")
    assert any(s.label == "Do_Entry" for s in segs)
