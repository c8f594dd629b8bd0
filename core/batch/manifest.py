"""What a batch replays: the manifest of traces, the runs (parameter sets) and the seeds.

Manifest: a CSV file, one trace per line, header over these columns (only ``trace`` is required; paths
are relative to the manifest's folder; an empty cell takes the default)::

    name         id of the trace in the outputs (default: the trace path relative to the manifest folder)
    trace        trace file or folder, any format the readers recognise
    edges        the graph's edge layer: GeoPackage / GeoJSON / any OGR file, ``file.gpkg|layername=edges``
                 (default: the graph given to the batch; a run may override it)
    reference    file with reference positions (default: the trace's own)
    walkable     walkable polygons with a ``level`` field: adds the surface-filter baseline
    start_x, start_y, start_level   start point in the graph's CRS (default: a GNSS fix, else the reference)
    height       walker height in m (default 1.75)

Runs: a CSV (``name`` column, then one column per :class:`~pednav.core.replay.ReplayConfig` field, e.g.
``particles``, ``p_uturn``, ``branch_proposal``, and optionally ``edges``) or a JSON list of objects with
the same keys.  Every run of every trace is replayed once per seed.
"""

import csv
import io
import itertools
import json
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional

import numpy as np

from ..errors import InputError
from ..traces.common import read_text

MANIFEST_COLUMNS = ("name", "trace", "edges", "reference", "walkable", "start_x", "start_y", "start_level",
                    "height")
DEFAULT_HEIGHT = 1.75


@dataclass(frozen=True)
class ManifestEntry:
    """One trace of the batch and what its replays need (paths as strings, absolute)."""

    name: str
    trace: str
    edges: Optional[str] = None
    reference: Optional[str] = None
    walkable: Optional[str] = None
    start: Optional[tuple] = None  # (x, y, level) in the graph's CRS; level NaN when unknown
    height: float = DEFAULT_HEIGHT


@dataclass(frozen=True)
class Run:
    """A named replay configuration: ReplayConfig fields (``seed`` excluded) and an optional graph."""

    name: str
    params: dict = field(default_factory=dict)
    edges: Optional[str] = None


def config_fields():
    """Names a run may set: the ReplayConfig fields except ``seed`` (given separately)."""
    from ..replay import ReplayConfig

    return [name for name in ReplayConfig.setting_names() if name != "seed"]


def _number(text, source, line, column):
    try:
        value = float(text)
    except ValueError as exc:
        raise InputError(f"expected a number, got {text!r}", source=source, line=line, field=column) from exc
    if not math.isfinite(value):
        raise InputError(f"expected a finite number, got {text!r}", source=source, line=line, field=column)
    return value


def resolve_path(text, base):
    """``text`` resolved against ``base`` (an OGR ``|layername=`` suffix kept)."""
    file, sep, rest = text.partition("|")
    p = Path(file).expanduser()
    return str(p if p.is_absolute() else (base / p).resolve()) + sep + rest


def read_manifest(path, default_edges=None):
    """The :class:`ManifestEntry` list of a manifest CSV (see the module doc)."""
    path = Path(path)
    if not path.is_file():
        raise InputError("manifest file not found", source=path)
    base = path.parent
    with io.StringIO(read_text(path), newline="") as fh:  # binary refused, BOM dropped
        reader = csv.DictReader(fh)
        header = [h.strip() for h in reader.fieldnames or []]
        unknown = [h for h in header if h not in MANIFEST_COLUMNS]
        if unknown or "trace" not in header:
            raise InputError(f"columns {', '.join(unknown) or '(none)'} not understood; expected 'trace' and any "
                             f"of {', '.join(MANIFEST_COLUMNS)}" if unknown else "no 'trace' column",
                             source=path, line=1)
        entries, names = [], set()
        for line, raw in enumerate(reader, start=2):
            row = {k.strip(): (v or "").strip() for k, v in raw.items() if k is not None}
            if not any(row.values()):
                continue
            if not row.get("trace"):
                raise InputError("empty trace path", source=path, line=line, field="trace")
            num = {c: _number(row[c], path, line, c) for c in ("start_x", "start_y", "start_level", "height")
                   if row.get(c)}
            if ("start_x" in num) != ("start_y" in num) or ("start_level" in num and "start_x" not in num):
                raise InputError("a start point needs both start_x and start_y (start_level is optional)",
                                 source=path, line=line, field="start_x")
            start = (num["start_x"], num["start_y"], num.get("start_level", np.nan)) if "start_x" in num else None
            if num.get("height", DEFAULT_HEIGHT) <= 0:
                raise InputError(f"height must be > 0 (got {num['height']})", source=path, line=line, field="height")
            name = row.get("name") or row["trace"]
            if name in names:
                raise InputError(f"trace name {name!r} appears twice; give a distinct 'name'", source=path,
                                 line=line, field="name")
            names.add(name)
            entries.append(ManifestEntry(
                name=name, trace=resolve_path(row["trace"], base),
                edges=resolve_path(row["edges"], base) if row.get("edges") else default_edges,
                reference=resolve_path(row["reference"], base) if row.get("reference") else None,
                walkable=resolve_path(row["walkable"], base) if row.get("walkable") else None,
                start=start, height=num.get("height", DEFAULT_HEIGHT)))
    if not entries:
        raise InputError("the manifest lists no trace", source=path)
    return entries


def is_manifest(path):
    """Whether ``path`` is a manifest: a CSV file whose header names a ``trace`` column (a PedNav or per-sensor
    CSV trace has none)."""
    path = Path(path)
    if not path.is_file() or path.suffix.lower() != ".csv":
        return False
    with open(path, newline="", encoding="utf-8-sig") as fh:
        header = next(csv.reader(fh), [])
    return "trace" in (h.strip() for h in header)


