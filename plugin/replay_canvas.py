"""What the replay dock draws on the map canvas at the current step, and the level filter.

Canvas items (rubber bands, vertex markers) only: nothing is added to the
project.  :class:`LevelFilter` makes the map's PedNav layers draw the current
level only, through their renderers and labels (never their data: a replay or
a Processing run reading a layer sees all of it), and later restores them.
"""

import math

import numpy as np
from qgis.core import (
    QgsCoordinateTransform,
    QgsGeometry,
    QgsPalLayerSettings,
    QgsPointXY,
    QgsProject,
    QgsProperty,
    QgsRuleBasedLabeling,
    QgsRuleBasedRenderer,
    QgsVectorLayer,
    QgsVectorLayerSimpleLabeling,
    QgsWkbTypes,
)
from qgis.gui import QgsRubberBand, QgsVertexMarker
from qgis.PyQt.QtCore import Qt
from qgis.PyQt.QtGui import QColor

from ..core.motion.detection import detection_records
from ..core.palette import palette, run_colour
from . import styling

FILTERED = QColor(run_colour("graph"))
PDR = QColor(run_colour("pdr"))
REFERENCE = QColor(run_colour("reference"))
ACCEPTED = QColor(palette()["detections"]["accepted"])
REJECTED = QColor(palette()["detections"]["rejected"])


def _marker(canvas, icon, colour, size, width=2, fill=None):
    m = QgsVertexMarker(canvas)
    m.setIconType(icon)
    m.setColor(colour)
    m.setIconSize(size)
    m.setPenWidth(width)
    if fill is not None:
        m.setFillColor(fill)
    m.hide()
    return m


def _band(canvas, geometry_type, colour, width=2, style=Qt.SolidLine):
    band = QgsRubberBand(canvas, geometry_type)
    band.setColor(colour)
    band.setWidth(width)
    band.setLineStyle(style)
    return band


