"""Where, when and on which level a walk starts: one choice shared by ``pednav:pdr`` and ``pednav:replay``.

Start time: ``start_time`` (START_TIME) when given, else the first landmark's time of a landmark reference
(the first IPIN POSI landmark, the first Microsoft waypoint), else none (a dense track starts at the first
step). Steps before it are not integrated: IPIN walks begin with 20–40 s of phone calibration motions that
the step detector takes for steps.

Start position, the first of these that exists:

1. ``start`` (START): the user's point, with ``start_sigma`` (START_SIGMA) when stated;
2. the reference at the start time (a dense track: at the first step, or its own first point if later): a
   surveyed landmark or ground truth. Its σ is not stated: the reference is exact, but the graph's edges are
   not where people walk (a hall's edges lie metres off), so the filter's own ``init_sigma`` applies;
3. the first GNSS fix within ``gnss_init_window`` s of the first step taken from the start time on that
   passes the rejection test of :class:`~pednav.core.filter.common.GnssObservations` (satellites in use,
   accuracy, SNR, HDOP) *and* reports its accuracy: σ = that accuracy. A fix with 0 satellites in use,
   or with no or too large an accuracy, is never a start;
4. for the PDR alone, the origin of a local frame (``allow_origin``); the replay raises ``InputError``.

Start level: START_LEVEL when given, else the reference's level at the start time (whatever the position's
source) when the reference's levels are absolute (see :attr:`~pednav.core.traces.model.Reference.levels_relative`),
else the level of the map at the start point when that is unambiguous (:func:`start_level_on_map`), else the
reference's relative level when the map has that level there, else unknown (each particle takes its edge's).
"""

from dataclasses import dataclass

import numpy as np
import shapely

from .errors import InputError


@dataclass(frozen=True)
class Start:
    """The chosen start: position (metric CRS), level (NaN unknown), σ (m; NaN: not stated, the filter's
    ``init_sigma``), time (NaN: none), source."""

    x: float
    y: float
    level: float
    sigma: float
    t: float
    source: str  # "start", "reference", "gnss" or "origin"
    note: str = ""  # what was chosen and why (for the log and the report)

    def describe(self):
        level = f", level {self.level:g}" if np.isfinite(self.level) else ""
        when = f" at {self.t:.1f} s" if np.isfinite(self.t) else ""
        sigma = f", σ {self.sigma:.1f} m" if np.isfinite(self.sigma) else ""
        return f"{self.source} ({self.x:.2f}, {self.y:.2f}){level}{sigma}{when}" + \
            (f"; {self.note}" if self.note else "")


def start_time_of(reference=None, start_time=None):
    """The start time (s): ``start_time`` when finite, else the first landmark's time of a landmark reference
    (IPIN POSI, waypoints), else NaN (a dense track, e.g. per-step ground truth, starts at the first step)."""
    if start_time is not None and np.isfinite(start_time):
        return float(start_time)
    if reference is not None and len(reference) and getattr(reference, "kind", "track") == "landmarks":
        return float(np.min(reference.t))
    return float("nan")


def steps_from(steps, t0):
    """The steps taken at or after ``t0`` (all of them when ``t0`` is NaN); InputError when none is left."""
    if not np.isfinite(t0) or not len(steps):
        return steps
    keep = np.asarray(steps.t, dtype=float) >= t0
    if not keep.any():
        raise InputError(f"no step at or after the start time {t0:.1f} s (the steps end at {steps.t[-1]:.1f} s): "
                         "check START_TIME or the reference's times", field="START_TIME")
    if keep.all():
        return steps
    return steps.select(keep, skipped_before_start=int((~keep).sum()), start_time=float(t0))


def gnss_start_fix(gnss, accuracy, t_first, window):
    """Index of the first GNSS fix that may start the walk (accepted, ``accuracy`` (m, per fix) reported,
    within ``window`` s of ``t_first``), or None, and a note on the fixes refused there."""
    if gnss is None or not len(gnss):
        return None, ""
    accuracy = np.full(len(gnss), np.nan) if accuracy is None else np.asarray(accuracy, dtype=float)
    near = np.abs(gnss.t - t_first) <= window
    usable = near & gnss.accepted & np.isfinite(accuracy) & (accuracy > 0)
    if usable.any():
        return int(np.flatnonzero(usable)[0]), ""
    refused = np.flatnonzero(near)
    if not refused.size:
        return None, f"no GNSS fix within {window:g} s of the first step"
    i = int(refused[0])
    why = gnss.reason[i] or "no accuracy reported"
    return None, f"{refused.size} GNSS fix(es) near the first step refused as a start (first: {why})"


