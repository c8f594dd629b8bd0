"""PDR building blocks on constructed signals with known answers."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from pednav.core.errors import InputError
from pednav.core.pdr import PdrParams, run_pdr
from pednav.core.pdr.attitude import heading_filter
from pednav.core.pdr.steps import detect_steps, step_frequency, step_length
from pednav.core.pdr.vertical import smooth_height, vertical_segments
from pednav.core.traces.model import SensorSeries, Trace

FS = 100.0
P = PdrParams()


def _walk_norm(step_times, duration, rng, amp=2.5, noise=0.15, bounce=True):
    """Acceleration norm: a bounce at the step rate (peaks at the steps) plus a heel-strike impact."""
    t = np.arange(0, duration, 1 / FS)
    x = np.full(len(t), 9.81)
    step_times = np.sort(step_times)
    if bounce:
        walking = np.zeros(len(t), bool)
        for a, b in zip(step_times[:-1], step_times[1:]):
            walking |= (t >= a) & (t <= b) & (b - a < 1.0)
        x += np.where(walking, amp * 0.5 * np.cos(2 * np.pi * np.interp(t, step_times, np.arange(len(step_times)))),
                      0.0)
    for ts in step_times:
        x += amp * np.exp(-0.5 * ((t - ts) / 0.05) ** 2) - amp / 3 * np.exp(-0.5 * ((t - ts) / 0.15) ** 2)
    return t, x + noise * rng.standard_normal(len(t))


def test_steps_counted_and_none_while_still():
    rng = np.random.default_rng(0)
    steps = np.concatenate([5 + np.arange(40) / 1.8, 40 + np.arange(30) / 2.1])  # still 0–5 s and 27–40 s
    t, x = _walk_norm(steps, 60.0, rng)
    idx = detect_steps(x, FS, P)
    assert len(idx) == 70
    assert np.max(np.abs(t[idx] - steps)) < 0.05
    assert not np.any((t[idx] < 4.5) | ((t[idx] > 27.5) & (t[idx] < 39.5)))


def test_min_step_period_merges_double_peaks():
    rng = np.random.default_rng(1)
    steps = 2 + np.arange(20) / 1.6
    t, x = _walk_norm(np.concatenate([steps, steps + 0.12]), 16.0, rng, bounce=False)
    assert len(detect_steps(x, FS, P)) == 20


def test_step_frequency_spectral():
    rng = np.random.default_rng(2)
    steps = np.concatenate([np.arange(0, 30, 1 / 1.6), 30 + np.arange(0, 30, 1 / 2.0)])
    t, x = _walk_norm(steps, 60.0, rng)
    f = step_frequency(x, FS, np.array([10.0, 20.0, 45.0, 55.0]), P)
    assert f[:2] == pytest.approx([1.6, 1.6], abs=0.05)
    assert f[2:] == pytest.approx([2.0, 2.0], abs=0.05)


def test_step_length_model():
    assert step_length(1.8, 1.75, 0.2, 0.1, 0.05) == pytest.approx(1.75 * (0.36 + 0.1) + 0.05)
    assert step_length([0.0, 10.0], 1.75, 0.2, 0.1, 0.0).tolist() == [pytest.approx(0.175), 1.6]


def _device(yaw_deg, pitch_deg, n, field=(0.0, 20.0, -44.0)):
    """Specific force and magnetic field seen by a phone with yaw (clockwise from north) and pitch."""
    rot = Rotation.from_euler("ZXY", np.column_stack([-np.radians(yaw_deg) * np.ones(n),
                                                      np.radians(pitch_deg) * np.ones(n), np.zeros(n)]))
    acc = rot.inv().apply(np.tile([0, 0, 9.81], (n, 1)))
    mag = rot.inv().apply(np.tile(field, (n, 1)))
    return rot, acc, mag


@pytest.mark.parametrize("yaw,pitch", [(90.0, 30.0), (200.0, 10.0), (315.0, 75.0)])
def test_heading_from_magnetometer(yaw, pitch):
    _, acc, mag = _device(yaw, pitch, 2000)
    out = heading_filter(acc, np.zeros_like(acc), mag, FS, P, quaternions=True)
    assert np.degrees(np.angle(np.exp(1j * (out["theta"][1000] - np.radians(yaw))))) == pytest.approx(0, abs=0.5)
    assert out["absolute"] and out["quat"].shape == (2000, 4)


def test_gyro_turn_is_followed_and_disturbed_field_rejected():
    n = 6000
    yaw = np.where(np.arange(n) < 3000, 0.0, np.minimum((np.arange(n) - 3000) / FS * 45.0, 90.0))  # 90° in 2 s
    rot = Rotation.from_euler("ZXY", np.column_stack([-np.radians(yaw), np.full(n, 0.5), np.zeros(n)]))
    acc = rot.inv().apply(np.tile([0, 0, 9.81], (n, 1)))
    field = np.tile([0.0, 20.0, -44.0], (n, 1))
    field[4000:5000] += [30.0, 0.0, 0.0]  # an indoor disturbance: norm and dip change
    mag = rot.inv().apply(field)
    rel = (rot[:-1].inv() * rot[1:]).as_rotvec() * FS
    gyro = np.vstack([rel, rel[-1:]])
    out = heading_filter(acc, gyro, mag, FS, P)
    theta = np.degrees(np.unwrap(out["theta"]))
    assert theta[2000] == pytest.approx(0.0, abs=1.0)
    assert theta[4500] == pytest.approx(90.0, abs=1.5)  # the disturbed field does not pull it
    assert not out["mag_ok"][4200:4800].any()


def test_stairs_and_elevator_from_pressure():
    t = np.arange(0, 120, 0.1)
    z = np.interp(t, [0, 20, 35, 60, 64, 90, 100], [0, 0, 4.0, 4.0, 8.0, 8.0, 8.0])  # stairs 0.27 m/s, lift 1 m/s
    p = 1013.25 * (1 - z / 44330) ** 5.255 + 0.01 * np.random.default_rng(3).standard_normal(len(t))
    tg, h, v = smooth_height(t, p, P)
    segs = vertical_segments(tg, h, v, P)
    assert [s["mode"] for s in segs] == ["stairs", "elevator"]
    assert [s["levels"] for s in segs] == [1, 1]
    assert segs[0]["t_change"] == pytest.approx(27.5, abs=1.5)


def _acc_only_trace(seconds=30.0):
    rng = np.random.default_rng(4)
    steps = 3 + np.arange(0, seconds - 5, 1 / 1.8)
    t, x = _walk_norm(steps, seconds, rng)
    acc = np.column_stack([0.05 * rng.standard_normal(len(t)), 0.05 * rng.standard_normal(len(t)), x])
    return Trace("synthetic", "test", acc=SensorSeries(t, acc, "m/s²")), steps


def test_run_pdr_without_gyro_mag_or_positions():
    trace, steps = _acc_only_trace()
    out = run_pdr(trace, 1.75)
    assert len(out) == len(steps)
    assert np.all(out.heading == 0) and not out.meta["heading_absolute"]
    assert np.all(np.isnan(out.height)) and np.all(out.level_change == 0)
    expected = 1.75 * (P.a * 1.8 + P.b) + P.c
    assert np.median(out.length) == pytest.approx(expected, rel=0.03)


def test_run_pdr_rejects_bad_input():
    trace, _ = _acc_only_trace()
    with pytest.raises(InputError, match="height"):
        run_pdr(trace, 17.5)
    with pytest.raises(InputError, match="accelerometer"):
        run_pdr(Trace("empty", "test"), 1.75)
    with pytest.raises(InputError, match="unknown PDR parameter"):
        P.with_(alpha=1)