class ReplayOverlay:
    """Particle cloud, spread circle, estimate, PDR and reference positions, trails and detections."""

    def __init__(self, canvas):
        self.canvas = canvas
        self.result = None
        self.detections = []
        self.src_crs = None
        cloud_colour = QColor(FILTERED)
        cloud_colour.setAlpha(150)
        self.cloud = _band(canvas, QgsWkbTypes.PointGeometry, cloud_colour, 1)
        self.cloud.setIcon(QgsRubberBand.ICON_CIRCLE)
        self.cloud.setIconSize(3)
        spread_fill = QColor(FILTERED)
        spread_fill.setAlpha(35)
        self.spread = _band(canvas, QgsWkbTypes.PolygonGeometry, FILTERED, 1, Qt.DotLine)
        self.spread.setFillColor(spread_fill)
        self.trail = _band(canvas, QgsWkbTypes.LineGeometry, FILTERED, 3)
        self.pdr_trail = _band(canvas, QgsWkbTypes.LineGeometry, PDR, 2, Qt.DashLine)
        self.ref_trail = _band(canvas, QgsWkbTypes.LineGeometry, REFERENCE, 2, Qt.DotLine)
        self.estimate = _marker(canvas, QgsVertexMarker.ICON_CIRCLE, QColor("#ffffff"), 16, 3, FILTERED)
        self.pdr = _marker(canvas, QgsVertexMarker.ICON_X, PDR, 14, 4)
        self.reference = _marker(canvas, QgsVertexMarker.ICON_BOX, REFERENCE, 12, 3)
        self.detection_markers = []

    def set_result(self, result, crs, detections=()):
        """Show ``result`` (a ReplayResult in ``crs``, a QgsCoordinateReferenceSystem)."""
        self.clear()
        self.result = result
        self.src_crs = crs
        self.detections = [(attrs["time"], xy, bool(attrs["accepted"])) for attrs, xy in detection_records(detections)]
        for _, _, accepted in self.detections:
            self.detection_markers.append(_marker(
                self.canvas, QgsVertexMarker.ICON_TRIANGLE if accepted else QgsVertexMarker.ICON_X,
                ACCEPTED if accepted else REJECTED, 14, 3))

    def _transform(self):
        dest = self.canvas.mapSettings().destinationCrs()
        return QgsCoordinateTransform(self.src_crs, dest, QgsProject.instance())

    def _points(self, xy, transform):
        xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        xy = xy[np.isfinite(xy).all(axis=1)]
        return [transform.transform(QgsPointXY(float(x), float(y))) for x, y in xy]

    def show_step(self, i):
        """Draw the state at step ``i``; returns the estimate in canvas coordinates (or None)."""
        r = self.result
        if r is None or not len(r.t):
            return None
        i = int(min(max(i, 0), len(r.t) - 1))
        tr = self._transform()
        f = r.filtered
        self.cloud.reset(QgsWkbTypes.PointGeometry)
        w = np.asarray(r.cloud_w[i], dtype=float)
        pts = self._points(np.asarray(r.cloud_xy[i])[w > 0] if (w > 0).any() else r.cloud_xy[i], tr)
        for j, p in enumerate(pts):
            self.cloud.addPoint(p, j == len(pts) - 1)
        est = self._points([[f["x"][i], f["y"][i]]], tr)
        radius = float(f["spread"][i]) if math.isfinite(float(f["spread"][i])) else 0.0
        if est and radius > 0:
            centre = QgsGeometry.fromPointXY(QgsPointXY(float(f["x"][i]), float(f["y"][i]))).buffer(radius, 24)
            centre.transform(tr)
            self.spread.setToGeometry(centre, None)
        else:
            self.spread.reset(QgsWkbTypes.PolygonGeometry)
        self._set_line(self.trail, np.column_stack([f["x"][: i + 1], f["y"][: i + 1]]), tr)
        pdr_xy = np.vstack([np.asarray(r.start_xy, dtype=float)[None, :], r.pdr_xy[: i + 1]])
        self._set_line(self.pdr_trail, pdr_xy, tr)
        self._place(self.estimate, est)
        self._place(self.pdr, self._points(r.pdr_xy[i:i + 1], tr))
        if r.reference_xy is not None:
            self._set_line(self.ref_trail, r.reference_xy[: i + 1], tr)
            self._place(self.reference, self._points(r.reference_xy[i:i + 1], tr))
        t_now = float(r.t[i])
        for (t, xy, _), marker in zip(self.detections, self.detection_markers):
            shown = xy is not None and t is not None and float(t) <= t_now
            self._place(marker, self._points([xy], tr) if shown else [])
        return est[0] if est else None

    @staticmethod
    def _place(marker, points):
        if points:
            marker.setCenter(points[0])
            marker.show()
        else:
            marker.hide()

    def _set_line(self, band, xy, tr):
        band.reset(QgsWkbTypes.LineGeometry)
        pts = self._points(xy, tr)
        for j, p in enumerate(pts):
            band.addPoint(p, j == len(pts) - 1)

    def clear(self):
        for band in (self.trail, self.pdr_trail, self.ref_trail):
            band.reset(QgsWkbTypes.LineGeometry)
        self.cloud.reset(QgsWkbTypes.PointGeometry)
        self.spread.reset(QgsWkbTypes.PolygonGeometry)
        for m in (self.estimate, self.pdr, self.reference):
            m.hide()
        for m in self.detection_markers:
            self.canvas.scene().removeItem(m)
        self.detection_markers = []
        self.result = None

    def remove(self):
        """Take every item off the canvas (the dock is closing)."""
        self.clear()
        for item in (self.cloud, self.spread, self.trail, self.pdr_trail, self.ref_trail, self.estimate, self.pdr,
                     self.reference):
            self.canvas.scene().removeItem(item)


def _level_text(value):
    """Level strings a layer may hold for ``value``: '1', '1.0'."""
    v = float(value)
    forms = {repr(v), f"{v:g}"}
    if v.is_integer():
        forms.add(str(int(v)))
    return sorted(forms)


