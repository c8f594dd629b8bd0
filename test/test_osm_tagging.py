"""Golden OSM files for Simple Indoor Tagging cases (test/data/osm/*.osm, written by hand; each file's header
comment gives the layout in metres east/north of 51.0 N, 13.7 E): flights, escalators, a pillar and a fence
in a hall, rooms mapped without doors."""

from pathlib import Path

import numpy as np
import pytest
import shapely
from shapely.geometry import Point

from pednav.core.errors import InputError
from pednav.core.graphs.portal import build_portal_graph
from pednav.core.graphs.validate import check_graph
from pednav.core.maps.osm import read_osm, scenes_from_osm
from pednav.core.profiles import load_profiles
from pednav.core.route import plan_route

DATA = Path(__file__).parent / "data" / "osm"
LAT0, LON0 = 51.0, 13.7  # origin of the golden files
M = 1 / 111320.0  # degrees of latitude per metre
PROFILES = load_profiles()


def load(name, **kwargs):
    ss = scenes_from_osm(read_osm(DATA / name), **kwargs)
    return ss, *build_portal_graph(ss, PROFILES)


def at(ss, x, y):
    """The metric point of the golden files' (x, y) metres."""
    lon, lat = LON0 + x * M / np.cos(np.radians(LAT0)), LAT0 + y * M
    return Point(ss.frame.to_metric(lon, lat))


def flight_length(geometry):
    """The long side of a flight's minimum rotated rectangle."""
    c = np.asarray(shapely.minimum_rotated_rectangle(geometry).exterior.coords)[:3]
    return max(np.hypot(*(c[1] - c[0])), np.hypot(*(c[2] - c[1])))


def flight_portals(ss, sid):
    """{level: (x, y) in file metres, stairs_end} of the portals opening onto flight ``sid``."""
    origin = at(ss, 0, 0)
    out = {}
    for p in ss.portals:
        if sid in p.scenes:
            assert p.level not in out, f"{sid}: two portals on level {p.level:g}"
            out[p.level] = (round(p.point.x - origin.x), round(p.point.y - origin.y), p.stairs_end)
    return out


def test_flights_open_at_their_bottom_on_the_lower_level_and_their_top_on_the_upper_one():
    ss, graph, _, issues = load("flights.osm")
    # A: incline=up, drawn bottom → top; B: incline=down, drawn top → bottom; C: no incline, its ends touch
    # a level-0 hall and a level-1 gallery; D: a stairs=yes area whose bottom side touches both corridors
    # ((x, y) rounded to the metre in the UTM frame: the files' metres turned by the grid convergence)
    expected = {"w200": ((5, 2), (12, 2)), "w201": ((18, 2), (25, 2)), "w202": ((35, 3), (35, 9)),
                "w203": ((3, 4), (3, 10))}
    origin = at(ss, 0, 0)
    for sid, (bottom, top) in expected.items():
        got = flight_portals(ss, sid)
        assert set(got) == {0.0, 1.0}, (sid, got)
        for level, (x, y), end in ((0.0, bottom, "bottom"), (1.0, top, "top")):
            want = at(ss, x, y)
            assert got[level][:2] == (round(want.x - origin.x), round(want.y - origin.y)), (sid, level, got)
            assert got[level][2] == end
    # no portal opens onto a flight alone, nor onto nothing
    index = ss.scene_index()
    assert all(any(not index[s].is_vertical for s in p.scenes) for p in ss.portals)
    # one vertical edge per flight, bottom (level 0) to top (level 1); no horizontal edge runs along a flight
    vertical = graph.edge_level_from != graph.edge_level_to
    assert sorted(graph.edge_scene[vertical]) == sorted(expected)
    for sid in expected:
        flight = index[sid].geometry
        for j in np.flatnonzero(~vertical):
            inside = graph.edge_geometry[j].intersection(flight.buffer(-0.05)).length  # beside it is fine
            assert inside <= 0.5 * flight_length(flight), (sid, j)
    check = check_graph(graph, ss)
    assert check.edges_outside == [] and check.vertical_levels == {(0.0, 1.0)}
    assert not [i for i in ss.issues if i.kind.startswith("flight_")]
    # walking from level 0 at the west end to the gallery (level 1, only reached by flight C)
    walk = plan_route(graph, (at(ss, 1, 2).x, at(ss, 1, 2).y), (at(ss, 38, 8).x, at(ss, 38, 8).y), "pedestrian",
                      3.0, 0.0, 1.0)
    assert walk.levels == [0.0, 1.0] and walk.level_changes == 1
    assert "w202" in set(graph.edge_scene[np.isin(graph.edge_id, walk.edges)])


