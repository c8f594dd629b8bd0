"""POIs from constructed scenes and graphs: corners, top/bottom of stairs, elevators, entrances."""

import pytest
from shapely.geometry import Point, Polygon, box

from pednav.core.crs import LocalFrame
from pednav.core.errors import InputError
from pednav.core.graphs.portal import build_portal_graph
from pednav.core.maps.scenes import Portal, Scene, SceneSet
from pednav.core.pois import extract_pois, poi_features
from pednav.core.profiles import load_profiles

FRAME = LocalFrame.for_data("EPSG:32632", [500000.0], [5000000.0])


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
