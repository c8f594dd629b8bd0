"""Centerline and mesh baselines on constructed scenes: same schema, inside the scenes, known shapes."""

import networkx as nx
import numpy as np
import pytest
from shapely.geometry import Point, Polygon, box

from pednav.core.crs import LocalFrame
from pednav.core.errors import InputError
from pednav.core.graphs.centerline import build_centerline_graph, skeleton
from pednav.core.graphs.mesh import build_mesh_graph, grid_points
from pednav.core.graphs.navgraph import EDGE_FIELDS, NavGraph
from pednav.core.graphs.portal import build_portal_graph
from pednav.core.graphs.validate import check_graph
from pednav.core.maps.scenes import Portal, Scene, SceneSet
from pednav.core.profiles import load_profiles

FRAME = LocalFrame.for_data("EPSG:32632", [500000.0], [5000000.0])
PROFILES = load_profiles()


def corridor_and_room():
    corridor = Polygon([(0, 0), (20, 0), (20, 20), (18, 20), (18, 2), (0, 2)])  # an L, 2 m wide
    room = box(4, 2, 10, 8)
    scenes = [Scene("C", "corridor", frozenset({0.0}), True, corridor),
              Scene("R", "room", frozenset({0.0}), True, room)]
    portals = [Portal("a", "corridor_end", 0.0, Point(0, 1), ["C"]),
               Portal("b", "corridor_end", 0.0, Point(19, 20), ["C"]),
               Portal("d", "door", 0.0, Point(7, 2), ["C", "R"])]
    return SceneSet(FRAME, scenes, portals)


def test_skeleton_of_a_corridor_runs_along_its_middle():
    g = skeleton(box(0, 0, 20, 2), 0.25, 1.0)
    pts = np.array(list(g.nodes))
    assert np.all(np.abs(pts[:, 1] - 1.0) < 0.05)  # on the mid-line y = 1
    assert pts[:, 0].max() - pts[:, 0].min() > 16


@pytest.mark.parametrize("builder", ["centerline", "square", "hex"])
def test_baselines_stay_inside_and_join_all_portals(builder):
    ss = corridor_and_room()
    if builder == "centerline":
        graph, extras, _ = build_centerline_graph(ss, PROFILES)
    else:
        graph, extras, _ = build_mesh_graph(ss, PROFILES, 1.0, builder)
    check = check_graph(graph, ss)
    assert check.edges_outside == []
    g = graph.to_networkx()
    portal_nodes = [int(n) for n, r in zip(graph.node_id, graph.node_ref) if r in ("a", "b", "d")]
    assert all(nx.has_path(g, portal_nodes[0], n) for n in portal_nodes[1:])
    back = NavGraph.from_edge_features(graph.edge_features(), graph.node_features())
    assert set(EDGE_FIELDS) <= set(graph.edge_features().features[0].attributes)
    assert back.n_edges == graph.n_edges
    # routes are longer than the portal graph's optimum but not absurdly so
    portal, _, _ = build_portal_graph(ss, PROFILES)
    ref = {r: int(n) for n, r in zip(graph.node_id, graph.node_ref)}
    pref = {r: int(n) for n, r in zip(portal.node_id, portal.node_ref)}
    best = nx.shortest_path_length(portal.to_networkx(), pref["a"], pref["b"], weight="weight")
    here = nx.shortest_path_length(g, ref["a"], ref["b"], weight="weight")
    assert best - 1e-9 <= here <= 1.35 * best


def test_grids_have_the_expected_spacing_and_bad_parameters_fail():
    sq = grid_points((0, 0, 10, 10), 1.0, "square")
    assert len(sq) == 100 and tuple(sq[0]) == (0.5, 0.5)
    hx = grid_points((0, 0, 10, 10), 1.0, "hex")
    d = np.sort(np.hypot(*(hx[1:] - hx[0]).T))
    assert d[0] == pytest.approx(1.0)
    with pytest.raises(InputError, match="CELL_SIZE"):
        build_mesh_graph(corridor_and_room(), PROFILES, 0.0)
    with pytest.raises(InputError, match="SHAPE"):
        build_mesh_graph(corridor_and_room(), PROFILES, 1.0, "triangle")
