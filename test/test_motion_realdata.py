"""Motion recognition on the real labelled sets and labels derived from a real walk (../shared/data)."""

import numpy as np
import pytest

from pednav.core.motion import datasets
from pednav.core.motion.descriptors import available_channels
from pednav.core.motion.training import train_model

pytestmark = pytest.mark.realdata


@pytest.fixture(scope="module")
def iphone(data_dir):
    return datasets.read_iphone_coremotion(data_dir / "iphone-coremotion-change-floor")


@pytest.fixture(scope="module")
def galaxy(data_dir):
    return datasets.read_galaxy_har(data_dir / "galaxy-s8-har-walk-stairs")


def test_iphone_reader_quirks(iphone):
    assert len(iphone) == 80
    counts = datasets.class_counts(iphone)["iphone-coremotion"]
    assert {c: n for c, (n, _) in counts.items()} == {"US": 13, "DS": 11, "Static": 11, "EU": 27, "ED": 18}
    lt = iphone[0]
    tr = lt.trace
    assert available_channels(tr) == ("Acc", "Gyro", "Pres", "Grad_Pres", "AccUpEnv", "Grad_AccUpEnv")  # no mag
    assert tr.acc.rate == pytest.approx(50, abs=0.5)
    assert any(i.kind == "stale" for i in tr.issues)
    # the stale first second is gone and only the barometer's own ~1 Hz updates are kept
    assert tr.pressure.t[0] >= 0.9 and 0.5 < np.median(np.diff(tr.pressure.t)) < 1.5
    assert lt.segments[0].t_start == pytest.approx(tr.pressure.t[0])
    # acceleration rebuilt with gravity: the norm averages 1 g
    assert np.mean(np.linalg.norm(tr.acc.values, axis=1)) == pytest.approx(9.81, abs=0.4)
    up = [x for x in iphone if x.segments[0].label == "EU"]
    dh = [x.trace.pressure.values[0] - x.trace.pressure.values[-1] for x in up]
    assert np.median(dh) > 0.5  # hPa: the lift goes up ~6 m


def test_galaxy_reader_quirks(galaxy):
    assert len(galaxy) == 10
    exp5 = next(lt for lt in galaxy if lt.trace.name == "galaxy_exp05_user03")
    assert any("past the file" in i.message for i in exp5.trace.issues)
    assert exp5.segments[-1].t_end == pytest.approx(16621 / datasets.GALAXY_RATE)
    assert available_channels(exp5.trace) == ("Acc", "Gyro", "AccUpEnv", "Grad_AccUpEnv")
    assert {s.label for lt in galaxy for s in lt.segments} == {"NW", "US", "DS", "Static"}
    assert len({lt.group for lt in galaxy}) == 6


def test_vertical_classes_on_unseen_iphone_sessions(iphone):
    """RF-MI (50 trees here; 500 by default) with the barometer, validated on later sessions."""
    train = [lt for lt in iphone if lt.group < "iphone:2022-09-28"]
    val = [lt for lt in iphone if lt.group >= "iphone:2022-09-28"]
    model, evs, S, V, _ = train_model(train, val, "MI", "RF", selectors=["MI"], classifiers=["RF"], n_trees=50)
    assert "Pres" in model.channels and not S.simulated.any()
    v = evs[0].validation
    assert v["classes"].oa > 0.85 and v["merged"].oa > 0.9
    assert v["merged"].precision["E"] > 0.9


def test_labels_derived_from_the_hcu_walk(data_dir):
    from pednav.core.motion.labels import derive_labels
    from pednav.core.traces import load_trace

    root = data_dir / "ipin21data-hcu-hamburg"
    trace = load_trace(root / "SensorLog" / "Zero2fourExperiment")  # waypoint reference
    segs, report = derive_labels(trace)
    found = {s.label for s in segs}
    assert {"NW", "Co", "US", "EU", "Static"} <= found
    us = next(s for s in segs if s.label == "US")
    eu = next(s for s in segs if s.label == "EU")
    # the barometer: 0.6 hPa over ~15 s (stairs), then 1.6 hPa in ~10 s at an unchanged XY (lift)
    assert 10 < us.duration < 25 and 8 < eu.duration < 20 and us.t_end < eu.t_start
    assert report.counts["EU"][0] == 1 and report.counts["US"][0] == 1
