"""A floor outline holding untyped shops (the Microsoft indoor competition's geojson_map.json layout) imports with
no option: constructed maps of other floors and sites (written as GeoJSON here), the site1 F1 map through
Processing, and plain plans that must not be taken for that layout."""

import json
import time

import numpy as np
import pytest
import shapely
from shapely.geometry import MultiPolygon, box, mapping

from pednav.core.errors import InputError
from pednav.core.feature_sets import read_ogr
from pednav.core.maps.plan import scenes_from_plan
from pednav.core.traces.msilc import floor_level, read_msilc

LINK = {"type": "link", "properties": {"href": "http://spatialreference.org/ref/sr-org/6928/ogcwkt/",
                                       "type": "ogcwkt"}}


def lonlat(geom, lon0, lat0):
    """Metres east/north of (lon0, lat0) → lon/lat (a local tangent plane: the maps are 100 m wide)."""
    r = 6371008.8
    return shapely.transform(geom, lambda xy: np.column_stack([
        lon0 + np.degrees(xy[:, 0] / (r * np.cos(np.radians(lat0)))), lat0 + np.degrees(xy[:, 1] / r)]))


def mall_geojson(path, floor_props, shops, lon0=116.40, lat0=39.90, outline=None, crs_links=False):
    """A floor map in the competition's layout: one outline MultiPolygon (``floor_props``) and shop Polygons
    ``shops`` ((name, geometry in metres)) with id/name/display/category/point and no type."""
    outline = outline or MultiPolygon([box(0, 0, 60, 30), box(60, 10, 100, 20)])
    features = [{"type": "Feature", "properties": floor_props, "geometry": mapping(lonlat(outline, lon0, lat0))}]
    for k, (name, g) in enumerate(shops):
        geometry = dict(mapping(lonlat(g, lon0, lat0)), **({"crs": LINK} if crs_links else {}))
        features.append({"type": "Feature", "id": f"shop{k}", "geometry": geometry,
                         "properties": {"id": f"shop{k}", "name": name, "display": name.upper(),
                                        "category": ["5d35733bdb07255e495599ac"], "point": [1.0e7, 3.0e6]}})
    if crs_links:
        features[0]["crs"] = LINK
    path.write_text(json.dumps({"type": "FeatureCollection", "features": features}), encoding="utf-8")
    return path


SHOPS = [("tea house", box(2, 2, 10, 10)), ("shoes", box(12, 2, 20, 10)), ("books", box(30, 20, 40, 28)),
         ("kiosk", box(70, 12, 74, 16))]


def expected_area(scene_set, shops, outline=None, lon0=116.40, lat0=39.90):
    """The outline minus the shops, in the import's metric frame."""
    outline = outline or MultiPolygon([box(0, 0, 60, 30), box(60, 10, 100, 20)])
    walk = outline.difference(shapely.union_all([g for _, g in shops]))
    return scene_set.frame.geometry_to_metric(lonlat(walk, lon0, lat0)).area


def hall_of(scene_set):
    halls = [s for s in scene_set.scenes if s.kind == "hall"]
    assert len(halls) == 1 and not scene_set.portals
    return halls[0]


def test_other_site_and_floor_imports_with_no_option(tmp_path):
    """Another floor (F3, floor_num 3) of another site, other shop names: a hall on level 2, the shops cut out,
    the log says what was recognised."""
    path = mall_geojson(tmp_path / "geojson_map.json", {"type": "floor", "name": "F3", "floor_num": 3,
                                                          "category": "floor", "code": "X"}, SHOPS)
    ss = scenes_from_plan(read_ogr(path), "Type")
    hall = hall_of(ss)
    assert hall.levels == {2.0} and hall.name == "F3"
    assert hall.geometry.area == pytest.approx(expected_area(ss, SHOPS), rel=1e-6)
    assert hall.geometry.area == pytest.approx(60 * 30 + 40 * 10 - 3 * 64 - 16, rel=0.01)  # UTM scale
    note = " ".join(ss.notes)
    assert "floor outline" in note and "1 outline polygon" in note and "4 polygon(s) with no role" in note
    assert "level 2" in note and "ROLE_MAP" in note
    assert not [i for i in ss.issues if i.kind in ("unknown_type", "no_geometry")]


