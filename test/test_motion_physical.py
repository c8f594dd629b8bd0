"""Physical channels (Vert, Step, Turn): phone-invariant evidence, the vertical mirror, leave-one-dataset-out."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation
from sklearn.base import BaseEstimator, ClassifierMixin

from pednav.core.motion import descriptors as feat
from pednav.core.motion.datasets import LabelledTrace
from pednav.core.motion.labels import LabelSegment
from pednav.core.motion.samples import build_samples
from pednav.core.motion.training import mirror_vertical
from pednav.core.motion.validation import leave_one_dataset_out
from pednav.core.traces.model import SensorSeries, Trace

RATE = 100.0
PHYSICAL = feat.FeatureDefinition().for_channels(feat.PHYSICAL_CHANNELS)
COL = {c: i for i, c in enumerate(PHYSICAL.columns())}


def phone(duration=20.0, cadence=1.8, amp=2.0, gain=1.0, tilt=None, pressure=None, seed=0, name="t"):
    """A walker (acc norm g + amp·sin(2π cadence t) + noise, turning at 0.3 rad/s about the vertical) seen
    by a phone of sensor ``gain`` held turned by ``tilt`` (a rotation matrix); pressure 1000 hPa or given."""
    rng = np.random.default_rng(seed)
    t = np.arange(0, duration, 1 / RATE)
    acc = np.zeros((len(t), 3))
    acc[:, 2] = 9.81 + amp * np.sin(2 * np.pi * cadence * t) + 0.3 * rng.standard_normal(len(t))
    gyro = np.tile([0.0, 0.0, 0.3], (len(t), 1))
    if tilt is not None:
        acc, gyro = acc @ tilt.T, gyro @ tilt.T
    p = np.full(len(t), 1000.0) if pressure is None else pressure(t)
    return Trace(name=name, source="constructed", acc=SensorSeries(t, gain * acc, "m/s2"),
                 gyro=SensorSeries(t, gyro, "rad/s"), pressure=SensorSeries(t, p, "hPa"))


def features(trace, starts, length=1.5):
    X, ok = feat.window_features(feat.compute_channels(trace, PHYSICAL), starts, starts + length)
    assert ok.all() and np.isfinite(X).all()
    return X


def test_cadence_is_unchanged_by_a_gain_x3_and_a_rotated_phone():
    starts = np.array([1.0, 5.0, 9.5, 17.0])
    tilt = Rotation.from_euler("xyz", [35, -80, 150], degrees=True).as_matrix()
    step = [COL["Step_Freq"], COL["Step_Period"], COL["Step_Conc"]]
    base = features(phone(), starts)[:, step]
    for other in (phone(gain=3.0), phone(tilt=tilt), phone(gain=3.0, tilt=tilt)):
        np.testing.assert_allclose(features(other, starts)[:, step], base, rtol=1e-6, atol=1e-9)
    # and it means what it says: 1.8 Hz steps, a periodic signal concentrated at its cadence
    assert base[:, 0] == pytest.approx(1.8, abs=0.1)
    assert np.all(base[:, 1] > 0.85) and np.all(base[:, 2] > 0.7)
    # a fidgeting "stay": as vigorous (acc variance 2.7 m²/s⁴) but aperiodic, whatever its amplitude
    rng = np.random.default_rng(1)
    fidget = phone(amp=0.0)
    fidget.acc.values[:, 2] += np.sqrt(2.7) * rng.standard_normal(len(fidget.acc.t))
    X = features(fidget, starts)
    assert np.all(X[:, COL["Step_Period"]] < 0.3)
    # the turn rate about the vertical is the phone's too, however it is held: 0.3 rad/s
    assert features(phone(tilt=tilt), starts)[:, COL["Turn_Rate"]] == pytest.approx(np.degrees(0.3), rel=1e-3)


def barometer(slope_hpa_s, noise_hpa=0.03, hold_s=1.0, seed=0):
    """Pressure 1000 hPa + slope·t with noise, held between ~1 Hz updates (as CMAltimeter gives it)."""
    rng = np.random.default_rng(seed)

    def pressure(t):
        held = np.floor(t / hold_s) * hold_s
        return 1000.0 + slope_hpa_s * held + noise_hpa * rng.standard_normal(len(t))
    return pressure


@pytest.mark.parametrize("slope", [-0.12, -0.03, 0.03, 0.12])
def test_vertical_speed_on_a_noisy_held_pressure_ramp(slope):
    """dh = −R T / (g p) dp: −0.12 hPa/s at 1000 hPa is +1.01 m/s (a lift going up), 0.03 is −0.25 m/s."""
    starts = np.arange(4.0, 40.0, 1.5)
    X = features(phone(duration=50.0, pressure=barometer(slope)), starts)
    expected = -slope * 8.4345  # m/hPa at 1000 hPa, 15 °C
    assert np.median(X[:, COL["Vert_Speed"]]) == pytest.approx(expected, rel=0.05)
    assert np.all(np.abs(X[:, COL["Vert_Speed"]] - expected) < 0.12)  # each window, not only the median
    assert X[:, COL["Vert_Dist"]] == pytest.approx(8.0 * expected, rel=0.1, abs=0.15)  # over 8 s
    flat = features(phone(duration=50.0, pressure=barometer(0.0)), starts)
    assert np.all(np.abs(flat[:, COL["Vert_Speed"]]) < 0.08)


def labelled(name, label, slope, dataset, group_key):
    tr = phone(duration=12.0, pressure=barometer(slope), name=name, cadence=0.0 if label in ("EU", "ED") else 1.8)
    return LabelledTrace(tr, [LabelSegment(name, 0.5, 11.5, label)], f"{dataset}:{name}", dataset,
                         {"recording": name, "phone": group_key})


def test_the_vertical_mirror_swaps_up_and_down_and_negates_the_vertical_speed():
    data = [labelled("lift", "EU", -0.1, "a", "p1"), labelled("walk", "NW", 0.0, "a", "p1")]
    copies = mirror_vertical(data)
    assert [c.segments[0].label for c in copies] == ["ED", "NW"]
    assert all(c.keys["augmented"] and c.group_labels()["recording"] == o.group_labels()["recording"]
               for c, o in zip(copies, data))
    assert data[0].segments[0].label == "EU" and "augmented" not in data[0].keys  # inputs untouched
    S = build_samples(data + copies, list(feat.PHYSICAL_CHANNELS))
    v = S.X[:, COL["Vert_Speed"]]
    up, down = v[S.y == "EU"], v[S.y == "ED"]
    assert np.median(up) == pytest.approx(0.84, rel=0.1)
    assert down == pytest.approx(-up, rel=2e-3)  # to 1/p: the mirrored pressure's own level


FITTED_ON = []  # module level: clone() deep-copies an estimator's parameters


class SpyClassifier(ClassifierMixin, BaseEstimator):
    """Predicts the majority class; records the traces it was fitted on (coded in the last column)."""

    def fit(self, X, y):
        FITTED_ON.append(X[:, -1].copy())
        values, counts = np.unique(y, return_counts=True)
        self.classes_, self.majority_ = values, values[np.argmax(counts)]
        return self

    def predict(self, X):
        return np.full(len(X), self.majority_, dtype=object)


def test_leave_one_dataset_out_never_fits_on_the_set_it_scores_nor_on_its_copies():
    data = [labelled(f"{d}{k}", lab, s, d, f"phone-{d}") for d in ("a", "b", "c")
            for k, (lab, s) in enumerate((("EU", -0.1), ("NW", 0.0), ("US", -0.03)))]
    data += mirror_vertical(data)
    S = build_samples(data, list(feat.PHYSICAL_CHANNELS))
    trace_code = {t: i for i, t in enumerate(sorted(set(S.trace_ids)))}
    S.X = np.column_stack([S.X, [trace_code[t] for t in S.trace_ids]])  # the spy reads the trace in the last column
    datasets = np.array([t[0] for t in S.trace_ids], dtype=object)  # a0~mirror belongs to a, like a0
    FITTED_ON.clear()
    pred, per_set = leave_one_dataset_out(SpyClassifier(), S, datasets)
    assert sorted(per_set) == ["a", "b", "c"] and len(FITTED_ON) == 3
    for d, fitted in zip(sorted(per_set), FITTED_ON):
        seen = {t for t, i in trace_code.items() if i in set(fitted.astype(int))}
        assert seen and not any(t.startswith(d) for t in seen)  # neither the set nor its mirrored copies
        assert any("~mirror" in t for t in seen)  # the other sets' copies are trained on
    copies = np.char.find(S.trace_ids.astype(str), "~mirror") >= 0
    assert all(p is None for p in pred[copies]) and all(p is not None for p in pred[~copies])  # never tested


def test_default_recipe_is_physical_with_a_barometer_and_table6_without():
    from pednav.core.motion.training import default_recipe

    data = [labelled("w", "NW", 0.0, "a", "p1")]
    assert default_recipe(data)[1:3] == (feat.PHYSICAL_CHANNELS + ("Mag", "Grad_Mag"), "SVM")
    assert build_samples(data, default_channels=default_recipe(data)[1]).definition.channels == \
        feat.PHYSICAL_CHANNELS  # no magnetometer here: Mag is left out, with a note
    no_baro = [LabelledTrace(Trace(name="g", source="c", acc=data[0].trace.acc, gyro=data[0].trace.gyro),
                             data[0].segments, "g", "g")]
    assert default_recipe(data + no_baro)[1:3] == (feat.CHANNELS, "RF")
    assert default_recipe(data, ["table6"])[:3] == (None, feat.CHANNELS, "RF")
    assert default_recipe(data, ["Vert", "Step"])[::2] == (["Vert", "Step"], "SVM")
    assert default_recipe(data, ["Vert", "Step", "Mag"])[2] == "SVM"
    assert default_recipe(data, ["Acc", "Vert"])[2] == "RF"


def test_a_feature_definition_written_before_the_physical_channels_reads_as_the_code_s():
    """Model files saved before this change have no vert_/step_ keys: they load with the code's values."""
    stored = feat.FeatureDefinition().to_dict()
    for key in ("vert_context_s", "vert_long_s", "step_context_s", "step_highpass_hz", "step_min_hz", "step_max_hz"):
        stored.pop(key)
    assert feat.FeatureDefinition.from_dict(stored) == feat.FeatureDefinition()
