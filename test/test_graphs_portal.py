"""Portal graph on constructed scenes with known answers (no QGIS)."""

import math

import networkx as nx
import numpy as np
import pytest
import shapely
from shapely.geometry import LineString, Point, Polygon, box

from pednav.core.crs import LocalFrame
from pednav.core.graphs.common import ScenePaths
from pednav.core.graphs.navgraph import NavGraph
from pednav.core.graphs.portal import COVER_RADIUS, build_portal_graph
from pednav.core.graphs.validate import check_graph
from pednav.core.maps.scenes import Portal, Scene, SceneSet
from pednav.core.profiles import load_profiles

FRAME = LocalFrame.for_data("EPSG:32632", [500000.0], [5000000.0])
PROFILES = load_profiles()


def scene_set(scenes, portals):
    return SceneSet(FRAME, scenes, portals)


def l_corridor():
    """An L: 10 m east along y∈[0,2], then 10 m north along x∈[8,10]; inner corner at (8, 2)."""
    poly = Polygon([(0, 0), (10, 0), (10, 10), (8, 10), (8, 2), (0, 2)])
    a = Portal("a", "corridor_end", 0.0, Point(0, 1), ["L"])
    b = Portal("b", "corridor_end", 0.0, Point(9, 10), ["L"])
    return scene_set([Scene("L", "corridor", frozenset({0.0}), True, poly)], [a, b])


def test_l_corridor_bends_at_the_inner_corner_with_exact_length():
    ss = l_corridor()
    graph, _, _ = build_portal_graph(ss, PROFILES)
    assert graph.n_edges == 1
    coords = np.asarray(graph.edge_geometry[0].coords)
    assert len(coords) == 3
    assert tuple(coords[1]) == pytest.approx((8.0, 2.0))
    expected = math.hypot(8, 1) + math.hypot(1, 8)
    assert graph.edge_length[0] == pytest.approx(expected, abs=1e-9)
    assert graph.edge_cost["pedestrian"][0] == pytest.approx(expected)
    assert check_graph(graph, ss).edges_outside == []


def test_hall_with_pillar_routes_around_it():
    hall = box(0, 0, 20, 10).difference(box(9, 4, 11, 6))  # 2 m pillar in the middle
    a = Portal("w", "door", 0.0, Point(0, 5), ["H"])
    b = Portal("e", "door", 0.0, Point(20, 5), ["H"])
    ss = scene_set([Scene("H", "hall", frozenset({0.0}), True, hall)], [a, b])
    graph, _, _ = build_portal_graph(ss, PROFILES)
    line = graph.edge_geometry[0]
    assert line.intersection(box(9, 4, 11, 6).buffer(-1e-6)).is_empty  # may skirt the pillar, never enter it
    # around the pillar through two of its corners: 2 × hypot(9, 1) + 2
    assert line.length == pytest.approx(2 * math.hypot(9, 1) + 2, abs=1e-9)
    assert graph.edge_sigma_heading[0] == pytest.approx(15.0)  # open space: 1.5 × indoor 10°


def test_two_rooms_joined_by_a_door_and_visible_pairs_are_straight():
    west, east = box(0, 0, 5, 4), box(5, 0, 10, 4)
    door = Portal("d", "door", 0.0, Point(5, 2), ["W", "E"], width=0.9)
    w_exit = Portal("w1", "door", 0.0, Point(0, 1), ["W"])
    e_exit = Portal("e1", "door", 0.0, Point(10, 3), ["E"])
    ss = scene_set([Scene("W", "room", frozenset({0.0}), True, west), Scene("E", "room", frozenset({0.0}), True, east)],
                   [door, w_exit, e_exit])
    graph, extras, issues = build_portal_graph(ss, PROFILES)
    assert graph.n_edges == 2
    assert all(len(g.coords) == 2 for g in graph.edge_geometry)
    assert sorted(graph.edge_length) == pytest.approx(sorted([math.hypot(5, 1), math.hypot(5, 1)]))
    g = graph.to_networkx()
    assert nx_path_length(g, 1, 2) == pytest.approx(2 * math.hypot(5, 1))
    assert np.nanmin(extras["width"]) == pytest.approx(0.9)
    assert set(graph.edge_kind) == {"room"}
    check = check_graph(graph, ss)
    assert check.edges_outside == [] and check.rooms_with_unreachable_doors == []
    assert check.components_per_level[0.0] == [3]


