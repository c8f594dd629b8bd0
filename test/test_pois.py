"""POIs from constructed scenes and graphs: corners, top/bottom of stairs, elevators, entrances; the same
rules checked on the real HCU floor plans, the APB OSM file and the sample campus."""

import sys
from pathlib import Path

import numpy as np
import pytest
from shapely.geometry import Point, Polygon, box

from pednav.core.crs import LocalFrame
from pednav.core.errors import InputError
from pednav.core.graphs.common import GraphAssembly
from pednav.core.graphs.portal import build_portal_graph
from pednav.core.maps.osm import read_osm, scenes_from_osm
from pednav.core.maps.scenes import Portal, Scene, SceneSet
from pednav.core.pois import CORNER_MERGE, extract_pois, poi_features
from pednav.core.profiles import load_profiles

FRAME = LocalFrame.for_data("EPSG:32632", [500000.0], [5000000.0])
REPO = Path(__file__).resolve().parents[1]


def of_type(pois, kind):
    return sorted((p["level"], round(p["x"], 3), round(p["y"], 3)) for p in pois if p["type"] == kind)


def assert_stairs_pois_at_edge_ends(graph, pois):
    """Every vertical stairs edge has a DS at its lower end and a US at its upper end, with that end's level,
    unless that end is an oriented flight end of the other kind; every US/DS sits at such an end or at an
    oriented flight end (a portal)."""
    row = graph.node_index()
    ends = set()
    for j in np.flatnonzero((graph.edge_kind == "stairs") & (graph.edge_level_from != graph.edge_level_to)):
        low, high = sorted(((graph.edge_level_from[j], int(graph.edge_a[j])),
                            (graph.edge_level_to[j], int(graph.edge_b[j]))))
        for (level, node), kind in ((low, "DS"), (high, "US")):
            i = row[node]
            assert graph.node_level[i] == level
            ends.add((kind, float(level), round(graph.node_xy[i][0], 3), round(graph.node_xy[i][1], 3)))
    stairs = {(p["type"], p["level"], round(p["x"], 3), round(p["y"], 3)) for p in pois if p["type"] in ("US", "DS")}
    from_edges = {p for p in stairs if p in ends}
    assert from_edges, "no stairs POI at a stairs edge end"
    assert all(p["source"].startswith("portal") for p in pois if p["type"] in ("US", "DS")
               and (p["type"], p["level"], round(p["x"], 3), round(p["y"], 3)) not in ends)
    return ends, stairs


def corner_spacing(pois):
    """Smallest distance between two Co POIs of one level (inf when fewer than two)."""
    xy = np.array([(p["x"], p["y"]) for p in pois if p["type"] == "Co"]).reshape(-1, 2)
    lv = np.array([p["level"] for p in pois if p["type"] == "Co"])
    d = np.hypot(*(xy[:, None] - xy[None]).transpose(2, 0, 1))
    d[lv[:, None] != lv[None]] = np.inf
    np.fill_diagonal(d, np.inf)
    return d.min() if len(xy) > 1 else np.inf


def site():
    scenes = [Scene("L0", "corridor", frozenset({0.0}), True,
                    Polygon([(0, 0), (10, 0), (10, 10), (8, 10), (8, 2), (0, 2)])),
              Scene("L1", "corridor", frozenset({1.0}), True, box(0, 0, 10, 2)),
              Scene("S", "stairs", frozenset({0.0, 1.0}), True, box(0, 2, 3, 6), obstacles=("stairs",)),
              Scene("E", "elevator", frozenset({0.0, 1.0}), True, box(4, 2, 6, 4))]
    portals = [Portal("in", "building_entrance", 0.0, Point(9, 10), ["L0"]),
               Portal("s0", "door", 0.0, Point(1.5, 2), ["L0", "S"]),
               Portal("s1", "door", 1.0, Point(1.5, 2), ["L1", "S"]),
               Portal("e0", "elevator_door", 0.0, Point(5, 2), ["L0", "E"]),
               Portal("e1", "elevator_door", 1.0, Point(5, 2), ["L1", "E"]),
               Portal("x1", "corridor_end", 1.0, Point(10, 1), ["L1"])]
    return SceneSet(FRAME, scenes, portals)


