"""Floor-plan import: constructed plans with messy labels, the HCU Hamburg plan (3 floors) and the IMDF
archive of SPbPU."""

import json

import networkx as nx
import numpy as np
import pytest
import shapely
from shapely.geometry import Polygon, box, shape

from pednav.core.errors import InputError
from pednav.core.feature_sets import Feature, FeatureSet, read_ogr
from pednav.core.graphs.portal import build_portal_graph
from pednav.core.graphs.validate import check_graph
from pednav.core.maps.plan import DEFAULT_ROLES, parse_role_map, role_of, scenes_from_plan
from pednav.core.maps.scenes import merge_scene_sets
from pednav.core.profiles import load_profiles

X0, Y0 = 566500.0, 5932800.0


def plan(features, crs="EPSG:32632"):
    return FeatureSet("plan", crs, [Feature(i, None if g is None else shapely.affinity.translate(g, X0, Y0),
                                            {"Type": t}) for i, (t, g) in enumerate(features)])


def two_rooms_and_corridor():
    """Corridor y 0–2, two rooms above behind a 0.2 m wall with door polygons in the wall gaps."""
    return [("Corridor", box(0, 0, 12, 2)), ("Room", box(0, 2.2, 6, 6)), ("Rooms", box(6, 2.2, 12, 6)),
            ("Wall", box(0, 2, 2, 2.2)), ("Wa", box(3, 2, 8, 2.2)), ("Wall", box(9, 2, 12, 2.2)),
            ("Door", box(2, 2, 3, 2.2)), ("D", box(8, 2, 9, 2.2)), ("Stairscase", box(12, 0, 15, 2)),
            ("furniture", box(1, 4, 2, 5)), ("NaNs", box(20, 20, 21, 21)), ("Mystery", box(30, 0, 31, 1)),
            ("Room", None)]


def test_roles_cope_with_messy_labels():
    assert role_of("Stairscase", DEFAULT_ROLES) == "stairs" and role_of("Lift", DEFAULT_ROLES) == "elevator"
    assert role_of("restroom.male", DEFAULT_ROLES) == "room" and role_of(" WALL ", DEFAULT_ROLES) == "obstacle"
    assert role_of("Mystery", DEFAULT_ROLES) is None
    assert parse_role_map("Gallery=corridor; Balcony = ignore") == {"gallery": "corridor", "balcony": "ignore"}
    with pytest.raises(InputError, match="ROLE_MAP"):
        parse_role_map("Gallery=dancefloor")


def test_constructed_plan_scenes_doors_walls_and_reports():
    ss = scenes_from_plan(plan(two_rooms_and_corridor()), "Type", level=0)
    kinds = sorted(s.kind for s in ss.scenes)
    assert kinds == ["corridor", "room", "room", "stairs"]
    doors = [p for p in ss.portals if p.kind == "door"]
    assert len(doors) == 2 and all(len(p.scenes) == 2 for p in doors)
    assert sorted(round(p.width, 6) for p in doors) == [1.0, 1.0]
    opening = [p for p in ss.portals if p.kind == "stairs_end"]
    assert len(opening) == 1 and opening[0].width == pytest.approx(2.0)
    room = next(s for s in ss.scenes if s.kind == "room" and s.geometry.bounds[0] < X0 + 1)
    assert room.geometry.area == pytest.approx(6 * 3.8 - 1 + 0.2 * 0.5, abs=0.2)  # furniture cut, door strip added
    text = " ".join(str(i) for i in ss.issues)
    assert "Type='Mystery'" in text and "without geometry" in text
    graph, _, _ = build_portal_graph(ss, load_profiles())
    check = check_graph(graph, ss, walls=ss.walls)
    assert check.edges_outside == [] and check.edges_crossing_walls == []
    assert check.components_per_level[0.0] == [4]


def test_plan_bad_inputs():
    with pytest.raises(InputError, match="no field 'Kind'"):
        scenes_from_plan(plan(two_rooms_and_corridor()), "Kind", level=0)
    with pytest.raises(InputError, match="LEVEL"):
        scenes_from_plan(plan(two_rooms_and_corridor()), "Type")
    with pytest.raises(InputError, match="no coordinate reference system"):
        scenes_from_plan(plan(two_rooms_and_corridor(), crs=None), "Type", level=0)
    with pytest.raises(InputError, match="no feature"):
        scenes_from_plan(FeatureSet("plan", "EPSG:32632", []), "Type", level=0)
    with pytest.raises(InputError, match="no walkable polygon"):
        scenes_from_plan(plan([("Wall", box(0, 0, 1, 1))]), "Type", level=0)
    bowtie = Polygon([(0, 0), (4, 4), (4, 0), (0, 4)])
    ss = scenes_from_plan(plan([("Room", bowtie), ("Door", box(3.9, 1, 4.1, 2))]), "Type", level=0)
    assert ss.scenes[0].geometry.is_valid and any(i.kind == "repaired_polygon" for i in ss.issues)
    assert any(i.kind == "few_portals" for i in ss.issues)