def test_escalators_run_one_way_and_wheelchairs_never_take_them():
    ss, graph, extras, _ = load("escalators.osm")
    index = ss.scene_index()
    assert index["w200"].conveying == "up" and index["w201"].conveying == "down"  # forward / backward, incline=up
    vertical = graph.edge_level_from != graph.edge_level_to
    oneway = dict(zip(graph.edge_scene[vertical], graph.edge_oneway[vertical]))
    assert oneway == {"w200": 1, "w201": -1}  # A is the lower end of a vertical edge
    assert set(graph.edge_oneway[~vertical & (graph.edge_scene != "w202")]) == {0}
    start, end = (at(ss, 1, 2).x, at(ss, 1, 2).y), (at(ss, 39, 2).x, at(ss, 39, 2).y)
    up = plan_route(graph, start, end, "pedestrian", 2.0, 0.0, 1.0)
    down = plan_route(graph, end, start, "pedestrian", 2.0, 1.0, 0.0)
    used = {r: set(graph.edge_scene[np.isin(graph.edge_id, route.edges)]) for r, route in (("up", up), ("down", down))}
    assert "w200" in used["up"] and "w201" not in used["up"]
    assert "w201" in used["down"] and "w200" not in used["down"]
    assert up.levels == [0.0, 1.0] and down.levels == [1.0, 0.0] and down.level_changes == 1
    with pytest.raises(InputError, match="no route accessible to profile 'wheelchair'.*escalator"):
        plan_route(graph, start, end, "wheelchair", 2.0, 0.0, 1.0, obstacles=extras["obstacles"])
    # the moving walkway (level 2, drawn west → east, conveying=backward) moves west: eastward one walks the
    # corridor beside it
    assert index["w202"].conveying.startswith("az=") and 265 < float(index["w202"].conveying[3:]) < 275
    walkway = graph.edge_scene == "w202"
    assert set(graph.edge_oneway[walkway & (graph.edge_length > 15)]) == {-1}
    west, east = (at(ss, 11, 22).x, at(ss, 11, 22).y), (at(ss, 29, 22).x, at(ss, 29, 22).y)
    walk = plan_route(graph, west, east, "pedestrian", 0.2, 2.0, 2.0)
    assert not np.any(np.isin(graph.edge_id, walk.edges) & walkway & (graph.edge_oneway != 0))


def test_pillar_and_fence_are_obstacles_no_edge_crosses():
    ss, graph, _, _ = load("pillar.osm")
    hall = ss.scene_index()["w100"]
    pillar = shapely.box(at(ss, 7.5, 4.5).x, at(ss, 7.5, 4.5).y, at(ss, 8.5, 5.5).x, at(ss, 8.5, 5.5).y)
    assert not hall.geometry.intersects(pillar.buffer(-0.05))
    assert 0 in ss.walls and ss.walls[0].area == pytest.approx(1.0 + 0.7, abs=0.05)  # pillar + 7 m × 0.1 m fence
    check = check_graph(graph, ss, walls=ss.walls)
    assert check.edges_crossing_walls == [] and check.edges_outside == []
    ref = {r: i for i, r in enumerate(graph.node_ref)}
    west, east = graph.node_xy[ref["n60"]], graph.node_xy[ref["n61"]]
    route = plan_route(graph, west, east, "pedestrian", 0.5)
    assert not route.geometry.intersects(pillar.buffer(-0.05))
    # round the fence's north end at (14, 7): longer than the straight 20 m
    assert route.length > 20.0 + 0.5
    fence_end = at(ss, 14, 7)
    assert min(Point(c).distance(fence_end) for c in route.geometry.coords) < 0.2


def test_doorless_rooms_get_an_inferred_opening_onto_the_corridor():
    ss, graph, _, _ = load("doorless.osm")
    inferred = [p for p in ss.portals if p.source == "inferred"]
    assert [(sorted(p.scenes), p.kind) for p in inferred] == [(["w100", "w101"], "door")]
    assert inferred[0].point.distance(at(ss, 4.5, 3)) < 0.05
    assert any(i.kind == "inferred_opening" and i.message.startswith("1 ") for i in ss.issues)
    ref = {r: i for i, r in enumerate(graph.node_ref)}
    door = graph.node_xy[ref["i1"]]
    assert plan_route(graph, graph.node_xy[ref["n51"]], door, "pedestrian", 0.1).length < 6.0
    off, _, _, _ = load("doorless.osm", infer_openings=False)
    assert not [p for p in off.portals if p.source == "inferred"]
    assert off.portal_counts()["w101"] == 0


