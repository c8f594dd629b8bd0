"""The sample site, walks and project: OGR reads campus.osm with its indoor tags, the walks load with
ground truth, and sample_project.qgz opens with every layer valid through relative paths only."""

import json
import zipfile
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parent.parent
SAMPLE = REPO / "resources" / "sample"
PROJECT = REPO / "sample_project.qgz"


def test_campus_osm_opens_with_ogr_and_carries_the_indoor_tags():
    from pednav.core.feature_sets import read_ogr

    polys = read_ogr(SAMPLE / "campus.osm", "multipolygons")
    lines = read_ogr(SAMPLE / "campus.osm", "lines")
    points = read_ogr(SAMPLE / "campus.osm", "points")
    assert all(f.geometry.is_valid for f in polys)
    indoor = {f.attributes["indoor"] for f in polys}
    assert {"room", "corridor", "area"} <= indoor
    levels = {f.attributes["level"] for f in polys if f.attributes["indoor"]}
    assert {"0", "1", "0;1"} <= levels
    assert sum(1 for f in polys if f.attributes["building"]) == 2
    assert any(f.attributes["stairs"] == "yes" for f in polys)
    assert any(f.attributes["elevator"] == "yes" for f in polys)  # osmconf reports elevator as a field
    assert any(f.attributes["highway"] == "pedestrian" and f.attributes["area"] == "yes" for f in polys)
    steps = [f for f in lines if f.attributes["highway"] == "steps"]
    assert len(steps) == 1 and steps[0].attributes["incline"] == "up" and steps[0].attributes["level"] == "0;1"
    footways = {f.attributes["footway"] for f in lines if f.attributes["highway"] == "footway"}
    assert {"sidewalk", "crossing", None} <= footways
    assert all(f.attributes["width"] for f in lines if f.attributes["highway"] == "footway")
    entrances = [f for f in points if f.attributes["entrance"]]
    assert len(entrances) == 4 and all(f.attributes["door"] for f in entrances)
    # near Nantes, as drawn by scripts/make_sample_site.py
    lon, lat = np.mean([f.geometry.centroid.coords[0] for f in polys], axis=0)
    assert lat == pytest.approx(47.2, abs=0.01) and lon == pytest.approx(-1.55, abs=0.01)


def test_site_generator_is_deterministic(tmp_path):
    import subprocess
    import sys

    out = tmp_path / "campus.osm"
    subprocess.run([sys.executable, str(REPO / "scripts" / "make_sample_site.py"), "--output", str(out)], check=True,
                   capture_output=True)
    assert out.read_bytes() == (SAMPLE / "campus.osm").read_bytes()


@pytest.mark.parametrize("walk", ["campus_tour", "campus_tour_back"])
def test_sample_walks_load_with_ground_truth_and_gnss_outdoors_only(walk):
    from pednav.core.traces import load_trace

    trace = load_trace(SAMPLE / "walks" / walk)
    assert trace.simulated and set(trace.sensors()) == {"acc", "gyro", "mag", "pressure"}
    assert trace.acc.rate == pytest.approx(50.0)
    ref = trace.reference
    assert len(ref) > 1000 and set(np.unique(ref.level)) == {0.0, 1.0}
    labels = {c for _, _, c in trace.meta["labels"]}
    assert {"US", "DS"} & labels and {"EU", "ED"} & labels and {"Do_Entry", "Do_Exit"} <= labels
    # GNSS only outdoors: no fix while the reference is upstairs
    upstairs = ref.t[ref.level == 1]
    assert not np.any((trace.gnss.t > upstairs.min()) & (trace.gnss.t < upstairs.max()))
    meta = json.loads((SAMPLE / "walks" / walk / "trace.json").read_text())
    assert meta["simulated"] is True


def test_sample_resources_stay_small():
    total = sum(p.stat().st_size for p in SAMPLE.rglob("*") if p.is_file())
    assert total < 5_000_000


def copy_sample_project(folder):
    """sample_project.qgz and resources/sample copied to ``folder`` (another checkout, as far as paths go;
    QGIS touches a GeoPackage's header when it opens it, the repo's copy stays as committed)."""
    import shutil

    shutil.copytree(SAMPLE, folder / "resources" / "sample")
    shutil.copyfile(PROJECT, folder / PROJECT.name)
    return folder / PROJECT.name