def test_geographic_plan_is_reprojected_to_utm():
    lonlat = FeatureSet("plan", "EPSG:4326", [Feature(0, box(9.99, 53.54, 9.9901, 53.5401), {"Type": "Room"})])
    ss = scenes_from_plan(lonlat, "Type", level=0)
    assert ss.frame.metric.to_epsg() == 32632
    assert ss.scenes[0].geometry.area == pytest.approx(6.6 * 11.1, rel=0.05)


@pytest.fixture(scope="module")
def hcu(data_dir):
    folder = data_dir / "ipin21data-hcu-hamburg" / "MapMaterial"
    sets = [scenes_from_plan(read_ogr(folder / f"Plan{name}.geojson"), "Type", level=lv)
            for name, lv in (("EG", 0), ("1OG", 1), ("4OG", 4))]
    ss = merge_scene_sets(sets)
    graph, extras, issues = build_portal_graph(ss, load_profiles())
    return folder, ss, graph, extras, issues


@pytest.mark.realdata
def test_hcu_graph_valid_and_levels_joined(hcu):
    folder, ss, graph, extras, issues = hcu
    check = check_graph(graph, ss, walls=ss.walls)
    assert check.edges_outside == [] and check.edges_crossing_walls == []
    assert check.portals_without_scene == [] and check.rooms_with_unreachable_doors == []
    assert {(0.0, 1.0), (1.0, 4.0)} <= check.vertical_levels
    vertical = graph.edge_level_from != graph.edge_level_to
    assert {"stairs", "elevator"} <= set(graph.edge_kind[vertical])
    g = graph.to_networkx()
    g.remove_nodes_from([n for n in list(g) if g.degree(n) == 0])
    assert nx.number_connected_components(g) == 1  # one building graph across the three floors
    # per level: 4OG is one part; parts of EG / 1OG reached only by stairs are reported
    assert len(check.components_per_level[4.0]) == 1
    split = [i for i in issues if i.kind == "level_split"]
    assert {i.message.split(":")[0] for i in split} == {"level 0", "level 1"}
    for level in (0.0, 1.0):
        sizes = check.components_per_level[level]
        assert sizes[0] >= 0.75 * sum(sizes)


@pytest.mark.realdata
def test_hcu_graph_covers_the_authors_routing_graph(hcu):
    folder, ss, graph, _, _ = hcu
    for name, level in (("EG", 0.0), ("1OG", 1.0), ("4OG", 4.0)):
        data = json.loads((folder / f"Route{name}.geojson").read_text())  # CRS84 declared, UTM 32N coordinates
        route = shapely.union_all([shape(f["geometry"]) for f in data["features"] if f["geometry"]])
        walk = shapely.union_all([s.geometry for s in ss.scenes if level in s.levels])
        assert route.difference(walk.buffer(0.5)).length < 0.02 * route.length  # their graph runs in our scenes
        ours = shapely.STRtree([e for e, lf, lt in zip(graph.edge_geometry, graph.edge_level_from,
                                                       graph.edge_level_to) if lf == lt == level])
        samples = shapely.line_interpolate_point(route, np.arange(0.0, route.length, 1.0))
        hit = np.unique(ours.query(samples, predicate="dwithin", distance=3.0)[0])
        near = len(hit) / len(samples)
        assert near > 0.6, f"{name}: only {near:.0%} of the authors' graph within 3 m of ours"


@pytest.mark.realdata
def test_imdf_units_and_openings(data_dir):
    folder = data_dir / "imdf-polymap-spbpu"
    levels = {f.attributes["id"]: f.attributes["ordinal"] for f in read_ogr(folder / "level.geojson")}
    ss = scenes_from_plan(read_ogr(folder / "unit.geojson"), "category", level_field="level_id", level_map=levels,
                          openings=read_ogr(folder / "opening.geojson"))
    assert {lv for s in ss.scenes for lv in s.levels} == {0.0, 1.0, 2.0, 3.0, 4.0, 5.0}
    assert sum(s.kind == "stairs" for s in ss.scenes) == 59 and sum(s.kind == "elevator" for s in ss.scenes) == 5
    assert len(ss.portals) >= 470 and all(p.scenes for p in ss.portals)
    graph, _, _ = build_portal_graph(ss, load_profiles())
    check = check_graph(graph, ss)
    assert check.edges_outside == [] and check.rooms_with_unreachable_doors == []
    assert {(0.0, 1.0), (1.0, 2.0), (2.0, 3.0), (3.0, 4.0), (4.0, 5.0)} <= check.vertical_levels
    assert np.all(np.isfinite(graph.edge_length)) and graph.n_edges > 5000
