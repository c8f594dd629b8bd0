"""A replay's results as a GeoPackage, and loading it into the project styled.

Layers written (CRS: the replay's metric CRS; ``datetime`` fields feed
QGIS's temporal controller; NaN is written as NULL):

- ``trajectory``  one point per step at the filtered estimate: ``step``, ``time`` (s on the
  trace clock), ``datetime``, ``level``, ``spread``, ``edge``, ``k`` (k̂), ``beta_deg`` (β̂),
  ``alpha`` (α̂), ``heading_offset_deg``, ``neff``, ``resampled``, ``recovered``,
  ``observations``, ``gnss_fix``, ``gnss_indicators``, ``error`` / ``error_pdr`` /
  ``error_surface`` (m, NULL without a reference);
- ``pdr`` and ``reference``  one point per step (PDR-only position; reference at the step time);
- ``tracks``  one line per run (``kind`` = filtered / pdr / surface / reference) with its error statistics;
- ``detections``  POI detections (accepted and rejected), when the replay made any;
- ``errors``  table, one row per step, the error of every run;
- ``statistics``  table, one row per run: n, mean, median, rmse, p75, p95, max, wrong_floor, ipin_score.
"""

import math
import os
from pathlib import Path

import numpy as np
from qgis.core import (
    QgsCoordinateReferenceSystem,
    QgsCoordinateTransformContext,
    QgsFeature,
    QgsField,
    QgsFields,
    QgsGeometry,
    QgsPointXY,
    QgsProject,
    QgsVectorFileWriter,
    QgsVectorLayer,
    QgsWkbTypes,
)
from qgis.PyQt.QtCore import QDateTime, Qt, QVariant

from . import styling

#: Base of the ``datetime`` fields when the trace has no absolute time (``meta["t0_unix"]``).
DEFAULT_T0_UNIX = 946_684_800.0  # 2000-01-01T00:00:00Z
#: Layer name → style applied when loading (None: a table).
LAYER_STYLES = {"trajectory": "trajectory", "tracks": "tracks", "detections": "detections", "pdr": None,
                "reference": None, "errors": None, "statistics": None}
STAT_FIELDS = ("n", "mean", "median", "rmse", "p75", "p95", "max", "wrong_floor", "ipin_score")
RUN_KINDS = {"graph": "filtered", "pdr": "pdr", "surface": "surface"}
_TYPES = {int: QVariant.LongLong, float: QVariant.Double, str: QVariant.String, bool: QVariant.Bool,
          "datetime": QVariant.DateTime}


def unique_path(folder, stem):
    """``folder/stem.gpkg``, or ``stem_2.gpkg``, ``stem_3.gpkg``... the first that does not exist."""
    folder = Path(folder)
    path, n = folder / f"{stem}.gpkg", 1
    while path.exists():
        n += 1
        path = folder / f"{stem}_{n}.gpkg"
    return path


def _value(v):
    if v is None:
        return None
    if isinstance(v, (np.bool_, bool)):
        return bool(v)
    if isinstance(v, np.integer):
        return int(v)
    if isinstance(v, (float, np.floating)):
        return float(v) if math.isfinite(float(v)) else None
    return v


class _Table:
    """Rows of one output layer: field spec, geometry type, (geometry, values) rows."""

    def __init__(self, name, spec, wkb_type=QgsWkbTypes.NoGeometry):
        self.name, self.spec, self.wkb_type = name, spec, wkb_type
        self.rows = []

    def add(self, geometry, **values):
        self.rows.append((geometry, [_value(values.get(n)) for n, _ in self.spec]))

    def write(self, path, crs, first):
        fields = QgsFields()
        for fname, ftype in self.spec:
            fields.append(QgsField(fname, _TYPES[ftype]))
        options = QgsVectorFileWriter.SaveVectorOptions()
        options.driverName = "GPKG"
        options.layerName = self.name
        options.actionOnExistingFile = (QgsVectorFileWriter.CreateOrOverwriteFile if first
                                        else QgsVectorFileWriter.CreateOrOverwriteLayer)
        writer = QgsVectorFileWriter.create(str(path), fields, self.wkb_type, crs, QgsCoordinateTransformContext(),
                                            options)
        if writer.hasError() != QgsVectorFileWriter.NoError:
            raise OSError(f"cannot write layer '{self.name}' to {path}: {writer.errorMessage()}")
        feats = []
        for geometry, values in self.rows:
            feat = QgsFeature(fields)
            if geometry is not None:
                feat.setGeometry(geometry)
            feat.setAttributes(values)
            feats.append(feat)
        ok = writer.addFeatures(feats)
        message = writer.errorMessage()
        del writer  # flushes and closes the layer
        if not ok:
            raise OSError(f"cannot write the features of '{self.name}' to {path}: {message}")


def _point(x, y):
    if x is None or y is None or not (math.isfinite(x) and math.isfinite(y)):
        return None
    return QgsGeometry.fromPointXY(QgsPointXY(float(x), float(y)))


