"""Pedestrian dead reckoning (SPEC §7, thesis §II.2): ``run_pdr(trace, height, params) -> Steps``.

Pipeline: IMU resampled onto one uniform clock → attitude / heading θ_PDR per
sample (:mod:`.attitude`) → steps on the acceleration norm (:mod:`.steps`) →
step frequency (spectral, independent of the detection) → step length E. 15
→ barometric height and level changes (:mod:`.vertical`)."""

from dataclasses import asdict

import numpy as np
from pyproj import Transformer

from ..angles import wrap_angle
from ..crs import WGS84, LocalFrame
from ..errors import InputError
from ..parameters import settings
from ..progress import no_progress
from ..traces.common import common_clock, resample
from ..traces.model import Steps
from .attitude import heading_filter, mean_heading_between
from .steps import detect_steps, step_frequency, step_length
from .vertical import level_changes_at_steps, smooth_height, vertical_segments

__all__ = ["PdrParams", "run_pdr", "trace_frame", "start_position", "grid_convergence"]


@settings("PDR parameter")
class PdrParams:
    """Every PDR setting (defaults documented and calibrated in docs/traces.md)."""

    # step length E. 15, s = h·(a·f + b) + c
    a: float = 0.1920
    b: float = 0.0426
    c: float = 0.0
    # step detection
    step_cutoff: float = 3.0  # Hz, low-pass of the acceleration norm
    threshold_window: float = 2.0  # s, window of the adaptive threshold
    threshold_k: float = 0.3  # peak > k × local std above the local mean
    min_peak: float = 0.3  # m/s², and at least this much
    min_prominence: float = 0.3  # m/s²
    min_step_period: float = 0.3  # s
    static_std: float = 0.3  # m/s², no step where the local std is lower
    # step frequency
    freq_window: float = 4.0  # s
    freq_hop: float = 0.5  # s
    f_min: float = 0.6  # Hz
    f_max: float = 2.8  # Hz (walking; running is out of scope)
    harmonic_ratio: float = 0.3
    stride_max: float = 1.2  # Hz: a dominant peak below this is taken for a stride when its harmonic is strong
    # attitude / heading
    gravity_cutoff: float = 0.5  # Hz
    mag_cutoff: float = 2.0  # Hz
    heading_tau: float = 120.0  # s, complementary filter time constant
    mag_norm_tolerance: float = 0.10  # relative deviation of |m| from its median still trusted
    mag_dip_tolerance: float = 5.0  # degrees of dip deviation still trusted
    mag_steady_window: float = 1.0  # s, window of the magnetic/gyro heading consistency test
    mag_steady_deg: float = 10.0  # degrees of std of (θ_mag − θ_gyro) over that window still trusted
    declination_deg: float = 0.0  # magnetic declination (east positive); no offline model: give it
    initial_heading: float = 0.0  # rad, heading at the start when there is no magnetometer
    sigma_heading_deg: float = 5.0  # σθ_PDR(t1) passed to the particle filter
    # barometer
    baro_cutoff: float = 0.2  # Hz
    vertical_speed_min: float = 0.08  # m/s
    vertical_min_duration: float = 3.0  # s
    vertical_merge_gap: float = 10.0  # s, pauses (stair landings) shorter than this join two runs
    level_min_dh: float = 1.8  # m
    floor_height: float = 4.0  # m per level (storeys of 3–4.5 m all count one)
    elevator_speed: float = 0.7  # m/s: faster is an elevator, slower stairs
    stairs_step_length: float = 0.30  # m, planimetric length of a step on stairs (0: keep E. 15)
    rate: float = 0.0  # Hz of the common clock; 0 = the accelerometer's own rate


def trace_frame(trace):
    """LocalFrame of the trace's positions (GNSS first, else reference), or None."""
    if trace.gnss is not None and len(trace.gnss):
        return LocalFrame.for_data(WGS84, trace.gnss.lon, trace.gnss.lat, what="GNSS fixes")
    r = trace.reference
    if r is not None and len(r) and r.crs is not None:
        return LocalFrame.for_data(r.crs, r.x, r.y, what="reference")
    return None


def start_position(trace, frame=None):
    """(x, y, t, what) in ``frame``'s metric CRS, for a track with no step times to hand (grid convergence, a
    PDR track to search POIs around): the first reference position, else the first GNSS fix that passes
    the rejection test and reports its accuracy (as :mod:`pednav.core.start`), else the local origin."""
    from ..filter.common import GnssObservations
    from ..filter.params import FilterParams

    frame = frame or trace_frame(trace)
    r = trace.reference
    if frame is not None and r is not None and len(r) and r.crs is not None:
        x, y = Transformer.from_crs(r.crs, frame.metric, always_xy=True).transform(r.x[0], r.y[0])
        return float(x), float(y), float(r.t[0]), "reference"
    g = trace.gnss
    if frame is not None and g is not None and len(g):
        obs = GnssObservations.from_fixes(g, frame.metric, FilterParams())
        ok = obs.accepted & np.isfinite(np.asarray(g.accuracy, dtype=float))
        if ok.any():
            i = int(np.argmax(ok))
            return float(obs.x[i]), float(obs.y[i]), float(g.t[i]), "gnss"
    return 0.0, 0.0, 0.0, "origin"


