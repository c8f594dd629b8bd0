"""PedNav's own trace CSV schema (see docs/traces.md), read and written.

Folder form (what the simulator writes)::

    trace.json      {"format": "pednav-trace", "version": 1, "name", "t0_unix", "simulated",
                     "step_count", "reference_crs", "reference_kind", "labels": [[t0, t1, class], ...], "meta"}
    acc.csv         t,x,y,z          (s, m/s²)
    gyro.csv        t,x,y,z          (s, rad/s)
    mag.csv         t,x,y,z          (s, µT)
    pressure.csv    t,pressure       (s, hPa)
    gnss.csv        t,lat,lon,altitude,accuracy,hdop,snr,satellites   (empty cell = unknown)
    reference.csv   t,x,y,level,height                                (reference_crs)
    labels.csv      t_start,t_end,class
    true_steps.csv  t,length,heading,level       (simulated traces: the steps actually walked)

Single-file form: ``# pednav-trace v1`` first line, optional ``# key=value``
lines (name, t0_unix, simulated, step_count, reference_crs, reference_kind),
then a header over any of the columns ``t, acc_x..z, gyro_x..z, mag_x..z,
pressure, gnss_<field>, ref_<field>``; a row fills the columns of the sensors
sampled at that time and leaves the others empty."""

import json
from pathlib import Path

import numpy as np
from pyproj import CRS

from ..errors import InputError
from .common import (
    BadLines,
    check_clocks,
    make_gnss,
    make_reference,
    make_series,
    read_table,
    read_text,
    report_missing,
    text_lines,
    time_unit,
    to_float,
)
from .model import Trace
from .registry import TraceFormat

MAGIC = "# pednav-trace"
XYZ = ("x", "y", "z")
GNSS_FIELDS = ("lat", "lon", "altitude", "accuracy", "hdop", "snr", "satellites")
REF_FIELDS = ("x", "y", "level", "height")
FOLDER_FILES = {"acc": XYZ, "gyro": XYZ, "mag": XYZ, "pressure": ("pressure",), "gnss": GNSS_FIELDS,
                "reference": REF_FIELDS}
_PREFIX = {"acc": "acc_", "gyro": "gyro_", "mag": "mag_", "pressure": "", "gnss": "gnss_", "reference": "ref_"}


def sniff(head):
    return head.startswith(MAGIC)


def folder_files(folder):
    """The files of a PedNav trace folder that exist."""
    names = ["trace.json", "labels.csv", "true_steps.csv"] + [f"{name}.csv" for name in FOLDER_FILES]
    return [Path(folder) / n for n in names if (Path(folder) / n).exists()]


def _squash(text):
    """A header line with its separators and blanks removed ('t; x; y; z' → 'txyz')."""
    return "".join(c for c in text.lower() if c.isalnum() or c == "_")


def sniff_folder(folder):
    """True for a folder with a trace.json, or an acc.csv with a 't,x,y,z' header over times in seconds."""
    meta = Path(folder) / "trace.json"
    if meta.exists():
        return True
    acc = Path(folder) / "acc.csv"
    if acc.exists():
        try:
            lines = [ln for ln in read_text(acc, limit=4096).splitlines() if ln.strip()][:6]
        except InputError:
            return False
        if not lines or _squash(lines[0]) != "txyz":
            return False
        table = read_table(acc, None, BadLines(skip=True), header=True, lines=lines[:-1] if len(lines) > 2 else lines)
        return not len(table) or not time_unit(table.values[:, 0])[2]  # epoch times: a per-sensor (HCU) folder
    return False


def _header_table(path, errors, allow_empty):
    """(column names, table, ``# key=value`` comments) of a CSV whose first non-comment line is its header
    (any of the separators :func:`~pednav.core.traces.common.sniff_delimiter` knows)."""
    lines = text_lines(path)
    comments = {}
    for line in lines:
        text = line.strip()
        if text and not text.startswith("#"):
            break
        key, sep, value = text.lstrip("#").partition("=")
        if sep:
            comments[key.strip()] = value.strip()
    table = read_table(path, None, errors, header=True, allow_empty=allow_empty, min_cols=1 if allow_empty else None,
                       lines=lines)
    names = table.names
    if not names or "t" not in names and "t_start" not in names:
        first = next((i + 1 for i, ln in enumerate(lines) if ln.strip() and not ln.lstrip().startswith("#")), 1)
        raise InputError(f"expected a header line naming the columns (t,...), found {names}", source=path,
                         line=first)
    return names, table, comments


