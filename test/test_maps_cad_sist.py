"""CAD import of plans without an outline whose facades have windows and entrances: a constructed one, and the real
ShanghaiTech SIST F1 plan (mm, CJK layers, walls with door gaps, windows on the door layer): meaningful scenes and
portals, and a portal graph that passes the issue-3 checks."""

import time

import ezdxf
import pytest
import shapely
from shapely.geometry import Point

from pednav.core.graphs.portal import build_portal_graph
from pednav.core.graphs.validate import check_graph
from pednav.core.maps.cad import read_cad, scenes_from_cad
from pednav.core.profiles import load_profiles


def test_facade_with_window_and_entrance_keeps_the_outside_out(tmp_path):
    """Two 5 × 4 m rooms (0.2 m walls, mm) with a 1 m door between them; the south facade has a 3 m window drawn on
    the door layer in room A and a 1 m entrance gap in room B."""
    doc = ezdxf.new("R2010")
    doc.header["$INSUNITS"] = 4
    msp = doc.modelspace()
    wall = {"layer": "A-WALL"}
    for face in ([(2000, 0), (0, 0), (0, 4400), (10400, 4400), (10400, 0), (8000, 0)], [(7000, 0), (5000, 0)],
                 [(5100, 2700), (5100, 4200), (200, 4200), (200, 200), (2000, 200)], [(5000, 200), (5100, 200),
                  (5100, 1700)], [(5300, 2700), (5300, 4200), (10200, 4200), (10200, 200), (8000, 200)],
                 [(7000, 200), (5300, 200), (5300, 1700)], [(5100, 1700), (5300, 1700)],
                 [(5100, 2700), (5300, 2700)], [(2000, 0), (2000, 200)], [(5000, 0), (5000, 200)],
                 [(7000, 0), (7000, 200)], [(8000, 0), (8000, 200)]):
        msp.add_lwpolyline(face, dxfattribs=wall)
    for y in (0, 100, 200):  # the window: three glazing lines across the 3 m gap, on the door/window layer
        msp.add_line((2000, y), (5000, y), dxfattribs={"layer": "A-DOOR"})
    doc.saveas(tmp_path / "facade.dxf")
    entities, scale = read_cad(tmp_path / "facade.dxf")
    ss = scenes_from_cad(entities, scale=scale, crs="EPSG:32632")
    assert len(ss.scenes) == 2
    room_a, room_b = sorted(ss.scenes, key=lambda s: s.geometry.centroid.x)
    inside = shapely.box(0, 0.25, 10.4, 4.4)  # north of the facade's inner face (+ 5 cm wall margin)
    for room in (room_a, room_b):  # each within its room, plus its side of the door gap
        assert 18.0 < room.geometry.intersection(inside).area < 4.8 * 3.9 + 0.3 * 0.9 / 2 + 0.01
    assert room_a.geometry.bounds[1] >= 0.25 - 1e-6  # the window is a wall: room A stops at the facade's inner face
    threshold = room_b.geometry.difference(inside)  # room B takes the entrance gap, up to the facade line
    assert threshold.area == pytest.approx(0.9 * 0.25, abs=0.03)
    assert 6.95 < threshold.bounds[0] < threshold.bounds[2] < 8.05 and threshold.bounds[1] < 0.01
    doors = [p for p in ss.portals if p.kind == "door"]
    assert len(doors) == 1 and doors[0].point.distance(Point(5.2, 2.2)) < 0.15
    entrances = [p for p in ss.portals if p.kind == "building_entrance"]  # the 1 m gap; the window is no entrance
    assert len(entrances) == 1 and entrances[0].scenes == [room_b.scene_id]
    assert entrances[0].point.distance(Point(7.5, 0.0)) < 0.01 and entrances[0].width == pytest.approx(0.9, abs=0.05)
    graph, _, _ = build_portal_graph(ss, load_profiles())
    check = check_graph(graph, ss, walls=ss.walls)
    assert check.edges_outside == [] and check.edges_crossing_walls == []


def lab_floor(tmp_path):
    """Two 6 × 5 m labs (mm, single-line walls) under a 3 m corridor. The partition between them stops at a 0.6 m
    column (x 5.7–6.3, y 4.7–5.3) drawn on an unmapped layer, like SIST's AUDIT_* columns; lab A opens onto the
    corridor by a 1.8 m door gap beside the column (x 3.9–5.7), lab B by a 1 m one (x 7.5–8.5). Without the
    column the corridor wall's gap is 2.4 m, wider than a door: lab A and the corridor were one scene. The facade
    has a 1 m gap at the corridor's west end (x 0, y 6–7)."""
    doc = ezdxf.new("R2010")
    doc.header["$INSUNITS"] = 4
    msp = doc.modelspace()
    wall = {"layer": "A-WALL"}
    msp.add_lwpolyline([(0, 7000), (0, 8000), (12000, 8000), (12000, 0), (0, 0), (0, 6000)], dxfattribs=wall)
    for line in ([(6000, 0), (6000, 4700)], [(0, 5000), (3900, 5000)], [(6300, 5000), (7500, 5000)],
                 [(8500, 5000), (12000, 5000)]):
        msp.add_lwpolyline(line, dxfattribs=wall)
    corners = [(5700, 4700), (6300, 4700), (6300, 5300), (5700, 5300)]
    for a, b in zip(corners, corners[1:] + corners[:1]):
        msp.add_line(a, b, dxfattribs={"layer": "AUDIT_D_1"})
    doc.saveas(tmp_path / "labs.dxf")
    return read_cad(tmp_path / "labs.dxf")


