"""The output tables of a replay: one schema for ``pednav:replay`` and the replay dock.

Both write these tables (the dock all of them into one GeoPackage; Processing ``trajectory``,
``tracks`` and ``detections`` to its sinks), so a layer from either is styled by the same QML and
compared field by field.  Tables (field types: int, float, str, bool, ``"datetime"``):

- ``trajectory``  one point per step at the filtered estimate (without a graph: at the PDR position, the
  filter's fields None): ``step``, ``time`` (s on the trace clock),
  ``datetime`` (UTC), ``trace``, ``x``, ``y``, ``level``, ``spread``, ``best_x``, ``best_y``, ``edge``,
  ``k`` (k̂), ``beta_deg`` (β̂), ``alpha`` (α̂), ``heading_offset_deg`` (γ̂), ``neff``, ``resampled``,
  ``recovered``, ``observations``, ``hypotheses`` (distinct clusters of the cloud), ``injected`` (particles
  re-drawn by the recovery), ``gnss_fix`` (index of the fix used, −1 none), ``gnss_indicators``,
  ``step_length``, ``heading_pdr_deg``, ``pdr_x``, ``pdr_y``, ``ref_x``, ``ref_y``, ``error`` /
  ``error_pdr`` / ``error_surface`` (m, None without a reference; ``error`` is the shown position's);
- ``pdr``, ``reference``  one point per step (PDR-only position; reference at the step time);
- ``tracks``  one line per run, ``kind`` = filtered / pdr / surface / reference, with its error statistics;
- ``detections``  POI detections (accepted and rejected), when the replay made any;
- ``errors``  no geometry, one row per step: the error of every run and both levels;
- ``statistics``  no geometry, one row per run: the statistics of ``core.trajectory_evaluation.STAT_KEYS``.

Coordinates are in the replay's metric CRS unless ``to_output(x, y)`` reprojects them (lengths and
errors stay in metres).  NaN values are written as NULL by the writers.
"""

import math
from dataclasses import dataclass, field
from datetime import datetime, timezone

import numpy as np
from shapely.geometry import LineString, Point

from .feature_sets import Feature
from .motion.detection import DETECTION_FIELDS, detection_records
from .trajectory_evaluation import STAT_FIELDS

#: Base of the ``datetime`` fields when the trace has no absolute time (``meta["t0_unix"]``).
DEFAULT_T0_UNIX = 946_684_800.0  # 2000-01-01T00:00:00Z
RUN_KINDS = {"graph": "filtered", "pdr": "pdr", "surface": "surface"}  # result.stats key → track kind

TRAJECTORY_FIELDS = [
    ("step", int), ("time", float), ("datetime", "datetime"), ("trace", str), ("x", float), ("y", float),
    ("level", float), ("spread", float), ("best_x", float), ("best_y", float), ("edge", int), ("k", float),
    ("beta_deg", float), ("alpha", int), ("heading_offset_deg", float), ("neff", float), ("resampled", bool),
    ("recovered", bool), ("observations", int), ("hypotheses", int), ("injected", int), ("gnss_fix", int),
    ("gnss_indicators", str),
    ("step_length", float), ("heading_pdr_deg", float), ("pdr_x", float), ("pdr_y", float), ("ref_x", float),
    ("ref_y", float), ("error", float), ("error_pdr", float), ("error_surface", float)]
STEP_POINT_FIELDS = [("step", int), ("time", float), ("datetime", "datetime")]
TRACK_FIELDS = [("kind", str), ("trace", str), ("steps", int), ("length_m", float), ("t_start", float),
                ("t_end", float), ("datetime_start", "datetime"), ("datetime_end", "datetime")] + \
               STAT_FIELDS
REPLAY_DETECTION_FIELDS = DETECTION_FIELDS[:2] + [("datetime", "datetime")] + DETECTION_FIELDS[2:]
ERROR_FIELDS = STEP_POINT_FIELDS + [("error_graph", float), ("error_pdr", float), ("error_surface", float),
                                    ("level", float), ("reference_level", float)]
STATISTICS_FIELDS = [("run", str), ("trace", str)] + STAT_FIELDS


@dataclass
class Table:
    """One output layer: name, field spec, geometry type ("point", "line" or None) and its features."""

    name: str
    fields: list
    geometry: str = None
    features: list = field(default_factory=list)

    def add(self, geometry, **values):
        self.features.append(Feature(len(self.features), geometry, {n: values.get(n) for n, _ in self.fields}))


def step_datetimes(t, t0_unix=None):
    """UTC datetimes of the times ``t`` (s on the trace clock; ``t0_unix``: the clock's epoch, if known)."""
    base = DEFAULT_T0_UNIX if t0_unix is None or not math.isfinite(float(t0_unix)) else float(t0_unix)
    return [datetime.fromtimestamp(round((base + float(s)) * 1000.0) / 1000.0, tz=timezone.utc) for s in t]


def _identity(x, y):
    return np.asarray(x, dtype=float), np.asarray(y, dtype=float)


def _point(x, y):
    return Point(float(x), float(y)) if math.isfinite(x) and math.isfinite(y) else None


def _line(xy):
    xy = xy[np.isfinite(xy).all(axis=1)]
    return LineString(xy) if len(xy) >= 2 else None


