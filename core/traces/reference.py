"""Ground-truth tables: one position a line, ``time E N [height]`` (e.g. the HCU dense truth
``GroundTruthZero2Four.csv``), and putting any reference on a trace's clock.

Accepted: tab, semicolon, comma or blank separated; an optional header line (then the columns named
``t``/``time``/``timestamp``/``unix_ms``, ``x``/``e``/``east``/``easting``, ``y``/``n``/``north``/``northing``
and ``height``/``h``/``z``/``altitude`` are used wherever they are; without one: time, x, y and an optional
4th height); BOM, CRLF; times as integers, floats or scientific notation, in s, ms, µs or ns since
the Unix epoch (told from the range, see :data:`pednav.core.traces.common.EPOCH_UNITS`), or seconds on the
trace's clock.  The file names no CRS: give ``crs``, else the trace's own reference CRS is used."""

from pathlib import Path

import numpy as np

from ..errors import InputError
from .common import BadLines, make_reference, read_table, text_lines, time_unit
from .model import Reference, Trace
from .registry import TraceFormat

_TIME = ("t", "time", "timestamp", "unix_ms", "unix_time", "ts")
_X = ("x", "e", "east", "easting", "lon", "longitude")
_Y = ("y", "n", "north", "northing", "lat", "latitude")
_HEIGHT = ("height", "h", "z", "altitude", "alt", "ele")


def sniff(head):
    """True for lines of 3 or more numbers (after an optional header) whose time column holds epoch times."""
    lines = head.replace("\r\n", "\n").replace("\r", "\n").split("\n")[:40]
    table = read_table("head", None, BadLines(skip=True), lines=lines[:-1] if len(lines) > 2 else lines)
    if not len(table) or table.values.shape[1] < 3:
        return False
    t = table.column(*_TIME) if table.names else table.values[:, 0]
    return t is not None and time_unit(t, sensor=False)[2]


def read_reference_table(path, skip_bad_lines=False, crs=None):
    """A :class:`Trace` holding only the table's positions as a ``track`` reference (t0 = its first time)."""
    errors = BadLines(skip_bad_lines)
    table = read_table(path, None, errors, min_cols=3, allow_empty=True)
    if not len(table):
        raise InputError("no position line (time E N) found" + (" after the header" if table.names else ""),
                         source=path, line=len(text_lines(path)))
    named = table.names is not None and all(table.column(*c) is not None for c in (_TIME, _X, _Y))
    t, x, y = ((table.column(*c) for c in (_TIME, _X, _Y)) if named else table.values[:, :3].T)
    height = table.column(*_HEIGHT) if named else (table.values[:, 3] if table.values.shape[1] > 3 else None)
    ref = make_reference(t, x, y, np.full(len(t), np.nan), crs, "track", height, path, table.lines, errors)
    if ref is None:
        raise InputError("no valid position line found", source=path)
    t, x, y, height = ref.t, ref.x, ref.y, ref.height
    scale, unit, epoch = time_unit(t, sensor=False)
    t = t * scale
    t0 = float(t[0]) if epoch else 0.0
    trace = Trace(name=Path(path).stem, source=str(path))
    trace.reference = Reference(t=t - t0, x=x, y=y, level=np.full(len(t), np.nan), crs=crs, kind="track",
                                height=height)
    trace.meta.update({"format": "table", "t0_unix": t0 if epoch else None, "time_unit": unit,
                       "delimiter": table.delimiter})
    trace.issues = errors.issues()
    return trace


def align_reference(reference, ref_t0_unix, trace, source=None):
    """``reference`` on ``trace``'s clock (shifted by the difference of their Unix start times when both
    are known), its levels taken from the trace's landmarks when it has none, its CRS from the trace's
    reference when it has none.  Refused when it does not overlap the trace's time span."""
    t = np.asarray(reference.t, dtype=float)
    t0_trace = trace.meta.get("t0_unix")
    if ref_t0_unix is not None and t0_trace is not None:
        t = t + (float(ref_t0_unix) - float(t0_trace))
    start, end = trace.time_span()
    if end > start and (t[-1] < start - 60 or t[0] > end + 60):
        raise InputError(f"reference times {t[0]:.1f}–{t[-1]:.1f} s do not overlap the trace's {start:.1f}–"
                         f"{end:.1f} s (on the trace clock)", source=source, field="time")
    level = np.asarray(reference.level, dtype=float)
    relative = reference.levels_relative
    own = trace.reference
    if not np.isfinite(level).any() and own is not None and len(own) and np.isfinite(own.level).any():
        i = np.searchsorted(own.t, t, side="right") - 1
        level = np.where(i >= 0, own.level[np.clip(i, 0, None)], own.level[0])
        relative = own.levels_relative  # the levels are the landmarks': relative when theirs are
    crs = reference.crs if reference.crs is not None else (own.crs if own is not None else None)
    return Reference(t=t, x=reference.x, y=reference.y, level=level, crs=crs, kind=reference.kind,
                     height=reference.height, levels_relative=relative)


def load_reference(path, trace=None, crs=None, skip_bad_lines=False):
    """The reference positions of a file, on ``trace``'s clock when given (see :func:`align_reference`).

    The file: a ground-truth table (this module), or any trace file carrying a reference (IPIN POSI,
    Microsoft waypoints, GPX, PedNav CSV ...), or else a GNSS track used as the reference.  ``crs`` is the
    positions' CRS where the file names none."""
    from . import load_trace

    source = load_trace(path, skip_bad_lines=skip_bad_lines)
    ref = source.reference
    if (ref is None or not len(ref)) and source.gnss is not None and len(source.gnss):
        g = source.gnss
        ref = Reference(t=g.t, x=g.lon, y=g.lat, level=np.full(len(g), np.nan), crs="EPSG:4326")
    if ref is None or not len(ref):
        raise InputError("the file carries no reference positions (nor a track to use as one)", source=path)
    if ref.crs is None and crs is not None:
        ref = Reference(t=ref.t, x=ref.x, y=ref.y, level=ref.level, crs=crs, kind=ref.kind, height=ref.height,
                        levels_relative=ref.levels_relative)
    if trace is None:
        return ref
    return align_reference(ref, source.meta.get("t0_unix"), trace, source=path)


def attach_reference(trace, path, crs=None, skip_bad_lines=False):
    """Make the reference of ``path`` ``trace``'s reference; its own one is kept in ``meta["waypoints"]``."""
    reference = load_reference(path, trace, crs=crs, skip_bad_lines=skip_bad_lines)
    trace.meta["waypoints"] = trace.reference
    trace.meta["reference_file"] = str(path)
    trace.reference = reference
    return trace


FORMAT = TraceFormat("table", read_reference_table, "a ground-truth table (time E N [height])", sniff=sniff,
                     options=("crs",), last=True)
