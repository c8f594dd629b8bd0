"""Graph particle filter on constructed graphs with known answers (exact synthetic ground truth)."""

import numpy as np
import pytest
from pyproj import Transformer

from pednav.core.errors import InputError
from pednav.core.filter.common import GnssObservations
from pednav.core.filter.graph_arrays import GraphArrays
from pednav.core.filter.graph_filter import GraphParticleFilter
from pednav.core.filter.observations import PositionObservation
from pednav.core.filter.params import FilterParams
from pednav.core.filter.synthetic import graph_from_lines, walk
from pednav.core.traces.model import GnssFixes, Steps

X0, Y0 = 500000.0, 5930000.0
UTM = "EPSG:32632"


def run(graph, steps, start, params=None, n=2000, seed=1, gnss=None, observer=None, level=np.nan):
    arrays = GraphArrays.from_navgraph(graph)
    flt = GraphParticleFilter(arrays, params or FilterParams(), n, np.random.default_rng(seed))
    return flt.run(steps, start, level, gnss=gnss, observer=observer)


def err(rec, truth):
    return np.hypot(rec["x"] - truth[:, 0], rec["y"] - truth[:, 1])


def fixes_from(t, xy, snr=35.0, hdop=1.0, accuracy=np.nan, satellites=np.nan):
    lon, lat = Transformer.from_crs(UTM, "EPSG:4326", always_xy=True).transform(xy[:, 0], xy[:, 1])
    n = len(t)

    def full(v):
        return np.broadcast_to(np.asarray(v, dtype=float), (n,)).copy()

    return GnssFixes(t=np.asarray(t, float), lat=np.asarray(lat), lon=np.asarray(lon), altitude=np.zeros(n),
                     accuracy=full(accuracy), hdop=full(hdop), snr=full(snr), satellites=full(satellites))


def test_graph_arrays_split_polylines_and_csr():
    g = graph_from_lines([[(0, 0), (10, 0), (10, 5)], [(10, 5), (20, 5)], [(10, 5), (10, 5)]],
                         kinds=["corridor", "corridor", "elevator"], levels=[0.0, 0.0, (0.0, 2.0)], crs=UTM)
    ga = GraphArrays.from_navgraph(g)
    assert ga.n_segments == 4  # 2 + 1 + the zero-length lift shaft
    assert len(ga.nodes.xy) == g.n_nodes + 1  # one intermediate vertex became a node
    np.testing.assert_allclose(ga.segments.length, [10, 5, 10, 0])
    np.testing.assert_allclose(np.degrees(ga.segments.azimuth[:3]), [90, 0, 90])
    assert ga.segments.vertical.tolist() == [False, False, False, True]
    assert ga.segments.edge_id.tolist() == [100, 100, 101, 102]
    # the node at (10, 5) on level 0 touches segments 1, 2 and the lift
    n = int(ga.segments.b[1])
    assert sorted(ga.adjacency.indices[ga.adjacency.indptr[n]:ga.adjacency.indptr[n + 1]].tolist()) == [1, 2, 3]
    assert ga.segments.level_b[3] == 2.0 and ga.levels.tolist() == [0.0, 2.0]
    x, y, lv, _ = ga.positions(np.array([0, 2]), np.array([5.0, 2.5]))
    np.testing.assert_allclose(np.column_stack([x, y]), [[5, 0], [12.5, 5]])


def test_segments_within_a_radius_match_the_projection_on_every_segment():
    # from (3, 3): segment 0 at 3 m, the diagonal 1 at 2√2 m, segment 2 at 3√2 m although its bounding box comes
    # within 3 m, segment 3 at 17 m
    g = graph_from_lines([[(0, 0), (10, 0)], [(0, 4), (4, 8)], [(6, 6), (9, 9)], [(20, 0), (20, 10)]], crs=UTM)
    ga = GraphArrays.from_navgraph(g)
    dist, dp = ga.project(3.0, 3.0)
    for radius in (1.0, 2.9, 3.0, 4.3, 30.0):
        idx, d, a = ga.within(3.0, 3.0, radius)
        expected = np.flatnonzero(dist <= radius)
        assert idx.tolist() == expected.tolist(), radius
        np.testing.assert_array_equal(d, dist[expected])
        np.testing.assert_array_equal(a, dp[expected])
    idx, d, a = ga.within(3.0, 3.0, 3.0)
    assert idx.tolist() == [0, 1]
    np.testing.assert_allclose(d, [3.0, 2.0 * np.sqrt(2.0)])
    np.testing.assert_allclose(a, [3.0, np.sqrt(2.0)])  # feet (3, 0) and (1, 5)
    assert ga.within(3.0, 3.0, 4.3)[0].tolist() == [0, 1, 2]


