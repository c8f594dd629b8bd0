"""Microsoft Indoor Location Competition 2.0 traces (``unix_ms<TAB>TYPE_...<TAB>values``).

``TYPE_WAYPOINT x y`` are metres in the floor's local frame: x east and y north
from the south-west corner of the floor GeoJSON's bounding box, whose size is
``floor_info.json``'s width × height.  When the GeoJSON is found (option
``floor_geojson``, else ``geojson_map.json`` beside the trace or one folder up)
the waypoints are converted to WGS84 by the linear map of that frame onto the
lon/lat box; otherwise they stay in the local frame (crs None)."""

import json
import re
from pathlib import Path

import numpy as np

from ..errors import InputError
from .common import BadLines, check_clocks, make_series, report_missing, text_lines
from .model import Reference, Trace, TraceIssue
from .registry import TraceFormat

_SENSORS = {"TYPE_ACCELEROMETER": "acc", "TYPE_GYROSCOPE": "gyro", "TYPE_MAGNETIC_FIELD": "mag",
            "TYPE_PRESSURE": "pressure"}


def sniff(head):
    return "TYPE_ACCELEROMETER" in head or "\tTYPE_" in head or head.startswith("#\tstartTime")


def _find(path, name, given):
    if given:
        given = Path(given)
        if not given.exists():
            raise InputError("file not found", source=given)
        return given
    for folder in (path.parent, path.parent.parent):
        if (folder / name).exists():
            return folder / name
    return None


def _coordinates(obj):
    """Every (lon, lat) pair of nested GeoJSON coordinates, as a list."""
    if obj and isinstance(obj[0], (int, float)):
        return [obj[:2]]
    return [pair for item in obj for pair in _coordinates(item)]


_FLOOR_NAME = re.compile(r"^(?:([FL])(\d+)|(\d+)F|B(\d+)|(\d+)B)$")


def floor_level(name):
    """Level number of a competition floor name (the trace's ``FloorName``, the floor map's ``name``): F1 / 1F /
    L1 → 0, F2 → 1, B1 / 1B → -1, B2 → -2 (NaN otherwise, and for F0 / B0)."""
    match = _FLOOR_NAME.match(str(name or "").strip().upper())
    if match is None:
        return np.nan
    letter, above, above_suffix, below, below_suffix = match.groups()
    n = int(above or above_suffix or below or below_suffix)
    if n == 0:
        return np.nan
    return float(n - 1) if letter or above_suffix else float(-n)


def local_frame(geojson_path, floor_info_path=None):
    """The local-metre → lon/lat frame: dict with the lon/lat box and the frame's width/height in metres."""
    try:
        data = json.loads(Path(geojson_path).read_text(encoding="utf-8"))
        coords = np.asarray([pair for f in data["features"] if f.get("geometry")
                             for pair in _coordinates(f["geometry"]["coordinates"])], dtype=float)
    except (OSError, ValueError, KeyError, TypeError) as exc:
        raise InputError(f"cannot read the floor GeoJSON: {exc}", source=geojson_path) from exc
    if coords.ndim != 2 or len(coords) == 0 or not np.isfinite(coords).all() or (np.abs(coords) > [180, 90]).any():
        raise InputError("the floor GeoJSON holds no valid lon/lat coordinate", source=geojson_path)
    lon0, lat0 = coords.min(axis=0)
    lon1, lat1 = coords.max(axis=0)
    frame = {"lon0": float(lon0), "lat0": float(lat0), "lon1": float(lon1), "lat1": float(lat1),
             "geojson": str(geojson_path)}
    if floor_info_path is not None:
        try:
            info = json.loads(Path(floor_info_path).read_text(encoding="utf-8"))["map_info"]
            frame["width"], frame["height"] = float(info["width"]), float(info["height"])
        except (OSError, ValueError, KeyError, TypeError) as exc:
            raise InputError(f"cannot read map_info width/height: {exc}", source=floor_info_path) from exc
    else:  # the box's own size in metres (local tangent plane)
        r = 6371008.8
        frame["width"] = float(np.radians(lon1 - lon0) * r * np.cos(np.radians((lat0 + lat1) / 2)))
        frame["height"] = float(np.radians(lat1 - lat0) * r)
    if not all(np.isfinite(frame[k]) and frame[k] > 0 for k in ("width", "height")) or lon1 == lon0 or lat1 == lat0:
        raise InputError(f"floor frame {frame['width']:g} m × {frame['height']:g} m over lon {lon0:g}–{lon1:g}, "
                         f"lat {lat0:g}–{lat1:g}: expected a box of positive size",
                         source=floor_info_path or geojson_path, field="map_info" if floor_info_path else None)
    return frame


def local_to_lonlat(frame, x, y):
    """Local floor metres → (lon, lat)."""
    lon = frame["lon0"] + np.asarray(x, dtype=float) / frame["width"] * (frame["lon1"] - frame["lon0"])
    lat = frame["lat0"] + np.asarray(y, dtype=float) / frame["height"] * (frame["lat1"] - frame["lat0"])
    return lon, lat


