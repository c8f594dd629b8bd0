"""Labelled traces for training and validating motion models.

Readers for the two public labelled sets (iPhone CoreMotion change-floor recordings,
Galaxy S8 pocket HAR walks), plus labels derived from any trace with a reference
(:func:`~pednav.core.motion.labels.derive_labels`) or given by the walk simulator
(``trace.meta["labels"]``, always marked simulated)."""

import csv
import gzip
import json
import re
from dataclasses import dataclass, field, replace
from datetime import datetime, timezone
from pathlib import Path

import numpy as np

from ..errors import InputError
from ..traces.model import SensorSeries, Trace, TraceIssue
from . import CLASSES
from .labels import LabelSegment, check_segment, derive_labels, read_labels_csv, resolve_overlaps

G = 9.80665
IPHONE_CLASSES = {"climb": "US", "descend": "DS", "elevator_up": "EU", "elevator_down": "ED", "stay": "Static"}
#: Galaxy HAR activity ids; sitting and standing are both Static (Table 4 has one static class).
GALAXY_CLASSES = {1: "NW", 2: "US", 3: "DS", 4: "Static", 5: "Static"}
#: rows per second: a 60 s label window spans about 2840 rows (SOURCE.md), not the nominal 50 Hz
GALAXY_RATE = 2840.0 / 60.0


#: Cross-validation groupings, coarsest first: the phone, the user, the session day, the recording.
GROUPINGS = ("phone", "user", "day", "recording")


@dataclass
class LabelledTrace:
    """A trace with its label segments.  ``group`` is the unit held out for validation
    (subject, session or trace); ``keys`` is what the data says about the recording:
    ``phone``, ``user``, ``day`` (absent when the data does not say it) and ``recording``
    (always known: the trace, or the original of an augmented copy)."""

    trace: Trace
    segments: list
    group: str
    dataset: str
    keys: dict = field(default_factory=dict)

    @property
    def simulated(self):
        return bool(self.trace.simulated)

    def group_labels(self):
        """{grouping: group name, or None where the data does not say it}; the recording is always named."""
        out = {g: (f"{self.dataset}:{g}={self.keys[g]}" if self.keys.get(g) is not None else None)
               for g in GROUPINGS}
        out["recording"] = f"{self.dataset}:recording={self.keys.get('recording') or self.trace.name}"
        out["augmented"] = bool(self.keys.get("augmented"))
        return out


def group_at(labels, grouping):
    """The group at ``grouping`` from :meth:`LabelledTrace.group_labels`: the trace's own key where the data
    says it, else the next finer key it has (so a recording is never split)."""
    if grouping not in GROUPINGS:
        raise InputError(f"unknown grouping '{grouping}'; expected auto or one of {', '.join(GROUPINGS)}")
    return next(labels[g] for g in GROUPINGS[GROUPINGS.index(grouping):] if labels.get(g) is not None)


def trace_keys(trace, **known):
    """Grouping keys of a trace: ``known`` values, else its recording day (UTC, from ``t0_unix``) and the
    phone its header names (``Model:``); a simulated trace only its recording (the simulator is no phone,
    user or day: each walk is its own group)."""
    keys = {"recording": trace.name}
    if not trace.simulated:
        t0 = trace.meta.get("t0_unix")
        if t0 is not None and np.isfinite(t0) and t0 > 0:
            keys["day"] = datetime.fromtimestamp(float(t0), tz=timezone.utc).strftime("%Y-%m-%d")
        header = trace.meta.get("header")
        header = "\n".join(map(str, header)) if isinstance(header, (list, tuple)) else str(header or "")
        phone = re.search(r"Model:\s*(\S[^\n]*)", header)  # GetSensorData's "% Model: SM-A520F"
        if phone:
            keys["phone"] = phone.group(1).strip()
    keys.update({k: v for k, v in known.items() if v is not None})
    return keys


def is_iphone_folder(path):
    path = Path(path)
    return (path / "manifest.csv").is_file() and any((path / k).is_dir() for k in IPHONE_CLASSES)


def is_galaxy_folder(path):
    path = Path(path)
    return (path / "labels.txt").is_file() and any(path.glob("acc_exp*_user*.txt*"))


