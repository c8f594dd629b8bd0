"""Trace readers: every format becomes one :class:`pednav.core.trace.Trace`.

``load_trace(path, **options)`` recognises the format from the content
(``format=`` forces one): IPIN GetSensorData logfiles, Microsoft Indoor
Location Competition 2.0 files, HCU-style per-sensor CSV folders, Oxford
step-counter CSVs, PedNav's own CSV schema (folder or single file) and GPX."""

from pathlib import Path

from ..errors import InputError
from . import gpx, hcu, ipin, msilc, oxford, pednav_csv
from .common import common_clock, resample
from .pednav_csv import write_pednav_csv

READERS = {
    "ipin": ipin.read_ipin,
    "msilc": msilc.read_msilc,
    "hcu": hcu.read_hcu,
    "oxford": oxford.read_oxford,
    "pednav": None,  # folder or single file, chosen below
    "gpx": gpx.read_gpx,
}
FORMATS = tuple(READERS)

__all__ = ["FORMATS", "common_clock", "detect_format", "load_trace", "resample", "write_pednav_csv"]


def _head(path, size=8192):
    with open(path, "rb") as fh:
        return fh.read(size).decode("utf-8", errors="replace").lstrip("\ufeff")


def detect_format(path):
    """The format name of a trace file or folder, from what it contains."""
    path = Path(path)
    if not path.exists():
        raise InputError("trace file or folder not found", source=path)
    if path.is_dir():
        if pednav_csv.sniff_folder(path):
            return "pednav"
        if hcu.sniff_folder(path):
            return "hcu"
        raise InputError("folder is neither a PedNav trace folder (trace.json / acc.csv with a 't,x,y,z' header) "
                         "nor a per-sensor CSV folder (acc.csv with 'unix_ms x y z' lines)", source=path)
    head = _head(path)
    for name, module in (("pednav", pednav_csv), ("gpx", gpx), ("ipin", ipin), ("msilc", msilc),
                         ("oxford", oxford)):
        if module.sniff(head):
            return name
    if path.name == "trace.json" or pednav_csv.sniff_folder(path.parent) or hcu.sniff_folder(path.parent):
        return detect_format(path.parent)  # one file of a per-sensor folder: the folder is the trace
    first = head.splitlines()[0][:80] if head else ""
    raise InputError(f"unknown trace format (first line {first!r}); expected an IPIN logfile, a Microsoft "
                     "indoor-competition trace, an Oxford step-counter CSV, a PedNav CSV, a GPX file or a "
                     "per-sensor CSV folder", source=path)


def load_trace(path, format=None, **options):
    """Read a trace file or folder in any supported format.

    Options: ``skip_bad_lines`` (all), ``reference``, ``crs``, ``storey_height``,
    ``height_levels`` (per-sensor folders), ``floor_geojson``, ``floor_info``
    (Microsoft competition), ``kind`` ("gnss" / "reference", GPX)."""
    path = Path(path)
    fmt = format or detect_format(path)
    if path.is_file() and fmt in ("pednav", "hcu") and not (fmt == "pednav" and pednav_csv.sniff(_head(path))):
        path = path.parent
    if fmt not in READERS:
        raise InputError(f"unknown trace format {fmt!r}; known: {', '.join(FORMATS)}", source=path)
    if fmt == "pednav":
        if path.is_dir():
            reader = pednav_csv.read_pednav_folder
        else:
            reader = pednav_csv.read_pednav_file
    else:
        reader = READERS[fmt]
    try:
        return reader(path, **options)
    except TypeError as exc:
        if "unexpected keyword" in str(exc):
            raise InputError(f"option not understood by the {fmt} reader: {exc}", source=path) from exc
        raise