def test_pois_of_a_small_site():
    ss = site()
    graph, _, _ = build_portal_graph(ss, load_profiles())
    pois = extract_pois(ss, graph, corner_angle=60)
    by_type = {}
    for p in pois:
        by_type.setdefault(p["type"], []).append(p)
    assert sorted((p["level"], p["x"], p["y"]) for p in by_type["E"]) == [(0.0, 5.0, 3.0), (1.0, 5.0, 3.0)]
    assert [(p["level"], p["x"], p["y"]) for p in by_type["Do"]] == [(0.0, 9.0, 10.0)]
    assert [(p["level"], p["x"]) for p in by_type["DS"]] == [(0.0, 1.5)]
    assert [(p["level"], p["x"]) for p in by_type["US"]] == [(1.0, 1.5)]
    corners = [(p["x"], p["y"]) for p in by_type["Co"]]
    assert (8.0, 2.0) in corners  # the inner corner of the L corridor where the routes bend 90°
    assert all(p["level"] == 0.0 for p in by_type["Co"])
    fs = poi_features(pois, FRAME)
    assert {f.attributes["poi_id"] for f in fs} == {f"{p['type']}{i + 1}" for i, p in enumerate(pois)}


def test_corner_angle_threshold():
    ss = site()
    graph, _, _ = build_portal_graph(ss, load_profiles())
    strict = [p for p in extract_pois(ss, graph, corner_angle=170) if p["type"] == "Co"]
    assert strict == []
    with pytest.raises(InputError, match="CORNER_ANGLE"):
        extract_pois(ss, graph, corner_angle=0)


def stacked_lift_site():
    """Two floor plans, one shaft: labelled elevator on level 0, a Room of the same footprint on level 1."""
    scenes = [Scene("C0", "corridor", frozenset({0.0}), True, box(0, 0, 10, 2)),
              Scene("C1", "corridor", frozenset({1.0}), True, box(0, 0, 10, 2)),
              Scene("E0", "elevator", frozenset({0.0}), True, box(4, 2, 6, 4)),
              Scene("R1", "room", frozenset({1.0}), True, box(4, 2, 6, 4))]
    portals = [Portal("d0", "door", 0.0, Point(5, 2), ["C0", "E0"]),
               Portal("d1", "door", 1.0, Point(5, 2), ["C1", "R1"])]
    return SceneSet(FRAME, scenes, portals)


def test_lift_has_an_E_poi_on_every_level_its_graph_edges_reach():
    ss = stacked_lift_site()
    graph, _, _ = build_portal_graph(ss, load_profiles())
    vertical = (graph.edge_kind == "elevator") & (graph.edge_level_from != graph.edge_level_to)
    assert vertical.sum() == 1  # the shaft is stacked onto the mislabelled room
    # before: E on level 0 only (the room on level 1 is no elevator scene)
    assert of_type(extract_pois(ss, graph), "E") == [(0.0, 5.0, 3.0), (1.0, 5.0, 3.0)]


def test_split_shaft_polygons_are_one_E_poi():
    ss = site()
    ss.scenes.append(Scene("E_sliver", "elevator", frozenset({1.0}), True, box(4.5, 3.5, 5.5, 3.7)))
    ss.portals.append(Portal("es", "elevator_door", 1.0, Point(5, 3.7), ["E", "E_sliver"]))
    graph, _, _ = build_portal_graph(ss, load_profiles())
    assert of_type(extract_pois(ss, graph), "E") == [(0.0, 5.0, 3.0), (1.0, 5.0, 3.0)]