def _open_text(path):
    return gzip.open(path, "rt", encoding="utf-8") if str(path).endswith(".gz") else open(path, encoding="utf-8")


def _gravity_in_device(roll, pitch):
    """Unit gravity in the device frame from CoreMotion roll/pitch (yaw Z, pitch X, roll Y order)."""
    return np.column_stack([np.sin(roll) * np.cos(pitch), -np.sin(pitch), -np.cos(roll) * np.cos(pitch)])


def read_iphone_recording(path, label, first_fresh=None):
    """One CoreMotion JSON recording as a Trace and its single label segment.

    The acceleration is rebuilt with gravity (user acceleration + gravity from the
    attitude, in m/s²) so that its norm means what it means for other phones; the
    pressure keeps only the barometer's own updates (it is held ~1 s between them),
    from the first fresh one (the first second repeats the previous session's value)."""
    path = Path(path)
    try:
        with _open_text(path) as fh:
            doc = json.load(fh)
        recs = doc["motionRecords"]
        t_abs = np.array([r["recordTimestamp"] for r in recs], dtype=float)
        att = np.array([[r["attitude"]["roll"], r["attitude"]["pitch"]] for r in recs], dtype=float)
        rot = np.array([[r["rotationRate"][k] for k in "xyz"] for r in recs], dtype=float)
        user = np.array([[r["accelerationWithOutGravity"][k] for k in "xyz"] for r in recs], dtype=float)
        pres = np.array([r["altitude"]["pressure"] for r in recs], dtype=float) * 10.0  # kPa → hPa
    except (OSError, ValueError, KeyError, TypeError) as exc:
        raise InputError(f"{path}: not a CoreMotion recording with motionRecords[recordTimestamp, attitude, "
                         f"rotationRate, accelerationWithOutGravity, altitude] ({exc})") from exc
    if len(t_abs) < 10:
        raise InputError(f"{path}: only {len(t_abs)} records")
    t = t_abs - t_abs[0]
    issues = []
    if first_fresh is None:
        changed = np.flatnonzero(pres != pres[0])
        first_fresh = int(changed[0]) if len(changed) else len(pres)
    if first_fresh >= len(pres) - 1:
        raise InputError(f"{path}: the pressure never updates after the stale first value")
    issues.append(TraceIssue("stale", "pressure", "first pressure values repeat the previous session; dropped",
                             first_fresh))
    keep = np.concatenate([[True], pres[first_fresh + 1:] != pres[first_fresh:-1]])
    p_idx = first_fresh + np.flatnonzero(keep)
    acc = (user + _gravity_in_device(att[:, 0], att[:, 1])) * G
    trace = Trace(name=path.name.replace(".json.gz", "").replace(".json", ""), source=str(path),
                  acc=SensorSeries(t, acc, "m/s2"), gyro=SensorSeries(t, rot, "rad/s"),
                  pressure=SensorSeries(t[p_idx], pres[p_idx], "hPa"), issues=issues)
    trace.meta.update({"format": "iphone-coremotion", "t0_unix": float(t_abs[0]),
                       "acc_note": "user acceleration + gravity from attitude (no raw accelerometer)",
                       "no_sensor": ["mag"]})
    seg = LabelSegment(trace.name, float(t[first_fresh]), float(t[-1]), label, False, "dataset:iphone-coremotion")
    return trace, seg


def read_iphone_coremotion(folder):
    """All recordings of the iPhone change-floor set, one class per folder (see SOURCE.md)."""
    folder = Path(folder)
    fresh = {}
    manifest = folder / "manifest.csv"
    if manifest.is_file():
        with manifest.open(newline="", encoding="utf-8") as fh:
            for line, row in enumerate(csv.DictReader(fh), start=2):
                try:
                    fresh[row["file"]] = int(row["first_fresh_pressure_index"])
                except (KeyError, ValueError) as exc:
                    raise InputError(f"{manifest}: line {line}: field 'first_fresh_pressure_index' must be an "
                                     "integer") from exc
    out = []
    for name, label in IPHONE_CLASSES.items():
        for path in sorted((folder / name).glob("*.json*")):
            trace, seg = read_iphone_recording(path, label, fresh.get(f"{name}/{path.name}"))
            day = re.match(r"(\d{4}-\d{2}-\d{2})", path.name)
            # one phone model ("iPhone", users not told apart: "the author and his family", SOURCE.md)
            keys = {"recording": trace.name, "phone": "iPhone", "day": day.group(1) if day else None}
            out.append(LabelledTrace(trace, [seg], f"iphone:{day.group(1) if day else trace.name}",
                                     "iphone-coremotion", keys))
    if not out:
        raise InputError(f"{folder}: no recording found under {', '.join(IPHONE_CLASSES)}")
    return out


