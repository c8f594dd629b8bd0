#!/usr/bin/env python3
"""Write PedNav's QML layer styles into ``resources/styles/`` with PyQGIS renderers.

One style per layer kind (fields as the PedNav algorithms and the replay dock
write them):

- ``trajectory``  points of a replay, rule-based graduated colour on ``error`` (m; grey when NULL);
- ``tracks``      filtered / PDR / reference / surface lines, by ``kind`` (or ``run``);
- ``detections``  POI detections by ``type`` (Co, US, DS, E, Do), filled when ``accepted``, hollow when rejected;
- ``pois``        POIs by ``type``, labelled;
- ``edges``       graph edges by ``kind``;  ``nodes``: graph nodes;
- ``scenes``      decision scenes by ``kind``;  ``portals``: portals by ``kind``.

Run with the venv's Python: ``QT_QPA_PLATFORM=offscreen .venv/bin/python scripts/make_styles.py``.
"""

import os
import sys
from pathlib import Path

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
os.environ.setdefault("QT_HASH_SEED", "0")  # stable attribute order: the QML files diff cleanly

from qgis.core import (  # noqa: E402
    QgsApplication,
    QgsCategorizedSymbolRenderer,
    QgsFillSymbol,
    QgsLineSymbol,
    QgsMapLayer,
    QgsMarkerSymbol,
    QgsPalLayerSettings,
    QgsRendererCategory,
    QgsRuleBasedRenderer,
    QgsSingleSymbolRenderer,
    QgsTextBufferSettings,
    QgsTextFormat,
    QgsVectorLayer,
    QgsVectorLayerSimpleLabeling,
)
from qgis.PyQt.QtGui import QColor, QFont  # noqa: E402

OUT = Path(__file__).resolve().parent.parent / "resources" / "styles"

from _bootstrap import import_pednav  # noqa: E402

import_pednav()
from pednav.core.palette import palette  # noqa: E402

COLOURS = palette()
#: Error classes (m) and colours, green (good) to dark red (lost).
ERROR_CLASSES = [tuple(c) for c in COLOURS["error_classes"]]
#: POI / detection types: (label, marker shape, colour, angle).
POI_TYPES = {poi: (label, shape, COLOURS["poi_types"][poi], angle) for poi, (label, shape, angle) in {
    "Co": ("corner", "diamond", 0),
    "US": ("top of stairs", "triangle", 0),
    "DS": ("bottom of stairs", "triangle", 180),
    "E": ("elevator", "square", 0),
    "Do": ("building door", "pentagon", 0),
}.items()}
TRACK_KINDS = {kind: (label, COLOURS["runs"][run], width, style) for kind, (label, run, width, style) in {
    "filtered": ("graph particle filter", "graph", 0.9, "solid"),
    "surface": ("surface particle filter", "surface", 0.6, "solid"),
    "pdr": ("PDR only", "pdr", 0.6, "dash"),
    "reference": ("reference (ground truth)", "reference", 0.5, "dot"),
}.items()}
EDGE_KINDS = COLOURS["edge_kinds"]
SCENE_KINDS = COLOURS["scene_kinds"]
PORTAL_SHAPES = {"building_entrance": "pentagon", "stairs_end": "triangle", "elevator_door": "square"}
PORTAL_KINDS = {kind: (colour, PORTAL_SHAPES.get(kind, "circle")) for kind, colour in COLOURS["portal_kinds"].items()}


def marker(colour, shape="circle", size=2.0, outline="#ffffff", angle=0, width=0.2):
    return QgsMarkerSymbol.createSimple({"name": shape, "color": colour, "outline_color": outline,
                                         "size": str(size), "angle": str(angle), "outline_width": str(width)})


def line(colour, width, style="solid"):
    symbol = QgsLineSymbol.createSimple({"line_color": colour, "line_width": str(width), "line_style": style,
                                         "capstyle": "round", "joinstyle": "round"})
    return symbol


def rule_based(root):
    """A rule-based renderer with stable rule keys (QGIS draws random ones)."""
    root.setRuleKey("root")
    for i, rule in enumerate(root.children()):
        rule.setRuleKey(f"rule{i}")
    return QgsRuleBasedRenderer(root)


def trajectory(layer):
    root = QgsRuleBasedRenderer.Rule(None)
    for lo, hi, colour in ERROR_CLASSES:
        expr = f'"error" >= {lo}' + (f' AND "error" < {hi}' if hi is not None else "")
        label = f"{lo}–{hi} m" if hi is not None else f"≥ {lo} m"
        root.appendChild(QgsRuleBasedRenderer.Rule(marker(colour, size=1.8, outline="#303030", width=0.1),
                                                   filterExp=expr, label=f"error {label}"))
    root.appendChild(QgsRuleBasedRenderer.Rule(marker(COLOURS["no_error"], size=1.4, outline="#616161", width=0.1),
                                               filterExp='"error" IS NULL', label="no reference"))
    layer.setRenderer(rule_based(root))