def stacked_flights_site():
    """Stairwell with two stacked oriented flights, 0→1 then 1→2 (bottom west, top east, as OSM incline says)."""
    scenes = [Scene(f"C{k}", "corridor", frozenset({float(k)}), True, box(0, 0, 10, 2)) for k in range(3)]
    scenes += [Scene("F01", "stairs", frozenset({0.0, 1.0}), True, box(2, 2, 8, 4), obstacles=("stairs",)),
               Scene("F12", "stairs", frozenset({1.0, 2.0}), True, box(2, 4, 8, 6), obstacles=("stairs",))]
    portals = []
    for flight, lo, y in (("F01", 0.0, 2.0), ("F12", 1.0, 4.0)):
        corridor_lo, corridor_hi = f"C{int(lo)}", f"C{int(lo) + 1}"
        for level, corridor in ((lo, corridor_lo), (lo + 1, corridor_hi)):
            # the importer puts both ends of a multi-level way on each of its levels
            portals.append(Portal(f"{flight}b{level:g}", "stairs_end", level, Point(2, y + 1),
                                  [flight] + ([corridor] if level == lo else []), stairs_end="bottom"))
            portals.append(Portal(f"{flight}t{level:g}", "stairs_end", level, Point(8, y + 1),
                                  [flight] + ([corridor] if level == lo + 1 else []), stairs_end="top"))
    for k in range(3):
        portals.append(Portal(f"x{k}", "corridor_end", float(k), Point(10, 1), [f"C{k}"]))
    return SceneSet(FRAME, scenes, portals)


def test_stacked_flights_bottom_and_top_on_their_own_flight_and_level():
    ss = stacked_flights_site()
    graph, _, _ = build_portal_graph(ss, load_profiles())
    pois = extract_pois(ss, graph)
    # before: also DS at (2, 3) on level 1 (the 0→1 flight's bottom end repeated on its upper level), US at
    # (8, 3) on level 0, and DS/US at the ends of the all-pairs edges under the tops / above the bottoms
    assert of_type(pois, "DS") == [(0.0, 2.0, 3.0), (1.0, 2.0, 5.0)]
    assert of_type(pois, "US") == [(1.0, 8.0, 3.0), (2.0, 8.0, 5.0)]
    assert_stairs_pois_at_edge_ends(graph, pois)


def test_unoriented_stairwell_pois_at_every_vertical_edge_end():
    ss = site()  # the stairwell S has one door per level and no incline
    graph, _, _ = build_portal_graph(ss, load_profiles())
    ends, stairs = assert_stairs_pois_at_edge_ends(graph, extract_pois(ss, graph))
    assert stairs == ends == {("DS", 0.0, 1.5, 2.0), ("US", 1.0, 1.5, 2.0)}


def dense_l_graph():
    """An L corridor whose routes all turn at its inner corner, each bending at a slightly different point
    (a dense portal graph: visibility routes around a chamfered corner), plus a junction at the corner."""
    asm = GraphAssembly("EPSG:32632", "portal")
    west = [asm.add_node((0.0, y), 0.0, "door", f"w{y}") for y in (0.5, 1.0, 1.5)]
    north = [asm.add_node((x, 12.0), 0.0, "door", f"n{x}") for x in (8.5, 9.0, 9.5)]
    bends = [(8.0, 1.6), (8.6, 1.2), (9.2, 0.8)]
    for w, n, bend in zip(west, north, bends):
        asm.add_edge(w, n, [asm.node_xy[w], bend, asm.node_xy[n]], "L", "corridor", True, 0.0, 0.0)
    j = asm.add_node((9.6, 0.4), 0.0, "junction", "j")
    for end in (asm.add_node((0.0, 0.4), 0.0, "door", "w"), asm.add_node((9.6, 12.0), 0.0, "door", "n")):
        asm.add_edge(j, end, [asm.node_xy[j], asm.node_xy[end]], "L", "corridor", True, 0.0, 0.0)
    far = asm.add_node((30.0, 12.0), 0.0, "door", "far")  # another corner, 20 m away, stays on its own
    bend = asm.add_node((20.0, 12.0), 0.0, "junction", "b")
    asm.add_edge(north[0], bend, [asm.node_xy[north[0]], asm.node_xy[bend]], "L", "corridor", True, 0.0, 0.0)
    asm.add_edge(bend, far, [asm.node_xy[bend], (20.0, 20.0), asm.node_xy[far]], "L", "corridor", True, 0.0, 0.0)
    return asm.finish(load_profiles())[0]