def test_headless_chain_keeps_escalator_direction_and_walking_order(run_alg, tmp_path):
    from pednav.core.feature_sets import read_ogr

    def lonlat(x, y):
        return f"{LON0 + x * M / np.cos(np.radians(LAT0)):.9f},{LAT0 + y * M:.9f} [EPSG:4326]"

    scenes, portals = str(tmp_path / "scenes.gpkg"), str(tmp_path / "portals.gpkg")
    run_alg("importosm", {"INPUT": str(DATA / "escalators.osm"), "OUTPUT_SCENES": scenes, "OUTPUT_PORTALS": portals})
    conveying = {f.attributes["scene_id"]: f.attributes["conveying"] for f in read_ogr(scenes)}
    assert conveying["w200"] == "up" and conveying["w201"] == "down"
    edges, nodes = str(tmp_path / "edges.gpkg"), str(tmp_path / "nodes.gpkg")
    run_alg("buildportalgraph", {"SCENES": scenes, "PORTALS": portals, "OUTPUT_NODES": nodes, "OUTPUT_EDGES": edges})
    oneway = {(f.attributes["scene_id"], f.attributes["level_from"] != f.attributes["level_to"]): f.attributes["oneway"]
              for f in read_ogr(edges)}
    assert oneway[("w200", True)] == 1 and oneway[("w201", True)] == -1
    route = run_alg("planroute", {"EDGES": edges, "NODES": nodes, "START": lonlat(39, 2), "END": lonlat(1, 2),
                                  "START_LEVEL": 1, "END_LEVEL": 0, "TOLERANCE": 2,
                                  "OUTPUT_ROUTE": str(tmp_path / "route.gpkg")})
    rec = read_ogr(route["OUTPUT_ROUTE"]).features[0].attributes
    assert rec["levels"] == "1;0" and rec["level_changes"] == 1
    off = run_alg("importosm", {"INPUT": str(DATA / "doorless.osm"), "INFER_OPENINGS": False,
                                "OUTPUT_SCENES": "TEMPORARY_OUTPUT", "OUTPUT_PORTALS": "TEMPORARY_OUTPUT"})
    on = run_alg("importosm", {"INPUT": str(DATA / "doorless.osm"), "OUTPUT_SCENES": "TEMPORARY_OUTPUT",
                               "OUTPUT_PORTALS": "TEMPORARY_OUTPUT"})
    assert on["OUTPUT_PORTALS"].featureCount() == off["OUTPUT_PORTALS"].featureCount() + 1
    html = tmp_path / "qa.html"
    qa = run_alg("checkgraph", {"SCENES": scenes, "PORTALS": portals, "EDGES": edges, "NODES": nodes,
                                "OUTPUT_PROBLEMS": "TEMPORARY_OUTPUT", "OUTPUT_HTML": str(html)})
    assert qa["OUTPUT_PROBLEMS"].featureCount() == qa["PROBLEM_COUNT"] and html.read_text().count("<table>") == 2


def test_map_problems_list_what_is_left_to_fix():
    from pednav.core.graphs.qa import map_problems, render_problems_html

    ss, graph, _, _ = load("doorless.osm")
    found = {(p.kind, p.ref) for p in map_problems(ss, graph)}
    assert ("inferred_opening", "i1") in found and ("unreachable_scene", "w103") in found  # Shop C: 0.5 m shared
    assert ("unreachable_scene", "w101") not in found
    off, graph_off, _, _ = load("doorless.osm", infer_openings=False)
    found_off = {(p.kind, p.ref) for p in map_problems(off, graph_off)}
    assert ("unreachable_scene", "w101") in found_off and not any(k == "inferred_opening" for k, _ in found_off)
    flights, fgraph, _, _ = load("flights.osm")
    problems = map_problems(flights, fgraph)
    assert not [p for p in problems if p.kind in ("flight_end", "portal_onto_nothing")]
    # level 1: the corridor, the landing (reached by flight D) and the gallery (by flight C) are apart
    assert sorted(p.level for p in problems if p.kind == "part") == [1.0, 1.0]
    assert "<table>" in render_problems_html(problems)


