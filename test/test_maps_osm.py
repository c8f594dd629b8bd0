"""OSM import: a small written .osm (indoor + outdoor) and the real TU Dresden APB file."""

import numpy as np
import pytest

from pednav.core.errors import InputError
from pednav.core.feature_sets import read_ogr
from pednav.core.graphs.portal import build_portal_graph
from pednav.core.graphs.validate import check_graph
from pednav.core.maps.osm import WAY_WIDTHS, read_osm, scenes_from_osm
from pednav.core.profiles import load_profiles
from pednav.core.route import plan_route

LAT0, LON0 = 51.0, 13.7
M = 1 / 111320.0  # degrees of latitude per metre


def ll(x, y):
    """lon, lat of a point x m east, y m north of the origin."""
    return LON0 + x * M / np.cos(np.radians(LAT0)), LAT0 + y * M


def write_osm(path, nodes, ways):
    """nodes: {id: (x, y, tags)}, ways: {id: (node ids, tags)} → an OSM XML file."""
    out = ["<?xml version='1.0' encoding='UTF-8'?>", "<osm version='0.6' generator='pednav-test'>"]
    for nid, (x, y, tags) in nodes.items():
        lon, lat = ll(x, y)
        body = "".join(f"<tag k='{k}' v='{v}'/>" for k, v in tags.items())
        out.append(f"<node id='{nid}' version='1' lat='{lat:.9f}' lon='{lon:.9f}'>{body}</node>")
    for wid, (refs, tags) in ways.items():
        body = "".join(f"<nd ref='{r}'/>" for r in refs) + "".join(f"<tag k='{k}' v='{v}'/>" for k, v in tags.items())
        out.append(f"<way id='{wid}' version='1'>{body}</way>")
    out.append("</osm>")
    path.write_text("\n".join(out), encoding="utf-8")
    return path


@pytest.fixture()
def small_site(tmp_path):
    """A building (10 × 6 m) with a corridor and a room on levels 0 and 1 (repeat_on), a stairwell 0–1, an
    entrance, and a footway with steps leading to it."""
    nodes = {
        1: (0, 0, {}), 2: (10, 0, {}), 3: (10, 6, {}), 4: (0, 6, {}),  # building / level outline
        5: (0, 2, {}), 6: (10, 2, {}),  # corridor y 0–2, room y 2–6 (x 0–7), stairwell x 7–10
        7: (7, 2, {}), 8: (7, 6, {}),
        20: (3, 2, {"door": "hinged", "level": "0", "repeat_on": "1"}),
        21: (8.5, 2, {"door": "hinged", "level": "0;1"}),
        22: (5, 0, {"entrance": "main", "door": "sliding", "level": "0"}),
        30: (5, -10, {}), 31: (5, -20, {}), 32: (-5, -20, {"kerb": "lowered"}),
    }
    ways = {
        100: ([1, 2, 6, 5, 1], {"indoor": "corridor", "level": "0;1"}),
        101: ([5, 7, 8, 4, 5], {"indoor": "room", "level": "0", "repeat_on": "1", "name": "Lab"}),
        102: ([7, 6, 3, 8, 7], {"indoor": "room", "stairs": "yes", "level": "0-1", "ref": "S1"}),
        103: ([1, 2, 3, 4, 1], {"building": "yes"}),
        200: ([22, 30], {"highway": "footway", "width": "3"}),
        201: ([30, 31], {"highway": "steps", "incline": "down"}),
        202: ([31, 32], {"highway": "footway", "footway": "sidewalk"}),
    }
    return write_osm(tmp_path / "site.osm", nodes, ways)


def test_osmconf_makes_indoor_polygons_with_indoor_fields(small_site):
    polys = read_ogr(small_site, "multipolygons")
    indoor = [f.attributes["indoor"] for f in polys if f.attributes.get("indoor")]
    assert sorted(indoor) == ["corridor", "room", "room"]
    assert {"level", "repeat_on", "stairs"} <= set(polys.features[0].attributes)
    lines = read_ogr(small_site, "lines")
    assert {f.attributes["highway"] for f in lines} == {"footway", "steps"}


def test_small_site_scenes_portals_and_graph(small_site):
    ss = scenes_from_osm(read_osm(small_site))
    by_id = ss.scene_index()
    assert {s.scene_id: (s.kind, tuple(sorted(s.levels))) for s in ss.scenes if s.indoor} == {
        "w100@0": ("corridor", (0.0,)), "w100@1": ("corridor", (1.0,)), "w101@0": ("room", (0.0,)),
        "w101@1": ("room", (1.0,)), "w102": ("stairs", (0.0, 1.0))}
    assert by_id["w101@0"].name == "Lab"
    doors = {p.portal_id: sorted(p.scenes) for p in ss.portals if p.kind == "door"}
    assert doors["n20@0"] == ["w100@0", "w101@0"] and doors["n20@1"] == ["w100@1", "w101@1"]
    assert doors["n21@1"] == ["w100@1", "w102"]
    entrance = next(p for p in ss.portals if p.kind == "building_entrance")
    assert sorted(entrance.scenes) == ["w100@0", "w200"]
    steps = by_id["w201"]
    assert steps.kind == "stairs" and "stairs" in steps.obstacles and not steps.indoor
    assert by_id["w200"].width == 3.0 and by_id["w202"].width == WAY_WIDTHS["sidewalk"]
    assert by_id["w202"].kind == "sidewalk"
    ends = {p.stairs_end for p in ss.portals if p.stairs_end}
    assert ends == {"top", "bottom"}
    top = next(p for p in ss.portals if p.stairs_end == "top")
    assert top.point.distance(by_id["w200"].geometry) < 0.01  # incline=down: the way starts at the top
    kerb = [p for p in ss.portals if "step" in p.obstacles]  # kerb=lowered: a small step
    assert len(kerb) == 1 and kerb[0].kind == "footway_end"
    graph, extras, _ = build_portal_graph(ss, load_profiles())
    check = check_graph(graph, ss)
    assert check.edges_outside == [] and check.vertical_levels == {(0.0, 1.0)}
    assert all(len(c) == 1 for c in check.components_per_level.values())
    # wheelchair cannot leave by the steps nor climb the stairwell
    ref = {r: i for i, r in enumerate(graph.node_ref)}
    start = graph.node_xy[ref["n20@0"]]
    far = next(p for p in ss.portals if p.kind == "footway_end").point
    with pytest.raises(InputError, match="stairs"):
        plan_route(graph, start, (far.x, far.y), "wheelchair", 1.0, start_level=0.0, end_level=0.0,
                   obstacles=extras["obstacles"])
    walk = plan_route(graph, start, (far.x, far.y), "pedestrian", 1.0, start_level=0.0, end_level=0.0)
    assert walk.length > 20


