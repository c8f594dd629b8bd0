"""Processing side of the map and graph algorithms: run through processing.run on small inputs."""

import numpy as np
import pytest
from qgis.core import QgsFeature, QgsGeometry, QgsPointXY, QgsProcessingException, QgsVectorLayer

from pednav.core.feature_sets import read_ogr
from pednav.core.graphs.navgraph import NavGraph

MAP_ALGS = ("importosm", "importcad", "importplan", "buildportalgraph", "buildcenterlinegraph", "buildmeshgraph",
            "extractpois", "planroute")


def plan_layer(crs="EPSG:32632"):
    """An L corridor, a room behind a door polygon, a stair flight: a floor plan with a Type field."""
    layer = QgsVectorLayer(f"Polygon?crs={crs}&field=Type:string", "plan", "memory")
    x0, y0 = 566500.0, 5932800.0
    shapes = [("Corridor", [(0, 0), (12, 0), (12, 12), (10, 12), (10, 2), (0, 2)]),
              ("Room", [(0, 2.2), (6, 2.2), (6, 6), (0, 6)]), ("Door", [(2, 2), (3, 2), (3, 2.2), (2, 2.2)]),
              ("Wall", [(0, 2), (2, 2), (2, 2.2), (0, 2.2)]), ("Wall", [(3, 2), (10, 2), (10, 2.2), (3, 2.2)]),
              ("Stairs", [(10, 12), (12, 12), (12, 15), (10, 15)]), ("Mystery", [(20, 0), (21, 0), (21, 1)])]
    feats = []
    for t, ring in shapes:
        f = QgsFeature(layer.fields())
        f.setAttributes([t])
        f.setGeometry(QgsGeometry.fromPolygonXY([[QgsPointXY(x0 + x, y0 + y) for x, y in ring]]))
        feats.append(f)
    layer.dataProvider().addFeatures(feats)
    return layer


def test_algorithms_are_registered_with_help(provider):
    for alg_id in MAP_ALGS:
        alg = provider.algorithm(alg_id)
        assert alg is not None, alg_id
        assert len(alg.shortHelpString()) > 200, alg_id
    names = [p.name() for p in provider.algorithm("buildportalgraph").parameterDefinitions()]
    assert names[:3] == ["SCENES", "PORTALS", "PROFILE"] and "OUTPUT_NODES" in names and "OUTPUT_EDGES" in names


def test_plan_to_graph_pois_and_route(run_alg, tmp_path):
    scenes = str(tmp_path / "scenes.gpkg")
    portals = str(tmp_path / "portals.gpkg")
    out = run_alg("importplan", {"INPUT": plan_layer(), "TYPE_FIELD": "Type", "LEVEL": 0,
                                 "OUTPUT_SCENES": scenes, "OUTPUT_PORTALS": portals})
    sc = read_ogr(out["OUTPUT_SCENES"])
    assert sorted(f.attributes["kind"] for f in sc) == ["corridor", "room", "stairs"]
    assert {"scene_id", "kind", "level", "indoor", "name", "source"} <= set(sc.features[0].attributes)
    po = read_ogr(out["OUTPUT_PORTALS"])
    assert sorted(f.attributes["kind"] for f in po) == ["door", "stairs_end"]
    edges = str(tmp_path / "edges.gpkg")
    nodes = str(tmp_path / "nodes.gpkg")
    res = run_alg("buildportalgraph", {"SCENES": scenes, "PORTALS": portals, "PROFILE": "pedestrian,wheelchair",
                                       "OUTPUT_NODES": nodes, "OUTPUT_EDGES": edges})
    layer = read_ogr(res["OUTPUT_EDGES"])
    graph = NavGraph.from_edge_features(layer, read_ogr(res["OUTPUT_NODES"]))  # core loads it without QGIS
    assert graph.n_edges == 1 and set(graph.edge_cost) == {"pedestrian", "wheelchair"}
    line = np.asarray(graph.edge_geometry[0].coords)
    assert np.min(np.hypot(*(line - (566510.0, 5932802.0)).T)) < 1e-6  # bends at the inner corner of the L
    assert layer.features[0].attributes["kind"] == "corridor"
    pois = run_alg("extractpois", {"SCENES": scenes, "PORTALS": portals, "EDGES": edges, "NODES": nodes,
                                   "CORNER_ANGLE": 60, "OUTPUT_POIS": str(tmp_path / "pois.gpkg")})
    types = sorted(f.attributes["type"] for f in read_ogr(pois["OUTPUT_POIS"]))
    assert "Co" in types
    corners = [f.attributes for f in read_ogr(pois["OUTPUT_POIS"]) if f.attributes["type"] == "Co"]
    assert all(60 < c["angle"] < 180 and c["arm_a"] is not None and c["arm_b"] is not None for c in corners)
    route = run_alg("planroute", {"EDGES": edges, "NODES": nodes, "START": "566502.5,5932801 [EPSG:32632]",
                                  "END": "566511,5932813 [EPSG:32632]", "PROFILE": "pedestrian", "TOLERANCE": 3,
                                  "OUTPUT_ROUTE": str(tmp_path / "route.gpkg")})
    assert route["LENGTH"] > 10
    rec = read_ogr(route["OUTPUT_ROUTE"]).features[0].attributes
    assert rec["levels"] == "0" and rec["profile"] == "pedestrian"
    with pytest.raises(QgsProcessingException, match="snapping tolerance"):
        run_alg("planroute", {"EDGES": edges, "START": "566600,5932900 [EPSG:32632]",
                              "END": "566511,5932813 [EPSG:32632]", "PROFILE": "pedestrian", "TOLERANCE": 3,
                              "OUTPUT_ROUTE": "TEMPORARY_OUTPUT"})
    for alg in ("buildmeshgraph", "buildcenterlinegraph"):
        res = run_alg(alg, {"SCENES": scenes, "PORTALS": portals, "OUTPUT_NODES": "TEMPORARY_OUTPUT",
                            "OUTPUT_EDGES": "TEMPORARY_OUTPUT"})
        assert res["OUTPUT_EDGES"].featureCount() > 1