def choose_start(steps_t, start=None, start_level=np.nan, start_sigma=None, reference=None, gnss=None,
                 gnss_accuracy=None, t0=np.nan, gnss_init_window=5.0, allow_origin=False):
    """The :class:`Start` (see the module's order of sources). ``start``: (x, y) in the metric CRS;
    ``reference``: a :class:`~pednav.core.trajectory_evaluation.MetricReference`; ``gnss``: GnssObservations in that CRS
    and ``gnss_accuracy`` the fixes' reported accuracy (m, NaN unknown: see :func:`fix_accuracy`);
    ``t0``: the start time (:func:`start_time_of`); ``steps_t``: the step times from ``t0`` on."""
    level = float(start_level) if start_level is not None and np.isfinite(start_level) else np.nan
    if start_sigma is not None and not (np.isfinite(start_sigma) and start_sigma > 0):
        raise InputError(f"START_SIGMA must be > 0 m (got {start_sigma})", field="START_SIGMA")
    if reference is not None and len(reference):
        t_ref = max(t0 if np.isfinite(t0) else (float(steps_t[0]) if len(steps_t) else -np.inf), reference.t[0])
        x, y, lv, _ = reference.at(np.array([t_ref]))
        if not np.isfinite(level) and not getattr(reference, "levels_relative", False):
            level = float(lv[0])
    t_first = float(steps_t[0]) if len(steps_t) else (t0 if np.isfinite(t0) else 0.0)
    t_begin = t0 if np.isfinite(t0) else t_first  # the walk starts then (relative reference levels anchor there)
    if start is not None:
        sigma = float(start_sigma) if start_sigma is not None else float("nan")
        return Start(float(start[0]), float(start[1]), level, sigma, t_begin, "start")
    if reference is not None and len(reference):
        return Start(float(x[0]), float(y[0]), level, float("nan"), t_ref, "reference")
    i, note = gnss_start_fix(gnss, gnss_accuracy, t_first, gnss_init_window)
    if i is not None:
        return Start(float(gnss.x[i]), float(gnss.y[i]), level, float(gnss_accuracy[i]), t_begin, "gnss",
                     f"GNSS fix at {gnss.t[i]:.1f} s ({gnss.indicators[i]})")
    if allow_origin:
        return Start(0.0, 0.0, level, float("nan"), t_begin, "origin", note)
    raise InputError("no start position: no START point, no reference, and no GNSS fix that may start the walk"
                     + (f" ({note})" if note else "") + "; give a START point", field="START")


def fix_accuracy(fixes):
    """The reported accuracy (m) of every fix of a GnssFixes (NaN where unknown; empty without fixes)."""
    if fixes is None or not len(fixes) or getattr(fixes, "accuracy", None) is None:
        return np.full(0 if fixes is None else len(fixes), np.nan)
    return np.asarray(fixes.accuracy, dtype=float)


def map_levels_near(graph, x, y, radius):
    """The levels of the horizontal graph edges within ``radius`` m of (x, y) (sorted, unique)."""
    horizontal = np.flatnonzero(graph.edge_level_from == graph.edge_level_to)
    geoms = np.asarray(graph.edge_geometry, dtype=object)[horizontal]
    near = shapely.dwithin(geoms, shapely.Point(x, y), radius) if horizontal.size else np.zeros(0, bool)
    return np.unique(graph.edge_level_from[horizontal][near])


def map_level_at(graph, x, y, radius):
    """The level of the map at (x, y): the one level of every horizontal edge within ``radius`` m, or NaN
    when there is none or several (stacked floors, a stairwell)."""
    levels = map_levels_near(graph, x, y, radius)
    return float(levels[0]) if levels.size == 1 else float("nan")


def start_level_on_map(graph, x, y, radius, relative_level=np.nan):
    """(level, where from) of a start with no absolute level: the map's level at (x, y) when unambiguous;
    else ``relative_level`` (the reference's level counted from the walk's lowest floor) when the map has
    that level there (e.g. a walk starting on the lowest floor of stacked floors); else (NaN, "")."""
    levels = map_levels_near(graph, x, y, radius)
    if levels.size == 1:
        return float(levels[0]), "the map"
    if np.isfinite(relative_level) and np.any(np.abs(levels - relative_level) < 0.25):
        return float(relative_level), "the reference's relative levels (a level of the map at the start)"
    return float("nan"), ""


def check_start_level(graph, x, y, level, radius, what):
    """InputError naming the level mismatch when no edge of ``level`` lies within ``radius`` m of (x, y) but
    edges of other levels do (``what``: where the level came from, e.g. "START_LEVEL")."""
    if not np.isfinite(level):
        return
    dist = shapely.distance(np.asarray(graph.edge_geometry, dtype=object), shapely.Point(x, y))
    lo, hi = np.minimum(graph.edge_level_from, graph.edge_level_to), np.maximum(graph.edge_level_from,
                                                                                graph.edge_level_to)
    on_level = (lo - 0.5 < level) & (level < hi + 0.5)
    if (on_level & (dist <= radius)).any():
        return
    near = dist <= radius
    if not near.any():
        return  # nothing near on any level: the filter's own message (distance, CRS) says it
    j = int(np.flatnonzero(near)[np.argmin(dist[near])])
    other = graph.edge_level_from[j] if graph.edge_level_from[j] == graph.edge_level_to[j] else \
        f"{graph.edge_level_from[j]:g}–{graph.edge_level_to[j]:g}"
    other = f"{other:g}" if isinstance(other, float) else other
    levels = ", ".join(f"{v:g}" for v in np.unique(np.concatenate([lo[near], hi[near]])))
    raise InputError(f"level mismatch at the start ({x:.1f}, {y:.1f}): the start is on level {level:g} (from {what}) "
                     f"but the graph edges within {radius:g} m are on level(s) {levels} (the nearest, "
                     f"{dist[j]:.1f} m away, on level {other}): set START_LEVEL or check the trace's levels",
                     field="START_LEVEL")