def test_sample_project_layers_valid_and_paths_relative(qgis_app, tmp_path):
    from qgis.core import QgsExpressionContextUtils, QgsProject

    with zipfile.ZipFile(PROJECT) as z:
        qgs = next(n for n in z.namelist() if n.endswith(".qgs"))
        text = z.read(qgs).decode("utf-8")
    assert str(REPO) not in text and "/work/" not in text
    copy = copy_sample_project(tmp_path)
    project = QgsProject.instance()
    assert project.read(str(copy))
    try:
        layers = list(project.mapLayers().values())
        assert len(layers) >= 8
        for layer in layers:
            assert layer.isValid(), layer.name()
            source = layer.source().split("|")[0].split("?")[0].replace("file://", "")
            assert Path(source).resolve().is_relative_to(tmp_path.resolve()), source
            assert next(iter(layer.getFeatures()), None) is not None, layer.name()
        names = {layer.name() for layer in layers}
        assert {"graph edges", "graph nodes", "scenes", "portals", "campus_tour — reference"} <= names
        edges = project.mapLayersByName("graph edges")[0]
        assert {"node_a", "node_b", "kind", "level_from", "level_to"} <= set(edges.fields().names())
        kinds = {f["kind"] for f in edges.getFeatures()}
        assert {"stairs", "elevator", "corridor", "sidewalk", "crossing"} <= kinds
        trace = QgsExpressionContextUtils.projectScope(project).variable("pednav_trace")
        assert not Path(trace).is_absolute() and (tmp_path / trace / "trace.json").exists()
    finally:
        project.clear()


def _signature(path, layer, fields):
    """The sorted attribute tuples ``fields`` of every feature of ``layer`` in ``path``."""
    from pednav.core.feature_sets import read_ogr

    return sorted(tuple(f.attributes[name] for name in fields) for f in read_ogr(path, layer))


GRAPH_SIGNATURE = {"nodes": ("node_id", "kind", "level"), "edges": ("node_a", "node_b", "kind", "scene_id"),
                   "pois": ("poi_id", "type", "level")}


def test_shipped_sample_site_is_what_todays_algorithms_build(run_alg, tmp_path):
    """resources/sample/campus.gpkg = importosm → buildportalgraph → extractpois on campus.osm today (the osm
    itself is what make_sample_site.py writes: test_site_generator_is_deterministic). Stale? Run
    ``scripts/make_sample_project.py --build``."""
    osm = SAMPLE / "campus.osm"
    out = {name: str(tmp_path / f"{name}.gpkg") for name in ("scenes", "portals", "nodes", "edges", "pois")}
    run_alg("importosm", {"INPUT": str(osm), "OUTPUT_SCENES": out["scenes"], "OUTPUT_PORTALS": out["portals"]})
    run_alg("buildportalgraph", {"SCENES": out["scenes"], "PORTALS": out["portals"], "OUTPUT_NODES": out["nodes"],
                                 "OUTPUT_EDGES": out["edges"]})
    run_alg("extractpois", {"SCENES": out["scenes"], "PORTALS": out["portals"], "EDGES": out["edges"],
                            "NODES": out["nodes"], "OUTPUT_POIS": out["pois"]})
    shipped = SAMPLE / "campus.gpkg"
    for layer, fields in GRAPH_SIGNATURE.items():
        built = _signature(out[layer], None, fields)
        assert _signature(shipped, layer, fields) == built, f"campus.gpkg '{layer}' is stale ({len(built)} built)"
    assert len(_signature(shipped, "scenes", ("scene_id",))) == len(_signature(out["scenes"], None, ("scene_id",)))


def test_sample_project_opens_on_the_campus_with_a_bookmark_per_level(qgis_app, tmp_path):
    """QGIS Desktop opens a project on its <mapcanvas> extent: it must frame the campus (in the project CRS),
    and each level has a bookmark framing that level's scenes."""
    import xml.etree.ElementTree as ET

    from qgis.core import QgsCoordinateTransform, QgsProject, QgsRectangle

    with zipfile.ZipFile(PROJECT) as z:
        root = ET.fromstring(z.read(next(n for n in z.namelist() if n.endswith(".qgs"))))
    canvas = root.find("mapcanvas[@name='theMapCanvas']/extent")
    view = QgsRectangle(*(float(canvas.find(k).text) for k in ("xmin", "ymin", "xmax", "ymax")))
    project = QgsProject.instance()
    assert project.read(str(copy_sample_project(tmp_path)))
    try:
        scenes = project.mapLayersByName("scenes")[0]
        to_project = QgsCoordinateTransform(scenes.crs(), project.crs(), project)
        campus = to_project.transformBoundingBox(scenes.extent())
        assert view.contains(campus) and view.width() < 3 * campus.width(), (view.toString(), campus.toString())
        assert project.viewSettings().defaultViewExtent().contains(campus)
        bookmarks = sorted(project.bookmarkManager().bookmarks(), key=lambda b: b.name())
        assert [b.name() for b in bookmarks] == ["Level 0", "Level 1"]
        for level, bookmark in enumerate(bookmarks):
            on_level = [to_project.transformBoundingBox(f.geometry().boundingBox()) for f in scenes.getFeatures()
                        if str(level) in str(f["level"]).split(";")]
            assert on_level and all(bookmark.extent().contains(box) for box in on_level), bookmark.name()
        assert bookmarks[1].extent().width() < bookmarks[0].extent().width()  # only building A has a level 1
    finally:
        project.clear()
