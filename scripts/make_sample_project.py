#!/usr/bin/env python3
"""Write ``sample_project.qgz`` (repo root) on the sample campus, with relative paths only.

Layers (all under ``resources/sample/``):

- *Campus site*: building footprints and the road from ``campus.osm`` (context),
  the decision scenes and portals (``campus.gpkg``);
- *Portal graph*: its edges and nodes (``campus.gpkg``), styled by kind;
- *POIs*: the POI layer (``campus.gpkg``);
- *Sample walks*: the reference track and the GNSS fixes of each walk in
  ``walks/`` (delimited-text layers over the CSV files).

The project variable ``pednav_trace`` names the walk the replay dock
proposes (relative to the project), so the sample is ready to replay.

``--build`` first rebuilds ``campus.gpkg`` from ``campus.osm`` by running
PedNav's own algorithms (``pednav:importosm``, ``pednav:buildportalgraph``,
``pednav:extractpois``) through ``scripts/qgis-process``.
"""

import argparse
import os
import subprocess
import sys

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

from _bootstrap import import_pednav  # noqa: E402

REPO = import_pednav()
SAMPLE = REPO / "resources" / "sample"
SITE_GPKG = SAMPLE / "campus.gpkg"
PROJECT = REPO / "sample_project.qgz"
DEFAULT_WALK = "campus_tour"
CRS = "EPSG:32630"


def qgis_process(alg, **params):
    """Run ``pednav:<alg>`` with scripts/qgis-process; raise with its output when it fails."""
    cmd = [str(REPO / "scripts" / "qgis-process"), "run", f"pednav:{alg}", "--"]
    cmd += [f"{k}={v}" for k, v in params.items()]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"pednav:{alg} failed ({done.returncode}):\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}")
    return done.stdout


def gpkg_table(path, table):
    """A qgis_process destination writing layer ``table`` into the GeoPackage ``path``."""
    return f"ogr:dbname='{path}' table=\"{table}\" (geom)"


def build_site(gpkg=SITE_GPKG):
    """campus.osm → scenes, portals, portal graph, POIs, with our algorithms, into ``gpkg``."""
    if gpkg.exists():
        gpkg.unlink()
    osm = SAMPLE / "campus.osm"
    print(qgis_process("importosm", INPUT=osm, OUTPUT_SCENES=gpkg_table(gpkg, "scenes"),
                       OUTPUT_PORTALS=gpkg_table(gpkg, "portals")))
    layer = f"{gpkg}|layername="
    print(qgis_process("buildportalgraph", SCENES=layer + "scenes", PORTALS=layer + "portals",
                       OUTPUT_NODES=gpkg_table(gpkg, "nodes"), OUTPUT_EDGES=gpkg_table(gpkg, "edges")))
    print(qgis_process("extractpois", SCENES=layer + "scenes", PORTALS=layer + "portals", EDGES=layer + "edges",
                       NODES=layer + "nodes", OUTPUT_POIS=gpkg_table(gpkg, "pois")))


def _vector(path_or_uri, name, provider="ogr"):
    from qgis.core import QgsVectorLayer

    layer = QgsVectorLayer(str(path_or_uri), name, provider)
    if not layer.isValid():
        sys.exit(f"cannot open {path_or_uri} as layer '{name}'")
    return layer


def _csv_points(csv, name, x, y, crs):
    """A delimited-text point layer over ``csv`` (a path under the repo)."""
    uri = f"{csv.as_uri()}?type=csv&delimiter=,&xField={x}&yField={y}&crs={crs}&spatialIndex=no&subsetIndex=no" \
          "&watchFile=no&detectTypes=yes&geomType=point"
    return _vector(uri, name, "delimitedtext")


def _simple_style(layer, colour, size="1.2", shape="circle"):
    from qgis.core import QgsMarkerSymbol, QgsSingleSymbolRenderer

    layer.setRenderer(QgsSingleSymbolRenderer(QgsMarkerSymbol.createSimple(
        {"name": shape, "color": colour, "outline_style": "no", "size": size})))


def _context_style(layer, fill, outline):
    from qgis.core import QgsFillSymbol, QgsLineSymbol, QgsSingleSymbolRenderer, QgsWkbTypes

    if layer.geometryType() == QgsWkbTypes.PolygonGeometry:
        symbol = QgsFillSymbol.createSimple({"color": fill, "outline_color": outline, "outline_width": "0.5"})
    else:
        symbol = QgsLineSymbol.createSimple({"line_color": outline, "line_width": "2.2"})
    layer.setRenderer(QgsSingleSymbolRenderer(symbol))


def make_project(path=PROJECT):
    from qgis.core import QgsCoordinateReferenceSystem, QgsExpressionContextUtils, QgsProject, QgsReferencedRectangle

    project = QgsProject.instance()
    project.clear()
    project.setTitle("PedNav sample campus")
    crs = QgsCoordinateReferenceSystem(CRS)
    project.setCrs(crs)
    project.writeEntry("Paths", "/Absolute", False)
    _add_layers(project)
    QgsExpressionContextUtils.setProjectVariable(project, "pednav_trace", f"resources/sample/walks/{DEFAULT_WALK}")
    scenes = project.mapLayersByName("scenes")[0]
    extent = _project_extent(project, scenes)
    project.viewSettings().setDefaultViewExtent(QgsReferencedRectangle(extent, crs))
    _add_level_bookmarks(project, scenes)
    canvas = _map_canvas(crs, extent)  # alive until the project is written: it writes its extent then
    if not project.write(str(path)):
        sys.exit(f"cannot write {path}: {project.error()}")
    print(f"wrote {path} ({len(project.mapLayers())} layers, {len(project.bookmarkManager().bookmarks())} bookmarks)")
    del canvas


