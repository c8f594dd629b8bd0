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

#: Error classes (m) and colours, green (good) to dark red (lost).
ERROR_CLASSES = [(0, 1, "#1a9850"), (1, 2, "#66bd63"), (2, 3, "#a6d96a"), (3, 5, "#fee08b"), (5, 10, "#fdae61"),
                 (10, 20, "#f46d43"), (20, None, "#a50026")]
#: POI / detection types: (label, marker shape, colour, angle).
POI_TYPES = {
    "Co": ("corner", "diamond", "#7b3294", 0),
    "US": ("top of stairs", "triangle", "#c2185b", 0),
    "DS": ("bottom of stairs", "triangle", "#e65100", 180),
    "E": ("elevator", "square", "#00796b", 0),
    "Do": ("building door", "pentagon", "#1565c0", 0),
}
TRACK_KINDS = {
    "filtered": ("graph particle filter", "#1f4fd1", 0.9, "solid"),
    "surface": ("surface particle filter", "#8e24aa", 0.6, "solid"),
    "pdr": ("PDR only", "#ef6c00", 0.6, "dash"),
    "reference": ("reference (ground truth)", "#212121", 0.5, "dot"),
}
EDGE_KINDS = {
    "corridor": "#5d4037", "room": "#8d6e63", "hall": "#a1887f", "footway": "#2e7d32", "sidewalk": "#558b2f",
    "crossing": "#f9a825", "square": "#00897b", "stairs": "#c62828", "elevator": "#00796b", "open_area": "#78909c",
}
SCENE_KINDS = {
    "room": "#f3e5d0", "corridor": "#e8d9b5", "hall": "#efe0c0", "footway": "#dcedc8", "sidewalk": "#e6ee9c",
    "crossing": "#fff59d", "square": "#c8e6c9", "stairs": "#ffcdd2", "elevator": "#b2dfdb", "open_area": "#eceff1",
}
PORTAL_KINDS = {
    "door": ("#6d4c41", "circle"), "building_entrance": ("#1565c0", "pentagon"),
    "corridor_end": ("#8d6e63", "circle"), "footway_end": ("#2e7d32", "circle"),
    "junction": ("#33691e", "circle"), "crossing": ("#f9a825", "circle"),
    "stairs_end": ("#c62828", "triangle"), "elevator_door": ("#00796b", "square"),
}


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
    root.appendChild(QgsRuleBasedRenderer.Rule(marker("#9e9e9e", size=1.4, outline="#616161", width=0.1),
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
        {"color": colour, "outline_color": "#9e9e9e", "outline_width": "0.15"}), kind)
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
