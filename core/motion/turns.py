"""Turns of the PDR heading as corner (``Co``) events, and turns of a reference track (their ground truth).

The PDR step headings are gyro-integrated (the magnetometer only corrects them over minutes), so they
drift slowly and are noisy from step to step, but a corner turns them fast.  :func:`detect_turns`:

1. the unwrapped step headings are put on a uniform clock (``turn_grid_s``) and smoothed by a
   Savitzky–Golay filter (scipy.signal.savgol_filter) that also gives the heading rate;
2. a turn is a run of rate above ``turn_rate_deg_s`` (runs closer than ``turn_join_s`` are one turn);
3. its signed angle is the circular mean heading of the steps in ``turn_side_s`` after the run minus
   that of the steps in ``turn_side_s`` before it: a drift of d °/s adds only ≈ d·(run + side) degrees;
4. it counts when the walker walked before and after (``turn_min_steps`` steps in each side window)
   and ``|angle| ≥ turn_min_deg``; its confidence is |angle| / (|angle| + 2 (σ_before + σ_after)) from
   the heading spread σ in the side windows (a straight walk before and after gives ≈ 1).

Angles are in degrees, positive clockwise (a right turn, as headings are clockwise from north), negative
for a left turn.  The event is at the peak rate; its decision time is the end of the after window
(causal).  :func:`reference_turns` finds the turns of a track (x, y, t) the same way on the chord heading
of the track resampled in time; they are the ground truth of the corner figures (docs/motion.md), counted
within the spans where the reference proves the heading (:func:`reference_spans`)."""

from dataclasses import dataclass

import numpy as np
from scipy.signal import savgol_filter

from ..angles import wrap_angle
from ..errors import InputError


@dataclass
class Turn:
    """One turn: its time (peak rate), start/end of the fast part, signed angle (deg, + right), confidence."""

    t: float
    t_start: float
    t_end: float
    angle: float
    confidence: float
    decided: float  # when a causal detector knows it (end of the after window)


def _circular_mean_std(theta):
    z = np.mean(np.exp(1j * theta))
    return float(np.angle(z)), float(np.sqrt(max(-2.0 * np.log(max(abs(z), 1e-12)), 0.0)))


def _rate_runs(fast, join):
    """(start, stop) index pairs of the True runs of ``fast``, runs separated by ≤ ``join`` samples merged."""
    d = np.diff(np.concatenate([[0], fast.astype(np.int8), [0]]))
    starts, stops = np.flatnonzero(d == 1), np.flatnonzero(d == -1)
    if len(starts) > 1:
        keep = np.concatenate([[True], starts[1:] - stops[:-1] > join])
        starts, stops = starts[keep], np.concatenate([stops[:-1][keep[1:]], stops[-1:]])
    return starts, stops


def detect_turns(t, heading, params, walking_t=None):
    """Turns of the heading series ``heading`` (rad, clockwise) at times ``t`` (s, increasing).

    ``walking_t``: times of the steps that prove walking before and after (default ``t``: the headings are
    step headings).  ``params``: a :class:`~pednav.core.motion.detection.DetectionParams` (``turn_*``)."""
    t, heading = np.asarray(t, float), np.asarray(heading, float)
    ok = np.isfinite(t) & np.isfinite(heading)
    t, heading = t[ok], heading[ok]
    walking_t = t if walking_t is None else np.asarray(walking_t, float)
    if np.any(np.diff(t) < 0):
        raise InputError("turn detection: heading times must be increasing")
    if len(t) < 4 or t[-1] - t[0] < 2 * params.turn_side_s:
        return []
    dt = params.turn_grid_s
    grid = np.arange(t[0], t[-1] + 1e-9, dt)
    unwrapped = np.interp(grid, t, np.unwrap(heading))
    window = max(5, int(round(params.turn_smooth_s / dt)) | 1)
    if window >= len(grid):
        return []
    rate = np.degrees(savgol_filter(unwrapped, window, 2, deriv=1, delta=dt))
    starts, stops = _rate_runs(np.abs(rate) >= params.turn_rate_deg_s, int(round(params.turn_join_s / dt)))
    out = []
    # the side windows stop at the neighbouring turns: two corners 4 s apart are two turns, not their sum
    prev_end = np.concatenate([[-np.inf], grid[stops[:-1] - 1]]) if len(starts) else []
    next_start = np.concatenate([grid[starts[1:]], [np.inf]]) if len(starts) else []
    for a, b, lo, hi in zip(starts, stops, prev_end, next_start):
        t0, t1 = grid[a], grid[b - 1]
        lo, hi = max(lo, t0 - params.turn_side_s), min(hi, t1 + params.turn_side_s)
        before, after = (t >= lo) & (t < t0), (t > t1) & (t <= hi)
        n_before = np.count_nonzero((walking_t >= lo) & (walking_t < t0))
        n_after = np.count_nonzero((walking_t > t1) & (walking_t <= hi))
        if min(n_before, n_after) < params.turn_min_steps or not before.any() or not after.any():
            continue
        h_in, s_in = _circular_mean_std(heading[before])
        h_out, s_out = _circular_mean_std(heading[after])
        # the turn's own sense: the unwrapped change across the run (a U-turn keeps its side)
        total = unwrapped[min(b, len(grid) - 1)] - unwrapped[a]
        angle = float(np.degrees(wrap_angle(h_out - h_in)))
        if abs(angle) > 150.0 and np.sign(total) != np.sign(angle):
            angle -= np.sign(angle) * 360.0
        if abs(angle) < params.turn_min_deg:
            continue
        peak = a + int(np.argmax(np.abs(rate[a:b])))
        spread = 2.0 * np.degrees(s_in + s_out)
        out.append(Turn(float(grid[peak]), float(t0), float(t1), angle, abs(angle) / (abs(angle) + spread),
                        float(t1 + params.turn_side_s)))
    return out