def _columns(names, table, wanted, prefix):
    """Columns ``prefix+wanted`` of ``table`` (NaN columns for the absent ones)."""
    cols = []
    for w in wanted:
        key = prefix + w
        cols.append(table.values[:, names.index(key)] if key in names else np.full(len(table), np.nan))
    cols = np.column_stack(cols) if cols else np.empty((len(table), 0))
    return cols


def _fill(trace, parts, crs, kind, issues, errors):
    """Put per-sensor (t, columns, line numbers, file, field) tables into ``trace``."""
    for name in ("acc", "gyro", "mag", "pressure"):
        if name in parts:
            t, v, lines, source, _ = parts[name]
            setattr(trace, name, make_series(name, t, v[:, 0] if name == "pressure" else v, issues, source, lines,
                                             errors))
    check_clocks(trace, {name: (parts[name][3], parts[name][4]) for name in parts})
    if "gnss" in parts:
        t, v = parts["gnss"][:2]
        trace.gnss = make_gnss(t, *v.T, issues=issues)
    if "reference" in parts:
        t, v, lines, source, _ = parts["reference"]
        trace.reference = make_reference(t, v[:, 0], v[:, 1], v[:, 2], crs, kind, v[:, 3], source, lines, errors)


def _bool(text):
    return str(text).strip().lower() in ("1", "true", "yes")


# trace.json keys → the JSON types they may hold (None = null)
_META_TYPES = {"name": (str,), "t0_unix": (int, float), "simulated": (bool,), "step_count": (int,),
               "reference_crs": (str,), "reference_kind": (str,), "labels": (list,), "meta": (dict,)}


def _read_meta(path):
    """trace.json as a dict, every known key of the right type."""
    try:
        meta = json.loads(read_text(path))
    except ValueError as exc:
        raise InputError(f"not valid JSON: {exc}", source=path) from exc
    if not isinstance(meta, dict):
        raise InputError(f"expected a JSON object {{\"format\": \"pednav-trace\", ...}}, found a "
                         f"{type(meta).__name__}", source=path)
    for key, types in _META_TYPES.items():
        value = meta.get(key)
        if value is not None and (not isinstance(value, types) or isinstance(value, bool) and bool not in types):
            raise InputError(f"expected {' or '.join(t.__name__ for t in types)} or null, found "
                             f"{type(value).__name__} {str(value)[:40]!r}", source=path, field=key)
    for i, label in enumerate(meta.get("labels") or []):
        if not (isinstance(label, list) and len(label) == 3 and all(isinstance(v, (int, float)) for v in label[:2])):
            raise InputError(f"label {i + 1} is {str(label)[:60]!r}, expected [t_start, t_end, class]",
                             source=path, field="labels")
    return meta


def _part(path, table, names, wanted, prefix="", rows=None):
    """(t, columns, line numbers, file, field) of the sensor ``wanted`` columns of a table."""
    rows = slice(None) if rows is None else rows
    return (table.values[rows, names.index("t")], _columns(names, table, wanted, prefix)[rows], table.lines[rows],
            path, "t")


def read_pednav_folder(folder, skip_bad_lines=False):
    folder = Path(folder)
    errors = BadLines(skip_bad_lines)
    meta = _read_meta(folder / "trace.json") if (folder / "trace.json").exists() else {}
    trace = Trace(name=meta.get("name") or folder.name, source=str(folder), simulated=bool(meta.get("simulated")),
                  step_count=meta.get("step_count"))
    issues = []
    parts = {}
    for name, wanted in FOLDER_FILES.items():
        path = folder / f"{name}.csv"
        if path.exists():
            names, table, _ = _header_table(path, errors, allow_empty=name in ("gnss", "reference"))
            if not len(table) and name in Trace.SENSORS:
                raise InputError("a header and no sample line", source=path, line=int(len(text_lines(path))))
            parts[name] = _part(path, table, names, wanted)
    _fill(trace, parts, meta.get("reference_crs"), meta.get("reference_kind") or "track", issues, errors)
    labels_path = folder / "labels.csv"
    labels = meta.get("labels") or []
    if labels_path.exists():
        labels = _read_labels(labels_path, errors)
    trace.meta.update(meta.get("meta") or {})
    trace.meta.update({"format": "pednav", "t0_unix": meta.get("t0_unix"), "labels": [tuple(x) for x in labels]})
    steps_path = folder / "true_steps.csv"
    if steps_path.exists():
        names, table, _ = _header_table(steps_path, errors, allow_empty=True)
        trace.meta["true_steps"] = {n: table.values[:, i] for i, n in enumerate(names)}
    trace.issues = issues + errors.issues()
    report_missing(trace)
    return trace


