"""What a trace holds, as records and a report: GNSS / reference point features with
time fields (seconds and UTC datetimes), and a summary (duration, rates, problems)."""

import html
from datetime import datetime, timedelta, timezone

import numpy as np
import shapely

from ..crs import WGS84
from ..feature_sets import Feature

GNSS_FIELDS = [("t", float), ("time", "datetime"), ("accuracy", float), ("hdop", float), ("snr", float),
               ("satellites", int), ("altitude", float)]
REFERENCE_FIELDS = [("t", float), ("time", "datetime"), ("level", float), ("height", float), ("kind", str)]


def _clean(v):
    v = float(v)
    return v if np.isfinite(v) else None


def _datetimes(trace, t):
    t0 = trace.meta.get("t0_unix")
    if t0 is None:
        return [None] * len(t)
    base = datetime.fromtimestamp(float(t0), tz=timezone.utc).replace(tzinfo=None)
    return [base + timedelta(seconds=float(x)) for x in t]


def gnss_features(trace):
    """(features, crs): one WGS84 point per GNSS fix (NaN → None)."""
    g = trace.gnss
    if g is None or not len(g):
        return [], WGS84.to_wkt()
    pts = shapely.points(np.column_stack([g.lon, g.lat]))
    times = _datetimes(trace, g.t)
    feats = []
    for i in range(len(g)):
        sats = _clean(g.satellites[i])
        feats.append(Feature(i, pts[i], {"t": float(g.t[i]), "time": times[i], "accuracy": _clean(g.accuracy[i]),
                                         "hdop": _clean(g.hdop[i]), "snr": _clean(g.snr[i]),
                                         "satellites": int(sats) if sats is not None else None,
                                         "altitude": _clean(g.altitude[i])}))
    return feats, WGS84.to_wkt()


def reference_features(trace):
    """(features, crs): one point per reference position, in the reference's CRS."""
    r = trace.reference
    if r is None or not len(r):
        return [], None
    pts = shapely.points(np.column_stack([r.x, r.y]))
    times = _datetimes(trace, r.t)
    height = r.height if r.height is not None else np.full(len(r), np.nan)
    feats = [Feature(i, pts[i], {"t": float(r.t[i]), "time": times[i], "level": _clean(r.level[i]),
                                 "height": _clean(height[i]), "kind": r.kind}) for i in range(len(r))]
    return feats, r.crs


def summary(trace):
    """A plain dict: name, format, duration, per-sensor count/rate/span, GNSS, reference, issues."""
    start, end = trace.time_span()
    sensors = {}
    for name in trace.SENSORS:
        s = getattr(trace, name)
        if s is not None and len(s):
            sensors[name] = {"samples": len(s), "rate_hz": round(s.rate, 2), "unit": s.unit,
                             "start_s": round(float(s.t[0]), 3), "end_s": round(float(s.t[-1]), 3)}
    out = {"name": trace.name, "source": trace.source, "format": trace.meta.get("format"),
           "duration_s": round(end - start, 3), "simulated": trace.simulated, "sensors": sensors,
           "gnss_fixes": len(trace.gnss) if trace.gnss is not None else 0,
           "reference": (f"{len(trace.reference)} {trace.reference.kind} positions"
                         if trace.reference is not None else "none"),
           "step_count": trace.step_count,
           "issues": [{"kind": i.kind, "sensor": i.sensor, "count": i.count, "message": i.message}
                      for i in trace.issues]}
    if trace.meta.get("t0_unix") is not None:
        out["start_utc"] = datetime.fromtimestamp(float(trace.meta["t0_unix"]), tz=timezone.utc).isoformat()
    return out


def summary_text(trace):
    """The summary as readable lines."""
    s = summary(trace)
    lines = [f"Trace {s['name']} ({s['format']}), {s['duration_s']:.1f} s" +
             (f", starting {s['start_utc']}" if "start_utc" in s else "")]
    for name, info in s["sensors"].items():
        lines.append(f"  {name}: {info['samples']} samples at {info['rate_hz']} Hz ({info['unit']}), "
                     f"{info['start_s']}–{info['end_s']} s")
    lines.append(f"  GNSS fixes: {s['gnss_fixes']}; reference: {s['reference']}"
                 + (f"; ground-truth step count {s['step_count']}" if s["step_count"] is not None else ""))
    lines.append(f"  problems: {len(s['issues'])}" if s["issues"] else "  problems: none found")
    lines += [f"    [{i['kind']}] {i['sensor']}: {i['message']}" for i in s["issues"]]
    return "\n".join(lines)


def summary_html(trace):
    """The summary as a small HTML page."""
    body = "".join(f"<li>{html.escape(line.strip())}</li>" if line.startswith("  ") else
                   f"<h2>{html.escape(line)}</h2><ul>" for line in summary_text(trace).splitlines())
    return f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{html.escape(trace.name)}</title></head>" \
           f"<body>{body}</ul></body></html>"
