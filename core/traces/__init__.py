"""Trace readers: every format becomes one :class:`pednav.core.traces.model.Trace`.

``load_trace(path, **options)`` recognises the format from the content
(``format=`` forces one): IPIN GetSensorData logfiles, Microsoft Indoor
Location Competition 2.0 files, HCU-style per-sensor CSV folders, Oxford
step-counter CSVs, PedNav's own CSV schema (folder or single file), GPX and
ground-truth tables (``time E N [height]``, a reference only).  ``open_trace``
is the whole user path: a trace, its optional reference file, the CRS of a
reference that names none and the Microsoft floor files.  The variants each
reader accepts and what it refuses: docs/formats.md."""

from pathlib import Path

from ..errors import InputError
from . import gpx, hcu, ipin, msilc, oxford, pednav_csv, reference
from .common import common_clock, cut_short_issues, read_text, resample
from .model import Reference, TraceIssue
from .pednav_csv import write_pednav_csv
from .reference import attach_reference, load_reference
from .registry import one_of

#: The trace formats, in the order they are sniffed (a new format: one module ending with a FORMAT, one entry).
READERS = tuple(m.FORMAT for m in (pednav_csv, gpx, ipin, msilc, oxford, hcu, reference))
FORMATS = tuple(r.name for r in READERS)

__all__ = ["FORMATS", "READERS", "attach_reference", "common_clock", "detect_format", "is_trace_folder",
           "load_reference", "load_trace", "open_trace", "resample", "write_pednav_csv"]


def _head(path, size=8192):
    return read_text(path, limit=size)


def _reader(name):
    return next((r for r in READERS if r.name == name), None)


def is_trace_folder(path):
    """Whether ``path`` is a folder one of the formats reads as a whole (e.g. a per-sensor CSV folder)."""
    return Path(path).is_dir() and any(r.sniff_folder is not None and r.sniff_folder(Path(path)) for r in READERS)


def detect_format(path):
    """The format name of a trace file or folder, from what it contains."""
    path = Path(path)
    if not path.exists():
        raise InputError("trace file or folder not found", source=path)
    if path.is_dir():
        for r in READERS:
            if r.sniff_folder is not None and r.sniff_folder(path):
                return r.name
        raise InputError(f"folder is not a trace folder; expected "
                         f"{one_of(r.expected_folder for r in READERS if r.sniff_folder is not None)}", source=path)
    head = _head(path)
    for r in READERS:
        if r.sniff is not None and not r.last and r.sniff(head):
            return r.name
    if any(r.member is not None and r.member(path) for r in READERS) and is_trace_folder(path.parent):
        return detect_format(path.parent)  # one file of a per-sensor folder: the folder is the trace
    for r in READERS:
        if r.sniff is not None and r.last and r.sniff(head):
            return r.name
    first = head.splitlines()[0][:80] if head else ""
    raise InputError(f"unknown trace format (first line {first!r}); expected {one_of(r.expected for r in READERS)}",
                     source=path)


def load_trace(path, format=None, **options):
    """Read a trace file or folder in any supported format.

    Options: ``skip_bad_lines`` (all), and each format's own (``TraceFormat.options``): ``reference``,
    ``crs``, ``storey_height``, ``height_levels`` (per-sensor folders), ``floor_geojson``, ``floor_info``
    (Microsoft competition), ``kind`` ("gnss" / "reference", GPX), ``crs`` (tables)."""
    path = Path(path)
    fmt = format or detect_format(path)
    reader = _reader(fmt)
    if reader is None:
        raise InputError(f"unknown trace format {fmt!r}; known: {', '.join(FORMATS)}", source=path)
    if path.is_file() and reader.sniff_folder is not None and not (reader.sniff is not None
                                                                    and reader.sniff(_head(path))):
        path = path.parent  # a file of a trace folder: the folder is the trace
    try:
        trace = reader.read(path, **options)
    except TypeError as exc:
        if "unexpected keyword" in str(exc):
            raise InputError(f"option not understood by the {fmt} reader: {exc}", source=path) from exc
        raise
    trace.issues += cut_short_issues(trace)
    return trace


def open_trace(path, reference=None, reference_crs=None, floor_geojson=None, floor_info=None,
               skip_bad_lines=False):
    """A trace as a user gives it: ``path`` (file or folder), an optional ``reference`` file (any format
    :func:`load_reference` reads, put on the trace's clock), ``reference_crs`` for a reference that names
    no CRS (per-sensor folders: instead of their EPSG:32632 default), and the Microsoft competition's
    ``floor_geojson`` / ``floor_info`` (default: found beside the trace or one folder up).  An option the
    format has no use for is reported in ``trace.issues``, never silently dropped."""
    fmt = detect_format(path)
    takes = _reader(fmt).options
    options = {"skip_bad_lines": skip_bad_lines}
    unused = []
    if "floor_geojson" in takes:
        options.update(floor_geojson=floor_geojson, floor_info=floor_info)
    else:
        unused += [name for name, value in (("floor map", floor_geojson), ("floor info", floor_info)) if value]
    if "crs" in takes and reference_crs:
        options["crs"] = reference_crs
    trace = load_trace(path, format=fmt, **options)
    if reference:
        attach_reference(trace, reference, crs=reference_crs, skip_bad_lines=skip_bad_lines)
    ref = trace.reference
    if ref is not None and ref.crs is None and reference_crs:
        trace.reference = Reference(t=ref.t, x=ref.x, y=ref.y, level=ref.level, crs=reference_crs, kind=ref.kind,
                                    height=ref.height)
    elif reference_crs and not ("crs" in takes or reference):
        unused.append("reference CRS (the reference names its own)")
    trace.issues += [TraceIssue("unused_option", "trace", f"{what} not used: the trace is a {fmt} trace"
                                if "CRS" not in what else f"{what} not used") for what in unused]
    return trace