def _line(xy):
    xy = np.asarray(xy, dtype=float)
    xy = xy[np.isfinite(xy).all(axis=1)]
    if len(xy) < 2:
        return None
    return QgsGeometry.fromPolylineXY([QgsPointXY(float(x), float(y)) for x, y in xy])


def step_datetimes(t, t0_unix):
    """QDateTime (UTC) of each step time."""
    base = DEFAULT_T0_UNIX if t0_unix is None or not math.isfinite(float(t0_unix)) else float(t0_unix)
    return [QDateTime.fromMSecsSinceEpoch(int(round((base + float(s)) * 1000.0)), Qt.UTC) for s in t]


def detection_records(result, observer=None):
    """The replay's POI detections as plain dicts (empty when there are none).

    Taken from ``result.detections`` or ``observer.detections`` (rows of
    ``core.motion.detection.POIObserver``: dicts, or objects with those attributes)."""
    records = None
    for source in (result, observer):
        if source is None:
            continue
        try:
            records = getattr(source, "detections", None)
        except AttributeError:
            records = None
        if records is not None:
            break
    out = []
    for rec in records or ():
        get = rec.get if isinstance(rec, dict) else (lambda k, default=None, r=rec: getattr(r, k, default))
        found = get("poi_x") is not None and get("poi_y") is not None
        out.append({  # drawn at the POI when one was found, else where it was searched
            "time": get("t", get("time")), "class": get("cls", get("class")),
            "type": get("poi_type", get("type")), "rho": get("rho"),
            "x": get("poi_x") if found else get("search_x"), "y": get("poi_y") if found else get("search_y"),
            "search_x": get("search_x"), "search_y": get("search_y"),
            "poi_id": get("poi_id"), "distance": get("distance"), "accepted": bool(get("accepted", False)),
            "jump": get("jump"), "step": get("step"), "reason": get("reason"),
        })
    return out


def build_tables(result, trace_name="", t0_unix=None, detections=()):
    """The output tables of ``result`` (a ``core.replay.ReplayResult``)."""
    n = len(result.t)
    f = result.filtered
    when = step_datetimes(result.t, t0_unix)
    errors = {run: result.error.get(run, np.full(n, np.nan)) for run in ("graph", "pdr", "surface")}
    indicators = result.gnss_indicators() if hasattr(result, "gnss_indicators") else [""] * n
    traj = _Table("trajectory", [
        ("step", int), ("time", float), ("datetime", "datetime"), ("trace", str), ("x", float), ("y", float),
        ("level", float), ("spread", float), ("best_x", float), ("best_y", float), ("edge", int), ("k", float),
        ("beta_deg", float), ("alpha", int), ("heading_offset_deg", float), ("neff", float),
        ("resampled", bool), ("recovered", bool), ("observations", int), ("gnss_fix", int),
        ("gnss_indicators", str), ("error", float), ("error_pdr", float), ("error_surface", float)],
        QgsWkbTypes.Point)
    for i in range(n):
        traj.add(_point(f["x"][i], f["y"][i]), step=i, time=result.t[i], datetime=when[i], trace=trace_name,
                 x=f["x"][i], y=f["y"][i], level=f["level"][i], spread=f["spread"][i], best_x=f["best_x"][i],
                 best_y=f["best_y"][i], edge=f["edge"][i], k=f["k"][i], beta_deg=np.degrees(f["beta"][i]),
                 alpha=f["alpha"][i], heading_offset_deg=np.degrees(f["heading_offset"][i]), neff=f["neff"][i],
                 resampled=f["resampled"][i], recovered=f["recovered"][i], observations=f["observations"][i],
                 gnss_fix=f["gnss_fix"][i], gnss_indicators=indicators[i] or None, error=errors["graph"][i],
                 error_pdr=errors["pdr"][i], error_surface=errors["surface"][i])
    pdr = _Table("pdr", [("step", int), ("time", float), ("datetime", "datetime"), ("error", float)],
                 QgsWkbTypes.Point)
    for i in range(n):
        pdr.add(_point(*result.pdr_xy[i]), step=i, time=result.t[i], datetime=when[i], error=errors["pdr"][i])
    tables = [traj, pdr]
    if result.reference_xy is not None:
        ref = _Table("reference", [("step", int), ("time", float), ("datetime", "datetime"), ("level", float)],
                     QgsWkbTypes.Point)
        for i in range(n):
            ref.add(_point(*result.reference_xy[i]), step=i, time=result.t[i], datetime=when[i],
                    level=result.reference_level[i])
        tables.append(ref)
    track_spec = [("kind", str), ("trace", str), ("steps", int), ("length_m", float), ("t_start", float),
                  ("t_end", float), ("datetime_start", "datetime"), ("datetime_end", "datetime")]
    track_spec += [(k, int if k in ("n", "wrong_floor") else float) for k in STAT_FIELDS]
    tracks = _Table("tracks", track_spec, QgsWkbTypes.LineString)
    lines = {"filtered": np.column_stack([f["x"], f["y"]]),
             "pdr": np.vstack([np.asarray(result.start_xy, dtype=float)[None, :], result.pdr_xy])}
    if result.surface is not None:
        lines["surface"] = np.column_stack([result.surface["x"], result.surface["y"]])
    if result.reference_xy is not None:
        lines["reference"] = result.reference_xy
    runs_of = {v: k for k, v in RUN_KINDS.items()}
    for kind, xy in lines.items():
        geom = _line(xy)
        stats = result.stats.get(runs_of.get(kind), {}) if kind != "reference" else {}
        tracks.add(geom, kind=kind, trace=trace_name, steps=n, length_m=geom.length() if geom else None,
                   t_start=result.t[0] if n else None, t_end=result.t[-1] if n else None,
                   datetime_start=when[0] if n else None, datetime_end=when[-1] if n else None, **stats)
    tables.append(tracks)
    if detections:
        det = _Table("detections", [
            ("step", int), ("time", float), ("datetime", "datetime"), ("class", str), ("type", str),
            ("rho", float), ("search_x", float), ("search_y", float), ("poi_id", str), ("distance", float),
            ("accepted", bool), ("jump", float), ("reason", str)], QgsWkbTypes.Point)
        for d in detections:
            t = d["time"]
            dt = step_datetimes([t], t0_unix)[0] if t is not None else None
            poi_id = d["poi_id"]
            det.add(_point(d["x"], d["y"]), datetime=dt, **{**d, "time": t,
                                                           "poi_id": None if poi_id is None else str(poi_id)})
        tables.append(det)
    err = _Table("errors", [("step", int), ("time", float), ("datetime", "datetime"), ("error_graph", float),
                            ("error_pdr", float), ("error_surface", float), ("level", float),
                            ("reference_level", float)])
    ref_level = result.reference_level if result.reference_level is not None else np.full(n, np.nan)
    for i in range(n):
        err.add(None, step=i, time=result.t[i], datetime=when[i], error_graph=errors["graph"][i],
                error_pdr=errors["pdr"][i], error_surface=errors["surface"][i], level=f["level"][i],
                reference_level=ref_level[i])
    tables.append(err)
    stat = _Table("statistics", [("run", str), ("trace", str)] + track_spec[8:])
    for run, stats in result.stats.items():
        stat.add(None, run=RUN_KINDS.get(run, run), trace=trace_name, **stats)
    tables.append(stat)
    return tables