def _read_rows(path):
    try:
        with _open_text(path) as fh:
            arr = np.loadtxt(fh, dtype=float, ndmin=2)
    except (OSError, ValueError) as exc:
        raise InputError(f"{path}: expected rows of three numbers 'x y z' ({exc})") from exc
    if arr.shape[1] != 3:
        raise InputError(f"{path}: {arr.shape[1]} columns, expected 3 (x y z)")
    return arr


def read_galaxy_har(folder, rate=GALAXY_RATE):
    """The Galaxy S8 HAR experiments with their labelled row segments (see SOURCE.md).

    The files carry no time: rows are timed at ``rate`` Hz.  All-zero rows (set-up)
    become NaN; a label row past the end of its file is clipped and reported."""
    folder = Path(folder)
    labels_path = folder / "labels.txt"
    rows = []
    with labels_path.open(encoding="utf-8") as fh:
        for line, text in enumerate(fh, start=1):
            if not text.strip():
                continue
            parts = text.split()
            try:
                exp, user, act, start, end = (int(p) for p in parts)
            except ValueError as exc:
                raise InputError(f"{labels_path}: line {line}: expected 'exp user activity start end' integers, "
                                 f"got {text.strip()!r}") from exc
            if act not in GALAXY_CLASSES:
                raise InputError(f"{labels_path}: line {line}: field 'activity' is {act}, expected 1..5")
            rows.append((line, exp, user, act, start, end))
    out = []
    for exp, user in sorted({(r[1], r[2]) for r in rows}):
        stem = f"exp{exp:02d}_user{user:02d}"
        acc_path = next(iter(sorted(folder.glob(f"acc_{stem}.txt*"))), None)
        gyro_path = next(iter(sorted(folder.glob(f"gyro_{stem}.txt*"))), None)
        if acc_path is None or gyro_path is None:
            raise InputError(f"{labels_path}: experiment {exp} user {user} has no acc_/gyro_{stem}.txt[.gz]")
        acc, gyro = _read_rows(acc_path), _read_rows(gyro_path)
        if len(acc) != len(gyro):
            raise InputError(f"{acc_path} has {len(acc)} rows but {gyro_path} has {len(gyro)}; expected aligned rows")
        n = len(acc)
        t = np.arange(n) / rate
        issues = [TraceIssue("unit", "acc", f"no timestamps: rows timed at {rate:.2f} Hz")]
        zero = np.all(acc == 0, axis=1)
        if zero.any():
            acc[zero] = np.nan
            gyro[zero] = np.nan
            issues.append(TraceIssue("bad_line", "acc", "all-zero rows set to NaN", int(zero.sum())))
        trace = Trace(name=f"galaxy_{stem}", source=str(acc_path), acc=SensorSeries(t, acc, "m/s2"),
                      gyro=SensorSeries(t, gyro, "rad/s"), issues=issues)
        trace.meta.update({"format": "galaxy-har", "no_sensor": ["mag", "pressure"], "rate_assumed": rate})
        segs = []
        for line, e, u, act, start, end in rows:
            if (e, u) != (exp, user):
                continue
            if end >= n:
                trace.issues.append(TraceIssue("bad_line", "labels", f"{labels_path} line {line}: end row {end} "
                                               f"past the file's {n} rows; clipped"))
                end = n - 1
            seg = LabelSegment(trace.name, start / rate, (end + 1) / rate, GALAXY_CLASSES[act], False,
                               "dataset:galaxy-har")
            check_segment(seg, f"{labels_path}: line {line}")
            segs.append(seg)
        # the set's phone: "a Samsung Galaxy S8 (or S7)" in the trouser pocket for every user (SOURCE.md)
        out.append(LabelledTrace(trace, segs, f"galaxy:user{user:02d}", "galaxy-har",
                                 {"recording": trace.name, "user": f"user{user:02d}", "phone": "Galaxy S8/S7"}))
    return out