def level_expression(layer, level):
    """An expression true for the features of ``layer`` on ``level`` (None when it has no level field).

    Multi-level values (``0;1``) match each of their levels; edges match by ``level_from``/``level_to``."""
    fields = layer.fields()
    if fields.indexOf("level_from") >= 0 and fields.indexOf("level_to") >= 0:
        names = ["level_from", "level_to"]
    elif fields.indexOf("level") >= 0:
        names = ["level"]
    else:
        return None
    parts = []
    for name in names:
        fld = fields.field(name)
        if fld.isNumeric():
            parts.append(f'"{name}" = {float(level)!r}')
            continue
        for text in _level_text(level):
            parts += [f"\"{name}\" = '{text}'", f"\"{name}\" LIKE '{text};%'", f"\"{name}\" LIKE '%;{text}'",
                      f"\"{name}\" LIKE '%;{text};%'"]
    return " OR ".join(parts)


def _rules_showing(kind, root_rule, expression):
    """A ``kind`` (QgsRuleBasedRenderer or QgsRuleBasedLabeling) whose one top rule is a copy of ``root_rule``
    filtered by ``expression``."""
    shown = root_rule.clone()
    shown.setFilterExpression(expression)
    root = kind.Rule(None)
    root.appendChild(shown)
    return kind(root)


def renderer_showing(renderer, expression):
    """A rule-based renderer drawing what ``renderer`` draws, for the features matching ``expression`` only."""
    converted = QgsRuleBasedRenderer.convertFromRenderer(renderer)  # owns its rules: kept while cloning
    return _rules_showing(QgsRuleBasedRenderer, converted.rootRule(), expression)


def labeling_showing(labeling, expression):
    """``labeling`` for the features matching ``expression`` only (simple or rule-based labels; else unchanged)."""
    if isinstance(labeling, QgsRuleBasedLabeling):
        return _rules_showing(QgsRuleBasedLabeling, labeling.rootRule(), expression)
    if isinstance(labeling, QgsVectorLayerSimpleLabeling):
        settings = QgsPalLayerSettings(labeling.settings())
        properties = settings.dataDefinedProperties()
        show = properties.property(QgsPalLayerSettings.Show)
        if show.isActive():
            expression = f"({show.asExpression()}) AND ({expression})"
        properties.setProperty(QgsPalLayerSettings.Show, QgsProperty.fromExpression(expression))
        settings.setDataDefinedProperties(properties)
        return QgsVectorLayerSimpleLabeling(settings)
    return labeling.clone()


class LevelFilter:
    """Draws the project's PedNav map layers (scenes, portals, POIs, graph) on one level only, restorably.

    Only the drawing changes (renderer and labels): the layers' subset strings, hence what a replay, Processing
    or any reader gets from them, stay as they were (a subset string here once fed a GUI replay the previous
    replay's level of the graph)."""

    STYLES = ("scenes", "portals", "pois", "edges", "nodes")

    def __init__(self):
        self.original = {}  # layer id -> (renderer, labeling) before filtering
        self.level = None

    def layers(self):
        for layer in QgsProject.instance().mapLayers().values():
            if isinstance(layer, QgsVectorLayer) and layer.renderer() is not None \
                    and styling.guess_style(layer) in self.STYLES:
                yield layer

    def apply(self, level):
        """Show only ``level`` (NaN / None: no change)."""
        if level is None or not math.isfinite(float(level)) or level == self.level:
            return
        self.level = level
        for layer in self.layers():
            expression = level_expression(layer, level)
            if expression is None:
                continue
            if layer.id() not in self.original:
                labeling = layer.labeling()
                self.original[layer.id()] = (layer.renderer().clone(), labeling.clone() if labeling else None)
            renderer, labeling = self.original[layer.id()]
            layer.setRenderer(renderer_showing(renderer, expression))
            if labeling is not None:
                layer.setLabeling(labeling_showing(labeling, expression))
            layer.triggerRepaint()

    def restore(self):
        """Put every filtered layer's drawing back as it was."""
        project = QgsProject.instance()
        for layer_id, (renderer, labeling) in self.original.items():
            layer = project.mapLayer(layer_id)
            if layer is not None:
                layer.setRenderer(renderer.clone())
                if labeling is not None:
                    layer.setLabeling(labeling.clone())
                layer.triggerRepaint()
        self.forget()

    def forget(self):
        """Drop what was filtered without touching the layers (they are gone with the project)."""
        self.original = {}
        self.level = None