def _add(project, group, layer, style=None, visible=True):
    """Add ``layer`` to ``group`` of ``project`` (collapsed), styled with the plugin's QML ``style``."""
    from pednav.plugin import styling

    if style:
        styling.apply_style(layer, style)
    project.addMapLayer(layer, False)
    node = group.addLayer(layer)
    node.setItemVisibilityChecked(visible)
    node.setExpanded(False)
    return layer


def _add_layers(project):
    """The groups of the sample project: the walks (reference, GNSS), the POIs, the portal graph, the site
    (portals, scenes, and buildings and road of campus.osm for context)."""
    from pednav.core.feature_sets import ogr_layer_names

    root = project.layerTreeRoot()
    walks = root.addGroup("Sample walks")
    for folder in sorted(p for p in (SAMPLE / "walks").iterdir() if (p / "trace.json").exists()):
        ref = _add(project, walks, _csv_points(folder / "reference.csv", f"{folder.name} — reference", "x", "y",
                                               CRS), visible=folder.name == DEFAULT_WALK)
        _simple_style(ref, "#424242", "0.8")
        gnss = _add(project, walks, _csv_points(folder / "gnss.csv", f"{folder.name} — GNSS fixes", "lon", "lat",
                                                "EPSG:4326"), visible=False)
        _simple_style(gnss, "#e53935", "1.6", "cross2")
    if "pois" in set(ogr_layer_names(SITE_GPKG)):
        _add(project, root.addGroup("POIs"), _vector(f"{SITE_GPKG}|layername=pois", "POIs"), "pois")
    graph = root.addGroup("Portal graph")
    _add(project, graph, _vector(f"{SITE_GPKG}|layername=edges", "graph edges"), "edges")
    _add(project, graph, _vector(f"{SITE_GPKG}|layername=nodes", "graph nodes"), "nodes", visible=False)
    site = root.addGroup("Campus site")
    _add(project, site, _vector(f"{SITE_GPKG}|layername=portals", "portals"), "portals", visible=False)
    _add(project, site, _vector(f"{SITE_GPKG}|layername=scenes", "scenes"), "scenes")
    osm = SAMPLE / "campus.osm"
    buildings = _vector(f"{osm}|layername=multipolygons|subset=\"building\" IS NOT NULL", "buildings (campus.osm)")
    _context_style(buildings, "#d7ccc8", "#6d4c41")
    _add(project, site, buildings)
    road = _vector(f"{osm}|layername=lines|subset=\"highway\" = 'residential'", "road (campus.osm)")
    _context_style(road, None, "#bdbdbd")
    _add(project, site, road)


def _map_canvas(crs, extent):
    """A map canvas shown on ``extent``: it writes the <mapcanvas> extent QGIS Desktop opens the project on."""
    from qgis.core import QgsApplication
    from qgis.gui import QgsMapCanvas

    canvas = QgsMapCanvas()
    canvas.setObjectName("theMapCanvas")
    canvas.setDestinationCrs(crs)
    canvas.resize(1200, 800)
    canvas.show()  # the map settings take the widget's size once it is shown and the events processed
    QgsApplication.processEvents()
    canvas.setExtent(extent)
    return canvas


def _project_extent(project, layer, margin=12.0, expression=None):
    """The extent of ``layer``'s features (matching ``expression``) in the project CRS, grown by ``margin`` m."""
    from qgis.core import QgsCoordinateTransform, QgsFeatureRequest, QgsRectangle

    request = QgsFeatureRequest()
    if expression:
        request.setFilterExpression(expression)
    transform = QgsCoordinateTransform(layer.crs(), project.crs(), project)
    extent = QgsRectangle()
    extent.setMinimal()
    for feature in layer.getFeatures(request):
        extent.combineExtentWith(transform.transformBoundingBox(feature.geometry().boundingBox()))
    extent.grow(margin)
    return extent


def _add_level_bookmarks(project, scenes):
    """One spatial bookmark per level: the extent of the scenes on it ("0;1" stairs count on both)."""
    from qgis.core import QgsBookmark, QgsReferencedRectangle

    levels = sorted({float(v) for f in scenes.getFeatures() for v in str(f["level"]).split(";") if v})
    for level in levels:
        label = f"{level:g}"
        bookmark = QgsBookmark()
        bookmark.setName(f"Level {label}")
        bookmark.setGroup("PedNav sample")
        bookmark.setExtent(QgsReferencedRectangle(_project_extent(
            project, scenes, 4.0, f"array_contains(string_to_array(\"level\", ';'), '{label}')"), project.crs()))
        project.bookmarkManager().addBookmark(bookmark)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", action="store_true", help="rebuild campus.gpkg with the PedNav algorithms first")
    args = parser.parse_args()
    if args.build:
        build_site()
    from qgis.core import QgsApplication

    app = QgsApplication([], True)  # a map canvas needs the GUI (offscreen)
    app.initQgis()
    make_project()
    app.exitQgis()


if __name__ == "__main__":
    main()
