"""Handheld walk simulator: a route with levels → a :class:`Trace` with exact ground truth.

``simulate_walk(route_parts, params, seed, crs)`` walks the route parts in
order (walking, stairs, elevator rides; indoor or outdoor), and synthesises
what a phone held in front of the chest measures: accelerometer with step
impacts, gyroscope with bias and noise, magnetometer with indoor
disturbances, hand misalignment, missed and extra steps, barometer on stairs
and in elevators, GNSS outdoors (noise, SNR/HDOP degraded near buildings,
none indoors).  The reference track, the steps actually walked and labelled
events (classes of the thesis' Table 4: Co, US, DS, NW, Static, EU, ED,
Do_Entry, Do_Exit) come with it.  Same route + params + seed → same trace.

Frame: x east, y north in the route's metric CRS; grid north is taken as true
north (the meridian convergence is below 1° in a UTM zone)."""

from dataclasses import asdict, dataclass, field
from typing import NamedTuple, Sequence, Union

import numpy as np
import shapely
from pyproj import CRS, Transformer
from scipy.ndimage import gaussian_filter1d
from scipy.signal import lfilter
from scipy.spatial.transform import Rotation
from shapely.geometry import LineString, Point

from .angles import azimuth
from .errors import InputError
from .levels import parse_levels
from .pdr import PdrParams
from .sizes import check_simulation_size
from .traces.model import GnssFixes, Reference, SensorSeries, Trace

G = 9.80665
KINDS = ("walk", "stairs", "elevator")


@dataclass
class RoutePart:
    """One piece of the route: a metric LineString (a Point for an elevator), its level(s)
    (one value, one per vertex, or (from, to) for an elevator), indoor or not, and its kind."""

    geometry: object
    levels: Union[float, Sequence[float]] = 0.0
    indoor: bool = True
    kind: str = "walk"


@dataclass(frozen=True)
class SimParams:
    """Every simulator setting (units: s, m, Hz, m/s², rad/s, µT, hPa, dB-Hz)."""

    rate: float = 100.0  # IMU rate (Hz)
    baro_rate: float = 25.0
    gnss_rate: float = 1.0
    user_height: float = 1.75
    step_scale: float = 1.0  # per-user factor on the E. 15 step length
    a: float = PdrParams.a
    b: float = PdrParams.b
    c: float = PdrParams.c
    cadence: float = 1.8  # steps per second on the flat
    cadence_sd: float = 0.04  # relative step-to-step variation
    stairs_cadence: float = 1.5
    stairs_step_length: float = 0.30  # planimetric, m
    storey_height: float = 4.0  # m between consecutive levels
    elevator_speed: float = 1.0  # m/s
    elevator_wait: float = 4.0  # s standing before and after the ride
    start_static: float = 5.0
    end_static: float = 3.0
    door_pause: float = 1.5  # s standing at an indoor/outdoor transition
    corner_angle_deg: float = 30.0  # turns sharper than this are labelled Co
    misalignment_deg: float = 8.0  # mean hand misalignment β (device vs walking direction)
    misalignment_sd_deg: float = 3.0  # β fluctuates around its mean (Ornstein-Uhlenbeck) with this sd
    misalignment_tau: float = 20.0  # s, correlation time of those fluctuations
    pitch_deg: float = 35.0  # phone tilted towards the face
    step_impact: float = 2.5  # m/s², vertical impact amplitude
    p_missed: float = 0.01  # probability that a step leaves almost no impact
    p_extra: float = 0.005  # probability of a spurious impact between two steps
    acc_noise: float = 0.05
    acc_bias_sd: float = 0.03
    gyro_noise: float = 0.004
    gyro_bias_sd: float = 0.005  # constant bias per axis, rad/s
    mag_horizontal: float = 19.0  # µT
    mag_vertical: float = 45.0  # µT (down)
    declination_deg: float = 0.0
    mag_noise: float = 0.3
    mag_indoor_disturbance: float = 6.0  # µT RMS indoors, spatially correlated
    mag_correlation_length: float = 3.0  # m
    p0: float = 1013.25  # hPa at level 0
    baro_noise: float = 0.015  # hPa
    gnss_sigma: float = 2.5  # m, open sky
    gnss_correlation: float = 10.0  # s
    building_distance: float = 15.0  # m: degradation scale near buildings
    snr_open: float = 42.0  # dB-Hz
    start_unix: float = 1.7e9

    def pdr_params(self, **changes):
        """The PDR settings that match this simulation (true step-length model and declination)."""
        s = self.step_scale
        return PdrParams(a=self.a * s, b=self.b * s, c=self.c * s, declination_deg=self.declination_deg,
                         floor_height=self.storey_height, **changes)


