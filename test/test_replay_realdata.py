"""The replay on real walks: HCU Zero2four on the portal graph built from its floor plans, and the
Microsoft site1 traces on the centerline graph of the mall's walkable area."""

import sys
from pathlib import Path

import numpy as np
import pytest

pytestmark = pytest.mark.realdata
BENCH = Path(__file__).resolve().parent.parent / "bench"


@pytest.fixture(scope="module")
def realdata(data_dir):
    sys.path.insert(0, str(BENCH))
    try:
        import replay_realdata
    finally:
        sys.path.remove(str(BENCH))
    return replay_realdata


@pytest.fixture(scope="module")
def hcu(realdata):
    from pednav.core.pdr import run_pdr
    from pednav.core.traces import load_trace

    try:
        scenes = realdata.hcu_scenes()
    except ImportError as exc:
        pytest.skip(f"plan importer not available: {exc}")
    graph = realdata.build_graph("portal", scenes)
    trace = load_trace(realdata.HCU / "SensorLog" / "Zero2fourExperiment",
                       reference=realdata.HCU / "GroundTruthZero2Four.csv")
    return graph, scenes, trace, run_pdr(trace, 1.75, None)


def test_hcu_graph_filter_beats_pdr_and_follows_the_floors(hcu, realdata):
    from pednav.core.replay import ReplayConfig, run_replay

    graph, scenes, trace, steps = hcu
    r = run_replay(trace, graph, ReplayConfig(seed=1, model="graph"), steps=steps,
                   walkable=realdata.walkable_of(scenes))
    g, pdr = r.stats["graph"], r.stats["pdr"]
    assert g["n"] > 170
    # one seed's mean ranges from 3.1 to 5.1 m (seeds 1-10, mean 3.84 m, PDR 7.51 m): judged on three seeds
    others = [run_replay(trace, graph, ReplayConfig(seed=seed), steps=steps).stats["graph"] for seed in (2, 3)]
    mean = np.mean([s["mean"] for s in [g, *others]])
    p75 = np.mean([s["p75"] for s in [g, *others]])
    assert mean < 0.6 * pdr["mean"] and p75 < 0.65 * pdr["p75"]
    assert mean < 4.5
    # floors: EG, then 1OG after the stairs, then 4OG after the lift, as the barometer says
    assert r.level[0] == 0 and r.level[-1] == 4
    assert set(np.unique(r.level)) == {0.0, 1.0, 4.0}
    # the dense ground truth takes the floor of the last waypoint, which lags the stairs: the "wrong
    # floor" steps lie between the barometric change and the 1OG waypoint, but for at most 3 steps
    # (leaving the lift before the particles have all been moved up)
    waypoints = trace.meta["waypoints"]
    t_1og = waypoints.t[np.flatnonzero(waypoints.level == 1)[0]]
    t_change = r.t[np.flatnonzero(steps.level_change)[0]]
    wrong = r.t[np.abs(r.level - r.reference_level) > 0.5]
    assert np.count_nonzero((wrong < t_change - 1e-6) | (wrong >= t_1og)) <= 3
    assert r.stats["surface"]["n"] == g["n"]


def test_hcu_portal_graph_reaches_the_walk(hcu):
    """The walk is near the portal graph of its floor: the start, in the dead end of the EG hall, was 6.8 m
    from every portal link before the interior nodes; the waypoints include both ends of the stairs."""
    import shapely

    graph, _, trace, _ = hcu
    ref, waypoints = trace.reference, trace.meta["waypoints"]
    geoms = np.asarray(graph.edge_geometry, dtype=object)
    flat = graph.edge_level_from == graph.edge_level_to

    def distance(x, y, level):
        return shapely.distance(geoms[flat & (graph.edge_level_from == level)], shapely.Point(x, y)).min()

    assert distance(ref.x[0], ref.y[0], 0.0) <= 4.5
    assert max(distance(x, y, lv) for x, y, lv in zip(waypoints.x, waypoints.y, waypoints.level)) < 3.0


def test_hcu_mesh_graph_beats_pdr(hcu, realdata):
    from pednav.core.replay import ReplayConfig, run_replay

    _, scenes, trace, steps = hcu
    mesh = realdata.build_graph("mesh", scenes)
    r = run_replay(trace, mesh, ReplayConfig(seed=1), steps=steps)
    g, pdr = r.stats["graph"], r.stats["pdr"]
    assert g["mean"] < 0.75 * pdr["mean"] and r.level[-1] == 4


def test_hcu_landmarks_and_determinism(hcu):
    from pednav.core.replay import ReplayConfig, run_replay

    graph, _, trace, steps = hcu
    waypoints = trace.meta["waypoints"]
    a = run_replay(trace, graph, ReplayConfig(seed=5), reference=waypoints, steps=steps)
    b = run_replay(trace, graph, ReplayConfig(seed=5), reference=waypoints, steps=steps)
    np.testing.assert_array_equal(a.x, b.x)
    assert a.stats["graph"]["n"] >= 6  # landmarks inside the stepping time
    assert a.stats["graph"]["mean"] < a.stats["pdr"]["mean"]


def test_microsoft_site1_mall(realdata):
    """Both traces on the mall: the graph filter on the centerline graph of the walkable area (the map has no
    doors: no portal graph) and the surface filter stay close to the waypoints."""
    from pednav.core.pdr import run_pdr
    from pednav.core.replay import ReplayConfig, run_replay
    from pednav.core.traces import load_trace

    frame, walk = realdata.ms_walkable()
    graph = realdata.build_graph("centerline", realdata.ms_scenes())
    if graph is None:
        pytest.skip("no centerline graph builder yet")
    means = []
    for path in sorted((realdata.MS / "path_data_files").glob("*.txt")):
        trace = load_trace(path)
        steps = run_pdr(trace, 1.75, None)
        r = run_replay(trace, graph, ReplayConfig(seed=2, model="graph"), steps=steps, walkable={0.0: walk})
        assert r.stats["graph"]["n"] >= 7 and r.stats["graph"]["wrong_floor"] == 0
        assert np.isfinite(r.surface["x"]).all() and np.isfinite(r.x).all()
        assert r.stats["graph"]["mean"] < 6.0 and r.stats["surface"]["mean"] < 2 * r.stats["pdr"]["mean"]
        means.append((r.stats["graph"]["mean"], r.stats["pdr"]["mean"]))
    assert sum(g for g, _ in means) < 1.2 * sum(p for _, p in means)
