"""Labelled segments (trace_id, t_start, t_end, class): CSV import/export and automatic
derivation from a trace's reference trajectory and the map.

The thesis labelled by hand with shake markers (§IV.4.4.2); here labels come from
ground truth: static where the reference stops, NW on straight stretches, Co where it
turns by more than a threshold, stairs/lift where the level changes (told apart by
vertical and horizontal speed), building entry/exit where it crosses a building
outline through a door.  Whatever cannot be decided is reported, not guessed."""

import csv
import io
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import NamedTuple

import numpy as np
import shapely
from scipy import signal
from scipy.ndimage import uniform_filter1d

from ..angles import wrap_angle
from ..crs import LocalFrame, parse_crs
from ..errors import InputError
from ..traces.common import read_text
from . import CLASSES

CSV_FIELDS = ("trace_id", "t_start", "t_end", "class", "simulated", "source")


@dataclass
class LabelSegment:
    """One labelled stretch of a trace; times on the trace's clock (s)."""

    trace_id: str
    t_start: float
    t_end: float
    label: str
    simulated: bool = False
    source: str = ""

    @property
    def duration(self):
        return self.t_end - self.t_start


def check_segment(seg, where):
    """InputError naming ``where`` when ``seg`` is not a valid segment."""
    if seg.label not in CLASSES:
        raise InputError(f"{where}: field 'class' is '{seg.label}', expected one of {', '.join(CLASSES)}")
    if not (np.isfinite(seg.t_start) and np.isfinite(seg.t_end)) or seg.t_end <= seg.t_start:
        raise InputError(f"{where}: t_start={seg.t_start}, t_end={seg.t_end}; expected finite times with "
                         "t_end > t_start")


def read_labels_csv(path):
    """Segments from a CSV with a header ``trace_id,t_start,t_end,class`` (optional ``simulated``, ``source``);
    read as any text table (UTF-8 or Latin-1, BOM dropped, a binary file refused: ``read_text``)."""
    path = Path(path)
    reader = csv.DictReader(io.StringIO(read_text(path), newline=""))
    missing = [f for f in CSV_FIELDS[:4] if f not in (reader.fieldnames or [])]
    if missing:
        raise InputError(f"{path}: line 1: missing column(s) {', '.join(missing)}; expected a header "
                         f"{','.join(CSV_FIELDS[:4])}[,simulated,source]")
    out = []
    for line, row in enumerate(reader, start=2):
        where = f"{path}: line {line}"
        try:
            t0, t1 = float(row["t_start"]), float(row["t_end"])
        except (TypeError, ValueError) as exc:
            raise InputError(f"{where}: t_start/t_end must be numbers (s), got "
                             f"'{row['t_start']}', '{row['t_end']}'") from exc
        sim = str(row.get("simulated") or "").strip().lower() in ("1", "true", "yes")
        seg = LabelSegment(str(row["trace_id"]).strip(), t0, t1, str(row["class"]).strip(), sim,
                           (row.get("source") or "csv").strip())
        if not seg.trace_id:
            raise InputError(f"{where}: field 'trace_id' is empty")
        check_segment(seg, where)
        out.append(seg)
    if not out:
        raise InputError(f"{path}: no label line after the header (expected trace_id,t_start,t_end,class rows)")
    return out


def write_labels_csv(segments, path):
    """Write segments as CSV (the format :func:`read_labels_csv` reads)."""
    with Path(path).open("w", newline="", encoding="utf-8") as handle:
        writer = csv.writer(handle)
        writer.writerow(CSV_FIELDS)
        for s in segments:
            writer.writerow([s.trace_id, f"{s.t_start:.3f}", f"{s.t_end:.3f}", s.label, int(bool(s.simulated)),
                             s.source])