def track_headings(t, x, y, grid_s=0.2, chord_s=1.0, min_chord_m=0.3):
    """(t, heading) of a track resampled every ``grid_s``: the direction of the chord over ``chord_s``
    centred at each instant, where that chord is at least ``min_chord_m`` long (stops dropped)."""
    t, x, y = (np.asarray(v, float) for v in (t, x, y))
    order = np.argsort(t, kind="stable")
    t, x, y = t[order], x[order], y[order]
    grid = np.arange(t[0], t[-1] + 1e-9, grid_s)
    gx, gy = np.interp(grid, t, x), np.interp(grid, t, y)
    k = max(1, int(round(chord_s / grid_s / 2)))
    dx, dy = gx[2 * k:] - gx[:-2 * k], gy[2 * k:] - gy[:-2 * k]
    moving = np.hypot(dx, dy) >= min_chord_m
    return grid[k:-k][moving], np.arctan2(dx, dy)[moving]


def reference_turns(t, x, y, params):
    """Ground-truth turns of a reference track (metric x, y at times t): :func:`detect_turns` on its chord
    heading (``params.turn_min_deg``: 60° for the figures, the map's corner angle)."""
    ht, hh = track_headings(t, x, y)
    return detect_turns(ht, hh, params)


def reference_spans(t, x, y, level=None, landmarks=False, min_speed=0.3, max_gap_s=3.0):
    """(k, 2) array of the time spans in which a reference proves the walker's heading: a dense track
    everywhere but across gaps longer than ``max_gap_s``; sparse landmarks only on the legs between two
    landmarks of one level walked at ``min_speed`` m/s or more (a straight leg: a slower one, a stop or a
    flight of stairs may hide turns the landmarks do not show, e.g. the U-turns of a stairwell)."""
    t, x, y = (np.asarray(v, float) for v in (t, x, y))
    order = np.argsort(t, kind="stable")
    t, x, y = t[order], x[order], y[order]
    dt = np.diff(t)
    if landmarks:
        lv = np.zeros(len(t)) if level is None else np.asarray(level, float)[order]
        speed = np.hypot(np.diff(x), np.diff(y)) / np.where(dt > 0, dt, np.inf)
        good = (speed >= min_speed) & (lv[1:] == lv[:-1])
    else:
        good = dt <= max_gap_s
    d = np.diff(np.concatenate([[0], good.astype(np.int8), [0]]))
    return np.column_stack([t[np.flatnonzero(d == 1)], t[np.flatnonzero(d == -1)]]).reshape(-1, 2)


def within(times, spans, margin=0.0):
    """Boolean mask of ``times`` inside one of ``spans`` by at least ``margin`` s."""
    times = np.asarray(times, float)
    spans = np.asarray(spans, float).reshape(-1, 2)
    return ((times[:, None] >= spans[:, 0] + margin) & (times[:, None] <= spans[:, 1] - margin)).any(axis=1)


def match_turns(detected, truth, tolerance_s, same_sign=True):
    """One-to-one matching of detected to true turn times (nearest first, within ``tolerance_s``, same
    sign): (pairs (i_detected, i_truth), precision, recall); precision/recall are NaN with nothing to count."""
    pairs = []
    if len(detected) and len(truth):
        d = np.abs(np.subtract.outer([a.t for a in detected], [b.t for b in truth]))
        if same_sign:
            sign = np.equal.outer(np.sign([a.angle for a in detected]), np.sign([b.angle for b in truth]))
            d = np.where(sign, d, np.inf)
        for flat in np.argsort(d, axis=None):
            i, j = np.unravel_index(flat, d.shape)
            if d[i, j] > tolerance_s:
                break
            if all(i != p and j != q for p, q in pairs):
                pairs.append((int(i), int(j)))
    precision = len(pairs) / len(detected) if len(detected) else np.nan
    recall = len(pairs) / len(truth) if len(truth) else np.nan
    return sorted(pairs), precision, recall