@dataclass
class _Plan:
    """Keyframes of the walk: times with distance along the route and height, plus events."""

    t: list = field(default_factory=list)
    d: list = field(default_factory=list)
    z: list = field(default_factory=list)
    steps: list = field(default_factory=list)  # (t, length, level, stairs)
    labels: list = field(default_factory=list)
    indoor: list = field(default_factory=list)  # (t_start, indoor)

    def add(self, t, d, z):
        self.t.append(float(t))
        self.d.append(float(d))
        self.z.append(float(z))


def _vertex_levels(part, n, what):
    lv = np.atleast_1d(np.asarray(part.levels, dtype=float))
    if lv.size == 1:
        return np.full(n, lv[0])
    if lv.size != n:
        raise InputError(f"{what}: {lv.size} levels for {n} vertices (give one level or one per vertex)")
    return lv


def _check_parts(route_parts):
    if not route_parts:
        raise InputError("the route has no part")
    for i, p in enumerate(route_parts):
        if p.kind not in KINDS:
            raise InputError(f"route part {i}: kind {p.kind!r} is not one of {KINDS}")
        g = p.geometry
        if g is None or g.is_empty:
            raise InputError(f"route part {i} has no geometry")
        if p.kind != "elevator" and (g.geom_type != "LineString" or g.length <= 0):
            raise InputError(f"route part {i} ({p.kind}) must be a LineString of non-zero length")


def _plan(route_parts, sp, rng):
    """Timeline of the walk (distance along the route and height against time)."""
    plan = _Plan()
    t = d = 0.0
    first = route_parts[0]
    z0 = _vertex_levels(first, len(first.geometry.coords) if first.kind != "elevator" else 1, "part 0")[0]
    z = z0 * sp.storey_height
    plan.add(t, d, z)
    t += sp.start_static
    plan.add(t, d, z)
    plan.labels.append((0.0, t, "Static"))
    plan.indoor.append((0.0, bool(first.indoor)))
    prev_indoor = bool(first.indoor)
    for i, part in enumerate(route_parts):
        if bool(part.indoor) != prev_indoor:  # door: slow down, stand, go on
            plan.labels.append((max(0.0, t - 1.0), t + sp.door_pause + 1.0, "Do_Entry" if part.indoor else "Do_Exit"))
            plan.indoor.append((t + sp.door_pause / 2, bool(part.indoor)))
            t += sp.door_pause
            plan.add(t, d, z)
            prev_indoor = bool(part.indoor)
        if part.kind == "elevator":
            t, z = _plan_ride(plan, part, t, d, z, sp)
            continue
        t, z = _plan_steps(plan, part, i, t, d, sp, rng)
        d += part.geometry.length
    t += sp.end_static
    plan.add(t, d, z)
    plan.labels.append((t - sp.end_static, t, "Static"))
    return plan


def _plan_ride(plan, part, t, d, z, sp):
    """A lift ride (wait, ride, wait) at distance ``d`` from height ``z``; returns the time and height after."""
    lv = np.atleast_1d(np.asarray(part.levels, dtype=float))
    z1 = lv[-1] * sp.storey_height
    ride = max(abs(z1 - z) / sp.elevator_speed, 1.0)
    t += sp.elevator_wait
    plan.add(t, d, z)
    plan.labels.append((t, t + ride, "EU" if z1 > z else "ED"))
    t += ride
    plan.add(t, d, z1)
    t += sp.elevator_wait
    plan.add(t, d, z1)
    return t, z1