def resolve_overlaps(segments, resolution_s=0.05):
    """Segments of one trace without overlaps: a shorter segment inside a longer one
    (a landing corner inside a flight of stairs) cuts it.  Order of the result: by time."""
    if len(segments) < 2:
        return list(segments)
    t0 = min(s.t_start for s in segments)
    t1 = max(s.t_end for s in segments)
    grid = t0 + np.arange(int(np.ceil((t1 - t0) / resolution_s)) + 1) * resolution_s
    owner = np.full(len(grid), -1)
    for i in sorted(range(len(segments)), key=lambda k: -segments[k].duration):
        s = segments[i]
        owner[(grid >= s.t_start) & (grid < s.t_end)] = i
    out = []
    change = np.flatnonzero(owner[1:] != owner[:-1]) + 1
    for a, b in zip(np.concatenate([[0], change]), np.concatenate([change, [len(grid)]])):
        if owner[a] < 0:
            continue
        s = segments[owner[a]]
        out.append(LabelSegment(s.trace_id, max(s.t_start, float(grid[a])), min(s.t_end, float(grid[b - 1]) +
                                resolution_s), s.label, s.simulated, s.source))
    return out


def count_by_class(segments):
    """{class: (segments, seconds)} over ``segments``, in Table 4 order."""
    n, secs = Counter(), Counter()
    for s in segments:
        n[s.label] += 1
        secs[s.label] += s.duration
    return {c: (n[c], secs[c]) for c in CLASSES if n[c]}


@dataclass
class LabelParams:
    """Thresholds of the automatic labelling (defaults in brackets in docs/motion.md)."""

    grid_hz: float = 10.0
    static_speed: float = 0.25  # m/s: below it the reference "stops"
    static_min_s: float = 1.5
    turn_deg: float = 60.0  # Co where the heading changes by more than this (SPEC §4 default)
    straight_deg: float = 20.0  # NW only where the heading changes by less than this
    turn_span_s: float = 1.5  # heading before/after each instant over this span
    turn_rate_deg_s: float = 20.0  # a corner is a run of turning faster than this
    co_min_s: float = 1.0
    co_max_s: float = 4.0
    door_s: float = 3.5  # mean door duration (§IV.4.6)
    door_tolerance_m: float = 3.0
    vertical_speed_min: float = 0.12  # m/s of barometric height: moving vertically
    lift_vertical_speed: float = 0.6  # m/s: faster than any stairs
    lift_horizontal_speed: float = 0.3  # m/s: a lift does not move horizontally
    stairs_horizontal_speed: float = 0.2
    level_height_m: float = 3.5  # used only without a barometer
    max_reference_gap_s: float = 3.0  # dense tracks only


@dataclass
class LabelReport:
    """What the automatic labelling found and what it could not decide."""

    trace_id: str
    counts: dict = field(default_factory=dict)  # class -> (segments, seconds)
    undecided: list = field(default_factory=list)  # (t_start, t_end, reason)
    notes: list = field(default_factory=list)

    def undecided_seconds(self):
        return float(sum(e - s for s, e, _ in self.undecided))

    def summary(self):
        parts = [f"{c}: {n} ({s:.1f} s)" for c, (n, s) in self.counts.items()]
        text = f"{self.trace_id}: " + (", ".join(parts) or "no segment")
        if self.undecided:
            reasons = Counter(r for _, _, r in self.undecided)
            text += f"; undecided {len(self.undecided)} ({self.undecided_seconds():.1f} s): " + \
                    ", ".join(f"{r} ×{n}" for r, n in reasons.items())
        return text


_UNDECIDED = "?"


def _assign(code, reason, sel, label, why=""):
    code[sel] = label
    reason[sel] = why


def _runs(mask):
    """(start, stop) index pairs of the True runs of ``mask``."""
    d = np.diff(np.concatenate([[0], mask.astype(np.int8), [0]]))
    return np.flatnonzero(d == 1), np.flatnonzero(d == -1)


def _height_from_pressure(trace, t, cutoff_hz=0.3):
    p = trace.pressure
    vals = np.asarray(p.values, dtype=float).reshape(len(p.t), -1)[:, 0]
    ok = np.isfinite(vals)
    if ok.sum() < 4:
        return None
    h = 44330.8 * (1.0 - (np.interp(t, p.t[ok], vals[ok]) / np.nanmedian(vals)) ** 0.190263)
    rate = 1.0 / (t[1] - t[0])
    sos = signal.butter(2, cutoff_hz, fs=rate, output="sos")
    return signal.sosfiltfilt(sos, h) if len(h) > 15 else h


