"""CAD import on the real ShanghaiTech SIST F1 plan (mm, CJK layers, walls with door gaps, windows on the door
layer, no floor outline): meaningful scenes and portals, and a portal graph that passes the issue-3 checks."""

import time

import pytest
from shapely.geometry import Point

from pednav.core.graphs.portal import build_portal_graph
from pednav.core.graphs.validate import check_graph
from pednav.core.maps.cad import read_cad, scenes_from_cad
from pednav.core.profiles import load_profiles

pytestmark = pytest.mark.realdata


@pytest.fixture(scope="module")
def sist(data_dir):
    entities, scale = read_cad(data_dir / "dxf-shanghaitech-sist-osmag" / "SIST-F1-filtered_new.dxf")
    start = time.perf_counter()
    scene_set = scenes_from_cad(entities, scale=scale, crs="EPSG:32651")  # drawing frame taken as metric
    built = time.perf_counter()
    graph, _, issues = build_portal_graph(scene_set, load_profiles())
    done = time.perf_counter()
    print(f"\nSIST F1: {len(scene_set.scenes)} scenes, {len(scene_set.portals)} portals, {len(graph.edge_id)} edges; "
          f"import {built - start:.1f} s, graph {done - built:.1f} s")
    return scene_set, graph, issues


def test_sist_scenes_are_rooms_and_corridors_not_one_region(sist):
    scene_set, _, _ = sist
    areas = sorted(s.geometry.area for s in scene_set.scenes)
    total = sum(areas)
    assert 80 <= len(areas) <= 400  # a multi-wing teaching building: tens of rooms per wing
    assert 4000 < total < 8000  # m²: the floor within the walls (footprint about 7 300 m²)
    assert areas[-1] < 0.35 * total  # the entrance hall is the largest scene, not the whole floor
    assert sum(1 for a in areas if 8 <= a <= 150) >= 50  # offices, labs, classrooms
    kinds = {s.kind for s in scene_set.scenes}
    assert {"room", "corridor"} <= kinds
    # the outside does not leak in: open ground between the wings and south of the south wing is in no scene
    for x, y in ((1400.0, 80.0), (1390.0, 100.0), (1450.0, 5.0)):
        assert not any(s.geometry.covers(Point(x, y)) for s in scene_set.scenes)
    walls = scene_set.walls[0.0].buffer(-0.01)
    assert all(s.geometry.intersection(walls).area < 1e-3 for s in scene_set.scenes)


def test_sist_portals_open_between_scenes(sist):
    scene_set, _, _ = sist
    index = scene_set.scene_index()
    doors = [p for p in scene_set.portals if p.kind == "door"]
    assert len(doors) >= 100
    assert all(len(p.scenes) >= 2 for p in doors)
    assert all(index[sid].geometry.distance(p.point) <= 0.004 for p in scene_set.portals for sid in p.scenes)
    assert all(p.width > 0.3 for p in doors)
    # most door openings are door-sized (0.6–2 m); a few necks are long seams inside open space
    assert sum(1 for p in doors if 0.6 <= p.width <= 2.0) >= 0.6 * len(doors)


def test_sist_portal_graph_passes_the_checks(sist):
    scene_set, graph, issues = sist
    assert len(graph.edge_id) > 1000
    check = check_graph(graph, scene_set, walls=scene_set.walls)
    assert check.edges_outside == []
    assert check.edges_crossing_walls == []
    assert check.portals_without_scene == []
    assert check.rooms_with_unreachable_doors == []
    assert not [i for i in issues if i.kind == "no_route_in_scene"]
    # the wings joined by the entrance hall form one component; the separate north building another
    sizes = check.components_per_level[0.0]
    assert sizes[0] >= 0.5 * sum(sizes)