def from_simulated(trace):
    """Label segments the walk simulator stored in ``trace.meta["labels"]`` as (t_start, t_end, class)."""
    raw = trace.meta.get("labels")
    if not raw:
        raise InputError(f"trace '{trace.name}' carries no simulator labels (meta['labels'])")
    segs = []
    for i, item in enumerate(raw):
        t0, t1, label = item
        seg = LabelSegment(trace.name, float(t0), float(t1), str(label), True, "simulator")
        check_segment(seg, f"trace '{trace.name}' simulator label {i}")
        segs.append(seg)
    trace_sim = trace if trace.simulated else replace(trace, simulated=True)
    return LabelledTrace(trace_sim, resolve_overlaps(segs), f"sim:{trace.name}", "simulated", trace_keys(trace_sim))


def from_reference(trace, buildings=None, doors=None, params=None, group=None, map_crs=None):
    """Labels derived from the trace's reference and the map; returns (LabelledTrace, LabelReport)."""
    segs, report = derive_labels(trace, buildings, doors, params, map_crs)
    return LabelledTrace(trace, segs, group or f"trace:{trace.name}", "simulated" if trace.simulated else "derived",
                         trace_keys(trace)), report


def load_labelled(path, labels=None, **derive_options):
    """Labelled traces from ``path``: the iPhone or Galaxy set folder, or one trace file/folder
    (labels from ``labels`` — a list of segments or a CSV path — else from the simulator's
    meta labels, else derived from its reference).  Returns (list of LabelledTrace, notes)."""
    path = Path(path)
    if is_iphone_folder(path):
        return read_iphone_coremotion(path), [f"{path}: iPhone CoreMotion set"]
    if is_galaxy_folder(path):
        return read_galaxy_har(path), [f"{path}: Galaxy S8 HAR set"]
    from ..traces import load_trace

    trace = load_trace(path)
    if isinstance(labels, (str, Path)):
        labels = read_labels_csv(labels)
    if labels:
        mine = [s for s in labels if s.trace_id == trace.name]
        if not mine:
            raise InputError(f"{path}: the labels name no segment for trace_id '{trace.name}' "
                             f"(they name {sorted({s.trace_id for s in labels})[:5]})")
        return [LabelledTrace(trace, mine, f"trace:{trace.name}", "simulated" if trace.simulated else "csv",
                              trace_keys(trace))], []
    if trace.meta.get("labels"):
        return [from_simulated(trace)], [f"{trace.name}: simulator labels (simulated)"]
    lt, report = from_reference(trace, **derive_options)
    return [lt], [report.summary()]


def class_counts(labelled):
    """{dataset: {class: (segments, seconds)}} with simulated sets named as such."""
    out = {}
    for lt in labelled:
        key = lt.dataset + (" (simulated)" if lt.simulated and "simulated" not in lt.dataset else "")
        per = out.setdefault(key, {})
        for s in lt.segments:
            n, secs = per.get(s.label, (0, 0.0))
            per[s.label] = (n + 1, secs + s.duration)
    return {k: {c: v[c] for c in CLASSES if c in v} for k, v in out.items()}


def load_many(paths, labels=None):
    """Labelled traces from several paths (a list, or one string with ';' between paths)."""
    if isinstance(paths, str):
        paths = [p.strip() for p in paths.split(";") if p.strip()]
    if isinstance(labels, (str, Path)) and str(labels):
        labels = read_labels_csv(labels)
    out, notes = [], []
    for p in paths:
        if not Path(p).exists():
            raise InputError(f"{p}: no such file or folder")
        found, more = load_labelled(p, labels or None)
        out.extend(found)
        notes.extend(more)
    return out, notes
