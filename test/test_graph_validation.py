"""Graph and scene layers are validated on load (issue 21): each defect is an InputError naming the
feature and field, or a documented repair (reprojection) with its count."""

import numpy as np
import pytest
from pyproj import Transformer
from shapely.geometry import LineString, Point, box

from pednav.core.errors import InputError
from pednav.core.feature_sets import Feature, FeatureSet
from pednav.core.graphs.navgraph import NavGraph
from pednav.core.maps.scenes import scene_set_from_features

UTM = "EPSG:25832"
X0, Y0 = 566000.0, 5932000.0
TO_WGS84 = Transformer.from_crs(UTM, "EPSG:4326", always_xy=True)


def _edges(**changes):
    """Two edges 1-2-3 (10 m, 5 m) in UTM; ``changes`` = {attribute: (edge index, value)}."""
    rows = [{"id": 1, "node_a": 1, "node_b": 2, "length": 10.0, "level_from": 0.0, "level_to": 0.0,
             "cost_walk": 10.0},
            {"id": 2, "node_a": 2, "node_b": 3, "length": 5.0, "level_from": 0.0, "level_to": 0.0,
             "cost_walk": 5.0}]
    for name, (j, value) in changes.items():
        rows[j][name] = value
    lines = [LineString([(X0, Y0), (X0 + 10, Y0)]), LineString([(X0 + 10, Y0), (X0 + 10, Y0 + 5)])]
    return FeatureSet("edges", UTM, [Feature(10 + j, g, r) for j, (g, r) in enumerate(zip(lines, rows))])


def _nodes(crs=UTM, ids=(1, 2, 3)):
    pts = [(X0, Y0), (X0 + 10, Y0), (X0 + 10, Y0 + 5)]
    if crs != UTM:
        pts = [TO_WGS84.transform(x, y) for x, y in pts]
    return FeatureSet("nodes", crs, [Feature(20 + i, Point(p), {"node_id": n, "level": 0.0, "kind": "door"})
                                     for i, (n, p) in enumerate(zip(ids, pts))])


def test_a_sound_graph_loads():
    g = NavGraph.from_edge_features(_edges(), _nodes())
    assert list(g.node_id) == [1, 2, 3] and np.allclose(g.edge_length, [10, 5])


@pytest.mark.parametrize("field, value, message", [
    ("node_a", None, "node id is NULL"),  # was silently node −1 (a replay went 11.46 m instead of 1.63 m)
    ("node_b", "two", "'two' is not an integer node id"),
    ("node_b", 2.5, "2.5 is not an integer node id"),
    ("length", -3.0, "-3.0 is not a finite length ≥ 0 m"),
    ("length", float("inf"), "inf is not a finite length ≥ 0 m"),
    ("cost_walk", -1.0, "-1.0 is not a cost ≥ 0"),  # was used as is: another route
    ("level_to", "first", "'first' is not a finite number"),
    ("sigma_pos", 0.0, "0.0 is not a σ > 0"),
])
def test_bad_edge_attribute_is_an_input_error_naming_feature_and_field(field, value, message):
    with pytest.raises(InputError, match=message) as err:
        NavGraph.from_edge_features(_edges(**{field: (1, value)}))
    assert (err.value.feature, err.value.field, err.value.source) == (11, field, "edges")


def test_null_cost_means_impassable():
    g = NavGraph.from_edge_features(_edges(cost_walk=(1, None)))
    assert np.isnan(g.edge_cost["walk"][1]) and not g.to_networkx("walk").has_edge(2, 3)


def test_zero_length_edge_is_refused():
    edges = _edges()
    edges.features[0].geometry = LineString([(X0, Y0), (X0, Y0)])
    with pytest.raises(InputError, match="edge geometry has length 0 m") as err:
        NavGraph.from_edge_features(edges)
    assert err.value.feature == 10


def test_a_lift_between_stacked_doors_may_be_0_m_long_in_plan():
    """A vertical edge whose two ends are above one another (an OSM elevator node on two levels)."""
    edges = _edges(level_to=(1, 1.0), length=(1, 0.0))
    edges.features[1].geometry = LineString([(X0 + 10, Y0), (X0 + 10, Y0)])
    g = NavGraph.from_edge_features(edges)
    assert g.edge_length[1] == 0.0 and set(g.node_level) == {0.0, 1.0}


def test_edge_node_missing_from_the_node_layer():
    with pytest.raises(InputError, match="node 3 is not in node layer 'nodes'") as err:
        NavGraph.from_edge_features(_edges(), _nodes(ids=(1, 2, 4)))
    assert (err.value.feature, err.value.field) == (11, "node_b")


def test_node_id_used_twice_or_null():
    with pytest.raises(InputError, match="node id 2 is used twice") as err:
        NavGraph.from_edge_features(_edges(), _nodes(ids=(1, 2, 2)))
    assert err.value.feature == 22
    nodes = _nodes()
    nodes.features[0].attributes["node_id"] = None
    with pytest.raises(InputError, match="node id is NULL"):
        NavGraph.from_edge_features(_edges(), nodes)


def test_node_level_not_a_number():
    nodes = _nodes()
    nodes.features[1].attributes["level"] = "EG"
    with pytest.raises(InputError, match="'EG' is not a finite number") as err:
        NavGraph.from_edge_features(_edges(), nodes)
    assert (err.value.feature, err.value.field) == (21, "level")


def test_nodes_in_another_crs_are_reprojected_to_the_edges_crs():
    """Was: node positions in degrees in a UTM graph."""
    nodes = _nodes(crs="EPSG:4326")
    g = NavGraph.from_edge_features(_edges(), nodes)
    assert g.crs == UTM
    np.testing.assert_allclose(g.node_xy, [(X0, Y0), (X0 + 10, Y0), (X0 + 10, Y0 + 5)], atol=1e-3)
    assert nodes.crs == "EPSG:4326" and nodes.features[0].geometry.x < 180  # the caller's layer is untouched


def _scene_layers(portal_crs, level=0.0):
    scenes = FeatureSet("scenes", UTM, [
        Feature(1, box(X0, Y0, X0 + 10, Y0 + 4), {"scene_id": "a", "kind": "room", "level": "0", "indoor": True}),
        Feature(2, box(X0 + 10, Y0, X0 + 20, Y0 + 4), {"scene_id": "b", "kind": "corridor", "level": "0",
                                                        "indoor": True})])
    xy = (X0 + 10, Y0 + 2)
    if portal_crs != UTM:
        xy = TO_WGS84.transform(*xy)
    portals = FeatureSet("portals", portal_crs, [Feature(1, Point(xy), {"portal_id": "d1", "kind": "door",
                                                                        "level": level, "scenes": "a;b"})])
    return scenes, portals


def test_portals_in_another_crs_are_reprojected_with_an_issue():
    """Was: WGS 84 portal coordinates read as UTM metres (a nodes layer labelled UTM holding degrees)."""
    ss = scene_set_from_features(*_scene_layers("EPSG:4326"))
    (portal,) = ss.portals
    metric = ss.frame.metric
    expected = Transformer.from_crs(UTM, metric, always_xy=True).transform(X0 + 10, Y0 + 2)
    assert portal.point.distance(Point(expected)) < 1e-3
    assert [i.kind for i in ss.issues if i.kind == "reprojected"] == ["reprojected"]
    assert "1 portal(s) reprojected" in str(ss.issues[0])


def test_portal_level_not_a_number():
    with pytest.raises(InputError, match="level 'EG' is not a number") as err:
        scene_set_from_features(*_scene_layers(UTM, level="EG"))
    assert (err.value.source, err.value.feature) == ("portals", 1)