def derive_labels(trace, buildings=None, doors=None, params=None, map_crs=None):
    """Label segments of ``trace`` from its reference (and optional building outlines and doors,
    shapely geometries in ``map_crs``, default the reference's CRS).  Returns ``(segments, LabelReport)``.
    (The rules assign classes one after the other on one code array, later rules over earlier ones: their
    order is the labelling, kept here in one place.)"""
    params = params or LabelParams()
    grid, buildings, doors = _label_grid(trace, buildings, doors, params, map_crs)
    t, x, y = grid.t, grid.x, grid.y
    report = LabelReport(trace.name)
    code = np.full(len(t), "", dtype=object)
    reason = np.full(len(t), "", dtype=object)
    speed, turn = _speed_and_turn(t, x, y, params)
    moving = speed >= params.static_speed
    _assign(code, reason, moving & (turn < np.radians(params.straight_deg)), "NW")
    _assign(code, reason, moving & (turn >= np.radians(params.straight_deg)), _UNDECIDED,
            "curving between the straight and corner thresholds")
    _label_corners(t, x, y, code, reason, params)
    _label_stops(trace.reference.kind, grid, ~moving, code, reason, params)
    if trace.reference.kind == "track":
        for g in np.flatnonzero(np.diff(grid.rt) > params.max_reference_gap_s):
            sel = (t > grid.rt[g]) & (t < grid.rt[g + 1])
            _assign(code, reason, sel, _UNDECIDED, "gap in the reference track")
    _label_doors(t, x, y, code, reason, buildings, doors, params, report)
    _label_vertical(trace, t, grid.rt, grid.rlev, speed, code, reason, params, report)
    segments = _label_segments(trace, grid, code, reason, report, 1.0 / params.grid_hz)
    report.counts = count_by_class(segments)
    return segments, report


class _LabelGrid(NamedTuple):
    """The reference sorted by time (``rt``, metric ``rx``, ``ry``, ``rlev``) and interpolated on the labelling
    grid ``t`` (``x``, ``y``)."""

    rt: np.ndarray
    rx: np.ndarray
    ry: np.ndarray
    rlev: np.ndarray
    t: np.ndarray
    x: np.ndarray
    y: np.ndarray


def _label_grid(trace, buildings, doors, params, map_crs):
    """(:class:`_LabelGrid`, buildings, doors): the reference on a grid of ``params.grid_hz``, the map
    geometries in its metric frame; an error when there is no reference or it is too short."""
    ref = trace.reference
    if ref is None or len(ref) < 2:
        raise InputError(f"trace '{trace.name}' ({trace.source}) has no reference trajectory to label from")
    order = np.argsort(ref.t, kind="stable")
    mx, my, frame = ref.to_metric()
    rt, rx, ry = np.asarray(ref.t, dtype=float)[order], mx[order], my[order]
    map_frame = LocalFrame(parse_crs(map_crs, "map layers"), frame.metric) if map_crs is not None else frame
    if not map_frame.is_identity:
        buildings = [map_frame.geometry_to_metric(g) for g in buildings or []]
        doors = [map_frame.geometry_to_metric(g) for g in doors or []]
    t = np.arange(rt[0], rt[-1] + 1e-9, 1.0 / params.grid_hz)
    if len(t) < 4:
        raise InputError(f"trace '{trace.name}': reference spans {rt[-1] - rt[0]:.2f} s, too short to label")
    grid = _LabelGrid(rt, rx, ry, np.asarray(ref.level, dtype=float)[order], t, np.interp(t, rt, rx),
                      np.interp(t, rt, ry))
    return grid, buildings, doors