def test_lift_shaft_polygons_take_the_elevator_node_and_open_onto_the_floors_they_touch():
    ss, graph, _, _ = load("lifts.osm")
    index = ss.scene_index()
    # Lift A: the building:part=elevator polygon is the shaft (no assumed 1.5 m box around the node), with the
    # node's stops; Lift B: indoor=room + elevator=yes
    assert index["w200"].kind == "elevator" and index["w200"].levels == {0.0, 1.0, 2.0}
    assert index["w200"].geometry.area == pytest.approx(4.0, abs=0.1) and "n40" not in index
    assert index["w201"].kind == "elevator" and index["w201"].levels == {0.0, 1.0}
    assert not [i for i in ss.issues if i.kind == "elevator_node"]
    doors = {p.level: p for p in ss.portals if "w200" in p.scenes}
    assert sorted(doors) == [0.0, 1.0]  # none on level 2: no floor there
    for level, door in doors.items():
        assert door.kind == "elevator_door" and door.scenes == ["w200", f"w100@{level:g}"]
        assert door.point.distance(at(ss, 10, 1.5)) < 0.05  # the middle of the side it shares with the corridor
    issues = {(i.kind, i.ref) for i in ss.issues}
    assert ("lift_level_without_floor", "osm:way/200") in issues
    assert ("lift_door_onto_nothing", "osm:node/42") in issues  # Lift B's level-1 door faces nothing
    vertical = graph.edge_level_from != graph.edge_level_to
    assert sorted(zip(graph.edge_scene[vertical], graph.edge_level_from[vertical], graph.edge_level_to[vertical])) \
        == [("w200", 0.0, 1.0), ("w201", 0.0, 1.0)]
    # the wheelchair route from the entrance to the level-1 corridor rides Lift A
    walk = plan_route(graph, (at(ss, 0.5, 1.5).x, at(ss, 0.5, 1.5).y), (at(ss, 9, 1.5).x, at(ss, 9, 1.5).y),
                      "wheelchair", 1.0, 0.0, 1.0)
    assert walk.levels == [0.0, 1.0] and "w200" in set(graph.edge_scene[np.isin(graph.edge_id, walk.edges)])


def test_map_problems_report_a_lift_stopping_where_no_floor_is_mapped():
    from pednav.core.graphs.qa import map_problems

    ss, graph, _, _ = load("lifts.osm")
    problems = {(p.kind, p.ref, p.level): p.reason for p in map_problems(ss, graph)}
    assert "no floor is mapped on level 2" in problems[("lift_level", "w200", 2.0)]
    assert ("portal_onto_nothing", "n42", 1.0) in problems
    assert not [k for k in problems if k[0] == "lift_level" and k[2] != 2.0]


def test_platforms_mapped_as_ways_join_the_footways_and_hall_of_their_level():
    ss, graph, _, issues = load("platforms.osm")
    index = ss.scene_index()
    # the two platforms are walkable buffers (default 4 m, or their width) and the level-tagged footways inside
    # the station footprint are kept (not cut out as outdoor ways inside a building)
    assert index["w200"].kind == "footway" and index["w200"].geometry.area == pytest.approx(30 * 4.0, rel=0.01)
    assert index["w202"].geometry.area == pytest.approx(20 * 3.0, rel=0.01)
    assert {"w201", "w203"} <= set(index)
    joined = {frozenset(p.scenes) for p in ss.portals}
    assert {frozenset({"w100", "w200"}), frozenset({"w200", "w201"}), frozenset({"w200", "w203"}),
            frozenset({"w202", "w203"})} <= joined
    check = check_graph(graph, ss)
    assert check.components_per_level == {-1.0: [graph.n_nodes]} and check.edges_outside == []
    walk = plan_route(graph, (at(ss, 1, 3).x, at(ss, 1, 3).y), (at(ss, 38, 8.5).x, at(ss, 38, 8.5).y), "pedestrian",
                      1.0)
    assert {"w100", "w200", "w203", "w202"} <= set(graph.edge_scene[np.isin(graph.edge_id, walk.edges)])
    # the entrance touching nothing is reported, kept in the portal layer for the QA and left out of the graph
    lost = [p for p in ss.portals if not p.scenes]
    assert [(p.portal_id, p.kind) for p in lost] == [("n41", "building_entrance")]
    assert any(i.kind == "portal_without_scene" and i.ref == "osm:node/41" for i in ss.issues)
    assert "n41" not in set(graph.node_ref)
    from pednav.core.graphs.qa import map_problems

    problems = [(p.kind, p.ref) for p in map_problems(ss, graph)]
    assert problems == [("unattached_entrance", "n41")]
