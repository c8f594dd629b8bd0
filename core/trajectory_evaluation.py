"""Trajectory evaluation against a reference (thesis §VI.2).

A dense reference (``Reference.kind == "track"``: DGNSS, per-step ground
truth) is interpolated at the trajectory's times; sparse landmarks
(``"landmarks"``: IPIN ``POSI`` waypoints, surveyed points) are matched at
their own times, the trajectory being interpolated there.  Statistics of the
planimetric error: mean, median, RMSE, 75th/95th percentile, max, and the
IPIN-style score: 75th percentile of (horizontal error + 15 m × |floor
difference|), floors compared where both levels are known.
"""

from dataclasses import dataclass, replace

import numpy as np
from pyproj import Transformer

from .crs import parse_crs
from .errors import InputError

FLOOR_PENALTY = 15.0  # m per wrong floor (IPIN competition metric)
# floor_checked: points where both the trajectory and the reference have a floor; wrong_floor: those of them
# on another floor than the reference's
STAT_KEYS = ("n", "mean", "median", "rmse", "p75", "p95", "max", "floor_checked", "wrong_floor", "ipin_score")
COUNT_KEYS = ("n", "floor_checked", "wrong_floor")
#: (name, type) of every statistic, for the writers of statistics tables
STAT_FIELDS = [(k, int if k in COUNT_KEYS else float) for k in STAT_KEYS]


@dataclass
class MetricReference:
    """Reference positions in the working metric CRS, sorted by time."""

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    level: np.ndarray
    kind: str = "track"
    levels_relative: bool = False  # levels count storeys from the walk's lowest height (see Reference)

    def __len__(self):
        return len(self.t)

    def anchored(self, level, t):
        """A copy whose relative levels are shifted so that the level at time ``t`` is ``level`` (the map's
        level at the start): absolute from then on. Unchanged when the levels are absolute or ``level`` is
        unknown."""
        if not self.levels_relative or not np.isfinite(level):
            return self
        _, _, at_start, _ = self.at(np.array([max(t, self.t[0]) if np.isfinite(t) else self.t[0]]))
        offset = float(level) - (float(at_start[0]) if np.isfinite(at_start[0]) else 0.0)
        return replace(self, level=self.level + offset, levels_relative=False)

    @classmethod
    def from_reference(cls, reference, crs):
        """Reproject a :class:`~pednav.core.traces.model.Reference` into ``crs`` (the graph's metric CRS)."""
        if reference is None or len(reference) == 0:
            raise InputError("the reference has no position")
        t = np.asarray(reference.t, dtype=float)
        x = np.asarray(reference.x, dtype=float)
        y = np.asarray(reference.y, dtype=float)
        src, dst = parse_crs(reference.crs, "reference"), parse_crs(crs, "graph")
        if src != dst:
            x, y = Transformer.from_crs(src, dst, always_xy=True).transform(x, y)
            x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
        level = np.full(len(t), np.nan) if reference.level is None else np.asarray(reference.level, dtype=float)
        ok = np.isfinite(t) & np.isfinite(x) & np.isfinite(y)
        if not ok.any():
            raise InputError("the reference has no finite position")
        order = np.argsort(t[ok], kind="stable")
        return cls(t[ok][order], x[ok][order], y[ok][order], level[ok][order], getattr(reference, "kind", "track"),
                   bool(getattr(reference, "levels_relative", False)))

    def at(self, t):
        """(x, y, level, inside) of the reference at times ``t``; ``inside`` is False outside its time span
        (level: the last known level at or before t, NaN when unknown)."""
        t = np.asarray(t, dtype=float)
        inside = (t >= self.t[0]) & (t <= self.t[-1])
        x = np.interp(t, self.t, self.x)
        y = np.interp(t, self.t, self.y)
        i = np.clip(np.searchsorted(self.t, t, side="right") - 1, 0, len(self.t) - 1)
        return x, y, self.level[i], inside


def check_overlap(ref, t, what="trajectory"):
    """InputError when the reference and times ``t`` do not overlap in time."""
    t = np.asarray(t, dtype=float)
    if len(t) == 0 or t[-1] < ref.t[0] or t[0] > ref.t[-1]:
        span = f"[{t[0]:.1f}, {t[-1]:.1f}] s" if len(t) else "no time"
        raise InputError(f"the reference spans [{ref.t[0]:.1f}, {ref.t[-1]:.1f}] s and the {what} {span}: "
                         "no time overlap (are they on the same clock?)")


@dataclass
class ErrorSeries:
    """Errors of one run: at ``t`` (step times, or landmark times), NaN where not evaluated."""

    t: np.ndarray
    error: np.ndarray  # planimetric error, m
    floor_diff: np.ndarray  # |level − reference level|, NaN where either is unknown

    def valid(self):
        return np.isfinite(self.error)