def test_stairs_levels_interpolated():
    g = graph_from_lines([[(0, 0), (4, 0), (8, 0)]], kinds=["stairs"], levels=[(0.0, 1.0)], crs=UTM)
    ga = GraphArrays.from_navgraph(g)
    np.testing.assert_allclose(ga.segments.level_a, [0.0, 0.5])
    np.testing.assert_allclose(ga.segments.level_b, [0.5, 1.0])


def test_straight_corridor_k_converges_to_true_scale_with_gnss():
    path = [(X0, Y0), (X0 + 150, Y0)]
    g = graph_from_lines([path], crs=UTM)
    steps, truth, _ = walk(path, scale=1.15, heading_noise=np.radians(2), rng=np.random.default_rng(4))
    rng = np.random.default_rng(5)
    ft = steps.t[::2]
    fixes = fixes_from(ft, truth[::2] + rng.normal(0, 2.0, (len(ft), 2)))
    gnss = GnssObservations.from_fixes(fixes, UTM, FilterParams())
    assert gnss.accepted.all() and set(gnss.indicators) == {"snr+hdop"}
    rec = run(g, steps, path[0], gnss=gnss)
    assert abs(rec["k"][-20:].mean() - 1.15) < 0.04
    assert abs(rec["k"][0] - 1.0) < 0.05  # it started from the prior
    assert err(rec, truth)[-50:].mean() < 2.0


def l_corridor():
    path = [(X0, Y0), (X0 + 60, Y0), (X0 + 60, Y0 + 40)]
    return path, graph_from_lines([path[:2], path[1:]], crs=UTM, sigma_heading=2.0)


def test_l_corridor_beta_recovers_bias_and_estimate_turns():
    path, g = l_corridor()
    bias = np.radians(8.0)
    steps, truth, _ = walk(path, heading_bias=bias, heading_noise=np.radians(1), rng=np.random.default_rng(2))
    steps.sigma_heading = np.radians(0.2)
    rec = run(g, steps, path[0], FilterParams(heading_offset_deg=0, heading_offset_walk_deg=0, beta_max_deg=15))
    assert abs(np.degrees(np.median(rec["beta"])) - 8.0) < 2.0
    after = np.flatnonzero(truth[:, 1] > Y0 + 5)  # 5 m past the corner
    assert np.abs(rec["x"][after] - (X0 + 60)).max() < 2.0
    assert err(rec, truth).mean() < 2.5


def test_l_corridor_heading_offset_estimated():
    path, g = l_corridor()
    steps, truth, _ = walk(path, heading_bias=np.radians(25.0), heading_noise=np.radians(2),
                           rng=np.random.default_rng(3))
    rec = run(g, steps, path[0], FilterParams(heading_offset_deg=40))
    total = np.degrees(rec["heading_offset"][-30:] + rec["beta"][-30:]).mean()
    assert abs(total - 25.0) < 3.0
    assert err(rec, truth).mean() < 3.0
    without = run(g, steps, path[0], FilterParams(heading_offset_deg=0, heading_offset_walk_deg=0))
    assert err(without, truth).mean() > err(rec, truth).mean()


@pytest.mark.parametrize("branch", [1, -1])
def test_t_junction_heading_picks_branch(branch):
    stem = [(X0, Y0), (X0 + 30, Y0)]
    g = graph_from_lines([stem, [(X0 + 30, Y0), (X0 + 30, Y0 + 30)], [(X0 + 30, Y0), (X0 + 30, Y0 - 30)]],
                         crs=UTM)
    path = stem + [(X0 + 30, Y0 + branch * 25)]
    steps, truth, _ = walk(path, heading_noise=np.radians(4), rng=np.random.default_rng(7))
    rec = run(g, steps, path[0])
    end = rec["y"][-5:] - Y0
    assert np.all(branch * end > 15.0)
    assert rec["edge"][-1] == (101 if branch > 0 else 102)
    assert err(rec, truth)[-10:].max() < 4.0


