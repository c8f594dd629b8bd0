"""A replay's results as a GeoPackage, and loading it into the project styled.

The tables and their fields are :mod:`pednav.core.replay_tables`' (the schema ``pednav:replay`` writes
too); ``datetime`` fields feed QGIS's temporal controller; NaN is written as NULL.
"""

import math
import os
from datetime import datetime
from pathlib import Path

import numpy as np
import shapely
from qgis.core import (
    QgsCoordinateTransformContext,
    QgsFeature,
    QgsField,
    QgsFields,
    QgsGeometry,
    QgsProject,
    QgsVectorFileWriter,
    QgsVectorLayer,
)
from qgis.PyQt.QtCore import QDateTime, Qt

from ..core import replay_tables
from ..processing.base import VARIANT_TYPES, WKB_TYPES, qgis_crs
from . import styling

#: Layer name → style applied when loading (None: a table).
LAYER_STYLES = {"trajectory": "trajectory", "tracks": "tracks", "detections": "detections", "pdr": None,
                "reference": None, "errors": None, "statistics": None}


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
    if isinstance(v, datetime):
        return QDateTime.fromMSecsSinceEpoch(int(round(v.timestamp() * 1000.0)), Qt.UTC)
    if isinstance(v, (np.bool_, bool)):
        return bool(v)
    if isinstance(v, np.integer):
        return int(v)
    if isinstance(v, (float, np.floating)):
        return float(v) if math.isfinite(float(v)) else None
    return v


class _Table:
    """Rows of one output layer: field spec, geometry type, (geometry, values) rows."""

    def __init__(self, table):
        """From a :class:`~pednav.core.replay_tables.Table` (shapely geometries, Python values)."""
        self.name, self.spec, self.wkb_type = table.name, table.fields, WKB_TYPES[table.geometry]
        self.rows = []
        for feature in table.features:
            geometry = None
            if feature.geometry is not None:
                geometry = QgsGeometry()
                geometry.fromWkb(shapely.to_wkb(feature.geometry, output_dimension=2))
            self.rows.append((geometry, [_value(feature.attributes.get(n)) for n, _ in self.spec]))

    def write(self, path, crs, first):
        fields = QgsFields()
        for fname, ftype in self.spec:
            fields.append(QgsField(fname, VARIANT_TYPES[ftype]))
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


def step_datetimes(t, t0_unix):
    """QDateTime (UTC) of each step time, on the clock of the tables' ``datetime`` fields."""
    return [_value(d) for d in replay_tables.step_datetimes(t, t0_unix)]


def build_tables(result, trace_name="", t0_unix=None, detections=()):
    """The output tables of ``result`` (a ``core.replay.ReplayResult``) in QGIS form."""
    return [_Table(t) for t in replay_tables.replay_tables(result, trace_name, t0_unix, detections)]


def crs_of(result):
    """The QGIS CRS of a replay result."""
    return qgis_crs(result.crs)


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
        from ..core.feature_sets import ogr_layer_names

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