def test_bad_inputs_are_clear_errors(run_alg, tmp_path):
    with pytest.raises(QgsProcessingException, match="no coordinate reference system"):
        run_alg("importplan", {"INPUT": plan_layer(crs=""), "TYPE_FIELD": "Type", "LEVEL": 0,
                               "OUTPUT_SCENES": "TEMPORARY_OUTPUT", "OUTPUT_PORTALS": "TEMPORARY_OUTPUT"})
    empty = QgsVectorLayer("Polygon?crs=EPSG:32632&field=Type:string", "empty", "memory")
    with pytest.raises(QgsProcessingException, match="no feature"):
        run_alg("importplan", {"INPUT": empty, "TYPE_FIELD": "Type", "LEVEL": 0,
                               "OUTPUT_SCENES": "TEMPORARY_OUTPUT", "OUTPUT_PORTALS": "TEMPORARY_OUTPUT"})
    txt = tmp_path / "notes.txt"
    txt.write_text("hello")
    with pytest.raises(QgsProcessingException, match="osm"):
        run_alg("importosm", {"INPUT": str(txt), "OUTPUT_SCENES": "TEMPORARY_OUTPUT",
                              "OUTPUT_PORTALS": "TEMPORARY_OUTPUT"})
    with pytest.raises(QgsProcessingException, match="LEVELS"):
        run_alg("importosm", {"INPUT": str(txt.with_suffix(".osm")), "LEVELS": "ground",
                              "OUTPUT_SCENES": "TEMPORARY_OUTPUT", "OUTPUT_PORTALS": "TEMPORARY_OUTPUT"})
    out = run_alg("importplan", {"INPUT": plan_layer(), "TYPE_FIELD": "Type", "LEVEL": 0,
                                 "OUTPUT_SCENES": "TEMPORARY_OUTPUT", "OUTPUT_PORTALS": "TEMPORARY_OUTPUT"})
    with pytest.raises(QgsProcessingException, match="Incorrect parameter value for PROFILE"):  # an enum now
        run_alg("buildportalgraph", {"SCENES": out["OUTPUT_SCENES"], "PORTALS": out["OUTPUT_PORTALS"],
                                     "PROFILE": "jetpack", "OUTPUT_NODES": "TEMPORARY_OUTPUT",
                                     "OUTPUT_EDGES": "TEMPORARY_OUTPUT"})


def test_geographic_input_comes_back_in_the_project_crs(run_alg):
    from qgis.core import QgsCoordinateReferenceSystem, QgsProject

    QgsProject.instance().setCrs(QgsCoordinateReferenceSystem("EPSG:4326"))
    try:
        out = run_alg("importplan", {"INPUT": plan_layer(), "TYPE_FIELD": "Type", "LEVEL": 0,
                                     "OUTPUT_SCENES": "TEMPORARY_OUTPUT", "OUTPUT_PORTALS": "TEMPORARY_OUTPUT"})
    finally:
        QgsProject.instance().setCrs(QgsCoordinateReferenceSystem())
    layer = out["OUTPUT_SCENES"]
    assert layer.crs().authid() == "EPSG:4326"
    box = layer.extent()
    assert 9.0 < box.xMinimum() < 11.0 and 53.0 < box.yMinimum() < 54.0  # Hamburg in lon/lat


@pytest.mark.realdata
def test_importosm_on_apb_headless_outputs(run_alg, data_dir):
    out = run_alg("importosm", {"INPUT": str(data_dir / "osm-indoor-2.5d-indoor-maps" / "APBorig.osm"),
                                "LEVELS": "0", "OUTPUT_SCENES": "TEMPORARY_OUTPUT",
                                "OUTPUT_PORTALS": "TEMPORARY_OUTPUT"})
    assert out["OUTPUT_SCENES"].featureCount() > 100
    assert out["OUTPUT_PORTALS"].featureCount() > 100


@pytest.mark.realdata
def test_importcad_openindoor_with_control_points(run_alg, data_dir):
    out = run_alg("importcad", {"INPUT": str(data_dir / "dxf-openindoor6-autocad-plan" / "plan.dxf"),
                                "GCPS": "10762.72,4732.17>3.11171115,45.75836725;21216.99,4693.18>3.11118275,"
                                        "45.75924865;23826.85,12604.56>3.11011255,45.7591626",
                                "GCP_CRS": "EPSG:4326", "OUTPUT_SCENES": "TEMPORARY_OUTPUT",
                                "OUTPUT_PORTALS": "TEMPORARY_OUTPUT"})
    layer = out["OUTPUT_SCENES"]
    assert layer.featureCount() >= 55
    box = layer.extent()
    assert box.xMinimum() > 3.10 and box.yMaximum() < 45.77