def test_a_column_on_an_unmapped_layer_closes_the_wall_and_labs_stay_apart_from_the_corridor(tmp_path):
    entities, scale = lab_floor(tmp_path)
    ss = scenes_from_cad(entities, scale=scale, crs="EPSG:32632")

    def scene_at(x, y):
        return [s.scene_id for s in ss.scenes if s.geometry.covers(Point(x, y))]

    lab_a, lab_b, corridor = scene_at(3, 2.5), scene_at(9, 2.5), scene_at(6, 6.5)
    assert len(lab_a) == len(lab_b) == len(corridor) == 1 and len({*lab_a, *lab_b, *corridor}) == 3
    assert len(ss.scenes) == 3
    assert any(i.kind == "wall_fragments" and i.message.startswith("4 ") for i in ss.issues)  # the column's sides
    doors = {}
    for p in ss.portals:
        if p.kind == "door":
            doors.setdefault(tuple(sorted(p.scenes)), []).append(p.point.x)
    assert set(doors) == {tuple(sorted(lab_a + corridor)), tuple(sorted(lab_b + corridor))}
    assert all(3.9 < x < 5.7 for x in doors[tuple(sorted(lab_a + corridor))])  # in the door gaps
    assert all(7.5 < x < 8.5 for x in doors[tuple(sorted(lab_b + corridor))])
    graph, _, _ = build_portal_graph(ss, load_profiles())
    check = check_graph(graph, ss, walls=ss.walls)
    assert check.edges_outside == [] and check.edges_crossing_walls == []


def test_facade_gaps_are_building_entrances_on_the_ground_level_only(tmp_path):
    entities, scale = lab_floor(tmp_path)
    ground = scenes_from_cad(entities, scale=scale, crs="EPSG:32632")
    upper = scenes_from_cad(entities, scale=scale, crs="EPSG:32632", level=2.0)
    forced = scenes_from_cad(entities, scale=scale, crs="EPSG:32632", level=2.0, entrances=True)
    entrance = [p for p in ground.portals if p.kind == "building_entrance"]
    assert len(entrance) == 1 and entrance[0].point.distance(Point(0.0, 6.5)) < 0.1
    assert not [p for p in upper.portals if p.kind == "building_entrance"]
    gaps = [i.message for i in upper.issues if i.kind == "facade_gaps"]
    assert len(gaps) == 1 and gaps[0].startswith("1 gap(s) in the facade on level 2")
    assert sum(p.kind == "building_entrance" for p in forced.portals) == 1


def test_importcad_entrances_parameter(run_alg, tmp_path):
    lab_floor(tmp_path)
    counts = []
    for choice in (0, 1, 2):  # ground level only (default), yes, no
        out = run_alg("importcad", {"INPUT": str(tmp_path / "labs.dxf"), "CRS": "EPSG:32632", "LEVEL": 2,
                                    "ENTRANCES": choice, "OUTPUT_SCENES": "TEMPORARY_OUTPUT",
                                    "OUTPUT_PORTALS": "TEMPORARY_OUTPUT"})
        counts.append(sum(f["kind"] == "building_entrance" for f in out["OUTPUT_PORTALS"].getFeatures()))
    assert counts == [0, 1, 0]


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


@pytest.mark.realdata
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


@pytest.mark.realdata
def test_sist_portals_open_between_scenes_and_to_the_outside(sist):
    scene_set, _, _ = sist
    index = scene_set.scene_index()
    doors = [p for p in scene_set.portals if p.kind == "door"]
    assert len(doors) >= 100
    assert all(len(p.scenes) >= 2 for p in doors)
    assert all(index[sid].geometry.distance(p.point) <= 0.004 for p in scene_set.portals for sid in p.scenes)
    assert all(p.width > 0.3 for p in doors)
    entrances = [p for p in scene_set.portals if p.kind == "building_entrance"]
    assert 10 <= len(entrances) <= 80 and all(len(p.scenes) == 1 for p in entrances)
    # most door openings are door-sized (0.6–2 m); a few necks are long seams inside open space
    assert sum(1 for p in doors if 0.6 <= p.width <= 2.0) >= 0.6 * len(doors)


@pytest.mark.realdata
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


@pytest.mark.realdata
@pytest.mark.parametrize("floor", [2, 3, 4, 5])
def test_sist_upper_floors_have_no_lab_and_corridor_hall_nor_entrances(data_dir, floor):
    """SIST F2–F5 (same repository and commit as F1, cad2osm/data/SIST/dxf/manual_filter/; not in the shared data
    yet: skipped without them). Before the wall fragments, F2 had a 1 177 m² "hall" of three labs and their
    corridor, and 11 building entrances."""
    path = data_dir / "dxf-shanghaitech-sist-osmag" / f"SIST-F{floor}-filtered_new.dxf"
    if not path.exists():
        pytest.skip(f"{path.name} is not in the shared data")
    entities, scale = read_cad(path)
    ss = scenes_from_cad(entities, scale=scale, crs="EPSG:32651", level=floor - 1.0)
    areas = sorted(s.geometry.area for s in ss.scenes)
    assert areas[-1] < 0.25 * sum(areas)
    assert not [p for p in ss.portals if p.kind == "building_entrance"]
    assert any(i.kind == "facade_gaps" for i in ss.issues)
