"""The batch's tables and their writers (no QGIS).

``summary``: one row per (trace, run, seed, method), method = graph (the graph particle filter), pdr
(PDR only) or surface (surface filter, when the trace has walkable polygons); a failed job is one row with
its message in ``error`` and no method.  ``trajectories``: one point per (trace, run, seed, method, step).
Coordinates are in the CRS of the first replay written (the graph's metric CRS); replays on a graph in
another CRS are reprojected to it.  NaN is written as NULL.  Trajectory points are written as the replays
finish (their order varies with the number of workers; the key fields identify them); the summary, small,
is written in job order (trace, run, seed as given) when the writer is closed.

Writers: a GeoPackage through GDAL/OGR (``osgeo.ogr``, which core already uses to read vector files), or,
for any other destination, a folder with ``summary.csv`` and ``trajectories.csv``.
"""

import contextlib
import csv
import math
from pathlib import Path

import numpy as np

from ..errors import InputError
from ..trajectory_evaluation import STAT_FIELDS

KEY_FIELDS = [("trace", str), ("run", str), ("seed", int), ("method", str)]
SUMMARY_FIELDS = KEY_FIELDS + [("steps", int)] + STAT_FIELDS + [("wall_s", float), ("cpu_s", float), ("error", str)]
TRAJECTORY_FIELDS = KEY_FIELDS + [("step", int), ("time", float), ("x", float), ("y", float), ("level", float),
                                  ("error", float), ("spread", float), ("edge", int), ("k", float)]


def _clean(value, ftype):
    """None for NaN / missing, else a plain Python value of ``ftype``."""
    if value is None:
        return None
    if isinstance(value, (float, np.floating)) and not math.isfinite(float(value)):
        return None
    return ftype(value.item() if isinstance(value, np.generic) else value)


def summary_rows(res):
    """Summary rows (dicts over SUMMARY_FIELDS) of one JobResult."""
    base = {"trace": res.trace, "run": res.run, "seed": res.seed, "steps": res.steps}
    if res.error is not None:
        return [{**base, "method": None, "steps": None, "error": res.error}]
    return [{**base, "method": m, **st, "wall_s": res.wall_s, "cpu_s": res.cpu_s, "error": None}
            for m, st in res.stats.items()]


class _Reprojector:
    """(x, y) arrays from a replay's CRS into the output CRS (set by the first replay)."""

    def __init__(self):
        self.crs = None
        self._cache = {}

    def __call__(self, crs, x, y):
        if self.crs is None:
            self.crs = crs
        if crs == self.crs or crs is None:
            return x, y
        if crs not in self._cache:
            from pyproj import Transformer

            from ..crs import parse_crs

            self._cache[crs] = Transformer.from_crs(parse_crs(crs), parse_crs(self.crs), always_xy=True)
        tx, ty = self._cache[crs].transform(x, y)
        return np.asarray(tx, dtype=float), np.asarray(ty, dtype=float)


def _column(values, ftype):
    """A list of plain Python values of ``ftype``, None where NaN (vectorised: no per-value Python checks)."""
    a = np.asarray(values, dtype=float)
    ok = np.isfinite(a)
    out = np.full(len(a), None, dtype=object)
    out[ok] = (a[ok].astype(np.int64) if ftype is int else a[ok]).astype(object)
    return out.tolist()


def trajectory_rows(res, reproject):
    """(x, y, values) per step and method of one JobResult: values in TRAJECTORY_FIELDS order, None for NaN,
    x and y in the output CRS."""
    for method, arr in res.trajectory.items():
        x, y = reproject(res.crs, arr["x"], arr["y"])
        n = len(x)
        keys = [[res.trace] * n, [res.run] * n, [res.seed] * n, [method] * n, list(range(n))]
        cols = {"x": x, "y": y, **arr}
        values = [_column(cols[name], ftype) for name, ftype in TRAJECTORY_FIELDS[5:]]
        yield from zip(np.asarray(x, dtype=float).tolist(), np.asarray(y, dtype=float).tolist(),
                       zip(*keys, *values))


class _SummaryInJobOrder:
    """The summary rows of the results written so far, in job order (results arrive as they finish)."""

    def __init__(self):
        self._by_job = []

    def add(self, res):
        self._by_job.append((res.index, [{n: _clean(r.get(n), t) for n, t in SUMMARY_FIELDS}
                                         for r in summary_rows(res)]))

    def rows(self):
        return [row for _, rows in sorted(self._by_job, key=lambda item: item[0]) for row in rows]


class CollectingWriter:
    """Keeps the rows in memory: ``summary`` (in job order) and ``trajectories`` (as the replays finished)."""

    def __init__(self, trajectories=True):
        self._summary = _SummaryInJobOrder()
        self.trajectories = []
        self.reproject = _Reprojector()
        self.keep_trajectories = trajectories

    @property
    def summary(self):
        return self._summary.rows()

    def __call__(self, res):
        self._summary.add(res)
        if self.keep_trajectories:
            self.trajectories.extend(trajectory_rows(res, self.reproject))

    def close(self):
        return None