def tracks(layer):
    cats = [QgsRendererCategory(kind, line(colour, width, style), label)
            for kind, (label, colour, width, style) in TRACK_KINDS.items()]
    # the dock writes "kind", pednav:replay writes "run": either names the track
    layer.setRenderer(QgsCategorizedSymbolRenderer("coalesce(attribute('kind'), attribute('run'))",
                                                   cats))


def detections(layer):
    root = QgsRuleBasedRenderer.Rule(None)
    for poi, (label, shape, colour, angle) in POI_TYPES.items():
        root.appendChild(QgsRuleBasedRenderer.Rule(
            marker(colour, shape, 3.4, "#000000", angle, 0.3),
            filterExp=f"\"type\" = '{poi}' AND \"accepted\"", label=f"{poi} {label}, accepted"))
        root.appendChild(QgsRuleBasedRenderer.Rule(
            marker("255,255,255,0", shape, 3.4, colour, angle, 0.5),
            filterExp=f"\"type\" = '{poi}' AND NOT \"accepted\"", label=f"{poi} {label}, rejected"))
    root.appendChild(QgsRuleBasedRenderer.Rule(marker("#bdbdbd", "cross2", 2.6, "#616161"), elseRule=True,
                                               label="other"))
    layer.setRenderer(rule_based(root))


def pois(layer):
    cats = [QgsRendererCategory(poi, marker(colour, shape, 2.8, "#ffffff", angle, 0.3), f"{poi} {label}")
            for poi, (label, shape, colour, angle) in POI_TYPES.items()]
    layer.setRenderer(QgsCategorizedSymbolRenderer("type", cats))
    settings = QgsPalLayerSettings()
    settings.fieldName = "type"
    settings.placement = QgsPalLayerSettings.OverPoint
    settings.yOffset = -2.2
    text = QgsTextFormat()
    text.setFont(QFont("Sans Serif", 7))
    text.setSize(7)
    text.setColor(QColor("#37474f"))
    buffer = QgsTextBufferSettings()
    buffer.setEnabled(True)
    buffer.setSize(0.6)
    buffer.setColor(QColor("#ffffff"))
    text.setBuffer(buffer)
    settings.setFormat(text)
    layer.setLabeling(QgsVectorLayerSimpleLabeling(settings))
    layer.setLabelsEnabled(True)


def edges(layer):
    cats = []
    for kind, colour in EDGE_KINDS.items():
        vertical = kind in ("stairs", "elevator")
        cats.append(QgsRendererCategory(kind, line(colour, 0.7 if vertical else 0.4, "dash" if vertical else "solid"),
                                        kind))
    layer.setRenderer(QgsCategorizedSymbolRenderer("kind", cats))
    layer.setOpacity(0.85)


def nodes(layer):
    layer.setRenderer(QgsSingleSymbolRenderer(marker("#455a64", size=1.2, outline="#ffffff", width=0.1)))


def scenes(layer):
    cats = [QgsRendererCategory(kind, QgsFillSymbol.createSimple(
        {"color": colour, "outline_color": COLOURS["scene_outline"], "outline_width": "0.15"}), kind)
        for kind, colour in SCENE_KINDS.items()]
    layer.setRenderer(QgsCategorizedSymbolRenderer("kind", cats))


def portals(layer):
    cats = [QgsRendererCategory(kind, marker(colour, shape, 1.6, "#ffffff", 0, 0.15), kind.replace("_", " "))
            for kind, (colour, shape) in PORTAL_KINDS.items()]
    layer.setRenderer(QgsCategorizedSymbolRenderer("kind", cats))


STYLES = {
    "trajectory": ("Point", "error:double", trajectory),
    "tracks": ("LineString", "kind:string", tracks),
    "detections": ("Point", "type:string&field=accepted:boolean", detections),
    "pois": ("Point", "type:string", pois),
    "edges": ("LineString", "kind:string", edges),
    "nodes": ("Point", "kind:string", nodes),
    "scenes": ("Polygon", "kind:string", scenes),
    "portals": ("Point", "kind:string", portals),
}


#: Only what a style is about: the QML stays valid for layers with other fields.
STYLE_CATEGORIES = QgsMapLayer.Symbology | QgsMapLayer.Labeling | QgsMapLayer.Rendering


def main():
    app = QgsApplication([], False)
    app.initQgis()
    OUT.mkdir(parents=True, exist_ok=True)
    for name, (geometry, fields, build) in STYLES.items():
        layer = QgsVectorLayer(f"{geometry}?crs=EPSG:4326&field={fields}", name, "memory")
        build(layer)
        path = OUT / f"{name}.qml"
        message, ok = layer.saveNamedStyle(str(path), categories=STYLE_CATEGORIES)
        if not ok:
            sys.exit(f"could not write {path}: {message}")
        print(f"wrote {path}")
    app.exitQgis()


if __name__ == "__main__":
    main()
