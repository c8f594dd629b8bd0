"""IPIN competition GetSensorData logfiles (``ACCE;``, ``GYRO;``, ``POSI;`` ... lines).

Inertial sensors are put on the app clock (AppTimestamp) through their own
SensorTimestamp, which gives exact sample intervals: t = SensorTs − offset,
with one offset (median SensorTs − AppTs over the inertial lines) for the
shared sensor clock.  GNSS and POSI lines use the AppTimestamp."""

from pathlib import Path

import numpy as np

from .common import BadLines, check_clocks, make_gnss, make_series, report_missing, text_lines
from .model import Reference, Trace, TraceIssue
from .registry import TraceFormat

# record type → (trace sensor, number of numeric fields after the type)
_SENSORS = {"ACCE": ("acc", 5), "GYRO": ("gyro", 5), "MAGN": ("mag", 5), "PRES": ("pressure", 3)}
_OTHER_MIN_FIELDS = {"GNSS": 10, "POSI": 6, "AHRS": 8}
KNOWN = set(_SENSORS) | set(_OTHER_MIN_FIELDS) | {
    "LIGH", "PROX", "HUMI", "TEMP", "SOUN", "WIFI", "BLUE", "BLE4", "RFID", "IMUX", "IMUL", "IMUI", "GSBS", "GNSB"}


def sniff(head):
    """True when the text looks like a GetSensorData logfile."""
    if "GetSensorData" in head[:400]:
        return True
    lines = [ln for ln in head.splitlines() if ln and not ln.startswith("%")][:20]
    return bool(lines) and sum(ln.split(";", 1)[0] in KNOWN for ln in lines) >= max(1, len(lines) // 2)


def read_ipin(path, skip_bad_lines=False):
    """Read a GetSensorData logfile into a :class:`Trace` (POSI = reference landmarks)."""
    path = Path(path)
    errors = BadLines(skip_bad_lines)
    rows, line_numbers, unknown, header = _records(path, errors)
    issues = []
    need = {**{k: n for k, (_, n) in _SENSORS.items()}, **_OTHER_MIN_FIELDS}
    arrays = {k: np.asarray(v, dtype=float).reshape(-1, need[k]) for k, v in rows.items()}
    for kind in ("GNSS", "POSI"):
        a = arrays[kind]
        bad = ~np.isfinite(a).all(axis=1) | (np.abs(np.nan_to_num(a[:, 2:4])) > 180).any(axis=1)
        for i in np.flatnonzero(bad):
            errors.bad(path, line_numbers[kind][i], f"{kind} line has a non-finite value or a position beyond "
                       "±180°")
        arrays[kind] = a[~bad]
    # one offset for the shared sensor clock (SensorTs − AppTs), from the inertial lines
    offsets = [a[:, 1] - a[:, 0] for k, a in arrays.items() if k in _SENSORS and len(a)]
    offset = float(np.median(np.concatenate(offsets))) if offsets else 0.0
    trace = Trace(name=path.stem, source=str(path))
    for kind, (name, _) in _SENSORS.items():
        a = arrays[kind]
        if len(a):
            t = a[:, 1] - offset
            values = a[:, 2:5] if name != "pressure" else a[:, 2]
            setattr(trace, name, make_series(name, t, values, issues, path, line_numbers[kind], errors))
    check_clocks(trace, {name: (path, f"{kind} SensorTimestamp") for kind, (name, _) in _SENSORS.items()})
    _set_gnss(trace, arrays["GNSS"], issues)
    _set_landmarks(trace, arrays["POSI"])
    a = arrays["AHRS"]
    if len(a):
        trace.meta["ahrs"] = {"t": a[:, 1] - offset, "pitch_roll_yaw_deg": a[:, 2:5]}
    for kind, n in unknown.items():
        issues.append(TraceIssue("unknown_record", kind, f"{n} line(s) of unknown record type {kind!r} ignored", n))
    trace.meta["header"] = header
    trace.meta["format"] = "ipin"
    trace.issues = issues + errors.issues()
    report_missing(trace)
    return trace


def _records(path, errors):
    """(kind → rows of numbers, kind → their line numbers, unknown kind → count, header lines) of a logfile;
    short or non-numeric lines go to ``errors``."""
    rows = {k: [] for k in list(_SENSORS) + ["GNSS", "POSI", "AHRS"]}
    line_numbers = {k: [] for k in rows}
    unknown = {}
    header = []
    for lineno, line in enumerate(text_lines(path), start=1):
        line = line.strip()
        if not line:
            continue
        if line.startswith("%"):
            header.append(line)
            continue
        parts = line.split(";")
        kind = parts[0]
        if kind in _SENSORS or kind in _OTHER_MIN_FIELDS:
            need = _SENSORS[kind][1] if kind in _SENSORS else _OTHER_MIN_FIELDS[kind]
            fields = [p for p in parts[1:] if p != ""]
            if len(fields) < need:
                errors.bad(path, lineno, f"{kind} line has {len(fields)} values, expected {need}")
                continue
            try:
                rows[kind].append([float(v) for v in fields[:need]])
                line_numbers[kind].append(lineno)
            except ValueError:
                errors.bad(path, lineno, f"{kind} line has a non-numeric value: {line[:60]!r}")
        elif kind not in KNOWN:
            unknown[kind] = unknown.get(kind, 0) + 1
            if not kind.isalnum() or len(kind) != 4:
                errors.bad(path, lineno, f"not a GetSensorData record: {line[:60]!r}")
    return rows, line_numbers, unknown, header


def _set_gnss(trace, g, issues):
    """The GNSS fixes of the GNSS rows (AppTs; SensorTs (unix); lat; lon; alt; bearing; accuracy; speed; sat in
    view; sat in use), a fix repeating the previous receiver time dropped."""
    if not len(g):
        return
    repeated = np.concatenate([[False], np.diff(g[:, 1]) == 0])
    if repeated.any():
        issues.append(TraceIssue("duplicate", "gnss", f"{int(repeated.sum())} GNSS line(s) repeat the previous "
                                 "fix (same receiver time); dropped", int(repeated.sum())))
        g = g[~repeated]
    trace.gnss = make_gnss(g[:, 0], g[:, 2], g[:, 3], g[:, 4], g[:, 6], None, None, g[:, 9], issues)
    trace.meta["t0_unix"] = float(np.median(g[:, 1] - g[:, 0]))


def _set_landmarks(trace, p):
    """The reference landmarks of the POSI rows (AppTs; counter; lat; lon; floor; building)."""
    if not len(p):
        return
    trace.reference = Reference(t=p[:, 0], x=p[:, 3], y=p[:, 2], level=p[:, 4], crs="EPSG:4326", kind="landmarks")
    trace.meta["landmark_ids"] = p[:, 1].astype(int)
    trace.meta["building_ids"] = p[:, 5].astype(int)


FORMAT = TraceFormat("ipin", read_ipin, "an IPIN logfile", sniff=sniff)