def _speed_and_turn(t, x, y, params):
    """Horizontal speed (chord over one second) and heading change (chords over ``turn_span_s`` before / after
    each instant, 0 where a chord is under 0.5 m) on the grid."""
    dt = 1.0 / params.grid_hz
    half = max(1, int(round(0.5 * params.grid_hz)))
    speed = np.hypot(x[2 * half:] - x[:-2 * half], y[2 * half:] - y[:-2 * half]) / (2 * half * dt)
    speed = np.concatenate([np.full(half, speed[0]), speed, np.full(half, speed[-1])])
    k = max(1, int(round(params.turn_span_s * params.grid_hz)))
    idx = np.arange(len(t))
    back, fwd = np.clip(idx - k, 0, len(t) - 1), np.clip(idx + k, 0, len(t) - 1)
    head_in = np.arctan2(x - x[back], y - y[back])
    head_out = np.arctan2(x[fwd] - x, y[fwd] - y)
    chord_ok = (np.hypot(x - x[back], y - y[back]) > 0.5) & (np.hypot(x[fwd] - x, y[fwd] - y) > 0.5)
    return speed, np.where(chord_ok, np.abs(wrap_angle(head_out - head_in)), 0.0)


def _label_corners(t, x, y, code, reason, params):
    """Co over runs of sustained turning (smoothed heading rate above ``turn_rate_deg_s``) whose total heading
    change exceeds ``turn_deg``, ``co_min_s`` to ``co_max_s`` long around the peak rate."""
    dt = 1.0 / params.grid_hz
    half = max(1, int(round(0.5 * params.grid_hz)))
    dxc, dyc = x[2 * half:] - x[:-2 * half], y[2 * half:] - y[:-2 * half]
    heading = np.full(len(t), np.nan)
    heading[half:-half] = np.arctan2(dxc, dyc)
    heading[np.hypot(np.pad(dxc, half, mode="edge"), np.pad(dyc, half, mode="edge")) < 0.2] = np.nan
    good = np.isfinite(heading)
    if good.sum() < 2:
        return
    heading = np.interp(t, t[good], np.unwrap(heading[good]))
    smooth = uniform_filter1d(heading, max(1, int(round(params.grid_hz))), mode="nearest")
    rate = np.abs(np.gradient(smooth, dt))
    for a, b in zip(*_runs(rate > np.radians(params.turn_rate_deg_s))):
        if abs(smooth[b - 1] - smooth[a]) < np.radians(params.turn_deg):
            continue
        peak = a + int(np.argmax(rate[a:b]))
        dur = float(np.clip((b - a) * dt, params.co_min_s, params.co_max_s))
        lo = min(max(t[a], t[peak] - dur / 2), t[b - 1] - dur) if (b - a) * dt > dur else t[peak] - dur / 2
        _assign(code, reason, (t >= lo) & (t <= lo + dur), "Co")


def _label_stops(kind, grid, stopped, code, reason, params):
    """Static over stops of at least ``static_min_s`` (shorter ones undecided); a landmark reference only
    proves a stop where a landmark repeats (and not at a corner, where the chord speed dips)."""
    t, dt = grid.t, 1.0 / params.grid_hz
    if kind == "landmarks":
        same = np.hypot(np.diff(grid.rx), np.diff(grid.ry)) < 0.5
        proven = np.zeros(len(t), bool)
        for i in np.flatnonzero(same):
            proven |= (t >= grid.rt[i]) & (t <= grid.rt[i + 1])
        corner = code == "Co"
        _assign(code, reason, stopped & ~proven & ~corner, _UNDECIDED, "slow between landmarks (stop not proven)")
        stopped = stopped & proven & ~corner
    for a, b in zip(*_runs(stopped)):
        if (b - a) * dt >= params.static_min_s:
            _assign(code, reason, slice(a, b), "Static")
        else:
            _assign(code, reason, slice(a, b), _UNDECIDED, "short stop")


def _label_segments(trace, grid, code, reason, report, dt):
    """The runs of one code (and reason) as :class:`LabelSegment` (undecided runs to ``report.undecided``),
    clipped to the reference's end."""
    t = grid.t
    segments = []
    change = np.flatnonzero((code[1:] != code[:-1]) | (reason[1:] != reason[:-1])) + 1
    bounds = np.concatenate([[0], change, [len(t)]])
    for a, b in zip(bounds[:-1], bounds[1:]):
        t0, t1 = t[a], t[b - 1] + dt if b == len(t) else t[b]
        t1 = min(t1, grid.rt[-1])
        if t1 <= t0 or code[a] == "":
            continue
        if code[a] == _UNDECIDED:
            report.undecided.append((float(t0), float(t1), reason[a]))
        else:
            segments.append(LabelSegment(trace.name, float(t0), float(t1), code[a], bool(trace.simulated), "derived"))
    return segments


