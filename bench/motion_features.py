#!/usr/bin/env python3
"""Feature extraction throughput: the 8 channels × 10 descriptors over a 1-hour, 200 Hz trace.

The trace is built in memory (accelerometer with step impacts at ~1.8 Hz, gyroscope,
magnetometer, barometer with slow drift; not timed).  Timed: the channels (norms on a
uniform grid, zero-phase Butterworth, gradients), then the descriptors for the online
segmentation (windows of 1.5 s, 1.8 s and 3.5 s every 0.5 s, as pednav:detectpois and
the replay use) and for training-style windows (consecutive 1.5 s).

    .venv/bin/python bench/motion_features.py [--minutes 60] [--rate 200] [--hop 0.5]
"""

import argparse
import resource
import time

import _paths  # noqa: F401 - the bench bootstrap: pednav (this checkout) on sys.path
import numpy as np


def synthetic_trace(minutes, rate, seed=0):
    from pednav.core.traces.model import SensorSeries, Trace

    rng = np.random.default_rng(seed)
    t = np.arange(0, minutes * 60.0, 1.0 / rate)
    phase = 2 * np.pi * np.cumsum(1.8 + 0.2 * np.sin(2 * np.pi * t / 300.0)) / rate
    acc = np.column_stack([0.8 * np.sin(phase / 2), 0.5 * np.cos(phase), 9.81 + 2.5 * np.sin(phase)])
    acc += rng.normal(0, 0.2, acc.shape)
    gyro = np.column_stack([0.3 * np.sin(phase / 2), 0.2 * np.sin(phase), 0.1 + 0.05 * rng.normal(size=len(t))])
    mag = np.column_stack([20 + 3 * np.sin(2 * np.pi * t / 60), np.zeros(len(t)), 40 + rng.normal(0, 1, len(t))])
    baro_t = t[:: max(1, int(rate // 25))]
    pressure = 1000 + 0.05 * np.sin(2 * np.pi * baro_t / 600) + rng.normal(0, 0.01, len(baro_t))
    return Trace(name="bench", source="synthetic", acc=SensorSeries(t, acc, "m/s2"),
                 gyro=SensorSeries(t, gyro, "rad/s"), mag=SensorSeries(t, mag, "uT"),
                 pressure=SensorSeries(baro_t, pressure, "hPa"))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--minutes", type=float, default=60.0)
    ap.add_argument("--rate", type=float, default=200.0)
    ap.add_argument("--hop", type=float, default=0.5)
    args = ap.parse_args()
    from pednav.core.motion.descriptors import compute_channels, sliding_windows, window_features

    trace = synthetic_trace(args.minutes, args.rate)
    print(f"trace: {args.minutes:g} min at {args.rate:g} Hz = {len(trace.acc)} IMU samples, all 4 sensors")
    t0 = time.perf_counter()
    ch = compute_channels(trace)
    t1 = time.perf_counter()
    print(f"channels (8, on a {ch.rate:g} Hz grid): {t1 - t0:.2f} s")
    total = t1 - t0
    n_total = 0
    for length in (1.5, 1.8, 3.5):
        s, e = sliding_windows(ch.t0, ch.t_end, length, args.hop)
        t2 = time.perf_counter()
        X, ok = window_features(ch, s, e)
        dt = time.perf_counter() - t2
        total += dt
        n_total += len(s)
        print(f"online windows {length:g} s every {args.hop:g} s: {len(s)} windows × {X.shape[1]} features in "
              f"{dt:.2f} s ({ok.mean() * 100:.0f} % valid, finite: {bool(np.isfinite(X[ok]).all())})")
    print(f"online segmentation total (channels + {n_total} windows): {total:.2f} s")
    s, e = sliding_windows(ch.t0, ch.t_end, 1.5, 1.5)
    t3 = time.perf_counter()
    window_features(ch, s, e)
    print(f"training windows 1.5 s consecutive: {len(s)} windows in {time.perf_counter() - t3:.2f} s")
    print(f"peak memory (max RSS): {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} MB")


if __name__ == "__main__":
    main()