def read_msilc(path, skip_bad_lines=False, floor_geojson=None, floor_info=None):
    """Read a Microsoft Indoor Location Competition 2.0 trace file into a :class:`Trace`."""
    path = Path(path)
    errors = BadLines(skip_bad_lines)
    rows, line_numbers, header = _records(path, errors)
    issues = []
    arrays = {k: np.asarray(v, dtype=float).reshape(-1, 4 if k != "TYPE_WAYPOINT" else 3) for k, v in rows.items()}
    starts = [a[0, 0] for a in arrays.values() if len(a)]
    if not starts:
        raise InputError("no sensor or waypoint line found", source=path)
    t0_ms = float(header.get("startTime", min(starts))) if header.get("startTime", "").isdigit() else min(starts)
    trace = Trace(name=path.stem, source=str(path))
    trace.meta.update({"format": "msilc", "t0_unix": t0_ms / 1000.0, "header": header})
    for kind, name in _SENSORS.items():
        a = arrays[kind]
        if len(a):
            setattr(trace, name, make_series(name, (a[:, 0] - t0_ms) / 1000.0, a[:, 1:4], issues, path,
                                             line_numbers[kind], errors))
    check_clocks(trace, {name: (path, kind) for kind, name in _SENSORS.items()})
    if len(arrays["TYPE_WAYPOINT"]):
        _set_waypoints(trace, arrays["TYPE_WAYPOINT"], t0_ms, path, header, floor_geojson, floor_info, issues)
    trace.issues = issues + errors.issues()
    report_missing(trace)
    return trace


def _records(path, errors):
    """(kind → rows [unix ms, values...], kind → their line numbers, header key → value) of a trace file; bad
    lines go to ``errors``."""
    rows = {k: [] for k in list(_SENSORS) + ["TYPE_WAYPOINT"]}
    line_numbers = {k: [] for k in rows}
    header = {}
    for lineno, line in enumerate(text_lines(path), start=1):
        if not line.strip():
            continue
        if line.startswith("#"):
            for item in line[1:].split("\t"):
                if ":" in item:
                    key, _, value = item.partition(":")
                    header.setdefault(key.strip(), value.strip())
            continue
        parts = line.split("\t")
        if len(parts) < 2 or not parts[1].startswith("TYPE_"):
            errors.bad(path, lineno, f"expected 'unix_ms<TAB>TYPE_...<TAB>values', got {line[:60]!r}")
            continue
        kind = parts[1]
        if kind in rows:
            vals = _record_values(path, lineno, line, kind, parts, errors)
            if vals is not None:
                rows[kind].append(vals)
                line_numbers[kind].append(lineno)
    return rows, line_numbers, header


def _record_values(path, lineno, line, kind, parts, errors):
    """[unix ms, values...] of one record line, or None (in ``errors``) when a value is missing, not a number, or
    a waypoint position is not finite or beyond ±1e6 m."""
    need = 2 if kind == "TYPE_WAYPOINT" else 3
    try:
        vals = [float(parts[0])] + [float(v) for v in parts[2:2 + need]]
    except ValueError:
        errors.bad(path, lineno, f"{kind} line has a non-numeric value: {line[:60]!r}")
        return None
    if len(vals) < need + 1:
        errors.bad(path, lineno, f"{kind} line has {len(vals) - 1} values, expected {need}")
        return None
    if kind == "TYPE_WAYPOINT" and not (np.isfinite(vals).all() and max(map(abs, vals[1:])) < 1e6):
        errors.bad(path, lineno, f"TYPE_WAYPOINT position {vals[1:]} is not finite or beyond ±1e6 m")
        return None
    return vals


def _set_waypoints(trace, w, t0_ms, path, header, floor_geojson, floor_info, issues):
    """The reference landmarks of the waypoint rows ``w`` (repeats dropped): in WGS 84 when the floor's GeoJSON
    is found (or given), else in the floor's local metres."""
    t = (w[:, 0] - t0_ms) / 1000.0
    order = np.argsort(t, kind="stable")
    dup = np.concatenate([[False], (np.diff(t[order]) == 0)
                          & (np.abs(np.diff(w[order, 1])) + np.abs(np.diff(w[order, 2])) == 0)])
    if dup.any():
        issues.append(TraceIssue("duplicate", "reference", f"{int(dup.sum())} repeated TYPE_WAYPOINT line(s) "
                                 "(same time and position) dropped", int(dup.sum())))
    w, t = w[order][~dup], t[order][~dup]
    trace.meta["local_xy"] = w[:, 1:3].copy()
    geojson = _find(path, "geojson_map.json", floor_geojson)
    level = np.full(len(t), floor_level(header.get("FloorName")))
    if geojson is not None:
        frame = local_frame(geojson, _find(path, "floor_info.json", floor_info))
        lon, lat = local_to_lonlat(frame, w[:, 1], w[:, 2])
        trace.meta["local_frame"] = frame
        trace.reference = Reference(t=t, x=lon, y=lat, level=level, crs="EPSG:4326", kind="landmarks")
    else:
        issues.append(TraceIssue("no_georeference", "reference", "no floor GeoJSON found: waypoints stay "
                                 "in the floor's local metres (no CRS)"))
        trace.reference = Reference(t=t, x=w[:, 1], y=w[:, 2], level=level, crs=None, kind="landmarks")


FORMAT = TraceFormat("msilc", read_msilc, "a Microsoft indoor-competition trace", sniff=sniff,
                     options=("floor_geojson", "floor_info"))