def _read_labels(path, errors):
    labels = []
    lines = text_lines(path)
    delimiter = next((d for d in ("\t", ";", ",") if d in lines[0]), ",") if lines else ","
    for lineno, line in enumerate(lines[1:], start=2):
        parts = [p.strip() for p in line.strip().split(delimiter)]
        if not line.strip():
            continue
        try:
            labels.append((to_float(parts[0]), to_float(parts[1]), parts[2]))
        except (ValueError, IndexError):
            errors.bad(path, lineno, "expected t_start,t_end,class")
    return labels


def read_pednav_file(path, skip_bad_lines=False):
    path = Path(path)
    errors = BadLines(skip_bad_lines)
    names, table, comments = _header_table(path, errors, allow_empty=True)
    trace = Trace(name=comments.get("name", path.stem), source=str(path), simulated=_bool(comments.get("simulated")),
                  step_count=int(comments["step_count"]) if comments.get("step_count", "").isdigit() else None)
    parts = {}
    for name, wanted in FOLDER_FILES.items():
        rows = np.isfinite(_columns(names, table, wanted[:1], _PREFIX[name])[:, 0])
        if rows.any():
            parts[name] = _part(path, table, names, wanted, _PREFIX[name], rows)
    issues = []
    _fill(trace, parts, comments.get("reference_crs"), comments.get("reference_kind", "track"), issues, errors)
    try:
        t0 = float(comments["t0_unix"]) if comments.get("t0_unix") else None
    except ValueError as exc:
        raise InputError(f"t0_unix is {comments['t0_unix']!r}, expected seconds", source=path,
                         field="t0_unix") from exc
    trace.meta.update({"format": "pednav", "t0_unix": t0, "labels": []})
    if not any(name in parts for name in FOLDER_FILES):
        raise InputError("no sample line after the header", source=path, line=len(text_lines(path)))
    trace.issues = issues + errors.issues()
    report_missing(trace)
    return trace


def _crs_text(crs):
    if crs is None or isinstance(crs, str):
        return crs
    return CRS.from_user_input(crs).to_wkt()


def _save(path, header, columns, fmt):
    """CSV with a header; NaN cells are written empty (never 'nan')."""
    data = np.column_stack(columns)
    with open(path, "w", encoding="utf-8", newline="\n") as fh:
        fh.write(",".join(header) + "\n")
        if not np.isnan(data).any():
            np.savetxt(fh, data, delimiter=",", fmt=fmt)
            return
        for row in data:
            fh.write(",".join("" if not np.isfinite(v) else f % v for v, f in zip(row, fmt)) + "\n")


def _json_safe(value):
    if isinstance(value, dict):
        return {str(k): _json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_json_safe(v) for v in value]
    if isinstance(value, np.ndarray):
        return _json_safe(value.tolist())
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not np.isfinite(value):
        return None
    return value if isinstance(value, (str, int, float, bool)) or value is None else str(value)