def nx_path_length(g, a, b):
    import networkx as nx

    return nx.shortest_path_length(g, a, b, weight="weight")


def test_edges_are_oriented_and_roundtrip_through_the_edge_layer():
    ss = l_corridor()
    graph, _, _ = build_portal_graph(ss, PROFILES)
    back = NavGraph.from_edge_features(graph.edge_features(), graph.node_features())
    assert back.n_edges == graph.n_edges and back.edge_geometry[0].equals(graph.edge_geometry[0])
    assert tuple(back.edge_geometry[0].coords[0]) == pytest.approx(tuple(graph.node_xy[graph.edge_a[0]]))
    assert back.edge_azimuth[0] == pytest.approx(graph.edge_azimuth[0])
    assert set(back.edge_cost) == set(PROFILES)


def stairwell(with_elevator=True):
    """Two corridors (levels 0 and 1) joined by a stairwell spanning 0–1 and an elevator shaft."""
    scenes = [Scene("C0", "corridor", frozenset({0.0}), True, box(0, 0, 20, 2)),
              Scene("C1", "corridor", frozenset({1.0}), True, box(0, 0, 20, 2)),
              Scene("S", "stairs", frozenset({0.0, 1.0}), True, box(0, 2, 4, 6), obstacles=("stairs",))]
    portals = [Portal("s0", "door", 0.0, Point(2, 2), ["C0", "S"]), Portal("s1", "door", 1.0, Point(2, 2), ["C1", "S"]),
               Portal("x0", "corridor_end", 0.0, Point(20, 1), ["C0"]),
               Portal("x1", "corridor_end", 1.0, Point(20, 1), ["C1"])]
    if with_elevator:
        scenes.append(Scene("E", "elevator", frozenset({0.0, 1.0}), True, box(16, 2, 18, 4)))
        portals += [Portal("e0", "elevator_door", 0.0, Point(17, 2), ["C0", "E"]),
                    Portal("e1", "elevator_door", 1.0, Point(17, 2), ["C1", "E"])]
    return scene_set(scenes, portals)


def test_stairs_and_elevator_make_vertical_edges_and_wheelchair_avoids_the_stairs():
    ss = stairwell()
    graph, _, _ = build_portal_graph(ss, PROFILES)
    vertical = np.flatnonzero(graph.edge_level_from != graph.edge_level_to)
    kinds = sorted(graph.edge_kind[vertical])
    assert kinds == ["elevator", "stairs"]
    for j in vertical:
        assert graph.edge_level_from[j] == 0.0 and graph.edge_level_to[j] == 1.0
        assert graph.edge_length[j] > 0  # through the shaft / flight centre, never a zero-length edge
    stairs = vertical[graph.edge_kind[vertical] == "stairs"][0]
    assert np.isnan(graph.edge_cost["wheelchair"][stairs])
    assert np.isfinite(graph.edge_cost["pedestrian"][stairs])
    import networkx as nx

    ref = {r: int(n) for n, r in zip(graph.node_id, graph.node_ref)}
    walk = nx.shortest_path(graph.to_networkx("pedestrian"), ref["s0"], ref["s1"], weight="weight")
    wheel = nx.shortest_path(graph.to_networkx("wheelchair"), ref["s0"], ref["s1"], weight="weight")
    assert len(walk) == 2  # straight up the stairs
    assert ref["e0"] in wheel and ref["e1"] in wheel
    assert check_graph(graph, ss).vertical_levels == {(0.0, 1.0)}