def _plan_steps(plan, part, i, t, d, sp, rng):
    """The steps along route part ``i`` (cadence drawn around the walking or stairs cadence, lengths from it by
    E. 15 or the stairs step), from time ``t`` at distance ``d``; returns the time and height at its end."""
    g = part.geometry
    coords = np.asarray(g.coords)[:, :2]
    cum = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(coords, axis=0).T))])
    zv = _vertex_levels(part, len(coords), f"route part {i}") * sp.storey_height
    stairs = part.kind == "stairs"
    cadence = sp.stairs_cadence if stairs else sp.cadence
    freq = cadence * (1.0 + sp.cadence_sd * rng.standard_normal(int(g.length / 0.2) + 4))
    if stairs:
        length = np.full(len(freq), sp.stairs_step_length)
    else:
        length = sp.step_scale * (sp.user_height * (sp.a * freq + sp.b) + sp.c)
    n = max(1, int(round(g.length / np.mean(length))))
    length = length[:n] * g.length / length[:n].sum()
    times = t + np.cumsum(1.0 / freq[:n])
    dist = np.cumsum(length)
    zs = np.interp(dist, cum, zv)
    level_at = np.interp(dist, cum, zv / sp.storey_height)
    for k in range(n):
        plan.add(times[k], d + dist[k], zs[k])
        plan.steps.append((times[k], length[k], level_at[k], stairs))
    if stairs:
        plan.labels.append((t, times[-1], "US" if zv[-1] > zv[0] else "DS"))
    return times[-1], zv[-1]


def _route_line(route_parts):
    """All parts joined into one polyline (elevators add no length)."""
    pts = []
    for p in route_parts:
        coords = [p.geometry.coords[0]] if p.kind == "elevator" else list(p.geometry.coords)
        for c in coords:
            c = (float(c[0]), float(c[1]))
            if not pts or pts[-1] != c:
                pts.append(c)
    return LineString(pts) if len(pts) > 1 else LineString([pts[0], (pts[0][0] + 1e-6, pts[0][1])])


def _corner_labels(line, plan_t, plan_d, sp):
    """Co segments (±1 s) at route vertices where the direction turns more than corner_angle_deg."""
    coords = np.asarray(line.coords)
    if len(coords) < 3:
        return []
    seg = np.diff(coords, axis=0)
    az = azimuth(seg[:, 0], seg[:, 1])
    turn = np.abs(np.angle(np.exp(1j * (az[1:] - az[:-1]))))
    cum = np.concatenate([[0.0], np.cumsum(np.hypot(seg[:, 0], seg[:, 1]))])
    out = []
    for k in np.nonzero(turn > np.radians(sp.corner_angle_deg))[0]:
        tc = float(np.interp(cum[k + 1], plan_d, plan_t))
        out.append((max(0.0, tc - 1.0), tc + 1.0, "Co"))
    return out


def _fill_walking(labels, walking_spans):
    """NW for walking time not covered by another label."""
    out = list(labels)
    for a, b in walking_spans:
        cuts = sorted((max(a, s), min(b, e)) for s, e, _ in labels if e > a and s < b)
        cur = a
        for s, e in cuts:
            if s > cur + 0.5:
                out.append((cur, s, "NW"))
            cur = max(cur, e)
        if b > cur + 0.5:
            out.append((cur, b, "NW"))
    return sorted(out)


def _pulse_sum(t, centres, amps, fs, s1=0.05, s2=0.15):
    """Sum of zero-mean step impacts (narrow positive peak, wide negative lobe) on grid ``t``."""
    out = np.zeros(len(t))
    if not len(centres):
        return out
    half = int(4 * s2 * fs)
    offs = np.arange(-half, half + 1)
    i0 = np.round((centres - t[0]) * fs).astype(int)
    idx = i0[:, None] + offs[None, :]
    tau = t[0] + idx / fs - centres[:, None]
    shape = np.exp(-0.5 * (tau / s1) ** 2) - (s1 / s2) * np.exp(-0.5 * (tau / s2) ** 2)
    ok = (idx >= 0) & (idx < len(t))
    np.add.at(out, idx[ok], (amps[:, None] * shape)[ok])
    return out


def _indoor_flag(t, indoor_changes):
    times = np.asarray([c[0] for c in indoor_changes])
    flags = np.asarray([c[1] for c in indoor_changes])
    return flags[np.clip(np.searchsorted(times, t, side="right") - 1, 0, None)]