def test_close_corners_of_a_dense_graph_are_one_poi():
    graph = dense_l_graph()
    ss = SceneSet(FRAME, [], [])
    old = [p for p in extract_pois(ss, graph, merge=1.0) if p["type"] == "Co"]
    at_l = [p for p in old if np.hypot(p["x"] - 8.6, p["y"] - 1.2) < 3.0]
    assert len(at_l) == 2 and corner_spacing(old) < 1.5  # before (merge 1 m): two POIs 1.4 m apart at one corner
    pois = extract_pois(ss, graph)
    corners = [(round(p["x"], 1), round(p["y"], 1)) for p in pois if p["type"] == "Co"]
    # the L's inner corner, the door (8.5, 12) where the way north turns east, and the two bends of the far way
    assert sorted(corners) == [(8.5, 12.0), (8.6, 1.2), (20.0, 12.0), (20.0, 20.0)]
    assert (8.6, 1.2) in corners  # the member nearest the centroid of the four
    assert "merged" in next(p["source"] for p in pois if (round(p["x"], 1), round(p["y"], 1)) == (8.6, 1.2))
    assert corner_spacing(pois) >= CORNER_MERGE
    with pytest.raises(InputError, match="CORNER_MERGE"):
        extract_pois(ss, graph, merge=-1.0)


def test_pois_are_deterministic_and_leave_inputs_alone():
    ss = stacked_flights_site()
    graph, _, _ = build_portal_graph(ss, load_profiles())
    before = [(p.portal_id, p.level, p.stairs_end) for p in ss.portals]
    assert extract_pois(ss, graph) == extract_pois(ss, graph)
    assert [(p.portal_id, p.level, p.stairs_end) for p in ss.portals] == before


def test_sample_campus_oriented_flight():
    ss = scenes_from_osm(read_osm(REPO / "resources" / "sample" / "campus.osm"))
    graph, _, _ = build_portal_graph(ss, load_profiles())
    pois = extract_pois(ss, graph)
    # Stairs A (incline up, level 0;1): bottom at x=609833 on level 0, top at x=609837 on level 1 only
    # (before: 3 DS and 3 US, among them a DS on level 1 and a US on level 0)
    assert [(lv, x) for lv, x, _ in of_type(pois, "DS")] == [(0.0, 609833.0)]
    assert [(lv, x) for lv, x, _ in of_type(pois, "US")] == [(1.0, 609837.0)]
    assert_stairs_pois_at_edge_ends(graph, pois)
    assert [lv for lv, _, _ in of_type(pois, "E")] == [0.0, 1.0]


@pytest.fixture(scope="module")
def hcu(data_dir):
    sys.path.insert(0, str(REPO / "bench"))
    try:
        from replay_realdata import build_graph, hcu_scenes
    finally:
        sys.path.remove(str(REPO / "bench"))
    ss = hcu_scenes()
    graph = build_graph("portal", ss)
    return ss, graph, extract_pois(ss, graph)


