"""Grouped validation (folds hold out whole phones / users / days / recordings), augmentation and the
attitude channels, on small constructed traces (seconds)."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from pednav.core.errors import InputError
from pednav.core.motion import descriptors as feat
from pednav.core.motion.classifiers import make_pipeline
from pednav.core.motion.datasets import LabelledTrace
from pednav.core.motion.labels import LabelSegment
from pednav.core.motion.samples import build_samples
from pednav.core.motion.training import augment
from pednav.core.motion.validation import cross_validate, cv_groups
from pednav.core.traces.model import SensorSeries, Trace

RATE = 50.0


def walk(name, f_step, amp, duration=12.0, seed=0, tilt=None):
    """Acc = g + amp·sin(2π f t) along the vertical (plus noise), a slow yaw rate; ``tilt`` turns the phone."""
    rng = np.random.default_rng(seed)
    t = np.arange(0, duration, 1 / RATE)
    acc = np.column_stack([0.3 * np.sin(2 * np.pi * f_step / 2 * t), 0.2 * np.cos(2 * np.pi * f_step * t),
                           9.81 + amp * np.sin(2 * np.pi * f_step * t)]) + rng.normal(0, 0.05, (len(t), 3))
    gyro = np.column_stack([0.05 * np.sin(t), 0.02 * np.cos(t), 0.2 + 0.1 * np.sin(0.5 * t)])
    if tilt is not None:
        acc, gyro = acc @ tilt.T, gyro @ tilt.T
    return Trace(name=name, source="constructed", acc=SensorSeries(t, acc, "m/s2"),
                 gyro=SensorSeries(t, gyro, "rad/s"))


def labelled(name, label, keys, seed):
    f, amp = {"NW": (2.0, 2.0), "US": (1.6, 3.0), "Static": (0.5, 0.05)}[label]
    return LabelledTrace(walk(name, f, amp, seed=seed), [LabelSegment(name, 0.5, 11.5, label)], f"trace:{name}",
                         "constructed", dict(keys, recording=name))


def users_and_days(with_days=True):
    """Three users, each recorded on two days, every class by every user: 18 recordings."""
    out = []
    for u in range(3):
        for d in range(2):
            for label in ("NW", "US", "Static"):
                keys = {"user": f"u{u}"}
                if with_days:
                    keys["day"] = f"2024-01-0{d + 1 + 2 * u}"
                out.append(labelled(f"u{u}d{d}{label}", label, keys, seed=len(out)))
    return out


def test_auto_grouping_picks_user_when_the_data_says_it_and_never_splits_a_user():
    S = build_samples(users_and_days())
    groups, used, note = cv_groups(S)
    assert used == "user" and len(set(groups)) == 3 and "user" in note
    res = cross_validate(make_pipeline("FS", "RF", 0, 20), S)
    assert res.grouping == "user" and len(res.folds) == 3  # leave-one-user-out
    users = np.array([name[:2] for name in S.trace_ids])
    for fold in res.folds:
        held = {g.split("=")[-1] for g in fold.groups}
        assert len(held) == 1
        assert fold.n == int((users == held.pop()).sum())  # the fold tests every window of its user, no other
    assert sum(f.n for f in res.folds) == len(S) and all(p is not None for p in res.pred)


def test_auto_grouping_picks_day_when_users_are_not_said_and_refuses_a_class_in_one_group():
    data = users_and_days()
    for lt in data:
        del lt.keys["user"]
    assert cv_groups(build_samples(data))[1] == "day"  # 6 days, every class on every day
    # one phone for all: a single group, refused; the days are used
    for lt in data:
        lt.keys["phone"] = "phoneA"
    groups, used, note = cv_groups(build_samples(data))
    assert used == "day" and "phone: 1 group(s)" in note
    # US recorded by user u0 only: leaving u0 out would test US on a model that never saw it
    data = [lt for lt in users_and_days() if lt.segments[0].label != "US" or lt.keys["user"] == "u0"]
    groups, used, note = cv_groups(build_samples(data))
    assert used == "day" and "class(es) US in one group only" in note


def test_a_chosen_grouping_falls_back_to_the_recording_where_the_data_does_not_say_it():
    data = users_and_days(with_days=False)
    data[0].keys.pop("user")
    S = build_samples(data)
    groups = cv_groups(S, "user")[0]
    assert set(groups[S.trace_ids == data[0].trace.name]) == {"constructed:recording=u0d0NW"}
    assert len(set(groups)) == 4
    with pytest.raises(InputError, match="unknown grouping 'building'"):
        cv_groups(S, "building")


def test_augmentation_is_seeded_preserves_labels_and_stays_in_its_group():
    data = users_and_days()[:3]
    a, b, c = augment(data, 2, seed=4), augment(data, 2, seed=4), augment(data, 2, seed=5)
    assert len(a) == 6
    for x, y in zip(a, b):
        np.testing.assert_array_equal(x.trace.acc.values, y.trace.acc.values)
    assert not np.allclose(a[0].trace.acc.values[:100], c[0].trace.acc.values[:100])
    for lt, orig in zip(a, np.repeat(data, 2)):
        assert [s.label for s in lt.segments] == [s.label for s in orig.segments]
        stretch = lt.segments[0].t_end / orig.segments[0].t_end
        assert abs(stretch - 1) <= 0.03 and lt.segments[0].t_start == pytest.approx(0.5 * stretch)
        assert lt.trace.acc.rate in (pytest.approx(50.0, rel=1e-6), pytest.approx(100.0, rel=1e-6),
                                     pytest.approx(200.0, rel=1e-6))
        # a turned phone: the axes differ, the norm (what the phone feels) stays within the ±5 % gain
        ratio = np.median(np.linalg.norm(lt.trace.acc.values, axis=1)) / np.median(
            np.linalg.norm(orig.trace.acc.values, axis=1))
        assert abs(ratio - 1) <= 0.06
        assert lt.group_labels()["recording"] == orig.group_labels()["recording"] and lt.keys["augmented"]
    assert data[0].trace.name == "u0d0NW" and "augmented" not in data[0].keys  # inputs untouched


def test_augmented_copies_are_trained_on_never_tested():
    data = users_and_days()
    S = build_samples(data + augment(data, 1, seed=0))
    res = cross_validate(make_pipeline("FS", "RF", 0, 20), S)
    copies = np.char.find(S.trace_ids.astype(str), "~aug") >= 0
    assert copies.any() and not res.tested[copies].any() and res.tested[~copies].all()
    assert sum(f.n for f in res.folds) == int((~copies).sum()) and res.grouping == "user"


def test_attitude_channels_are_unchanged_by_a_rotated_phone():
    definition = feat.FeatureDefinition().for_channels(["Acc", "Gyro", *feat.ATTITUDE_CHANNELS])
    tilt = Rotation.from_euler("xyz", [35, -80, 150], degrees=True).as_matrix()
    starts = np.array([1.0, 4.0, 8.0])
    X = [feat.window_features(feat.compute_channels(walk("w", 2.0, 2.0, tilt=m), definition), starts,
                              starts + 1.5)[0] for m in (None, tilt)]
    col = {c: i for i, c in enumerate(definition.columns())}
    np.testing.assert_allclose(X[1], X[0], rtol=1e-6, atol=1e-8)
    # and they mean what they say: the vertical carries the step's 2 m/s² sine, the turn rate 0.2 rad/s
    assert X[0][:, col["AccVert_Var"]] == pytest.approx(2.0, rel=0.1)
    assert np.all(X[0][:, col["AccHor_Moy"]] < 0.5)
    assert X[0][:, col["GyroVert_Moy"]] == pytest.approx([0.2] * 3, abs=0.1)
    S = build_samples(users_and_days()[:3], ["Acc", "AccVert", "GyroVert"])  # asked for by name
    assert S.columns[10:12] == ["AccVert_RMS", "AccVert_Var"] and len(S.columns) == 30 and np.isfinite(S.X).all()
    # the phone's own axes are not (the z axis of the turned phone is not the vertical)
    assert not np.allclose(walk("w", 2.0, 2.0, tilt=tilt).acc.values[:, 2].mean(), 9.81, atol=1.0)


def test_train_model_reports_the_grouping_and_the_fold_spread():
    from pednav.core.motion.training import train_model

    model, evs, S, _, report = train_model(users_and_days(), None, "FS", "RF", selectors=["FS"],
                                           classifiers=["RF"], n_trees=20)
    assert model.meta["cv_grouping"] == "user" and model.meta["cv_groups"] == 3
    ev = evs[0]
    assert ev.grouping == "user" and len(ev.folds) == 3
    lo, hi = ev.fold_spread()
    assert lo == min(f.oa for f in ev.folds) and lo <= ev.cv["classes"].oa <= hi
    assert "cross-validation grouped by user: 3 groups" in report and "min fold OA" in report
    assert "user=u0" in report
