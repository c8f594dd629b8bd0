"""Barometric height and level changes (stairs vs elevator by vertical speed)."""

import numpy as np
from scipy import ndimage

from .steps import lowpass


def pressure_height(pressure_hpa, p0=None):
    """Height (m) above the pressure ``p0`` (default: the first value) by the standard atmosphere."""
    p = np.asarray(pressure_hpa, dtype=float)
    p0 = p[0] if p0 is None else p0
    return 44330.0 * (1.0 - (p / p0) ** (1.0 / 5.255))


def smooth_height(t, pressure_hpa, params):
    """(t_grid, height, vertical speed) on a 10 Hz grid, low-passed at ``baro_cutoff`` Hz."""
    fs = 10.0
    tg = np.arange(t[0], t[-1] + 1e-9, 1.0 / fs)
    raw = np.interp(tg, t, pressure_height(pressure_hpa))
    n0 = max(1, int(2.0 * fs))
    h = lowpass(raw - np.median(raw[:n0]), fs, params.baro_cutoff) if len(tg) > 12 else raw - raw[0]
    v = np.gradient(h, 1.0 / fs) if len(tg) > 1 else np.zeros_like(h)
    return tg, h, v


def vertical_segments(tg, h, v, params):
    """Sustained climbs/descents: list of dicts (t_start, t_end, dh, speed, mode, levels).

    A segment is a run where |v| > ``vertical_speed_min`` (gaps shorter than
    1 s bridged) that lasts ``vertical_min_duration`` s and changes height by
    at least ``level_min_dh`` m.  mode "elevator" when the mean |v| exceeds
    ``elevator_speed`` m/s, else "stairs"; levels = ±max(1, round(|dh| /
    ``floor_height``))."""
    if len(tg) < 3:
        return []
    fs = 1.0 / (tg[1] - tg[0])
    moving = np.abs(v) > params.vertical_speed_min
    moving = ndimage.binary_closing(moving, structure=np.ones(int(fs) + 1)) | moving
    labels, n = ndimage.label(moving)
    out = []
    for k in range(1, n + 1):
        idx = np.nonzero(labels == k)[0]
        i0, i1 = idx[0], idx[-1]
        dur = tg[i1] - tg[i0]
        dh = h[i1] - h[i0]
        if dur < params.vertical_min_duration or abs(dh) < params.level_min_dh:
            continue
        speed = abs(dh) / max(dur, 1e-9)
        levels = int(np.sign(dh) * max(1, round(abs(dh) / params.floor_height)))
        out.append({"t_start": float(tg[i0]), "t_end": float(tg[i1]), "dh": float(dh), "speed": float(speed),
                    "mode": "elevator" if speed > params.elevator_speed else "stairs", "levels": levels})
    return out


def level_changes_at_steps(step_t, segments):
    """Signed level change per step: each segment's levels go to the first step at or after its end
    (the last step when the trace ends inside it)."""
    change = np.zeros(len(step_t), dtype=int)
    if not len(step_t):
        return change
    for seg in segments:
        i = int(np.searchsorted(step_t, seg["t_end"]))
        change[min(i, len(step_t) - 1)] += seg["levels"]
    return change