@pytest.mark.realdata
def test_hcu_lift_stairs_and_corners(hcu):
    ss, graph, pois = hcu
    # the lift of the walk: an elevator on 4OG stacked on a Room of the same footprint on 1OG
    lift = [(lv, x, y) for lv, x, y in of_type(pois, "E") if np.hypot(x - 566589.5, y - 5932855.8) < 1.0]
    assert [lv for lv, _, _ in lift] == [1.0, 4.0]  # before: 4.0 only
    assert len(of_type(pois, "E")) == 4  # the two shafts, on the levels the graph rides (the sliver merged)
    assert_stairs_pois_at_edge_ends(graph, pois)
    # the EG→1OG flight (stacked stairs scenes u235@0 / u475@1): DS on EG and US on 1OG at its graph edge ends
    flight = [j for j in range(graph.n_edges) if graph.edge_scene[j] == "u235@0" and graph.edge_kind[j] == "stairs"
              and graph.edge_level_from[j] != graph.edge_level_to[j]]
    assert len(flight) == 1
    row = graph.node_index()
    a, b = row[int(graph.edge_a[flight[0]])], row[int(graph.edge_b[flight[0]])]
    assert (0.0, *np.round(graph.node_xy[a], 3)) in of_type(pois, "DS")
    assert (1.0, *np.round(graph.node_xy[b], 3)) in of_type(pois, "US")
    corners = [p for p in pois if p["type"] == "Co"]
    # 104 once (three within 3.2 m at one corner), 70 from the edge bends alone; now also the doors and
    # junctions where a walker must turn, still no two closer than CORNER_MERGE
    assert 100 <= len(corners) < 200
    assert corner_spacing(pois) >= CORNER_MERGE


@pytest.mark.realdata
def test_apb_pois(data_dir):
    ss = scenes_from_osm(read_osm(data_dir / "osm-indoor-2.5d-indoor-maps" / "APBorig.osm"))
    graph, _, _ = build_portal_graph(ss, load_profiles())
    pois = extract_pois(ss, graph)
    assert_stairs_pois_at_edge_ends(graph, pois)
    # two lifts serving levels 0–3
    assert sorted({lv for lv, _, _ in of_type(pois, "E")}) == [0.0, 1.0, 2.0, 3.0]
    assert len(of_type(pois, "E")) == 8
    # the entrance at the top of outdoor steps (node 8109446493) is also a top of stairs
    assert any(p["type"] == "US" and p["source"] == "portal n8109446493" for p in pois)
    assert corner_spacing(pois) >= CORNER_MERGE


def walker_turns_graph():
    """A hall graph as a skeleton gives it: a way zigzagging ±0.15 m every 0.3 m along a straight line (no
    turn), a smooth quarter circle of radius 3 m (a 90° right turn over 4.7 m, 4.7° per vertex), a door at the
    stem of a T onto a corridor, and a crossing of two straight ways."""
    asm = GraphAssembly("EPSG:32632", "centerline")

    def way(a, b, coords, kind="hall"):
        asm.add_edge(a, b, [asm.node_xy[a], *coords, asm.node_xy[b]], "H", kind, True, 0.0, 0.0)

    x = np.arange(0.3, 30.0, 0.3)
    z0, z1 = asm.add_node((0.0, 0.0), 0.0, "skeleton", "z0"), asm.add_node((30.0, 0.0), 0.0, "skeleton", "z1")
    way(z0, z1, np.column_stack([x, 0.15 * (-1.0) ** np.arange(len(x))]))
    phi = np.radians(np.linspace(0.0, 90.0, 21))[1:-1]  # north along x = 50, bending east, centre (53, 20)
    a0, a1 = asm.add_node((50.0, 10.0), 0.0, "skeleton", "a0"), asm.add_node((63.0, 23.0), 0.0, "skeleton", "a1")
    way(a0, a1, [(50.0, 20.0), *np.column_stack([53.0 - 3.0 * np.cos(phi), 20.0 + 3.0 * np.sin(phi)]),
                 (53.0, 23.0)])
    door, west, east = (asm.add_node(xy, 0.0, k, r) for xy, k, r in
                        (((100.0, 0.0), "door", "d"), ((90.0, 0.0), "corridor_end", "w"),
                         ((110.0, 0.0), "corridor_end", "e")))
    room = asm.add_node((100.0, -8.0), 0.0, "skeleton", "r")
    way(room, door, [], "corridor")
    way(door, west, [], "corridor")
    way(door, east, [], "corridor")
    hub = asm.add_node((150.0, 0.0), 0.0, "junction", "x")
    for i, xy in enumerate(((140.0, 0.0), (160.0, 0.0), (150.0, -10.0), (150.0, 10.0))):
        way(hub, asm.add_node(xy, 0.0, "corridor_end", f"x{i}"), [], "corridor")
    return asm.finish(load_profiles())[0]


