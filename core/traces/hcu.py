"""A folder of per-sensor CSVs like the HCU Hamburg IPIN21 data: ``acc.csv``,
``gyr.csv``, ``mag.csv``, ``bar.csv`` (``unix_ms x y z`` / ``unix_ms hPa``) and ``ref.csv`` waypoints
``unix_ms E N height``.

Every file is read by sniffing, not by one file's layout: tab, semicolon, comma or blank separated, an
optional header line, BOM and CRLF, times as integers, floats or scientific notation in s, ms, µs or ns
since the Unix epoch (each file's unit told from its range, :func:`~pednav.core.traces.common.time_unit`;
relative clocks from the sample interval), extra columns ignored.

The reference CRS is a parameter (default EPSG:32632, UTM 32N, as in that
data).  Waypoint heights become levels by ``round((h - h_min) / storey_height)``
unless ``height_levels`` maps heights to levels.  A separate dense reference
file (``reference=``, e.g. ``GroundTruthZero2Four.csv``: ``unix_ms E N [height]``, see
:mod:`~pednav.core.traces.reference`) then replaces the waypoints as the reference, its levels taken from the
last waypoint at or before each time; the waypoints stay in ``meta["waypoints"]``."""

from pathlib import Path

import numpy as np

from ..errors import InputError
from .common import (
    BadLines,
    check_clocks,
    make_reference,
    make_series,
    read_table,
    read_text,
    report_missing,
    sniff_delimiter,
    split_fields,
    time_unit,
)
from .model import Trace
from .reference import attach_reference
from .registry import TraceFormat

FILES = {"acc": ("acc", "accelerometer"), "gyro": ("gyr", "gyro", "gyroscope"),
         "mag": ("mag", "magnetometer"), "pressure": ("bar", "baro", "pressure", "barometer")}
_NCOLS = {"acc": 4, "gyro": 4, "mag": 4, "pressure": 2}


def sensor_files(folder):
    """{sensor: path} for the per-sensor CSVs present in ``folder``."""
    found = {}
    for name, stems in FILES.items():
        for stem in stems:
            p = Path(folder) / f"{stem}.csv"
            if p.exists():
                found[name] = p
                break
    return found


def sniff_folder(folder):
    """True for a folder with an ``acc.csv`` whose first data lines are 4 or more numbers (any separator)."""
    files = sensor_files(folder)
    if "acc" not in files:
        return False
    try:
        head = read_text(files["acc"], limit=4096)
    except InputError:
        return False
    lines = [ln.strip() for ln in head.replace("\r", "\n").split("\n") if ln.strip()][:6]
    data = lines[1:-1] if len(lines) > 2 else lines
    delimiter = sniff_delimiter(data)
    return delimiter is not None and len(split_fields(data[0], delimiter)) >= 4


def _levels(height, storey_height, height_levels):
    if height_levels:
        keys = np.asarray(sorted(height_levels), dtype=float)
        idx = np.abs(height[:, None] - keys[None, :]).argmin(axis=1)
        return np.asarray([height_levels[k] for k in sorted(height_levels)], dtype=float)[idx]
    return np.round((height - np.nanmin(height)) / storey_height)


def _read_sensor(path, ncols, errors):
    """(times in seconds, epoch?, table) of one sensor file; a file without data is refused."""
    table = read_table(path, ncols, errors)
    if not len(table):
        raise InputError("no sample line" + (" after the header" if table.names else ""), source=path)
    scale, _, epoch = time_unit(table.values[:, 0])
    return table.values[:, 0] * scale, epoch, table


def read_hcu(folder, skip_bad_lines=False, reference=None, crs="EPSG:32632", storey_height=4.5,
             height_levels=None):
    """Read a per-sensor CSV folder (HCU layout) into a :class:`Trace`."""
    folder = Path(folder)
    if folder.is_file():
        folder = folder.parent
    files = sensor_files(folder)
    if not files:
        raise InputError("no acc.csv / gyr.csv / mag.csv / bar.csv found", source=folder)
    errors = BadLines(skip_bad_lines)
    issues = []
    read = {name: _read_sensor(p, _NCOLS[name], errors) for name, p in files.items()}
    ref_path = folder / "ref.csv"
    waypoints = read_table(ref_path, 4, errors) if ref_path.exists() else None
    epoch = [t[np.isfinite(t)].min() for t, is_epoch, _ in read.values() if is_epoch and np.isfinite(t).any()]
    t0 = min(epoch) if epoch else 0.0
    trace = Trace(name=folder.name, source=str(folder))
    trace.meta.update({"format": "hcu", "t0_unix": t0 if epoch else None})
    for name, (t, _, table) in read.items():
        values = table.values[:, 1:4] if name != "pressure" else table.values[:, 1]
        setattr(trace, name, make_series(name, t - t0, values, issues, files[name], table.lines, errors))
    check_clocks(trace, {name: (p, "time") for name, p in files.items()})
    wp_ref = None
    if waypoints is not None and len(waypoints):
        h = waypoints.values[:, 3]
        scale = time_unit(waypoints.values[:, 0], sensor=False)[0]
        wp_ref = make_reference(waypoints.values[:, 0] * scale - t0, waypoints.values[:, 1], waypoints.values[:, 2],
                                _levels(h, storey_height, height_levels), crs, "landmarks", h, ref_path,
                                waypoints.lines, errors)
        wp_ref.levels_relative = not height_levels  # levels from heights count from the walk's first floor
        trace.reference = wp_ref
    trace.issues = issues + errors.issues()
    if reference is not None:
        attach_reference(trace, reference, skip_bad_lines=skip_bad_lines)
    report_missing(trace)
    return trace


FORMAT = TraceFormat("hcu", read_hcu, "a per-sensor CSV folder", sniff_folder=sniff_folder,
                     member=lambda path: path in sensor_files(path.parent).values(),
                     expected_folder="a per-sensor CSV folder (acc.csv with lines of 4 numbers 'time x y z', any "
                                     "separator)",
                     options=("reference", "crs", "storey_height", "height_levels"))