class CsvWriter:
    """``summary.csv`` and ``trajectories.csv`` in a folder (trajectories written as results arrive, the
    summary in job order at the end)."""

    def __init__(self, folder):
        self.folder = Path(folder)
        self.folder.mkdir(parents=True, exist_ok=True)
        self._files = contextlib.ExitStack()
        self._summary, self._traj = (
            csv.writer(self._files.enter_context(open(self.folder / n, "w", newline="", encoding="utf-8")))  # noqa: SIM115
            for n in ("summary.csv", "trajectories.csv"))
        self._summary.writerow([n for n, _ in SUMMARY_FIELDS])
        self._traj.writerow([n for n, _ in TRAJECTORY_FIELDS])
        self._rows = _SummaryInJobOrder()
        self.reproject = _Reprojector()

    def __call__(self, res):
        self._rows.add(res)
        self._traj.writerows(["" if v is None else v for v in row]
                             for _, _, row in trajectory_rows(res, self.reproject))

    def close(self):
        self._summary.writerows(["" if r[n] is None else r[n] for n, _ in SUMMARY_FIELDS] for r in self._rows.rows())
        self._files.close()
        (self.folder / "crs.wkt").write_text(str(self.reproject.crs or ""), encoding="utf-8")
        return self.folder


class GpkgWriter:
    """Layers ``summary`` (no geometry) and ``trajectories`` (points) of a GeoPackage, through OGR; trajectory
    points are written as they arrive, in transactions of a few thousand, the summary in job order at the end."""

    OGR_TYPES = {int: "OFTInteger64", float: "OFTReal", str: "OFTString"}

    def __init__(self, path):
        from ..feature_sets import _gdal

        _, self.ogr = _gdal()
        self.path = Path(path)
        if self.path.exists():
            self.path.unlink()
        self._setters = {}
        self.ds = self.ogr.GetDriverByName("GPKG").CreateDataSource(str(self.path))
        if self.ds is None:
            raise InputError("GDAL cannot create the GeoPackage", source=path)
        self.summary = self._layer("summary", SUMMARY_FIELDS, self.ogr.wkbNone, None)
        self.traj = None
        self._rows = _SummaryInJobOrder()
        self.reproject = _Reprojector()
        self._pending = 0
        self.ds.StartTransaction()

    def _layer(self, name, spec, geom_type, srs):
        layer = self.ds.CreateLayer(name, srs, geom_type, options=["SPATIAL_INDEX=NO"] if srs else [])
        for fname, ftype in spec:
            layer.CreateField(self.ogr.FieldDefn(fname, getattr(self.ogr, self.OGR_TYPES[ftype])))
        feature = self.ogr.Feature
        self._setters[name] = [{int: feature.SetFieldInteger64, float: feature.SetField,
                                str: feature.SetFieldString}[ftype] for _, ftype in spec]
        return layer

    def _add(self, layer, values, xy=None):
        """One feature: ``values`` in the order of the layer's fields (None = NULL)."""
        feat = self.ogr.Feature(layer.GetLayerDefn())
        for i, (value, setter) in enumerate(zip(values, self._setters[layer.GetName()])):
            if value is not None:
                setter(feat, i, value)
        if xy is not None:
            pt = self.ogr.Geometry(self.ogr.wkbPoint)
            pt.AddPoint_2D(float(xy[0]), float(xy[1]))
            feat.SetGeometry(pt)
        layer.CreateFeature(feat)
        self._pending += 1
        if self._pending >= 20000:
            self.ds.CommitTransaction()
            self.ds.StartTransaction()
            self._pending = 0

    def _trajectory_layer(self, crs):
        from osgeo import osr

        srs = None
        if crs:
            srs = osr.SpatialReference()
            srs.SetFromUserInput(str(crs))
            srs.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)
        return self._layer("trajectories", TRAJECTORY_FIELDS, self.ogr.wkbPoint, srs)

    def __call__(self, res):
        self._rows.add(res)
        for x, y, row in trajectory_rows(res, self.reproject):
            if self.traj is None:
                self.traj = self._trajectory_layer(self.reproject.crs)
            self._add(self.traj, row, (x, y) if math.isfinite(x) and math.isfinite(y) else None)

    def close(self):
        for row in self._rows.rows():
            self._add(self.summary, [row[n] for n, _ in SUMMARY_FIELDS])
        if self.traj is None:
            self.traj = self._trajectory_layer(self.reproject.crs)
        self.ds.CommitTransaction()
        self.ds = None
        return self.path


def open_writer(out):
    """The writer of ``out``: a GeoPackage when it ends in .gpkg, else a folder of CSV files."""
    return GpkgWriter(out) if str(out).lower().endswith(".gpkg") else CsvWriter(out)