def test_basement_by_floor_number_and_the_trace_lands_on_the_same_level(tmp_path):
    """B1 named only by floor_num -1 (no name): level -1, the level a trace's FloorName B1 gets; F1 → 0 both."""
    for props, name, level in (({"type": "floor", "floor_num": -1}, "B1", -1.0),
                               ({"type": "floor", "name": "F1", "floor_num": 1}, "F1", 0.0),
                               ({"category": "floor", "name": "1F"}, "1F", 0.0)):
        folder = tmp_path / name
        (folder / "path_data_files").mkdir(parents=True)
        mall_geojson(folder / "geojson_map.json", props, SHOPS, lon0=120.1, lat0=30.3)
        hall = hall_of(scenes_from_plan(read_ogr(folder / "geojson_map.json"), "Type"))
        trace = folder / "path_data_files" / "walk.txt"
        lines = ["#\tstartTime:1574562661929", f"#\tSiteID:x\tFloorName:{name}"]
        lines += [f"{1574562661929 + 20 * k}\tTYPE_ACCELEROMETER\t0.1\t0.2\t9.8\t3" for k in range(200)]
        lines += [f"{1574562661929 + 100}\tTYPE_WAYPOINT\t10.5\t15.0"]
        trace.write_text("\n".join(lines) + "\n", encoding="utf-8")
        reference = read_msilc(trace).reference
        assert hall.levels == {level} and set(reference.level) == {level} == {floor_level(name)}, name


def test_shops_touching_and_crossing_the_outline(tmp_path):
    """Shops drawn up to the outline, and one 0.5 m over it (as on the site1 map): still held, still cut."""
    shops = [("edge", box(0, 0, 8, 8)), ("corner", box(52, 22, 60, 30)), ("over", box(20, 25, 30, 30.5)),
             ("wing", box(90, 10, 100, 20))]
    path = mall_geojson(tmp_path / "map.geojson", {"type": "floor", "name": "F2"}, shops)
    ss = scenes_from_plan(read_ogr(path), "Type")
    hall = hall_of(ss)
    assert hall.levels == {1.0}
    assert hall.geometry.area == pytest.approx(expected_area(ss, shops), rel=1e-6)
    assert "4 polygon(s) with no role" in ss.notes[0]


def test_explicit_options_override_the_recognition(tmp_path):
    path = mall_geojson(tmp_path / "geojson_map.json", {"type": "floor", "name": "F3"}, SHOPS)
    fs = read_ogr(path)
    assert hall_of(scenes_from_plan(fs, "Type", level=7)).levels == {7.0}
    ss = scenes_from_plan(fs, "type", {"floor": "hall", "*": "room"}, level=0)  # a ROLE_MAP: no recognition
    assert sorted(s.kind for s in ss.scenes) == ["hall"] + ["room"] * 4 and not ss.notes


def plain(features, crs="EPSG:32632"):
    from pednav.core.feature_sets import Feature, FeatureSet

    return FeatureSet("plan", crs, [Feature(i, shapely.affinity.translate(g, 566500.0, 5932800.0), attrs)
                                    for i, (attrs, g) in enumerate(features)])


def test_plain_plans_are_not_taken_for_the_layout():
    """A typed plan whose building outline holds typed rooms, and untyped polygons side by side, are plans."""
    typed = plain([({"Type": "Building"}, box(0, 0, 30, 20)), ({"Type": "Corridor"}, box(0, 8, 30, 12)),
                   ({"Type": "Room"}, box(0, 0, 10, 8)), ({"Type": "Room"}, box(10, 0, 20, 8)),
                   ({"Type": None}, box(2, 14, 4, 16))])
    ss = scenes_from_plan(typed, "Type", level=0)
    assert sorted(s.kind for s in ss.scenes) == ["corridor", "room", "room"] and not ss.notes
    assert any(i.kind == "unknown_type" and "Building" in i.message for i in ss.issues)
    side_by_side = plain([({"name": f"r{k}"}, box(10 * k, 0, 10 * k + 9, 9)) for k in range(4)])
    with pytest.raises(InputError, match="no field 'Type'"):
        scenes_from_plan(side_by_side, "Type", level=0)
    nested_typed = plain([({"Type": None, "name": "F1"}, box(0, 0, 50, 50))]
                         + [({"Type": "Room"}, box(10 * k + 1, 1, 10 * k + 9, 9)) for k in range(4)])
    ss = scenes_from_plan(nested_typed, "Type", level=0)  # the held polygons carry a role: a plan, not a mall
    assert sorted(s.kind for s in ss.scenes) == ["room"] * 4 and not ss.notes


def test_outline_without_storey_asks_for_level(tmp_path):
    path = mall_geojson(tmp_path / "geojson_map.json", {"type": "floor", "name": "ground hall"}, SHOPS)
    with pytest.raises(InputError, match="names no storey"):
        scenes_from_plan(read_ogr(path), "Type")