def replay_tables(result, trace_name="", t0_unix=None, detections=(), to_output=None):
    """The tables of ``result`` (a :class:`~pednav.core.replay.ReplayResult`); ``detections``: rows of
    :class:`~pednav.core.motion.detection.POIObserver`; ``to_output(x, y)`` reprojects coordinates."""
    to_output = to_output or _identity
    n = len(result.t)
    when = step_datetimes(result.t, t0_unix)
    nan = np.full(n, np.nan)
    errors = {run: result.error.get(run, nan) for run in ("graph", "pdr", "surface")}
    px, py = to_output(result.pdr_xy[:, 0], result.pdr_xy[:, 1])
    ref_xy = result.reference_xy if result.reference_xy is not None else np.column_stack([nan, nan])
    rx, ry = to_output(ref_xy[:, 0], ref_xy[:, 1])
    level = result.filtered["level"] if result.has_graph else result.pdr_level
    traj = _trajectory(result, trace_name, when, errors, (px, py), (rx, ry), to_output)
    pdr = Table("pdr", STEP_POINT_FIELDS + [("error", float)], "point")
    for i in range(n):
        pdr.add(_point(px[i], py[i]), step=i, time=float(result.t[i]), datetime=when[i], error=errors["pdr"][i])
    tables = [traj, pdr]
    if result.reference_xy is not None:
        ref = Table("reference", STEP_POINT_FIELDS + [("level", float)], "point")
        for i in range(n):
            ref.add(_point(rx[i], ry[i]), step=i, time=float(result.t[i]), datetime=when[i],
                    level=result.reference_level[i])
        tables.append(ref)
    tables.append(_tracks(result, trace_name, when, to_output))
    if detections:
        det = Table("detections", REPLAY_DETECTION_FIELDS, "point")
        for attrs, xy in detection_records(detections, to_output):
            dt = step_datetimes([attrs["time"]], t0_unix)[0] if attrs["time"] is not None else None
            det.add(Point(xy) if xy is not None else None, datetime=dt, **attrs)
        tables.append(det)
    err = Table("errors", ERROR_FIELDS)
    ref_level = result.reference_level if result.reference_level is not None else nan
    for i in range(n):
        err.add(None, step=i, time=float(result.t[i]), datetime=when[i], error_graph=errors["graph"][i],
                error_pdr=errors["pdr"][i], error_surface=errors["surface"][i], level=level[i],
                reference_level=ref_level[i])
    tables.append(err)
    stat = Table("statistics", STATISTICS_FIELDS)
    for run, stats in result.stats.items():
        stat.add(None, run=RUN_KINDS.get(run, run), trace=trace_name, **stats)
    tables.append(stat)
    return tables


def _trajectory(result, trace_name, when, errors, pdr_xy, ref_xy, to_output):
    """The ``trajectory`` table: one point per step at the filtered estimate (without a graph: the PDR's)."""
    n = len(result.t)
    nan = np.full(n, np.nan)
    (px, py), (rx, ry) = pdr_xy, ref_xy
    indicators = result.gnss_indicators()
    steps = result.steps
    traj = Table("trajectory", TRAJECTORY_FIELDS, "point")
    if result.has_graph:
        f = result.filtered
        x, y = to_output(f["x"], f["y"])
        bx, by = to_output(f["best_x"], f["best_y"])
        shown_error = errors["graph"]
    else:  # no map: the PDR baseline, the filter's fields None
        f = {"level": result.pdr_level}
        x, y, bx, by = px, py, nan, nan
        shown_error = errors["pdr"]

    def per_step(name, i, kind, convert=None):
        if name not in f:
            return None
        value = f[name][i]
        return kind(convert(value) if convert else value)

    for i in range(n):
        traj.add(_point(x[i], y[i]), step=i, time=float(result.t[i]), datetime=when[i], trace=trace_name,
                 x=x[i], y=y[i], level=f["level"][i], spread=per_step("spread", i, float), best_x=bx[i],
                 best_y=by[i], edge=per_step("edge", i, int), k=per_step("k", i, float),
                 beta_deg=per_step("beta", i, float, np.degrees), alpha=per_step("alpha", i, int),
                 heading_offset_deg=per_step("heading_offset", i, float, np.degrees), neff=per_step("neff", i, float),
                 resampled=per_step("resampled", i, bool), recovered=per_step("recovered", i, bool),
                 observations=per_step("observations", i, int), hypotheses=per_step("hypotheses", i, int),
                 injected=per_step("injected", i, int), gnss_fix=per_step("gnss_fix", i, int),
                 gnss_indicators=indicators[i] or None, step_length=float(steps.length[i]),
                 heading_pdr_deg=float(np.degrees(steps.heading[i])), pdr_x=px[i], pdr_y=py[i], ref_x=rx[i],
                 ref_y=ry[i], error=shown_error[i], error_pdr=errors["pdr"][i], error_surface=errors["surface"][i])
    return traj


def _tracks(result, trace_name, when, to_output):
    """One line per run, its length measured in the metric CRS."""
    f, n = result.filtered, len(result.t)
    lines = {"filtered": np.column_stack([f["x"], f["y"]])} if f is not None else {}
    lines["pdr"] = np.vstack([np.asarray(result.start_xy, dtype=float)[None, :], result.pdr_xy])
    if result.surface is not None:
        lines["surface"] = np.column_stack([result.surface["x"], result.surface["y"]])
    if result.reference_xy is not None:
        lines["reference"] = result.reference_xy
    runs_of = {kind: run for run, kind in RUN_KINDS.items()}
    tracks = Table("tracks", TRACK_FIELDS, "line")
    for kind, xy in lines.items():
        metric = _line(np.asarray(xy, dtype=float))
        geom = None
        if metric is not None:
            ox, oy = to_output(*np.asarray(metric.coords).T)
            geom = LineString(np.column_stack([ox, oy]))
        stats = result.stats.get(runs_of.get(kind), {}) if kind != "reference" else {}
        tracks.add(geom, kind=kind, trace=trace_name, steps=n, length_m=metric.length if metric else None,
                   t_start=float(result.t[0]) if n else None, t_end=float(result.t[-1]) if n else None,
                   datetime_start=when[0] if n else None, datetime_end=when[-1] if n else None, **stats)
    return tracks