def test_levels_filter_and_bad_inputs(small_site, tmp_path):
    ss = scenes_from_osm(read_osm(small_site), levels=[1])
    assert all(s.on_level(1.0) for s in ss.scenes if s.indoor)
    assert not any(p.level == 0.0 and p.kind == "door" for p in ss.portals)
    with pytest.raises(InputError, match="no walkable scene"):
        scenes_from_osm(read_osm(small_site), levels=[7])
    empty = write_osm(tmp_path / "empty.osm", {}, {})
    with pytest.raises(InputError):
        scenes_from_osm(read_osm(empty))
    bowtie = write_osm(tmp_path / "bowtie.osm", {1: (0, 0, {}), 2: (4, 4, {}), 3: (4, 0, {}), 4: (0, 4, {}),
                                                  5: (0, 2, {"door": "yes", "level": "0"})},
                       {9: ([1, 2, 3, 4, 1], {"indoor": "room", "level": "0"})})
    ss = scenes_from_osm(read_osm(bowtie))
    assert len(ss.scenes) == 1 and ss.scenes[0].geometry.is_valid
    assert any(i.kind == "repaired_polygon" for i in ss.issues)
    assert any(i.kind == "few_portals" for i in ss.issues)


@pytest.fixture(scope="module")
def apb(data_dir):
    ss = scenes_from_osm(read_osm(data_dir / "osm-indoor-2.5d-indoor-maps" / "APBorig.osm"))
    graph, extras, issues = build_portal_graph(ss, load_profiles())
    return ss, graph, extras, issues


@pytest.mark.realdata
def test_apb_scenes_and_portals(apb):
    ss = apb[0]
    kinds = {}
    for s in ss.scenes:
        kinds[s.kind] = kinds.get(s.kind, 0) + 1
    assert kinds["room"] >= 380 and kinds["corridor"] >= 40 and kinds["stairs"] >= 8 and kinds["elevator"] == 2
    assert sum(p.kind == "door" for p in ss.portals) >= 480
    assert sum(p.kind == "building_entrance" for p in ss.portals) >= 15
    assert all(p.scenes for p in ss.portals)  # doors touching nothing are reported and left out
    assert sum(i.kind == "portal_without_scene" for i in ss.issues) <= 5
    half = [s for s in ss.scenes if len(s.levels) > 1]
    assert half and all(s.kind in ("stairs", "elevator") for s in half)


@pytest.mark.realdata
def test_apb_graph_is_valid_connected_per_level_and_joined_by_stairs_and_elevators(apb):
    ss, graph, extras, issues = apb
    check = check_graph(graph, ss)
    assert check.edges_outside == []
    assert check.portals_without_scene == []
    assert check.rooms_with_unreachable_doors == []
    for level in (0.0, 1.0, 2.0, 3.0):
        assert len(check.components_per_level[level]) == 1, check.components_per_level[level]
    assert {(0.0, 1.0), (1.0, 2.0), (2.0, 3.0)} <= check.vertical_levels
    assert not [i for i in issues if i.kind == "level_split"]
    vertical = graph.edge_level_from != graph.edge_level_to
    assert set(graph.edge_kind[vertical]) == {"stairs", "elevator"}
    # wheelchair: stairs impassable, and a route 0 → 3 exists through the elevators
    stairs = vertical & (graph.edge_kind == "stairs")
    assert np.all(np.isnan(graph.edge_cost["wheelchair"][stairs]))
    i0 = int(np.flatnonzero(graph.node_level == 0)[5])
    i3 = int(np.flatnonzero(graph.node_level == 3)[40])
    route = plan_route(graph, graph.node_xy[i0], graph.node_xy[i3], "wheelchair", 1.0, 0.0, 3.0,
                       obstacles=extras["obstacles"])
    used = graph.edge_kind[np.isin(graph.edge_id, route.edges)]
    assert "elevator" in used and "stairs" not in used
    assert route.levels[0] == 0.0 and route.levels[-1] == 3.0
    walk = plan_route(graph, graph.node_xy[i0], graph.node_xy[i3], "pedestrian", 1.0, 0.0, 3.0,
                      obstacles=extras["obstacles"])
    assert walk.length <= route.length + 1e-9
    assert "stairs" in route.blocked or walk.length == pytest.approx(route.length)
