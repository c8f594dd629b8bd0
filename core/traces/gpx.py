"""GPX 1.0/1.1 tracks, routes or waypoints as GNSS fixes or as a reference track
(parsed with ``xml.etree``).  Every point needs a ``<time>``; ``ele``, ``hdop``,
``sat`` and a ``level`` extension are used when present."""

from datetime import datetime, timezone
from pathlib import Path
from xml.etree import ElementTree

import numpy as np

from ..errors import InputError
from .common import make_gnss, read_text
from .model import Reference, Trace, TraceIssue
from .registry import TraceFormat

KINDS = ("gnss", "reference")


def sniff(head):
    return "<gpx" in head[:2000]


def _local(tag):
    return tag.rsplit("}", 1)[-1]


def _child(elem, name):
    for c in elem.iter():
        if c is not elem and _local(c.tag) == name:
            return c.text
    return None


def _time(text, source, i):
    try:
        dt = datetime.fromisoformat(text.strip().replace("Z", "+00:00"))
    except (AttributeError, ValueError) as exc:
        raise InputError(f"point {i} has no valid <time> (got {text!r}); GPX traces need times", source=source) from exc
    if dt.tzinfo is None:
        dt = dt.replace(tzinfo=timezone.utc)
    return dt.timestamp()


def _number(text):
    try:
        return float(text) if text is not None else np.nan
    except ValueError:
        return np.nan


def read_gpx(path, kind="gnss", skip_bad_lines=False):
    """Read a GPX file: ``kind="gnss"`` → ``Trace.gnss``; ``kind="reference"`` → ``Trace.reference`` (EPSG:4326)."""
    path = Path(path)
    if kind not in KINDS:
        raise InputError(f"GPX kind must be one of {KINDS}, not {kind!r}", source=path)
    try:
        read_text(path, limit=65536)  # refuses a binary file with a message
        root = ElementTree.parse(path).getroot()
    except ElementTree.ParseError as exc:
        raise InputError(f"not well-formed GPX/XML: {exc}", source=path, line=exc.position[0]) from exc
    points = [e for e in root.iter() if _local(e.tag) in ("trkpt", "rtept")]
    if not points:
        points = [e for e in root.iter() if _local(e.tag) == "wpt"]
    rows, skipped = [], 0
    for i, p in enumerate(points, start=1):
        try:
            lat, lon = float(p.get("lat")), float(p.get("lon"))
            if not (abs(lat) <= 90 and abs(lon) <= 180):
                raise ValueError(f"lat={p.get('lat')!r} lon={p.get('lon')!r} is no WGS84 position")
            t = _time(_child(p, "time"), path, i)
        except (TypeError, ValueError, InputError) as exc:
            if not skip_bad_lines:
                raise InputError(f"point {i}: {exc}", source=path) from exc
            skipped += 1
            continue
        rows.append([t, lat, lon, _number(_child(p, "ele")), _number(_child(p, "hdop")),
                     _number(_child(p, "sat")), _number(_child(p, "level"))])
    if not rows:
        raise InputError("no point with a position and a time", source=path)
    a = np.asarray(rows, dtype=float)
    t0 = float(a[:, 0].min())
    trace = Trace(name=path.stem, source=str(path))
    trace.meta.update({"format": "gpx", "t0_unix": t0})
    issues = []
    if skipped:
        issues.append(TraceIssue("bad_line", "gpx", f"{skipped} GPX point(s) without position or time skipped",
                                 skipped))
    t = a[:, 0] - t0
    if kind == "gnss":
        trace.gnss = make_gnss(t, a[:, 1], a[:, 2], a[:, 3], None, a[:, 4], None, a[:, 5], issues)
    else:
        order = np.argsort(t, kind="stable")
        trace.reference = Reference(t=t[order], x=a[order, 2], y=a[order, 1], level=a[order, 6], crs="EPSG:4326",
                                    kind="track", height=a[order, 3] if np.isfinite(a[:, 3]).any() else None)
    trace.issues = issues
    return trace


FORMAT = TraceFormat("gpx", read_gpx, "a GPX file", sniff=sniff, options=("kind",))