def _label_doors(t, x, y, code, reason, buildings, doors, params, report):
    if not buildings:
        report.notes.append("no building outlines given: Do_Entry / Do_Exit not derived")
        return
    outline = shapely.union_all([b for b in buildings if b is not None and not b.is_empty])
    inside = shapely.contains_xy(outline, x, y)
    cross = np.flatnonzero(inside[1:] != inside[:-1])
    door_geom = shapely.union_all([d for d in (doors or []) if d is not None and not d.is_empty]) if doors else None
    if door_geom is None or door_geom.is_empty:
        report.notes.append("no door features given: outline crossings cannot be told to be doors")
    for i in cross:
        cx, cy = (x[i] + x[i + 1]) / 2, (y[i] + y[i + 1]) / 2
        sel = np.abs(t - (t[i] + t[i + 1]) / 2) <= params.door_s / 2
        near = door_geom is not None and not door_geom.is_empty and \
            shapely.distance(shapely.Point(cx, cy), door_geom) <= params.door_tolerance_m
        if near:
            _assign(code, reason, sel, "Do_Entry" if inside[i + 1] else "Do_Exit")
        else:
            _assign(code, reason, sel, _UNDECIDED, "crosses a building outline away from any door")


def _label_vertical(trace, t, rt, rlev, speed, code, reason, params, report):
    known = np.isfinite(rlev)
    if known.sum() < 2:
        report.notes.append("reference carries no levels: stairs / lift not derived")
        return
    kt, kl = rt[known], rlev[known]
    changes = np.flatnonzero(kl[1:] != kl[:-1])
    if not len(changes):
        return
    height = _height_from_pressure(trace, t) if trace.pressure is not None and len(trace.pressure) else None
    if height is None:
        report.notes.append("no barometer: stairs / lift placed over the whole level-change interval")
    dt = t[1] - t[0]
    mids = np.concatenate([[t[0]], (kt[changes[1:]] + kt[changes[:-1] + 1]) / 2, [t[-1]]])
    for n, c in enumerate(changes):
        up = kl[c + 1] > kl[c]
        if height is not None:
            # the vertical run may precede the first reference sample on the new level (levels taken
            # from waypoints): search between the neighbouring level changes
            vz = np.gradient(height, dt)
            win = (t >= mids[n]) & (t <= mids[n + 1])
            moving_v = win & (np.abs(vz) >= params.vertical_speed_min) & (np.sign(vz) == (1 if up else -1))
            a_s, b_s = _runs(moving_v)
            if not len(a_s):
                sel = (t >= kt[c]) & (t <= kt[c + 1])
                _assign(code, reason, sel, _UNDECIDED, "level changes but the barometer shows no vertical motion")
                continue
            groups = []  # runs separated by short pauses (landings) are one change
            for aa, bb in zip(a_s, b_s):
                if groups and (aa - groups[-1][1]) * dt < 4.0:
                    groups[-1][1] = bb
                else:
                    groups.append([aa, bb])
            a, b = max(groups, key=lambda g: abs(height[g[1] - 1] - height[g[0]]))
            sel = np.zeros(len(t), bool)
            sel[a:b] = True
            v_vert = abs(height[b - 1] - height[a]) / max((b - a) * dt, dt)
        else:
            sel = (t >= kt[c]) & (t <= kt[c + 1])
            v_vert = abs(kl[c + 1] - kl[c]) * params.level_height_m / max(kt[c + 1] - kt[c], dt)
        v_hor = float(np.median(speed[sel]))
        if v_vert >= params.lift_vertical_speed and v_hor <= params.lift_horizontal_speed:
            label = "EU" if up else "ED"
        elif v_vert < params.lift_vertical_speed and v_hor >= params.stairs_horizontal_speed:
            label = "US" if up else "DS"
        else:
            _assign(code, reason, sel, _UNDECIDED, f"level change with vertical {v_vert:.2f} m/s and horizontal "
                    f"{v_hor:.2f} m/s fits neither stairs nor lift")
            continue
        _assign(code, reason, sel, label)