def test_scene_with_one_portal_is_reported_and_unreachable_pairs_too():
    two_parts = box(0, 0, 2, 2).union(box(5, 0, 7, 2))
    ss = scene_set([Scene("M", "room", frozenset({0.0}), True, two_parts),
                    Scene("lonely", "room", frozenset({0.0}), True, box(10, 0, 12, 2))],
                   [Portal("a", "door", 0.0, Point(0, 1), ["M"]), Portal("b", "door", 0.0, Point(7, 1), ["M"]),
                    Portal("c", "door", 0.0, Point(10, 1), ["lonely"])])
    graph, _, issues = build_portal_graph(ss, PROFILES)
    kinds = {(i.kind, i.ref) for i in issues}
    assert ("few_portals", "lonely") in kinds
    assert ("no_route_in_scene", "M") in kinds
    assert graph.n_edges == 0


def test_scene_paths_many_targets_match_pairwise_astar():
    poly = Polygon([(0, 0), (30, 0), (30, 30), (20, 30), (20, 10), (10, 10), (10, 30), (0, 30)])  # a U
    pts = [(1 + 2 * k, 29) for k in range(4)] + [(21 + 2 * k, 29) for k in range(4)]
    sp = ScenePaths(poly, pts)
    sweep = sp.routes_from(0, list(range(1, 8)))  # > MANY hidden targets: one Dijkstra sweep
    for b, coords in sweep.items():
        single = ScenePaths(poly, pts).route(0, b)
        assert LineString(coords).length == pytest.approx(LineString(single).length, abs=1e-9)
    assert LineString(sweep[4]).length > 2 * 19  # down and up round the inner wall


def test_dead_end_hall_gets_interior_nodes_covering_it():
    """Two doors at the west end of a 20 m hall: their link runs along the wall, so interior nodes (greedy
    farthest point) are added until every point of the hall is within COVER_RADIUS of an edge."""
    hall = box(0, 0, 20, 6)
    doors = [Portal("a", "door", 0.0, Point(0, 1), ["H"]), Portal("b", "door", 0.0, Point(0, 5), ["H"])]
    ss = scene_set([Scene("H", "hall", frozenset({0.0}), True, hall)], doors)
    graph, _, issues = build_portal_graph(ss, PROFILES)
    interior = np.flatnonzero(graph.node_kind == "interior")
    assert 1 <= len(interior) <= 6
    assert set(graph.node_ref[interior]) == {"H"}
    edges = shapely.union_all(graph.edge_geometry)
    gx, gy = np.meshgrid(np.arange(0.25, 20, 0.5), np.arange(0.25, 6, 0.5))
    assert shapely.distance(edges, shapely.points(gx.ravel(), gy.ravel())).max() <= COVER_RADIUS + 0.5
    assert check_graph(graph, ss).edges_outside == []
    assert nx.is_connected(graph.to_networkx())
    assert not [i for i in issues if i.kind == "few_portals"]
    # a room is entered through its doors only: no interior node
    ss = scene_set([Scene("R", "room", frozenset({0.0}), True, hall)],
                   [Portal(p.portal_id, "door", 0.0, p.point, ["R"]) for p in doors])
    graph, _, _ = build_portal_graph(ss, PROFILES)
    assert graph.n_edges == 1 and "interior" not in set(graph.node_kind)


def test_threshold_strips_are_counted_per_portal_and_per_scene():
    """Issue 15: a plan with 341 portals reported '631 portal(s) lay off their scene' (one per scene)."""
    from pednav.core.maps.scenes import glue_portals

    rooms = [Scene("a", "room", frozenset({0.0}), True, box(0, 0, 4, 4)),
             Scene("b", "room", frozenset({0.0}), True, box(4.3, 0, 8, 4))]
    door = Portal("d", "door", 0.0, Point(4.15, 2.0), ["a", "b"])  # in the 0.3 m wall gap: off both rooms
    inside = Portal("e", "door", 0.0, Point(2.0, 0.0), ["a"])
    scene_set = SceneSet(LocalFrame.for_data("EPSG:32632", [500000.0], [5930000.0]), rooms, [door, inside])
    glue_portals(scene_set, tolerance=0.05)
    message = next(i.message for i in scene_set.issues if i.kind == "threshold_added")
    assert message.startswith("1 of 2 portal(s) lay off") and "2 threshold strip(s)" in message
    assert all(s.geometry.distance(door.point) < 1e-9 for s in rooms)