def simulate_walk(route_parts, params=None, seed=0, crs=None, buildings=None):
    """Simulate a handheld walk along ``route_parts`` (list of :class:`RoutePart`, metric CRS).

    ``crs`` is the route's metric CRS (needed for GNSS latitude/longitude when
    some part is outdoors); ``buildings`` optional shapely polygons (default:
    the indoor parts buffered by 5 m) degrade GNSS near them.  Every sensor is drawn from one timeline by one
    generator: the steps below draw from it in this order, which is what a seed reproduces."""
    sp = params or SimParams()
    _check_parts(route_parts)
    check_simulation_size(sum(part.geometry.length for part in route_parts), sp.rate, sp.cadence)
    rng = np.random.default_rng(seed)
    plan = _plan(route_parts, sp, rng)
    line = _route_line(route_parts)
    m = _motion(plan, line, sp)
    beta = _misalignment(m, sp, rng)
    rot = _attitude(m, beta, sp)
    acc_b, amps, missed, extra_t = _accelerometer(m, rot, sp, rng)
    gyro_b, gyro_bias = _gyroscope(m.t, rot, sp, rng)
    indoor = _indoor_flag(m.t, plan.indoor)
    mag_b = _magnetometer(m, rot, indoor, line.length, sp, rng)
    trace = Trace(name=f"simulated walk (seed {seed})", source="pednav.core.simulate", simulated=True)
    trace.acc = SensorSeries(m.t, acc_b, "m/s²")
    trace.gyro = SensorSeries(m.t.copy(), gyro_b, "rad/s")
    trace.mag = SensorSeries(m.t.copy(), mag_b, "µT")
    trace.pressure = _barometer(m.t, m.z, sp, rng)
    trace.gnss = _gnss(m.t, m.xy, m.z, indoor, route_parts, sp, rng, crs, buildings)
    trace.reference = _reference_track(m, sp, crs)
    step_t, steps = m.step_t, m.steps
    step_az = np.interp(step_t, m.t, m.walk_az) % (2 * np.pi) if len(step_t) else np.empty(0)
    spans = _merge_spans([(float(s - 1.0 / sp.cadence), float(s)) for s in step_t])
    labels = plan.labels + _corner_labels(line, m.plan_t, m.plan_d, sp)
    trace.meta.update({
        "format": "simulated", "t0_unix": sp.start_unix,
        "labels": [(round(a, 3), round(b, 3), c) for a, b, c in _fill_walking(labels, spans)],
        "true_steps": {"t": step_t, "length": steps[:, 1], "heading": step_az, "level": steps[:, 2],
                       "misalignment": np.interp(step_t, m.t, beta), "missed": missed.astype(float)},
        "extra_impacts": extra_t, "simulation": {**asdict(sp), "seed": seed},
        "misalignment_mean_deg": float(np.degrees(np.mean(beta))), "gyro_bias": gyro_bias,
    })
    return trace


class _Motion(NamedTuple):
    """The walker's true motion on the sensor clock ``t`` (rate ``fs``)."""

    fs: float
    plan_t: np.ndarray  # the plan's knots: time, distance along the route, height
    plan_d: np.ndarray
    plan_z: np.ndarray
    t: np.ndarray
    d: np.ndarray  # distance along the route
    z: np.ndarray  # height (m)
    xy: np.ndarray  # (n, 2) position
    walk_az: np.ndarray  # walking direction (unwrapped, smoothed)
    steps: np.ndarray  # (n_steps, 4) the plan's steps: time, length, level, ...
    step_t: np.ndarray
    moving: np.ndarray  # bool: within a step
    phase: np.ndarray  # 2π × step count (interpolated)
    sway: np.ndarray  # 1 while moving, else 0