def test_processing_imports_a_linked_crs_map_without_fetching(run_alg, tmp_path):
    """Through Processing with no option; every feature carries a crs link, read without GDAL (which would try to
    fetch each one)."""
    from qgis.core import QgsProcessingFeedback

    class Log(QgsProcessingFeedback):
        def __init__(self):
            super().__init__()
            self.lines = []

        def pushInfo(self, text):
            self.lines.append(text)

    path = mall_geojson(tmp_path / "geojson_map.json", {"type": "floor", "name": "B2", "floor_num": -2}, SHOPS,
                        crs_links=True)
    feedback = Log()
    out = run_alg("importplan", {"INPUT": [str(path)], "OUTPUT_SCENES": str(tmp_path / "s.gpkg"),
                                 "OUTPUT_PORTALS": str(tmp_path / "p.gpkg")}, feedback)
    scenes = read_ogr(out["OUTPUT_SCENES"])
    assert [(f.attributes["kind"], f.attributes["level"]) for f in scenes] == [("hall", "-2")]
    log = "\n".join(feedback.lines)
    assert "read as plain JSON" in log and "recognised a floor outline" in log and "level -2" in log


def test_site1_f1_map_through_processing_with_no_option(run_alg, data_dir, tmp_path):
    """The real map: the same hall as with the options the README used to need, in seconds (no GDAL fetch)."""
    from pednav.core.maps.geojson import read_feature_crs_geojson

    path = data_dir / "indoor-location-competition-20-site1-F1" / "geojson_map.json"
    t0 = time.perf_counter()
    out = run_alg("importplan", {"INPUT": [str(path)], "OUTPUT_SCENES": str(tmp_path / "s.gpkg"),
                                 "OUTPUT_PORTALS": str(tmp_path / "p.gpkg")})
    seconds = time.perf_counter() - t0
    scenes = read_ogr(out["OUTPUT_SCENES"])
    assert [(f.attributes["kind"], f.attributes["level"], f.attributes["name"]) for f in scenes] == \
        [("hall", "0", "F1")]
    ss = scenes_from_plan(read_feature_crs_geojson(path), "type", {"floor": "hall", "*": "obstacle"}, level=0)
    utm = ss.frame.geometry_to_source(hall_of(ss).geometry)
    assert scenes.features[0].geometry.symmetric_difference(utm).area < 1e-12
    assert seconds < 15


def bench_module():
    import sys
    from pathlib import Path

    bench = str(Path(__file__).resolve().parent.parent / "bench")
    sys.path.insert(0, bench)
    try:
        import replay_realdata
    finally:
        sys.path.remove(bench)
    return replay_realdata


def test_bench_mall_is_the_processing_mall(run_alg, data_dir, tmp_path):
    """bench/replay_realdata.py has no map reading of its own: its mall scene set is importplan's output as the
    graph builders read it back, to the bit."""
    from pednav.core.maps.scenes import scene_set_from_features

    path = data_dir / "indoor-location-competition-20-site1-F1" / "geojson_map.json"
    scenes, portals = str(tmp_path / "scenes.gpkg"), str(tmp_path / "portals.gpkg")
    run_alg("importplan", {"INPUT": [str(path)], "OUTPUT_SCENES": scenes, "OUTPUT_PORTALS": portals})
    processing = scene_set_from_features(read_ogr(scenes), read_ogr(portals))
    bench = bench_module().ms_scenes()
    assert [s.scene_id for s in bench.scenes] == [s.scene_id for s in processing.scenes] == ["u0@0"]
    assert bench.frame.metric == processing.frame.metric
    assert bench.scenes[0].geometry.equals_exact(processing.scenes[0].geometry, 0.0)


@pytest.mark.slow
def test_bench_mall_graph_is_the_processing_graph(run_alg, data_dir, tmp_path):
    """bench/replay_realdata.py builds the mall's centerline graph through the Processing chain's core functions:
    the graph pednav:replay reads from pednav:buildcenterlinegraph's EDGES, node for node."""
    from pednav.core.graphs.navgraph import NavGraph

    replay_realdata = bench_module()
    path = data_dir / "indoor-location-competition-20-site1-F1" / "geojson_map.json"
    scenes, portals, edges = (str(tmp_path / f"{n}.gpkg") for n in ("scenes", "portals", "edges"))
    run_alg("importplan", {"INPUT": [str(path)], "OUTPUT_SCENES": scenes, "OUTPUT_PORTALS": portals})
    run_alg("buildcenterlinegraph", {"SCENES": scenes, "PORTALS": portals, "OUTPUT_EDGES": edges,
                                     "OUTPUT_NODES": str(tmp_path / "nodes.gpkg")})
    processing = NavGraph.from_edge_features(read_ogr(edges))
    bench_graph = replay_realdata.build_graph("centerline", replay_realdata.ms_scenes(), nodes=False)
    assert processing.n_edges == bench_graph.n_edges > 50
    np.testing.assert_array_equal(processing.node_xy, bench_graph.node_xy)
    np.testing.assert_array_equal(processing.edge_a, bench_graph.edge_a)
    np.testing.assert_array_equal(processing.edge_length, bench_graph.edge_length)
