"""PDR results as records: one point per step and the track line, in a metric CRS."""

import numpy as np
import shapely
from pyproj import CRS, Transformer
from shapely.geometry import LineString

from ..crs import LocalFrame
from ..errors import InputError
from ..feature_sets import Feature
from ..traces.model import dead_reckon
from . import trace_frame

STEP_FIELDS = [("step", int), ("time", float), ("step_length", float), ("frequency", float), ("heading", float),
               ("height", float), ("level_change", int), ("level", float)]
TRACK_FIELDS = [("steps", int), ("length", float), ("start", str), ("duration", float), ("start_sigma", float),
                ("start_time", float), ("skipped_steps", int)]


def pdr_frame(trace, start=None, start_crs=None):
    """The metric LocalFrame of a PDR: the trace's positions' (GNSS, else reference), else the START point's
    (``start`` x, y in ``start_crs``), else None (a trace without positions: a local frame at the origin)."""
    frame = trace_frame(trace)
    if start is None:
        return frame
    if start_crs is None:
        raise InputError("the START point has no CRS", field="START")
    return frame or LocalFrame.for_data(start_crs, [start[0]], [start[1]], what="START")


def resolve_start(trace, steps, frame, start=None, start_crs=None, start_sigma=None, start_time=None,
                  start_level=np.nan):
    """(:class:`~pednav.core.start.Start`, steps from the start time on) of a PDR in ``frame``
    (:func:`pdr_frame`); the order of sources and the start time are those of :mod:`pednav.core.start`
    (the GNSS test with the :class:`~pednav.core.filter.params.FilterParams` defaults), the origin last."""
    from ..filter.common import GnssObservations
    from ..filter.params import FilterParams
    from ..start import choose_start, fix_accuracy, start_time_of, steps_from
    from ..trajectory_evaluation import MetricReference

    ref = gnss = None
    if frame is not None:
        r = trace.reference
        if r is not None and len(r) and r.crs is not None:
            ref = MetricReference.from_reference(r, frame.metric)
        gnss = GnssObservations.from_fixes(trace.gnss, frame.metric, FilterParams())
    if start is not None:
        x, y = Transformer.from_crs(CRS.from_user_input(start_crs), frame.metric, always_xy=True).transform(*start)
        start = (float(x), float(y))
    t0 = start_time_of(ref, start_time)
    steps = steps_from(steps, t0)
    params = FilterParams()
    begin = choose_start(steps.t, start, start_level, start_sigma, ref, gnss, fix_accuracy(trace.gnss), t0,
                         params.gnss_init_window, allow_origin=True)
    return begin, steps


def step_features(steps, start_xy, start_level=np.nan):
    """(step point features, track line feature): positions by point-launched dead reckoning; ``level`` is
    ``start_level`` plus the barometric changes (NULL when the start level is unknown)."""
    xy = dead_reckon(steps, start_xy)
    pts = shapely.points(xy[1:]) if len(steps) else []
    level = float(start_level) + np.cumsum(steps.level_change) if np.isfinite(start_level) else \
        np.full(len(steps), np.nan)
    feats = []
    for i in range(len(steps)):
        h = float(steps.height[i])
        feats.append(Feature(i, pts[i], {
            "step": i + 1, "time": float(steps.t[i]), "step_length": float(steps.length[i]),
            "frequency": float(steps.frequency[i]), "heading": float(np.degrees(steps.heading[i])),
            "height": h if np.isfinite(h) else None, "level_change": int(steps.level_change[i]),
            "level": float(level[i]) if np.isfinite(level[i]) else None}))
    line = LineString(xy) if len(xy) > 1 else None
    return feats, line