def grid_convergence(frame, x, y):
    """Azimuth of true north in the metric grid at metric (x, y), radians (add to a true heading)."""
    to_geo = Transformer.from_crs(frame.metric, WGS84, always_xy=True)
    to_grid = Transformer.from_crs(WGS84, frame.metric, always_xy=True)
    lon, lat = to_geo.transform(x, y)
    x1, y1 = to_grid.transform(lon, lat + 1e-4)
    return float(np.arctan2(x1 - x, y1 - y))


def run_pdr(trace, height=1.75, params=None, frame=None, progress=None):
    """Steps of ``trace``: time, length (E. 15), frequency, heading (rad, clockwise from grid
    north: declination and meridian convergence applied), barometric height, level change.

    ``frame`` is the metric frame the headings refer to (default: the trace's
    positions' UTM zone; without positions grid = true north)."""
    progress = progress or no_progress
    params = params or PdrParams()
    if not (0.5 <= float(height) <= 2.5):
        raise InputError(f"user height {height} m is outside 0.5–2.5 m", field="HEIGHT")
    t, fs = common_clock(trace, params.rate or None)
    progress(0.05, f"{len(t)} samples at {fs:.1f} Hz")
    acc = resample(trace.acc, t)
    gyro = resample(trace.gyro, t) if trace.gyro is not None and len(trace.gyro) > 1 else None
    mag = resample(trace.mag, t) if trace.mag is not None and len(trace.mag) > 1 else None
    norm = np.linalg.norm(acc, axis=1)
    idx = detect_steps(norm, fs, params)
    progress(0.3, f"{len(idx)} steps detected")
    freq = step_frequency(norm, fs, t[idx] - t[0], params)
    progress(0.45)
    att = heading_filter(acc, gyro, mag, fs, params)
    progress(0.8)
    frame = frame or trace_frame(trace)
    convergence = 0.0
    if frame is not None:
        x0, y0, _, _ = start_position(trace, frame)
        convergence = grid_convergence(frame, x0, y0)
    offset = np.radians(params.declination_deg) + convergence if att["absolute"] else 0.0
    heading = np.mod(mean_heading_between(att["theta"], idx) + offset, 2 * np.pi) if len(idx) else np.empty(0)
    step_t = t[idx]
    segments = []
    if trace.pressure is not None and len(trace.pressure) > 2:
        tg, h, v = smooth_height(trace.pressure.t, trace.pressure.values, params)
        segments = vertical_segments(tg, h, v, params)
        height_at = np.interp(step_t, tg, h)
    else:
        height_at = np.full(len(idx), np.nan)
    progress(0.95)
    length = step_length(freq, float(height), params.a, params.b, params.c)
    if params.stairs_step_length > 0:
        for seg in segments:
            if seg["mode"] == "stairs":
                on = (step_t >= seg["t_start"]) & (step_t <= seg["t_end"])
                length[on] = params.stairs_step_length
    steps = Steps(t=step_t, length=length,
                  frequency=freq, heading=heading, height=height_at,
                  level_change=level_changes_at_steps(step_t, segments),
                  sigma_heading=float(np.radians(params.sigma_heading_deg)))
    steps.meta.update({"params": asdict(params), "user_height": float(height), "rate": fs,
                       "heading_absolute": bool(att["absolute"]), "convergence_deg": float(np.degrees(convergence)),
                       "vertical_segments": segments, "mag_trusted_fraction": float(att["mag_ok"].mean()),
                       "crs": frame.metric.to_wkt() if frame is not None else None})
    progress(1.0, f"{len(steps)} steps, {float(np.sum(steps.length)):.0f} m")
    return steps


def sample_headings(trace, params=None):
    """(t, θ, details) per sample of the common clock: θ from true north (declination applied, no
    grid convergence); details hold the attitude quaternions ``quat`` and ``mag_ok``."""
    params = params or PdrParams()
    t, fs = common_clock(trace, params.rate or None)
    acc = resample(trace.acc, t)
    gyro = resample(trace.gyro, t) if trace.gyro is not None else None
    mag = resample(trace.mag, t) if trace.mag is not None else None
    att = heading_filter(acc, gyro, mag, fs, params, quaternions=True)
    return t, wrap_angle(att["theta"] + np.radians(params.declination_deg)), att
