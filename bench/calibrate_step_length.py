"""Calibrate the step-length model E. 15, s = h·(a·f + b) + c, on the real data.

For every pair of consecutive reference landmarks on one level and at least
3 m apart (IPIN 2023 POSI, Microsoft competition waypoints, HCU waypoints),
the straight distance D between them is modelled as the sum of the step
lengths detected in between: D = h·(a·Σf + b·n) with c = 0 (every walker's
height is unknown and taken as h = 1.75 m, so b and c cannot be told apart).
Least squares over all pairs gives {a, b}.  Prints the values and the
distance ratio (PDR / reference) per data set before and after.

    .venv/bin/python bench/calibrate_step_length.py
"""


import numpy as np
from _paths import DATA  # the bench bootstrap: pednav (this checkout) on sys.path

from pednav.core.pdr import PdrParams, run_pdr  # noqa: E402
from pednav.core.traces import load_trace  # noqa: E402

HEIGHT = 1.75
TRACES = [
    ("IPIN trial 01", "ipin2023-track3-nuremberg/logfiles/IPIN2023_T3_TrainingTrial01_repetition01.txt", {}),
    ("IPIN trial 51", "ipin2023-track3-nuremberg/logfiles/IPIN2023_T3_TrainingTrial51_repetition02.txt", {}),
    ("MS 57086", "indoor-location-competition-20-site1-F1/path_data_files/5dd9ef979191710006b57086.txt", {}),
    ("MS 57090", "indoor-location-competition-20-site1-F1/path_data_files/5dd9efa99191710006b57090.txt", {}),
    ("HCU Zero2four", "ipin21data-hcu-hamburg/SensorLog/Zero2fourExperiment", {}),
]


def pairs(trace, steps, min_distance=3.0):
    """(distance, n steps, sum of frequencies) per usable landmark pair."""
    ref = trace.reference
    x, y, _ = ref.to_metric()
    out = []
    for i in range(len(ref) - 1):
        d = float(np.hypot(x[i + 1] - x[i], y[i + 1] - y[i]))
        if d < min_distance or ref.level[i] != ref.level[i + 1]:
            continue
        m = (steps.t > ref.t[i]) & (steps.t <= ref.t[i + 1])
        if m.sum() >= 3:
            out.append((d, int(m.sum()), float(steps.frequency[m].sum())))
    return out


def main():
    rows, per_set = [], {}
    for name, rel, opts in TRACES:
        trace = load_trace(DATA / rel, **opts)
        steps = run_pdr(trace, HEIGHT, PdrParams())
        p = pairs(trace, steps)
        per_set[name] = np.asarray(p)
        rows += p
    a_mat = np.asarray([[HEIGHT * f, HEIGHT * n] for _, n, f in rows])
    dist = np.asarray([d for d, _, _ in rows])
    (a, b), *_ = np.linalg.lstsq(a_mat, dist, rcond=None)
    default = PdrParams()
    print(f"{len(rows)} landmark pairs; fitted a = {a:.4f}, b = {b:.4f}, c = 0 "
          f"(defaults in PdrParams: a = {default.a}, b = {default.b}, c = {default.c})")
    for name, p in per_set.items():
        if not len(p):
            continue
        d, n, f = p[:, 0], p[:, 1], p[:, 2]
        fitted = HEIGHT * (a * f + b * n)
        used = HEIGHT * (default.a * f + default.b * n) + default.c * n
        print(f"  {name:14s} pairs {len(p):2d}  reference {d.sum():6.1f} m  fitted {fitted.sum():6.1f} m "
              f"(ratio {fitted.sum() / d.sum():.3f})  defaults {used.sum():6.1f} m; mean step frequency "
              f"{f.sum() / n.sum():.2f} Hz, reference step length {d.sum() / n.sum():.3f} m")


if __name__ == "__main__":
    main()
