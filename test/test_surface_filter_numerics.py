"""Surface filter over long walks: never a NaN weight (issue 21)."""

import numpy as np
import pytest
from shapely.geometry import LineString, box

from pednav.core.filter.params import FilterParams
from pednav.core.filter.surface_filter import SurfaceParticleFilter, walkable_by_level
from pednav.core.pdr import run_pdr
from pednav.core.simulate import RoutePart, SimParams, simulate_walk
from pednav.core.traces.model import Steps

X0, Y0 = 566000.0, 5932000.0
UTM = "EPSG:32632"


def _assert_finite(out):
    for name, arr in out.items():
        if arr.dtype.kind == "f":
            assert np.isfinite(arr).all(), f"{name}: first non-finite at step {np.argmin(np.isfinite(arr))}"


def test_particles_killed_earlier_do_not_keep_the_cloud_alive():
    """Some particles cross the wall into the next room (killed, weight 0, kept until a resampling), the
    rest hit the wall one step later: only dead particles are left, walking freely in the next room.
    That is a vanishing (recovery), not NaN weights."""
    n = 12
    steps = Steps(t=np.arange(n, dtype=float), length=np.ones(n), frequency=np.full(n, 2.0),
                  heading=np.full(n, np.pi / 2), height=np.full(n, np.nan), level_change=np.zeros(n))
    levels = walkable_by_level({0.0: box(0, 0, 10, 10).union(box(10.5, 0, 30, 10))}, UTM)
    flt = SurfaceParticleFilter(levels, FilterParams(surface_heading_offset_deg=0.0, sigma_k_init=0.01), 200,
                                np.random.default_rng(0))
    out = flt.run(steps, (5.0, 5.0), 0.0)
    _assert_finite(out)
    assert out["recovered"].sum() == 1


@pytest.fixture(scope="module")
def hour_walk():
    """40 laps (66 min, ~7000 steps) of a 40 m × 20 m corridor ring 1 m wide, rooms behind 0.1 m walls."""
    ring = [(X0, Y0), (X0 + 40, Y0), (X0 + 40, Y0 + 20), (X0, Y0 + 20), (X0, Y0)]
    trace = simulate_walk([RoutePart(LineString(ring * 40), 0, True)], SimParams(rate=50.0), seed=1, crs=UTM)
    steps = run_pdr(trace)
    corridor = LineString(ring).buffer(0.5, join_style=2)
    g = 0.6
    rooms = [box(X0 + g, Y0 + g, X0 + 19.8, Y0 + 20 - g), box(X0 + 20.2, Y0 + g, X0 + 40 - g, Y0 + 20 - g),
             box(X0 - 10, Y0 - 10, X0 + 50, Y0 - g)]
    return trace, steps, walkable_by_level({0.0: corridor.union(rooms[0]).union(rooms[1]).union(rooms[2])}, UTM)


def test_hour_long_walk_with_walkable_stays_finite(hour_walk):
    """Before the fix seed 5 ended in NaN weights at step 129 (then the mean position was NaN)."""
    trace, steps, levels = hour_walk
    assert trace.time_span()[1] > 3600 and len(steps) > 6000
    for seed in (3, 5):
        out = SurfaceParticleFilter(levels, FilterParams(), 50, np.random.default_rng(seed)).run(
            steps, (X0, Y0), 0.0)
        _assert_finite(out)
        assert out["recovered"].any()  # the ring is narrow: the cloud vanishes now and then and is re-spread


def test_hour_long_walk_on_the_graph_stays_finite(hour_walk):
    """The graph filter on the same hour: every per-step output finite, recoveries included (issue 21)."""
    from pednav.core.filter.graph_arrays import GraphArrays
    from pednav.core.filter.graph_filter import GraphParticleFilter
    from pednav.core.filter.synthetic import graph_from_lines

    _, steps, _ = hour_walk
    ring = [(X0, Y0), (X0 + 40, Y0), (X0 + 40, Y0 + 20), (X0, Y0 + 20), (X0, Y0)]
    graph = graph_from_lines([ring[i:i + 2] for i in range(4)], crs=UTM)
    for seed in (3, 5):
        flt = GraphParticleFilter(GraphArrays.from_navgraph(graph), FilterParams(), 50, np.random.default_rng(seed))
        out = flt.run(steps, (X0, Y0), 0.0)
        _assert_finite(out)
        assert np.isfinite(out["cloud_w"]).all() and np.isfinite(out["cloud_xy"]).all()


def test_a_self_intersecting_walkable_polygon_is_repaired_and_named():
    """Issue 15: a bow-tie WALKABLE polygon gave a GEOS TopologyException traceback."""
    from shapely.geometry import Polygon

    from pednav.core.feature_sets import Feature, FeatureSet

    bowtie = Polygon([(X0, Y0), (X0 + 10, Y0 + 10), (X0 + 10, Y0), (X0, Y0 + 10)])
    layer = FeatureSet("walkable", UTM, [Feature(7, bowtie, {"level": 0}), Feature(8, box(X0, Y0, X0 + 4, Y0 + 2),
                                                                                   {"level": 0}),
                                         Feature(9, None, {"level": 0})])
    import logging

    from pednav.core.log import get_logger

    records = []
    handler = logging.Handler()
    handler.emit = lambda record: records.append(record.getMessage())
    get_logger().addHandler(handler)
    try:
        levels = walkable_by_level(layer, UTM)
    finally:
        get_logger().removeHandler(handler)
    assert levels[0.0].area.area == pytest.approx(50.0 + 8.0 - 2.0)  # the bow-tie's two triangles ∪ the box
    text = "\n".join(records)
    assert "1 invalid one(s) repaired (make_valid): 7" in text and "without a polygon skipped: 9" in text


def test_a_recovery_at_a_level_change_keeps_the_change():
    """HCU seed 7: the cloud vanished at the step of the 1OG → 4OG lift ride and was re-spread on the old
    floor (98 steps on a wrong floor instead of 28)."""
    n = 8
    length = np.array([0.5, 0.5, 0.5, 0.5, 20.0, 0.5, 0.5, 0.5])  # step 4 jumps through the east wall
    change = np.zeros(n)
    change[4] = 1
    steps = Steps(t=np.arange(n, dtype=float), length=length, frequency=np.full(n, 2.0),
                  heading=np.full(n, np.pi / 2), height=np.full(n, np.nan), level_change=change)
    room = box(X0, Y0, X0 + 10, Y0 + 10)
    levels = walkable_by_level({0.0: room, 1.0: room}, UTM)
    params = FilterParams(surface_heading_offset_deg=0.0)
    out = SurfaceParticleFilter(levels, params, 100, np.random.default_rng(0)).run(steps, (X0 + 3, Y0 + 5), 0.0)
    assert out["recovered"][4] and not out["recovered"][:4].any()
    assert np.all(out["level"][:4] == 0.0) and np.all(out["level"][4:] == 1.0)