def _motion(plan, line, sp):
    """:class:`_Motion` of a plan along ``line``."""
    fs = sp.rate
    pt, pd, pz = (np.asarray(a) for a in (plan.t, plan.d, plan.z))
    t = np.arange(0.0, pt[-1], 1.0 / fs)
    d = np.interp(t, pt, pd)
    z = gaussian_filter1d(np.interp(t, pt, pz), 0.5 * fs)
    xy = shapely.get_coordinates(shapely.line_interpolate_point(line, d))
    ahead = shapely.get_coordinates(shapely.line_interpolate_point(line, np.minimum(d + 0.4, line.length)))
    behind = shapely.get_coordinates(shapely.line_interpolate_point(line, np.maximum(d - 0.4, 0.0)))
    walk_az = np.unwrap(azimuth(ahead[:, 0] - behind[:, 0], ahead[:, 1] - behind[:, 1]))
    walk_az = gaussian_filter1d(walk_az, 0.25 * fs)
    steps = np.asarray(plan.steps, dtype=float).reshape(-1, 4)
    step_t = steps[:, 0]
    moving = np.zeros(len(t), bool)
    if len(step_t):
        gaps = np.diff(np.concatenate([[step_t[0] - 0.6], step_t]))
        step_start = step_t - np.minimum(gaps, 1.0)
        inside = np.searchsorted(step_start, t, side="right") - 1
        moving = (inside >= 0) & (t <= step_t[np.clip(inside, 0, None)])
    phase = 2 * np.pi * np.interp(t, step_t, np.arange(len(step_t))) if len(step_t) else np.zeros(len(t))
    return _Motion(fs, pt, pd, pz, t, d, z, xy, walk_az, steps, step_t, moving, phase, np.where(moving, 1.0, 0.0))


def _misalignment(m, sp, rng):
    """The hand's misalignment β: it wanders (OU, 1 Hz knots, smooth) with the walking time only, so that a
    still hand keeps its angle."""
    walk_clock = np.cumsum(m.moving) / m.fs
    knots = _ar1(rng.standard_normal(int(walk_clock[-1]) + 3), sp.misalignment_tau)
    return np.radians(sp.misalignment_deg) + np.radians(sp.misalignment_sd_deg) * \
        gaussian_filter1d(np.interp(walk_clock, np.arange(len(knots)), knots), 0.5 * m.fs)


def _attitude(m, beta, sp):
    """Device attitude (body → east-north-up): walking direction + misalignment, tilted, swaying with the
    steps."""
    yaw = m.walk_az + beta + np.radians(1.5) * m.sway * np.sin(m.phase / 2)
    pitch = np.radians(sp.pitch_deg) + np.radians(2.0) * m.sway * np.sin(m.phase)
    roll = np.radians(3.0) * m.sway * np.sin(m.phase / 2 + 0.5)
    return Rotation.from_euler("ZXY", np.column_stack([-yaw, pitch, roll]))


def _accelerometer(m, rot, sp, rng):
    """(body specific force, step impact amplitudes, missed-step flags, extra impact times): motion + gravity +
    step impacts (some missed, some extra) and the body bounce, in the body frame with bias and noise."""
    t, fs, step_t = m.t, m.fs, m.step_t
    smooth = gaussian_filter1d(np.column_stack([m.xy, m.z]), 0.15 * fs, axis=0)
    acc_n = np.gradient(np.gradient(smooth, 1.0 / fs, axis=0), 1.0 / fs, axis=0)
    amps = sp.step_impact * (1.0 + 0.15 * rng.standard_normal(len(step_t)))
    missed = rng.random(len(step_t)) < sp.p_missed
    amps[missed] *= 0.05
    extra = np.nonzero(rng.random(max(len(step_t) - 1, 0)) < sp.p_extra)[0]
    extra_t = 0.5 * (step_t[extra] + step_t[extra + 1]) if len(extra) else np.empty(0)
    centres = np.concatenate([step_t - 0.05, extra_t])
    all_amps = np.concatenate([amps, np.full(len(extra_t), 0.8 * sp.step_impact)])
    impacts = _pulse_sum(t, centres, all_amps, fs)
    if len(step_t):  # body bounce at the step rate (peaks at the steps), scaled like each step's impact
        impacts += 0.5 * (np.interp(t, step_t, amps) * m.sway) * np.cos(m.phase)
    forward = np.column_stack([np.sin(m.walk_az), np.cos(m.walk_az), np.zeros(len(t))])
    acc_n[:, 2] += impacts + G
    acc_n += forward * (0.4 * np.gradient(impacts, 1.0 / fs) / (2 * np.pi * 3.0))[:, None]
    acc_b = rot.inv().apply(acc_n) + sp.acc_bias_sd * rng.standard_normal(3) + \
        sp.acc_noise * rng.standard_normal((len(t), 3))
    return acc_b, amps, missed, extra_t


def _gyroscope(t, rot, sp, rng):
    """(body rates from consecutive attitudes with bias and noise, the bias)."""
    rel = (rot[:-1].inv() * rot[1:]).as_rotvec() * sp.rate
    gyro_bias = sp.gyro_bias_sd * rng.standard_normal(3)
    return np.vstack([rel, rel[-1:]]) + gyro_bias + sp.gyro_noise * rng.standard_normal((len(t), 3)), gyro_bias