def errors_at_steps(t, x, y, level, ref):
    """Planimetric error of positions (x, y) at times t against the reference interpolated there."""
    rx, ry, rl, inside = ref.at(t)
    err = np.where(inside, np.hypot(np.asarray(x) - rx, np.asarray(y) - ry), np.nan)
    fd = np.where(inside, np.abs(np.asarray(level, dtype=float) - rl), np.nan)
    return ErrorSeries(np.asarray(t, dtype=float), err, fd)


def errors_at_landmarks(t, x, y, level, ref):
    """Errors at the landmark times: the trajectory is interpolated there (level: last before)."""
    t = np.asarray(t, dtype=float)
    inside = (ref.t >= t[0]) & (ref.t <= t[-1])
    ex, ey = np.interp(ref.t, t, x), np.interp(ref.t, t, y)
    i = np.clip(np.searchsorted(t, ref.t, side="right") - 1, 0, len(t) - 1)
    err = np.where(inside, np.hypot(ex - ref.x, ey - ref.y), np.nan)
    fd = np.where(inside, np.abs(np.asarray(level, dtype=float)[i] - ref.level), np.nan)
    return ErrorSeries(ref.t.copy(), err, fd)


def evaluate(t, x, y, level, ref):
    """The :class:`ErrorSeries` used for statistics: per step for a track, per landmark for landmarks."""
    check_overlap(ref, t)
    if ref.kind == "landmarks":
        return errors_at_landmarks(t, x, y, level, ref)
    return errors_at_steps(t, x, y, level, ref)


def error_stats(series):
    """Statistics of an :class:`ErrorSeries` (None values when nothing was evaluated)."""
    ok = series.valid()
    e = series.error[ok]
    if e.size == 0:
        return {k: (0 if k in COUNT_KEYS else None) for k in STAT_KEYS}
    checked = np.isfinite(series.floor_diff[ok])
    floors = np.round(np.where(checked, series.floor_diff[ok], 0.0))  # no floor on either side: not counted
    return {
        "n": int(e.size), "mean": float(e.mean()), "median": float(np.median(e)),
        "rmse": float(np.sqrt(np.mean(e * e))), "p75": float(np.percentile(e, 75)),
        "p95": float(np.percentile(e, 95)), "max": float(e.max()),
        "floor_checked": int(np.count_nonzero(checked)), "wrong_floor": int(np.count_nonzero(floors > 0)),
        "ipin_score": float(np.percentile(e + FLOOR_PENALTY * floors, 75)),
    }


def evaluate_runs(runs, ref):
    """``runs``: name → (t, x, y, level).  Returns name → (ErrorSeries, stats)."""
    return {name: (s := evaluate(t, x, y, lv, ref), error_stats(s)) for name, (t, x, y, lv) in runs.items()}


def _number(value, source, name, fid):
    """``value`` as a finite float, else InputError naming the layer, field and feature."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        v = np.nan
    if not np.isfinite(v):
        raise InputError(f"{value!r} is not a finite number", source=source, field=name, feature=fid)
    return v


def trajectory_from_features(features, crs, time_field="time", level_field="level"):
    """(t, x, y, level) of a point layer (a FeatureSet) in ``crs``, sorted by time.

    Features without geometry or time raise ``InputError`` naming the feature."""
    if len(features) == 0:
        raise InputError("the trajectory layer has no feature", source=features.name)
    if time_field not in features.features[0].attributes:
        raise InputError(f"no field '{time_field}' (seconds on the trace's clock)", source=features.name,
                         field=time_field)
    rows = []
    for f in features:
        g = f.geometry
        tv = f.attributes.get(time_field)
        if g is None or g.is_empty or tv is None:
            raise InputError("point without geometry or time", source=features.name, feature=f.fid)
        lv = f.attributes.get(level_field) if level_field else None
        rows.append((_number(tv, features.name, time_field, f.fid), g.x if g.geom_type == "Point" else g.centroid.x,
                     g.y if g.geom_type == "Point" else g.centroid.y,
                     np.nan if lv is None else _number(lv, features.name, level_field, f.fid)))
    t, x, y, lv = (np.array(c, dtype=float) for c in zip(*rows))
    src, dst = parse_crs(features.crs, f"layer '{features.name}'"), parse_crs(crs, "reference")
    if src != dst:
        x, y = (np.asarray(v, dtype=float) for v in Transformer.from_crs(src, dst, always_xy=True).transform(x, y))
    order = np.argsort(t, kind="stable")
    return t[order], x[order], y[order], lv[order]
