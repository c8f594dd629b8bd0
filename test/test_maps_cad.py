"""CAD (DXF) import: a drawing written with ezdxf, the open-indoor plan with its control points, and the
ShanghaiTech SIST layer names."""

import json

import ezdxf
import numpy as np
import pytest
import shapely
from pyproj import Transformer
from shapely.geometry import shape

from pednav.core.errors import InputError
from pednav.core.graphs.portal import build_portal_graph
from pednav.core.graphs.validate import check_graph
from pednav.core.maps.cad import (
    DEFAULT_LAYER_ROLES,
    fit_gcps,
    layer_role,
    parse_gcps,
    parse_layer_roles,
    read_cad,
    scenes_from_cad,
)
from pednav.core.profiles import load_profiles


def write_dxf(path, wall_layer="A-WALL", units=4):
    """Two 5 × 4 m rooms (mm), 0.2 m walls drawn as double lines, a 1 m gap in the middle wall, a door arc."""
    doc = ezdxf.new("R2010")
    doc.header["$INSUNITS"] = units
    msp = doc.modelspace()

    msp.add_lwpolyline([(0, 0), (10400, 0), (10400, 4400), (0, 4400)], close=True,
                       dxfattribs={"layer": wall_layer})  # outer face
    # inner faces of both rooms, open at the 1 m door gap of the middle wall (y 1.7–2.7, x 5.1–5.3)
    for face in ([(5100, 2700), (5100, 4200), (200, 4200), (200, 200), (5100, 200), (5100, 1700)],
                 [(5300, 2700), (5300, 4200), (10200, 4200), (10200, 200), (5300, 200), (5300, 1700)],
                 [(5100, 1700), (5300, 1700)], [(5100, 2700), (5300, 2700)]):  # the last two: door jambs
        msp.add_lwpolyline(face, dxfattribs={"layer": wall_layer})
    doc.saveas(path)
    return path


def test_layer_roles_defaults_and_overrides():
    assert layer_role("A-WALL", DEFAULT_LAYER_ROLES) == "walls"
    assert layer_role("E1-RI-1F$0$A-WALL", DEFAULT_LAYER_ROLES) == "walls"
    assert layer_role("A—墙体", DEFAULT_LAYER_ROLES) == "walls"
    assert layer_role("A—门窗", DEFAULT_LAYER_ROLES) == "doors"
    assert layer_role("A-FLOR-STRS", DEFAULT_LAYER_ROLES) == "stairs"
    assert layer_role("A-FLOR-EVTR", DEFAULT_LAYER_ROLES) == "elevators"
    assert layer_role("A—楼梯、电梯、栏杆", DEFAULT_LAYER_ROLES) == "stairs"
    roles = parse_layer_roles("MUR*=walls")
    assert layer_role("mur_porteur", roles) == "walls"
    with pytest.raises(InputError, match="LAYER_ROLES"):
        parse_layer_roles("MUR*=bricks")


def test_gcp_fit_recovers_an_affine_and_a_similarity():
    truth = np.array([[0.5, -0.2, 100.0], [0.3, 0.7, -50.0]])
    src = [(0, 0), (10, 0), (0, 10), (7, 3)]
    gcps = [(s, tuple(truth[:, :2] @ s + truth[:, 2])) for s in src]
    f, rms = fit_gcps(gcps)
    assert rms < 1e-9 and f(np.array([[3.0, 4.0]]))[0] == pytest.approx(truth[:, :2] @ (3, 4) + truth[:, 2])
    f2, _ = fit_gcps([((0, 0), (1, 1)), ((1, 0), (1, 3))])  # rotate 90°, scale 2, shift
    assert f2(np.array([[0.0, 1.0]]))[0] == pytest.approx((-1.0, 1.0))
    assert parse_gcps("1,2>3,4; 5,6>7,8") == [((1, 2), (3, 4)), ((5, 6), (7, 8))]
    with pytest.raises(InputError, match="GCPS"):
        parse_gcps("1,2>3")
    with pytest.raises(InputError, match="collinear"):
        fit_gcps([((0, 0), (0, 0)), ((1, 1), (1, 1)), ((2, 2), (2, 2))])