def test_corners_are_where_a_walker_following_the_graph_turns():
    pois = [p for p in extract_pois(SceneSet(FRAME, [], []), walker_turns_graph()) if p["type"] == "Co"]
    bend = [p for p in pois if 48 < p["x"] < 56]
    door = [p for p in pois if 95 < p["x"] < 105]
    # the smooth bend is one corner, at its middle (50.9, 22.1), of 90° with its arms south and east;
    # before: none (each vertex turns 4.7°), and 17 corners along the zigzag (every vertex turns 90°)
    assert len(bend) == 1 and np.hypot(bend[0]["x"] - 50.88, bend[0]["y"] - 22.12) < 0.3
    assert bend[0]["angle"] == pytest.approx(90.0, abs=10.0)
    assert sorted([round(bend[0]["arm_a"] / 45) * 45 % 360, round(bend[0]["arm_b"] / 45) * 45 % 360]) == [90, 180]
    # the door at the T's stem: the walker turns left or right there, so no single angle (any turn matches)
    assert [(p["x"], p["y"], p["angle"], p["arm_a"]) for p in door] == [(100.0, 0.0, None, None)]
    assert len(pois) == 2  # nothing on the zigzag, nothing at the crossing (straight on is possible)


@pytest.mark.realdata
def test_mall_corners_lie_where_the_walkers_turn(data_dir):
    """The Microsoft mall (centerline graph of the floor minus the shops): a corner of the turn's size within
    3 m of 5 of the 9 turns ≥ 60° of the two traces' waypoints (before: none within 14 m, 3 corners in all)."""
    from pednav.core.motion.detection import DetectionParams, POIDatabase
    from pednav.core.motion.turns import reference_spans, reference_turns, within
    from pednav.core.traces import load_trace
    from pednav.core.trajectory_evaluation import MetricReference

    sys.path.insert(0, str(REPO / "bench"))
    try:
        from replay_realdata import MS, build_graph, ms_scenes
    finally:
        sys.path.remove(str(REPO / "bench"))
    mall = ms_scenes()
    graph = build_graph("centerline", mall)
    db = POIDatabase.from_records([dict(p, poi_id=i, level="0") for i, p in enumerate(extract_pois(mall, graph))])
    distances = []
    for name in ("5dd9ef979191710006b57086", "5dd9efa99191710006b57090"):
        trace = load_trace(MS / "path_data_files" / f"{name}.txt")
        x, y, _ = trace.reference.to_metric()
        spans = reference_spans(trace.reference.t, x, y, trace.reference.level, landmarks=True)
        turns = [tr for tr in reference_turns(trace.reference.t, x, y, DetectionParams(turn_min_deg=60.0))
                 if within([tr.t], spans, 1.0)[0]]
        ref = MetricReference.from_reference(trace.reference, graph.crs)
        px, py, _, _ = ref.at(np.array([tr.t for tr in turns]))
        for tr, cx, cy in zip(turns, px, py):
            _, d = db.matching("Co", cx, cy, 0.0, (tr.angle, np.nan, 35.0))
            distances.append(d[0] if len(d) else np.inf)
    assert len(distances) == 9 and np.sum(np.array(distances) <= 3.0) >= 5, np.round(distances, 1)