def test_gnss_outliers_rejected_by_quality_test():
    path = [(X0, Y0), (X0 + 80, Y0)]
    g = graph_from_lines([path, [(X0 + 40, Y0), (X0 + 40, Y0 + 40)]], crs=UTM)
    steps, truth, _ = walk(path, heading_noise=np.radians(2), rng=np.random.default_rng(8))
    good_t = steps.t[::4]
    bad_t = steps.t[2::4]
    good = fixes_from(good_t, truth[::4])
    bad = fixes_from(bad_t, truth[2::4] + np.array([0.0, 35.0]), snr=12.0, hdop=6.0)
    both = GnssFixes(*(np.concatenate([getattr(good, f), getattr(bad, f)])[np.argsort(np.r_[good_t, bad_t])]
                       for f in ("t", "lat", "lon", "altitude", "accuracy", "hdop", "snr", "satellites")))
    obs = GnssObservations.from_fixes(both, UTM, FilterParams())
    assert obs.accepted.sum() == len(good_t) and (~obs.accepted).sum() == len(bad_t)
    assert all("SNR" in r and "HDOP" in r for r in obs.reason[~obs.accepted])
    rec = run(g, steps, path[0], gnss=obs)
    assert err(rec, truth).max() < 3.0
    used = rec["gnss_fix"][rec["gnss_fix"] >= 0]
    assert obs.accepted[used].all()
    # the same outliers, claimed good, would have dragged the estimate off the corridor
    lying = GnssObservations.from_fixes(fixes_from(bad_t, truth[2::4] + np.array([0.0, 35.0])), UTM, FilterParams())
    assert err(run(g, steps, path[0], gnss=lying), truth).max() > 10.0


def test_gnss_test_falls_back_on_accuracy_and_satellites():
    t = np.array([1.0, 2.0, 3.0, 4.0])
    xy = np.array([[X0, Y0]] * 4)
    fixes = fixes_from(t, xy, snr=np.nan, hdop=np.nan, accuracy=[4.0, 40.0, 4.0, np.nan],
                       satellites=[8, 8, 2, np.nan])
    obs = GnssObservations.from_fixes(fixes, UTM, FilterParams())
    assert obs.accepted.tolist() == [True, False, False, False]
    assert obs.indicators.tolist() == ["accuracy+satellites"] * 3 + ["none"]
    np.testing.assert_allclose(obs.sigma[:3], [4.0, 40.0, 4.0])
    np.testing.assert_allclose(obs.at_steps(np.array([0.5, 1.5, 3.5])), [-1, 0, -1])


def test_same_seed_same_output_and_no_nan():
    path, g = l_corridor()
    steps, _, _ = walk(path, heading_noise=np.radians(3))
    a = run(g, steps, path[0], seed=11, n=500)
    b = run(g, steps, path[0], seed=11, n=500)
    c = run(g, steps, path[0], seed=12, n=500)
    for key in a:
        np.testing.assert_array_equal(a[key], b[key])
        if a[key].dtype.kind == "f":
            assert np.isfinite(a[key]).all(), key
    assert not np.array_equal(a["x"], c["x"])


def test_stairs_between_levels_follow_barometer():
    lower = [(X0, Y0), (X0 + 30, Y0)]
    stairs = [(X0 + 30, Y0), (X0 + 38, Y0)]
    upper = [(X0 + 38, Y0), (X0 + 70, Y0)]
    g = graph_from_lines([lower, stairs, upper, [(X0 + 30, Y0), (X0 + 30, Y0 + 30)],
                          [(X0 + 38, Y0), (X0 + 38, Y0 + 20)]],
                         kinds=["corridor", "stairs", "corridor", "corridor", "corridor"],
                         levels=[0.0, (0.0, 1.0), 1.0, 0.0, 1.0], crs=UTM)
    path = [lower[0], lower[1], stairs[1], upper[1]]
    steps, truth, truth_level = walk(path, levels=[0, 0, 1, 1], heading_noise=np.radians(3),
                                     rng=np.random.default_rng(9))
    assert steps.level_change.sum() == 1
    rec = run(g, steps, path[0])
    assert (rec["level"][truth[:, 0] > X0 + 40] == 1).all()
    assert (rec["level"][truth[:, 0] < X0 + 28] == 0).all()
    assert err(rec, truth).mean() < 3.0


def test_lift_ride_without_steps_moves_particles_up():
    """Walk to a lift on level 0, ride (no step, one barometric change), walk away on level 2."""
    g = graph_from_lines([[(X0, Y0), (X0 + 30, Y0)], [(X0 + 30, Y0), (X0 + 30, Y0)],
                          [(X0 + 30, Y0), (X0 + 30, Y0 + 30)], [(X0 + 30, Y0), (X0, Y0)]],
                         kinds=["corridor", "elevator", "corridor", "corridor"],
                         levels=[0.0, (0.0, 2.0), 2.0, 2.0], crs=UTM)
    a, ta, _ = walk([(X0, Y0), (X0 + 29.5, Y0)], heading_noise=np.radians(2), rng=np.random.default_rng(1))
    b, tb, _ = walk([(X0 + 30, Y0), (X0 + 30, Y0 + 25)], heading_noise=np.radians(2), t0=a.t[-1] + 40,
                    rng=np.random.default_rng(2))
    change = np.zeros(len(a) + len(b))
    change[len(a)] = 1  # the barometer says "up" (one level by its count: the graph's next level up is 2)
    steps = Steps(t=np.r_[a.t, b.t], length=np.r_[a.length, b.length], frequency=np.r_[a.frequency, b.frequency],
                  heading=np.r_[a.heading, b.heading], height=np.zeros(len(change)), level_change=change,
                  sigma_heading=np.radians(1.0))
    truth = np.vstack([ta, tb])
    rec = run(g, steps, (X0, Y0), level=0.0)  # level 2 lies right above: the start level must be given
    assert (rec["level"][len(a):] == 2).all() and (rec["level"][:len(a)] == 0).all()
    assert err(rec, truth)[len(a) + 5:].mean() < 3.0