def test_written_dxf_two_rooms_split_at_the_door_gap(tmp_path):
    entities, scale = read_cad(write_dxf(tmp_path / "plan.dxf"))
    assert scale == 0.001
    ss = scenes_from_cad(entities, scale=scale, crs="EPSG:32632")
    assert len(ss.scenes) == 2
    # 4.9 × 4.0 m less wall margins, plus its side of the 0.3 × 0.9 m door gap (the rooms meet at the portal)
    assert all(18.0 < s.geometry.area < 4.8 * 3.9 + 0.3 * 0.9 / 2 + 0.01 for s in ss.scenes)
    doors = [p for p in ss.portals if p.kind == "door"]
    assert len(doors) == 1 and len(doors[0].scenes) == 2
    assert doors[0].point.x == pytest.approx(5.2, abs=0.15) and doors[0].point.y == pytest.approx(2.2, abs=0.15)
    graph, _, _ = build_portal_graph(ss, load_profiles())
    check = check_graph(graph, ss, walls=ss.walls)
    assert check.edges_outside == [] and check.edges_crossing_walls == []


def test_dxf_bad_inputs(tmp_path):
    entities, scale = read_cad(write_dxf(tmp_path / "odd.dxf", wall_layer="Layer42"))
    with pytest.raises(InputError, match="layers found: Layer42"):
        scenes_from_cad(entities, scale=scale, crs="EPSG:32632")
    entities, scale = read_cad(write_dxf(tmp_path / "plan.dxf"))
    with pytest.raises(InputError, match="no CRS"):
        scenes_from_cad(entities, scale=scale)
    with pytest.raises(InputError, match="geographic"):
        scenes_from_cad(entities, scale=scale, crs="EPSG:4326")
    entities, scale = read_cad(write_dxf(tmp_path / "nounits.dxf", units=0))
    assert scale is None
    with pytest.raises(InputError, match="UNITS"):
        scenes_from_cad(entities, scale=scale, crs="EPSG:32632")


@pytest.mark.realdata
def test_openindoor_plan_rooms_georeferenced_like_the_expected_result(data_dir):
    folder = data_dir / "dxf-openindoor6-autocad-plan"
    entities, scale = read_cad(folder / "plan.dxf")
    assert scale == 0.01
    # SOURCE.md control points: raw lon/lat (DXF coordinates read as EPSG:27561) → true lon/lat
    raw = [((-5.4896289, 47.46861965), (3.11171115, 45.75836725)),
           ((-5.35169495, 47.4779303), (3.11118275, 45.75924865)),
           ((-5.32791985, 47.5510717), (3.11011255, 45.7591626))]
    back = Transformer.from_crs("EPSG:4326", "EPSG:27561", always_xy=True)
    ss = scenes_from_cad(entities, gcps=[(back.transform(*a), b) for a, b in raw], gcp_crs="EPSG:4326")
    assert len(ss.scenes) >= 55
    assert sum(1 for s in ss.scenes if s.name) >= 40 and any("Foyer" in (s.name or "") for s in ss.scenes)
    assert any(i.kind == "few_portals" for i in ss.issues)  # the plan has no doors: reported
    scenes, _ = ss.to_feature_sets()
    expected = json.loads((folder / "plan.geojson").read_text())
    lines = [shape(f["geometry"]) for f in expected["features"]
             if f["properties"].get("Layer") == "ABY_Zone_ZIND" and f["geometry"]]
    polys = shapely.get_parts(shapely.polygonize(shapely.get_parts(shapely.union_all(lines))))
    tree = shapely.STRtree([p.centroid for p in polys])
    utm = Transformer.from_crs("EPSG:4326", "EPSG:32631", always_xy=True)
    offsets = []
    for f in scenes.features:
        c = f.geometry.centroid
        e = polys[tree.query_nearest(c)[0]].centroid
        (ax, ay), (bx, by) = utm.transform(c.x, c.y), utm.transform(e.x, e.y)
        offsets.append(np.hypot(ax - bx, ay - by))
    assert np.median(offsets) < 0.1 and np.max(offsets) < 0.5


@pytest.mark.realdata
def test_sist_cjk_layers_and_millimetres(data_dir):
    entities, scale = read_cad(data_dir / "dxf-shanghaitech-sist-osmag" / "SIST-F1-filtered_new.dxf")
    assert scale == 0.001
    layers = {f.attributes["Layer"] for f in entities}
    assert "A—墙体" in layers and "A—门窗" in layers  # read as UTF-8, not the header's code page
    roles = {layer_role(name, DEFAULT_LAYER_ROLES) for name in layers}
    assert {"walls", "doors", "stairs"} <= roles
