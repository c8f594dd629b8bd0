"""PDR results as records: one point per step and the track line, in a metric CRS."""

import numpy as np
import shapely
from pyproj import CRS, Transformer
from shapely.geometry import LineString

from ..crs import LocalFrame
from ..errors import InputError
from ..features import Feature
from ..trace import dead_reckon
from . import start_position, trace_frame

STEP_FIELDS = [("step", int), ("time", float), ("step_length", float), ("frequency", float), ("heading", float),
               ("height", float), ("level_change", int)]
TRACK_FIELDS = [("steps", int), ("length", float), ("start", str), ("duration", float)]


def resolve_start(trace, start=None, start_crs=None):
    """(x, y, what, LocalFrame or None): ``start`` (x, y in ``start_crs``) if given, else the
    first accepted GNSS fix, else the first reference position, else the local origin."""
    frame = trace_frame(trace)
    if start is None:
        x, y, _, what = start_position(trace, frame)
        return x, y, what, frame
    if start_crs is None:
        raise InputError("the START point has no CRS", field="START")
    if frame is None:
        frame = LocalFrame.for_data(start_crs, [start[0]], [start[1]], what="START")
    x, y = Transformer.from_crs(CRS.from_user_input(start_crs), frame.metric, always_xy=True).transform(*start)
    return float(x), float(y), "given", frame


def step_features(steps, start_xy):
    """(step point features, track line feature): positions by point-launched dead reckoning."""
    xy = dead_reckon(steps, start_xy)
    pts = shapely.points(xy[1:]) if len(steps) else []
    feats = []
    for i in range(len(steps)):
        h = float(steps.height[i])
        feats.append(Feature(i, pts[i], {
            "step": i + 1, "time": float(steps.t[i]), "step_length": float(steps.length[i]),
            "frequency": float(steps.frequency[i]), "heading": float(np.degrees(steps.heading[i])),
            "height": h if np.isfinite(h) else None, "level_change": int(steps.level_change[i])}))
    line = LineString(xy) if len(xy) > 1 else None
    return feats, line
