"""Apply PedNav's QML styles (``resources/styles/*.qml``) to QGIS layers.

Needs only QGIS (no ``pednav.core``), so scripts and the plugin can both use
it.  :func:`style_layer` recognises a PedNav layer from its fields; the QML
files are written by ``scripts/make_styles.py``.
"""

from pathlib import Path

from qgis.core import QgsMapLayer, QgsVectorLayerTemporalProperties, QgsWkbTypes

STYLES_DIR = Path(__file__).resolve().parent.parent / "resources" / "styles"
STYLE_NAMES = ("trajectory", "tracks", "detections", "pois", "edges", "nodes", "scenes", "portals")


def style_path(name):
    """The QML file of style ``name`` (one of :data:`STYLE_NAMES`)."""
    if name not in STYLE_NAMES:
        raise ValueError(f"unknown PedNav style '{name}'; styles: {', '.join(STYLE_NAMES)}")
    return STYLES_DIR / f"{name}.qml"


def apply_style(layer, name):
    """Load style ``name`` into ``layer`` and repaint it; raises ``RuntimeError`` with QGIS's message on failure."""
    path = style_path(name)
    message, ok = layer.loadNamedStyle(str(path), QgsMapLayer.Symbology | QgsMapLayer.Labeling | QgsMapLayer.Rendering)
    if not ok:
        raise RuntimeError(f"could not apply {path.name} to layer '{layer.name()}': {message}")
    layer.triggerRepaint()
    return name


def guess_style(layer):
    """The style that fits a PedNav layer, from its fields and geometry type (None when none fits)."""
    if layer is None or layer.type() != QgsMapLayer.VectorLayer:
        return None
    names = {f.name() for f in layer.fields()}
    geometry = layer.geometryType()
    if geometry == QgsWkbTypes.PointGeometry:
        if {"accepted", "type"} <= names:
            return "detections"
        if "poi_id" in names or ("type" in names and "source" in names):
            return "pois"
        if "portal_id" in names:
            return "portals"
        if "node_id" in names:
            return "nodes"
        if "error" in names or {"time", "k", "beta"} <= names:
            return "trajectory"
    if geometry == QgsWkbTypes.LineGeometry:
        if {"node_a", "node_b"} <= names:
            return "edges"
        if "kind" in names or "run" in names:
            return "tracks"
    if geometry == QgsWkbTypes.PolygonGeometry and "scene_id" in names:
        return "scenes"
    return None


def style_layer(layer):
    """Apply the fitting PedNav style to ``layer``; returns the style name, or None when none fits."""
    name = guess_style(layer)
    return apply_style(layer, name) if name else None


def enable_time(layer, field="datetime"):
    """Make ``layer`` temporal for QGIS's temporal controller: one instant per feature from ``field``."""
    if layer.fields().indexOf(field) < 0:
        return False
    props = layer.temporalProperties()
    props.setMode(QgsVectorLayerTemporalProperties.ModeFeatureDateTimeInstantFromField)
    props.setStartField(field)
    props.setIsActive(True)
    return True