class TruthObserver:
    """Says "you are here" once, at a given step (a perfect POI detection)."""

    keep_consistent = False

    def __init__(self, step, xy):
        self.step, self.xy, self.calls = step, xy, []

    def observe(self, step_index, t, estimate_xy, level):
        self.calls.append((step_index, estimate_xy, level))
        if step_index != self.step:
            return []
        return [PositionObservation(step_index, float(self.xy[0]), float(self.xy[1]), 3.0, np.nan, "test")]


def test_observer_resets_particles():
    path = [(X0, Y0), (X0 + 120, Y0)]
    g = graph_from_lines([path], crs=UTM)
    steps, truth, _ = walk(path, scale=0.8, heading_noise=np.radians(2))  # PDR overestimates by 25 %
    plain = run(g, steps, path[0])
    obs = TruthObserver(100, truth[100])
    reset = run(g, steps, path[0], observer=obs)
    assert len(obs.calls) == len(steps) and obs.calls[0][0] == 0
    assert reset["observations"][100] == 1 and reset["observations"].sum() == 1
    assert err(plain, truth)[100] > 8.0
    assert err(reset, truth)[100] < 2.0


def test_all_weights_vanish_recovers_and_flags():
    path = [(X0, Y0), (X0 + 60, Y0)]
    g = graph_from_lines([path], crs=UTM)
    steps, truth, _ = walk(path, heading_noise=np.radians(2))
    far = fixes_from(steps.t[40:41], truth[40:41] + np.array([0.0, 300.0]), snr=40, hdop=0.8)
    rec = run(g, steps, path[0], gnss=GnssObservations.from_fixes(far, UTM, FilterParams()))
    assert rec["recovered"][40] and rec["recovered"].sum() == 1
    assert all(np.isfinite(v).all() for v in rec.values() if v.dtype.kind == "f")
    assert err(rec, truth)[45:].mean() < 3.0


def test_start_far_from_graph_names_distance():
    g = graph_from_lines([[(X0, Y0), (X0 + 10, Y0)]], crs=UTM)
    steps, _, _ = walk([(X0, Y0), (X0 + 10, Y0)])
    with pytest.raises(InputError, match=r"nearest is 50\.0 m away"):
        run(g, steps, (X0 + 5, Y0 + 50))


def test_no_steps_is_an_input_error():
    g = graph_from_lines([[(X0, Y0), (X0 + 10, Y0)]], crs=UTM)
    e = np.zeros(0)
    with pytest.raises(InputError, match="no detected step"):
        run(g, Steps(e, e, e, e, e, e), (X0, Y0))


def test_mesh_heading_branch_model_keeps_k_unbiased():
    """On a 2 m square mesh the uniform branch choice (Figure 80) makes k drift low (every node crossing
    costs the mean branch likelihood); the heading branch model does not."""
    from pednav.core.filter.synthetic import grid_graph

    g = grid_graph(20, 20, spacing=2.0, origin=(X0, Y0))
    path = [(X0 + 2, Y0 + 4), (X0 + 32, Y0 + 4), (X0 + 32, Y0 + 32)]
    steps, truth, _ = walk(path, heading_noise=np.radians(3), rng=np.random.default_rng(3))
    seeds = range(1, 7)  # one run's k̂ varies by ±0.05 with the seed: compare means over seeds
    heading = [run(g, steps, path[0], seed=s) for s in seeds]
    uniform = [run(g, steps, path[0], FilterParams(branch_proposal="uniform"), seed=s) for s in seeds]
    k_heading = np.mean([r["k"][-10:].mean() for r in heading])
    k_uniform = np.mean([r["k"][-10:].mean() for r in uniform])
    assert abs(k_heading - 1.0) < 0.03
    assert k_uniform < k_heading - 0.05
    assert np.mean([err(r, truth).mean() for r in heading]) < np.mean([err(r, truth).mean() for r in uniform])
