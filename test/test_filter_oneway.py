"""The escalator-direction prior of the graph filter: a particle never rides a one-way edge against its motion."""

import numpy as np

from pednav.core.filter.graph_arrays import GraphArrays
from pednav.core.filter.graph_filter import GraphParticleFilter
from pednav.core.filter.params import FilterParams
from pednav.core.filter.synthetic import graph_from_lines

X0, Y0 = 500000.0, 5930000.0
WEST = 1.5 * np.pi  # azimuth of a walk towards −x


def station(oneway):
    """A level-0 hall (x 0–10), an escalator x 10–20 climbing to level 1 (two segments), a level-1 hall x 20–30;
    ``oneway`` of the escalator edge (+1: it runs up, A→B)."""
    g = graph_from_lines([[(X0, Y0), (X0 + 10, Y0)], [(X0 + 10, Y0), (X0 + 15, Y0), (X0 + 20, Y0)],
                          [(X0 + 20, Y0), (X0 + 30, Y0)]], kinds=["corridor", "stairs", "corridor"],
                         levels=[0.0, (0.0, 1.0), 1.0])
    g.edge_oneway = np.array([0, oneway, 0], dtype=np.int8)
    return g


def downward_mass(graph, seed=3, n=2000, steps=30, **params):
    """Largest share of the particles on the escalator moving down it (B→A) over a walk west (downhill) from
    the upper hall, from a start spread over the escalator's top."""
    arrays = GraphArrays.from_navgraph(graph)
    flt = GraphParticleFilter(arrays, FilterParams(**params), n, np.random.default_rng(seed))
    flt.initialise(X0 + 22.0, Y0, start_sigma=3.0)
    on_escalator = arrays.segments.edge_row == 1
    worst = 0.0
    for _ in range(steps):
        flt.propagate(0.7, WEST, np.radians(10.0))
        down = on_escalator[flt.seg] & (flt.delta < 0)
        worst = max(worst, float(down.mean()))
    return worst


def test_particles_never_ride_an_up_escalator_down():
    assert downward_mass(station(0)) > 0.2  # a two-way flight: the walk west takes it
    assert downward_mass(station(1)) == 0.0
    assert downward_mass(station(1), branch_proposal="uniform") == 0.0
    # drawn the other way (B→A runs up): oneway −1 on the reversed edge refuses the same moves
    g = station(-1)
    g.edge_geometry[1] = type(g.edge_geometry[1])(list(g.edge_geometry[1].coords)[::-1])
    g.edge_a[1], g.edge_b[1] = g.edge_b[1], g.edge_a[1]
    g.edge_level_from[1], g.edge_level_to[1] = 1.0, 0.0
    arrays = GraphArrays.from_navgraph(g)
    assert arrays.segments.oneway[arrays.segments.edge_row == 1].tolist() == [-1, -1]
    flt = GraphParticleFilter(arrays, FilterParams(), 2000, np.random.default_rng(3))
    flt.initialise(X0 + 22.0, Y0, start_sigma=3.0)
    for _ in range(30):
        flt.propagate(0.7, WEST, np.radians(10.0))
        assert not np.any((arrays.segments.edge_row[flt.seg] == 1) & (flt.delta > 0))  # A→B is downhill here


def test_the_prior_changes_nothing_without_one_way_edges():
    two_way = GraphArrays.from_navgraph(station(0))
    assert not two_way.has_oneway and not two_way.bundles.against.any() and not two_way.nodes.oneway.any()
    up = GraphArrays.from_navgraph(station(1))
    # the escalator's top (level 1) and its inner vertex refuse the way down; its foot does not
    refusing = sorted(np.round(up.nodes.xy[up.nodes.oneway, 0] - X0).tolist())
    assert refusing == [15.0, 20.0]


def test_a_lift_transfer_never_goes_against_an_escalator():
    """The barometer's level-change transfer (meant for lifts) follows an escalator's direction too."""
    def reach(graph):
        arrays = GraphArrays.from_navgraph(graph)
        conn = arrays.connectors
        x = np.round(arrays.nodes.xy[conn.node, 0] - X0).tolist()
        return {(xi, float(lv)): int(r) for xi, row in zip(x, conn.reach) for lv, r in zip(arrays.levels, row)}, \
            arrays

    two_way, arrays = reach(station(0))
    top = int(np.flatnonzero(np.round(arrays.nodes.xy[:, 0] - X0) == 20)[0])
    foot = int(np.flatnonzero(np.round(arrays.nodes.xy[:, 0] - X0) == 10)[0])
    assert two_way[(20.0, 0.0)] == foot and two_way[(10.0, 1.0)] == top
    up, _ = reach(station(1))
    assert up[(10.0, 1.0)] == top  # up the escalator: yes
    assert up[(20.0, 0.0)] == -1 and up[(15.0, 0.0)] == -1  # down it: no node to go to

    flt = GraphParticleFilter(arrays := GraphArrays.from_navgraph(station(1)), FilterParams(), 500,
                              np.random.default_rng(1))
    flt.initialise(X0 + 22.0, Y0, start_sigma=0.5)  # on the upper hall, beside the escalator's top
    x, y, lv, _ = flt._positions()
    flt.target = np.zeros(len(lv))  # the barometer says: level 0
    assert flt.transfer_vertically(x, y, lv) == 0

    flt = GraphParticleFilter(GraphArrays.from_navgraph(station(0)), FilterParams(), 500, np.random.default_rng(1))
    flt.initialise(X0 + 22.0, Y0, start_sigma=0.5)
    x, y, lv, _ = flt._positions()
    flt.target = np.zeros(len(lv))
    assert flt.transfer_vertically(x, y, lv) > 0  # a two-way flight: they go down