def _magnetometer(m, rot, indoor, route_length, sp, rng):
    """Body magnetic field: the Earth's (declination) + an indoor disturbance correlated along the route, with
    noise."""
    t, fs = m.t, m.fs
    dec = np.radians(sp.declination_deg)
    m_n = np.tile([sp.mag_horizontal * np.sin(dec), sp.mag_horizontal * np.cos(dec), -sp.mag_vertical], (len(t), 1))
    if sp.mag_indoor_disturbance > 0:
        grid_step = 0.25
        ng = int(route_length / grid_step) + 2
        noise = gaussian_filter1d(rng.standard_normal((ng, 3)), sp.mag_correlation_length / grid_step, axis=0)
        noise *= sp.mag_indoor_disturbance / max(np.sqrt(np.mean(noise ** 2)), 1e-12)
        dist_field = np.column_stack([np.interp(m.d / grid_step, np.arange(ng), noise[:, k]) for k in range(3)])
        m_n += dist_field * gaussian_filter1d(indoor.astype(float), fs)[:, None]
    return rot.inv().apply(m_n) + sp.mag_noise * rng.standard_normal((len(t), 3))


def _barometer(t, z, sp, rng):
    """Pressure at ``baro_rate`` from the height, with a random-walk drift and noise."""
    tb = np.arange(0.0, t[-1], 1.0 / sp.baro_rate)
    zb = np.interp(tb, t, z)
    drift = np.cumsum(rng.standard_normal(len(tb))) * 0.002 / np.sqrt(sp.baro_rate)
    pressure = sp.p0 * (1.0 - zb / 44330.0) ** 5.255 + sp.baro_noise * rng.standard_normal(len(tb)) + drift
    return SensorSeries(tb, pressure, "hPa")


def _reference_track(m, sp, crs):
    """The ground-truth track at 10 Hz, with the levels of the steps (before the first: the start height's)."""
    t, step_t, steps = m.t, m.step_t, m.steps
    ref_idx = np.arange(0, len(t), max(1, int(round(m.fs / 10))))
    level_keys = steps[:, 2] if len(steps) else np.zeros(1)
    level = np.round(np.interp(t[ref_idx], step_t, level_keys)) if len(step_t) else np.zeros(len(ref_idx))
    level = np.where(t[ref_idx] < (step_t[0] if len(step_t) else 0), np.round(m.plan_z[0] / sp.storey_height),
                     level)
    return Reference(t=t[ref_idx], x=m.xy[ref_idx, 0], y=m.xy[ref_idx, 1], level=level,
                     crs=CRS.from_user_input(crs).to_wkt() if crs is not None else None, kind="track",
                     height=m.z[ref_idx])


def _ar1(white, tau_samples):
    """Unit-variance AR(1) (discrete Ornstein-Uhlenbeck) noise along axis 0, correlation time in samples.

    ``white`` has one extra first row: the stationary initial state."""
    alpha = np.exp(-1.0 / max(tau_samples, 1e-9))
    return lfilter([np.sqrt(1.0 - alpha ** 2)], [1.0, -alpha], white[1:], axis=0, zi=alpha * white[:1])[0]


def _merge_spans(spans, gap=0.3):
    out = []
    for a, b in spans:
        if out and a <= out[-1][1] + gap:
            out[-1] = (out[-1][0], max(out[-1][1], b))
        else:
            out.append((a, b))
    return out