def crs_of(result):
    """The QGIS CRS of a replay result."""
    from pyproj import CRS

    pj = CRS.from_user_input(result.crs)
    code = pj.to_epsg()
    return QgsCoordinateReferenceSystem(f"EPSG:{code}") if code else QgsCoordinateReferenceSystem.fromWkt(pj.to_wkt())


def write_geopackage(result, path, trace_name="", t0_unix=None, detections=(), is_cancelled=None):
    """Write ``result`` to the GeoPackage ``path`` (written under a temporary name, then moved in
    place, so a failure or cancellation leaves no half-written file).  Returns the layer names."""
    path = Path(path)
    tmp = path.with_name(f".{path.stem}.part.gpkg")
    tables = build_tables(result, trace_name, t0_unix, detections)
    crs = crs_of(result)
    try:
        for i, table in enumerate(tables):
            if is_cancelled is not None and is_cancelled():
                raise InterruptedError("cancelled while writing")
            table.write(tmp, crs, first=i == 0)
        os.replace(tmp, path)
    finally:
        for leftover in (tmp, Path(f"{tmp}-wal"), Path(f"{tmp}-shm")):
            if leftover.exists():
                leftover.unlink()
    return [t.name for t in tables]


def load_geopackage(path, group_name, layer_names=None, project=None):
    """Add the layers of a PedNav replay GeoPackage to ``project`` in a new group on top, styled and
    temporal.  Returns {layer name: QgsVectorLayer}."""
    project = project or QgsProject.instance()
    root = project.layerTreeRoot()
    group = root.insertGroup(0, group_name)
    if layer_names is None:
        from ..core.features import ogr_layer_names

        layer_names = ogr_layer_names(path)
    order = [n for n in ("detections", "trajectory", "reference", "pdr", "tracks", "errors", "statistics")
             if n in layer_names]
    layers = {}
    for name in order:
        layer = QgsVectorLayer(f"{path}|layername={name}", name, "ogr")
        if not layer.isValid():
            raise OSError(f"QGIS cannot open layer '{name}' of {path}")
        style = LAYER_STYLES.get(name)
        if style:
            styling.apply_style(layer, style)
        elif name == "pdr":
            _simple_points(layer, "#ef6c00")
        elif name == "reference":
            _simple_points(layer, "#212121")
        styling.enable_time(layer)
        project.addMapLayer(layer, False)
        node = group.addLayer(layer)
        if name in ("pdr", "reference", "errors", "statistics"):
            node.setItemVisibilityChecked(False)
        layers[name] = layer
    group.setExpanded(True)
    return layers


def _simple_points(layer, colour):
    from qgis.core import QgsMarkerSymbol, QgsSingleSymbolRenderer

    layer.setRenderer(QgsSingleSymbolRenderer(QgsMarkerSymbol.createSimple(
        {"name": "circle", "color": colour, "outline_style": "no", "size": "1.0"})))