def write_pednav_csv(trace, folder_or_file):
    """Write ``trace`` in PedNav's schema: a folder (default) or, for a ``*.csv`` path, one wide file.

    The folder form also writes the ground truth (reference.csv, labels.csv,
    true_steps.csv when the trace has them).  Returns the path written."""
    out = Path(folder_or_file)
    if out.suffix.lower() == ".csv":
        _write_single(trace, out)
        return out
    out.mkdir(parents=True, exist_ok=True)
    for name in ("acc", "gyro", "mag"):
        s = getattr(trace, name)
        if s is not None:
            _save(out / f"{name}.csv", ("t",) + XYZ, [s.t, s.values], ["%.5f", "%.6f", "%.6f", "%.6f"])
    if trace.pressure is not None:
        _save(out / "pressure.csv", ("t", "pressure"), [trace.pressure.t, trace.pressure.values], ["%.5f", "%.4f"])
    g = trace.gnss
    if g is not None:
        _save(out / "gnss.csv", ("t",) + GNSS_FIELDS,
              [g.t, g.lat, g.lon, g.altitude, g.accuracy, g.hdop, g.snr, g.satellites],
              ["%.3f", "%.8f", "%.8f", "%.2f", "%.2f", "%.2f", "%.1f", "%.0f"])
    r = trace.reference
    if r is not None:
        height = r.height if r.height is not None else np.full(len(r), np.nan)
        _save(out / "reference.csv", ("t",) + REF_FIELDS, [r.t, r.x, r.y, r.level, height],
              ["%.3f", "%.3f", "%.3f", "%g", "%.3f"])
    labels = trace.meta.get("labels") or []
    with open(out / "labels.csv", "w", encoding="utf-8", newline="\n") as fh:
        fh.write("t_start,t_end,class\n")
        fh.writelines(f"{a:.3f},{b:.3f},{c}\n" for a, b, c in labels)
    steps = trace.meta.get("true_steps")
    if steps:
        keys = list(steps)
        _save(out / "true_steps.csv", keys, [np.asarray(steps[k], dtype=float) for k in keys],
              ["%.4f"] * len(keys))
    extra = {k: v for k, v in trace.meta.items() if k not in ("labels", "true_steps", "format", "t0_unix")}
    meta = {"format": "pednav-trace", "version": 1, "name": trace.name, "t0_unix": trace.meta.get("t0_unix"),
            "simulated": bool(trace.simulated), "step_count": trace.step_count,
            "reference_crs": _crs_text(r.crs) if r is not None else None,
            "reference_kind": r.kind if r is not None else None, "labels": [list(x) for x in labels],
            "meta": extra}
    (out / "trace.json").write_text(json.dumps(_json_safe(meta), indent=1), encoding="utf-8")
    return out


def _write_single(trace, path):
    """One wide CSV over the union of all timestamps."""
    groups = []
    for name, wanted in FOLDER_FILES.items():
        obj = getattr(trace, name)
        if obj is None or not len(obj):
            continue
        if name == "gnss":
            cols = np.column_stack([getattr(obj, f) for f in GNSS_FIELDS])
        elif name == "reference":
            h = obj.height if obj.height is not None else np.full(len(obj), np.nan)
            cols = np.column_stack([obj.x, obj.y, obj.level, h])
        else:
            cols = obj.values.reshape(len(obj), -1)
        groups.append(([_PREFIX[name] + w if name != "pressure" else "pressure" for w in wanted], obj.t, cols))
    times = np.unique(np.concatenate([g[1] for g in groups])) if groups else np.empty(0)
    header, columns = ["t"], [times]
    for names, t, cols in groups:
        full = np.full((len(times), cols.shape[1]), np.nan)
        full[np.searchsorted(times, t)] = cols
        header += names
        columns.append(full)
    path.parent.mkdir(parents=True, exist_ok=True)
    r = trace.reference
    lines = [f"{MAGIC} v1", f"# name={trace.name}", f"# simulated={str(bool(trace.simulated)).lower()}"]
    if trace.meta.get("t0_unix") is not None:
        lines.append(f"# t0_unix={trace.meta['t0_unix']}")
    if trace.step_count is not None:
        lines.append(f"# step_count={trace.step_count}")
    if r is not None:
        lines += [f"# reference_crs={_crs_text(r.crs)}", f"# reference_kind={r.kind}"]
    tmp = path.with_suffix(".tmp")
    _save(tmp, header, columns, ["%.5f"] + ["%.8f"] * (len(header) - 1))
    with open(path, "w", encoding="utf-8", newline="\n") as fh:
        fh.write("\n".join(lines) + "\n")
        with open(tmp, encoding="utf-8") as src:
            fh.writelines(src)
    tmp.unlink()


def read_pednav(path, skip_bad_lines=False):
    """A PedNav trace folder or single file."""
    read = read_pednav_folder if Path(path).is_dir() else read_pednav_file
    return read(path, skip_bad_lines=skip_bad_lines)


FORMAT = TraceFormat("pednav", read_pednav, "a PedNav CSV", sniff=sniff, sniff_folder=sniff_folder,
                     member=lambda path: path.name == "trace.json" or path in folder_files(path.parent),
                     expected_folder="a PedNav trace folder (trace.json / acc.csv with a 't,x,y,z' header)")