def _gnss(t, xy, z, indoor, route_parts, sp, rng, crs, buildings):
    """GNSS fixes outdoors: correlated noise growing near buildings, SNR/HDOP degraded there."""
    outdoor_any = any(not p.indoor for p in route_parts)
    if not outdoor_any:
        return None
    if crs is None:
        raise InputError("the route has outdoor parts: give its CRS so that GNSS fixes get latitudes/longitudes")
    idx = np.arange(0, len(t), max(1, int(round(sp.rate / sp.gnss_rate))))
    idx = idx[~indoor[idx]]
    if not len(idx):
        return None
    if buildings is None:
        indoor_geoms = [p.geometry for p in route_parts if p.indoor]
        buildings = [shapely.union_all([g.buffer(5.0) for g in indoor_geoms])] if indoor_geoms else []
    pts = shapely.points(xy[idx])
    dist = np.full(len(idx), np.inf)
    for b in buildings:
        dist = np.minimum(dist, shapely.distance(pts, b))
    q = np.exp(-dist / sp.building_distance)
    sigma = sp.gnss_sigma * (1.0 + 3.0 * q)
    err = _ar1(rng.standard_normal((len(idx) + 1, 2)), sp.gnss_correlation * sp.gnss_rate)
    exy = xy[idx] + err * sigma[:, None]
    to_geo = Transformer.from_crs(CRS.from_user_input(crs), CRS.from_epsg(4326), always_xy=True)
    lon, lat = to_geo.transform(exy[:, 0], exy[:, 1])
    hdop = 0.8 + 2.5 * q + 0.1 * np.abs(rng.standard_normal(len(idx)))
    snr = sp.snr_open - 12.0 * q + rng.standard_normal(len(idx))
    sats = np.clip(np.round(12 - 6 * q + rng.standard_normal(len(idx))), 4, None)
    return GnssFixes(t=t[idx], lat=np.asarray(lat), lon=np.asarray(lon), altitude=z[idx] + 30.0,
                     accuracy=1.5 * sigma, hdop=hdop, snr=snr, satellites=sats)


def route_parts_from_features(features, level_field=None, indoor_field=None, kind_field=None, what="route"):
    """RouteParts from core Features (LineStrings in a metric CRS), in feature order.

    ``level_field``: level value(s) (``0``, ``0;1``: a stairs/elevator part goes
    from the level it starts at to the other one); ``indoor_field``: true/1/yes/
    indoor vs false/0/no/outdoor (default indoor); ``kind_field``: walk / stairs
    / elevator (also ``steps`` = stairs, ``lift`` = elevator).  A part is
    reversed when that joins it to the previous one."""
    parts, end, end_level = [], None, None
    for f in features:
        geoms = [] if f.geometry is None else list(getattr(f.geometry, "geoms", [f.geometry]))
        for g in geoms:
            kind = str(f.attributes.get(kind_field) or "walk").strip().lower() if kind_field else "walk"
            kind = {"steps": "stairs", "stair": "stairs", "lift": "elevator", "footway": "walk"}.get(kind, kind)
            if kind not in KINDS:
                raise InputError(f"kind {kind!r} is not one of {KINDS}", feature=f.fid, field=kind_field)
            if g.geom_type != "LineString":
                raise InputError(f"expected a line, got a {g.geom_type}", feature=f.fid)
            if end is not None and Point(g.coords[-1]).distance(end) < Point(g.coords[0]).distance(end):
                g = LineString(list(g.coords)[::-1])
            levels = sorted(parse_levels(f.attributes.get(level_field))) if level_field and \
                f.attributes.get(level_field) not in (None, "") else [end_level if end_level is not None else 0.0]
            if kind in ("stairs", "elevator") and len(levels) > 1:
                start = end_level if end_level in levels else levels[0]
                other = levels[-1] if start == levels[0] else levels[0]
                lv = (start, other)
            else:
                lv = (levels[0], levels[0])
            indoor = _truthy(f.attributes.get(indoor_field), f.fid, indoor_field) if indoor_field else True
            if kind == "elevator":
                parts.append(RoutePart(Point(g.coords[0]), lv, indoor, "elevator"))
                if g.length > 0.5:
                    parts.append(RoutePart(g, lv[1], indoor, "walk"))
            else:
                coords = len(g.coords)
                parts.append(RoutePart(g, np.linspace(lv[0], lv[1], coords) if lv[0] != lv[1] else lv[0],
                                       indoor, kind))
            end, end_level = Point(g.coords[-1]), lv[1]
    if not parts:
        raise InputError(f"{what} has no line to walk along")
    return parts


def _truthy(value, fid, fieldname):
    if value is None or value == "":
        return True
    text = str(value).strip().lower()
    if text in ("1", "true", "yes", "indoor", "in", "t", "y"):
        return True
    if text in ("0", "false", "no", "outdoor", "out", "f", "n"):
        return False
    raise InputError(f"{value!r} is neither indoor (1/true/yes/indoor) nor outdoor (0/false/no/outdoor)",
                     feature=fid, field=fieldname)