def find_traces(folder):
    """Traces under ``folder`` (searched recursively, formats detected from the content), and the files
    that are not traces: (list of paths, list of (path, reason))."""
    from ..traces import detect_format, is_trace_folder

    folder = Path(folder)
    if not folder.is_dir():
        raise InputError("trace folder not found", source=folder)
    found, skipped = [], []

    def visit(d):
        if d != folder and is_trace_folder(d):
            found.append(d)
            return
        for p in sorted(d.iterdir()):
            if p.is_dir():
                visit(p)
            elif p.is_file():
                try:
                    detect_format(p)
                    found.append(p)
                except InputError as exc:
                    skipped.append((p, str(exc)))

    if is_trace_folder(folder):
        return [folder], []
    visit(folder)
    return found, skipped


def entries_for_traces(paths, base=None, edges=None, walkable=None, height=DEFAULT_HEIGHT):
    """Manifest entries for trace paths (files or trace folders), named by their path relative to ``base``
    (default: the folder holding them all); a path given twice is an error."""
    paths = [Path(p).resolve() for p in paths]
    if not paths:
        raise InputError("no trace given")
    base = Path(base).resolve() if base else Path(os.path.commonpath([p.parent for p in paths]))
    out, seen = [], set()
    for p in paths:
        if p in seen:
            raise InputError("trace given twice", source=p)
        seen.add(p)
        try:
            name = str(p.relative_to(base)) if p != base else p.name
        except ValueError:
            name = str(p)
        out.append(ManifestEntry(name=name, trace=str(p), edges=edges, walkable=walkable, height=height))
    return out


def _run_value(name, value, where):
    """A run parameter from text or JSON, typed like the ReplayConfig default."""
    from ..replay import ReplayConfig

    default = ReplayConfig().setting(name)
    if isinstance(default, dict) and isinstance(value, str):  # pdr_params: a JSON object in a CSV cell
        try:
            value = json.loads(value)
        except json.JSONDecodeError as exc:
            raise InputError(f"expected a JSON object like {{\"a\": 0.3}}, got {value!r}", **where) from exc
    if isinstance(default, (bool, str, dict)):
        return value
    if isinstance(default, tuple):
        try:
            values = json.loads(value) if isinstance(value, str) else value
            return tuple(float(v) for v in values)
        except (TypeError, ValueError) as exc:
            raise InputError(f"expected a list of numbers like [0.15, 0.7, 0.15], got {value!r}", **where) from exc
    try:
        number = float(value)
    except (TypeError, ValueError) as exc:
        raise InputError(f"expected a number, got {value!r}", **where) from exc
    if isinstance(default, int):
        if number != int(number):
            raise InputError(f"expected an integer, got {value!r}", **where)
        return int(number)
    return number


def make_run(name, params, edges=None, source=None, line=None):
    """A :class:`Run` with its parameters checked against the ReplayConfig fields."""
    known = config_fields()
    typed = {}
    for key, value in params.items():
        where = {"source": source, "line": line, "field": key}
        if key not in known:
            raise InputError(f"unknown run parameter {key!r}; known: {', '.join(known)}", **where)
        typed[key] = _run_value(key, value, where)
    run = Run(str(name), typed, edges)
    run_config(run, 0)  # every parameter is checked when the config is made
    return run


def run_config(run, seed, height=DEFAULT_HEIGHT):
    """The ReplayConfig of ``run`` with ``seed`` (the run's own height, if any, wins over ``height``)."""
    from ..replay import ReplayConfig

    return ReplayConfig.of(**{"height": height, **run.params, "seed": int(seed)})


def read_runs(path):
    """Runs from a CSV or JSON file (see the module doc)."""
    path = Path(path)
    if not path.is_file():
        raise InputError("runs file not found", source=path)
    base = path.parent
    if path.suffix.lower() == ".json":
        try:
            items = json.loads(read_text(path))
        except json.JSONDecodeError as exc:
            raise InputError(f"not valid JSON: {exc}", source=path, line=exc.lineno) from exc
        if not isinstance(items, list) or not all(isinstance(i, dict) for i in items):
            raise InputError("expected a JSON list of objects {\"name\": ..., parameter: value}", source=path)
        rows = [(i + 1, dict(item)) for i, item in enumerate(items)]
    else:
        with io.StringIO(read_text(path), newline="") as fh:  # binary refused, BOM dropped
            rows = [(line, {k.strip(): v.strip() for k, v in r.items() if k is not None and v and v.strip()})
                    for line, r in enumerate(csv.DictReader(fh), start=2)]
    runs = []
    for line, row in rows:
        name = row.pop("name", None) or f"run{len(runs) + 1}"
        edges = row.pop("edges", None)
        runs.append(make_run(name, row, resolve_path(edges, base) if edges else None, source=path, line=line))
    if not runs:
        raise InputError("the runs file defines no run", source=path)
    if len({r.name for r in runs}) != len(runs):
        raise InputError("two runs have the same name", source=path, field="name")
    return runs


def expand_grid(grid, prefix="", base=None):
    """Runs for every combination of ``grid`` (parameter → list of values), named ``p=v,q=w``;
    ``base``: parameters common to all of them."""
    keys = list(grid)
    runs = []
    for values in itertools.product(*(grid[k] for k in keys)):
        label = ",".join(f"{k}={v}" for k, v in zip(keys, values))
        runs.append(make_run(prefix + label, {**(base or {}), **dict(zip(keys, values))}))
    return runs
