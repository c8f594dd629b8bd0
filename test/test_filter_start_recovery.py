"""Graph filter: the start as a density over space (overlapping edges count once), hypotheses kept until the walk
separates them, recovery from a confidently wrong cloud (issue 14, items 1–2).  Constructed graphs, exact truth."""

import numpy as np
import pytest

from pednav.core.errors import InputError
from pednav.core.filter.common import count_hypotheses
from pednav.core.filter.graph_arrays import GraphArrays
from pednav.core.filter.graph_filter import GraphParticleFilter
from pednav.core.filter.params import FilterParams
from pednav.core.filter.synthetic import graph_from_lines, walk
from pednav.core.traces.model import Steps

X0, Y0 = 500000.0, 5930000.0


def overlapping(y, x_from, x_to, count):
    """``count`` overlapping edges along y (each 1 cm shorter at both ends than the previous: distinct nodes)."""
    return [[(x_from + 0.01 * i, y), (x_to - 0.01 * i, y)] for i in range(count)]


def filter_on(lines, params=None, n=2000, seed=1, **graph):
    arrays = GraphArrays.from_navgraph(graph_from_lines(lines, **graph))
    return GraphParticleFilter(arrays, params or FilterParams(), n, np.random.default_rng(seed))


def weights(flt):
    w = np.exp(flt.logw.astype(float))
    return w / w.sum()


def err(rec, truth):
    return np.hypot(rec["x"] - truth[:, 0], rec["y"] - truth[:, 1])


def test_start_density_counts_overlapping_edges_once():
    """The true corridor 1 m from the start holds one edge, a parallel one 8 m away 500 overlapping edges: with
    σ = 2 m the start density puts > 99 % of the mass near the truth (spreading over segments put 0.2 % there)."""
    flt = filter_on([[(X0 - 20, Y0 - 1), (X0 + 20, Y0 - 1)]] + overlapping(Y0 + 8, X0 - 20, X0 + 20, 500))
    flt.initialise(X0, Y0, start_sigma=2.0)
    _, y, _, _ = flt._positions()
    y = y + flt.g.origin[1]
    near = np.abs(y - (Y0 - 1)) <= 2.0
    assert weights(flt)[near].sum() > 0.99
    # along the true corridor the particles follow the Gaussian: about 68 % within ±σ of the start's foot
    x, _, _, _ = flt._positions()
    x = x + flt.g.origin[0]
    assert 0.6 < np.mean(np.abs(x[near] - X0) <= 2.0) < 0.76
    # the default σ is init_sigma
    default = filter_on([[(X0 - 20, Y0 - 1), (X0 + 20, Y0 - 1)]] + overlapping(Y0 + 8, X0 - 20, X0 + 20, 500),
                        FilterParams(init_sigma=8.0))
    default.initialise(X0, Y0)
    assert 0.05 < np.mean(np.abs(default._positions()[1] + default.g.origin[1] - (Y0 + 8)) < 1.0) < 0.6


def test_start_on_a_level_without_edges_names_the_levels():
    flt = filter_on([[(X0, Y0), (X0 + 10, Y0)]], levels=[1.0])
    with pytest.raises(InputError, match=r"nearest edge is on level 1, the start is on level 0: set START_LEVEL"):
        flt.initialise(X0 + 5, Y0 + 1, level=0.0)
    with pytest.raises(InputError, match=r"nearest is 50\.0 m away"):
        flt.initialise(X0 + 5, Y0 + 50, level=1.0)
    with pytest.raises(InputError, match="σ must be > 0"):
        flt.initialise(X0 + 5, Y0, start_sigma=0.0)


def test_count_hypotheses_groups_cells_per_level():
    x = np.r_[np.linspace(0, 30, 100), np.linspace(0, 30, 100), np.linspace(0, 30, 100)]
    y = np.r_[np.zeros(100), np.full(100, 8.0), np.zeros(100)]
    w = np.full(300, 1 / 300)
    assert count_hypotheses(x, y, np.zeros(300, int), w) == 2  # two corridors 8 m apart (the third overlaps one)
    assert count_hypotheses(x, y, np.r_[np.zeros(200, int), np.ones(100, int)], w) == 3  # one of them upstairs
    assert count_hypotheses(x, y + 0.3 * x, np.zeros(300, int), w) == 2  # diagonal: cells touch at corners
    few = np.r_[np.full(299, 1 / 299 * (1 - 1e-3)), 1e-3]  # a stray particle under 1 % of the mass
    assert count_hypotheses(np.r_[x[:299], 500.0], np.r_[y[:299], 500.0], np.zeros(300, int), few) == 2


def test_ambiguous_start_keeps_both_corridors_until_a_turn_separates_them():
    """Start between two parallel corridors 6 m apart (σ = 2 m): both hold about half the mass and are counted
    as two hypotheses while the walk runs along them; the walker turns where only the lower one turns: one."""
    lower, upper = Y0, Y0 + 6
    lines = [[(X0, lower), (X0 + 30, lower)], [(X0 + 30, lower), (X0 + 30, lower - 30)],
             [(X0, upper), (X0 + 60, upper)]]
    path = [(X0 + 4, lower), (X0 + 30, lower), (X0 + 30, lower - 20)]
    steps, truth, _ = walk(path, heading_noise=np.radians(3), rng=np.random.default_rng(3))
    turn = int(np.flatnonzero(truth[:, 1] < lower - 0.1)[0])
    for seed in (1, 2):
        flt = filter_on(lines, seed=seed)
        rec = flt.run(steps, (X0 + 4, Y0 + 3), start_sigma=2.0)
        assert (rec["hypotheses"][:turn - 5] == 2).all(), rec["hypotheses"][:turn]
        assert (rec["hypotheses"][turn + 8:] == 1).all(), rec["hypotheses"][turn:]
        assert err(rec, truth)[turn + 8:].max() < 2.0
        mid = np.abs(rec["y"][5:turn - 5] - (Y0 + 3))
        assert mid.max() < 2.4  # the estimate lies between the two: each corridor keeps > 10 % of the mass


def test_confidently_wrong_cloud_recovers():
    """The whole cloud starts in a wrong parallel corridor (200 overlapping edges, 8 m from the true one, both run
    the same way: the likelihood stays good there).  The wrong corridor ends at x = 40 and the walker walks on
    to x = 70 and turns: the re-spread share holds the true corridor as a hypothesis, the evidence drop at the
    corridor end moves the mass there, and after the turn the estimate is back on the truth.  (Before issue 14
    the cloud stayed behind at the dead end: 30–45 m off at the turn.)"""
    lines = [[(X0, Y0), (X0 + 70, Y0)], [(X0 + 70, Y0), (X0 + 70, Y0 - 30)]] + overlapping(Y0 + 8, X0, X0 + 40, 200)
    path = [(X0 + 2, Y0), (X0 + 70, Y0), (X0 + 70, Y0 - 20)]
    for seed in (1, 2):
        steps, truth, _ = walk(path, heading_noise=np.radians(3), rng=np.random.default_rng(seed))
        turn = int(np.flatnonzero(truth[:, 1] < Y0 - 0.1)[0])
        rec = filter_on(lines, FilterParams(init_radius=5.0), seed=seed).run(steps, (X0 + 2, Y0 + 8), start_sigma=1.0)
        assert np.abs(rec["y"][:10] - (Y0 + 8)).max() < 0.5  # it did start confidently wrong
        assert np.abs(rec["y"][turn - 10:turn] - Y0).max() < 1.5  # back in the true corridor before the turn
        assert err(rec, truth)[turn + 5:].max() < 2.5  # (γ ~ U(−30°, 30°): < 2.0; γ from 0, seed 2: 2.3 m)
        assert rec["injected"].sum() > 0


def test_params_of_the_start_and_recovery_are_validated():
    for bad in ({"init_sigma": 0.0}, {"recovery_fast": 1.5}, {"recovery_slow": 0.5, "recovery_fast": 0.1}):
        with pytest.raises(InputError, match=next(iter(bad))):
            FilterParams(**bad)


def test_a_recovery_at_a_level_change_keeps_the_change():
    """A recovery at the step of a lift ride re-spread the cloud on the floor the ride left (the surface
    filter lost HCU's 1OG → 4OG ride that way on one seed)."""
    from pednav.core.filter.graph_arrays import GraphArrays
    from pednav.core.filter.graph_filter import GraphParticleFilter
    from pednav.core.filter.params import FilterParams
    from pednav.core.filter.synthetic import graph_from_lines
    x0, y0 = 500000.0, 5930000.0
    a, b = (x0, y0), (x0 + 40, y0)
    graph = graph_from_lines([[a, b], [a, b], [b, b]], kinds=["corridor", "corridor", "elevator"],
                             levels=[0.0, 1.0, (0.0, 1.0)])
    n = 20
    heading = np.full(n, np.pi / 2)
    heading[12:] = -np.pi / 2  # turns back when the lift is reached: no particle fits (p_uturn 0)
    change = np.zeros(n)
    change[12] = 1
    steps = Steps(t=np.arange(n) * 0.6, length=np.full(n, 0.7), frequency=np.full(n, 1.7), heading=heading,
                  height=np.where(np.arange(n) >= 12, 4.0, 0.0), level_change=change, sigma_heading=np.radians(5))
    params = FilterParams(p_uturn=0.0, respread_mass=0.0, recovery_fast=0.0, recovery_slow=0.0)
    out = GraphParticleFilter(GraphArrays.from_navgraph(graph), params, 500, np.random.default_rng(1)).run(
        steps, (x0 + 1, y0), 0.0)
    assert out["recovered"][12]
    assert np.all(out["level"][:12] == 0.0) and np.all(out["level"][12:] == 1.0)


def lift_ride_on_a_wrong_level(seed):
    """The walker rides a lift 1 → 4 at x = 30 m and walks north on level 4; the filter was told level 0 (a start
    mid-stairs, levels by waypoint heights): level 0's corridor runs on below to another lift 0 ↔ 4, 15 m further
    (the HCU Zero2four failure, docs/filter.md).  Returns (records, truth, steps before the ride)."""
    lines = [[(X0, Y0), (X0 + 30, Y0)], [(X0 + 30, Y0), (X0 + 30, Y0)], [(X0 + 30, Y0), (X0 + 30, Y0 + 30)],
             [(X0 - 5, Y0), (X0 + 42, Y0)], [(X0 + 42, Y0), (X0 + 42, Y0)], [(X0 + 42, Y0), (X0 + 90, Y0)]]
    flt = filter_on(lines, seed=seed, kinds=["corridor", "elevator", "corridor"] * 2,
                    levels=[1.0, (1.0, 4.0), 4.0, 0.0, (0.0, 4.0), 4.0], crs="EPSG:32632")
    a, ta, _ = walk([(X0, Y0), (X0 + 29.5, Y0)], heading_noise=np.radians(2), rng=np.random.default_rng(seed))
    b, tb, _ = walk([(X0 + 30, Y0), (X0 + 30, Y0 + 25)], heading_noise=np.radians(2), t0=a.t[-1] + 40,
                    rng=np.random.default_rng(seed + 1))
    change = np.zeros(len(a) + len(b))
    change[len(a)] = 3  # the barometer: three storeys up (from level 0 the map's next level that way is 4)
    ride = {"t_change": float(b.t[0]), "mode": "elevator", "levels": 3}  # the PDR's vertical segment
    steps = Steps(t=np.r_[a.t, b.t], length=np.r_[a.length, b.length], frequency=np.r_[a.frequency, b.frequency],
                  heading=np.r_[a.heading, b.heading], height=np.zeros(len(change)), level_change=change,
                  sigma_heading=np.radians(1.0), meta={"vertical_segments": [ride]})
    return flt.run(steps, (X0, Y0), 0.0), np.vstack([ta, tb]), len(a)


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_lift_ride_from_a_wrong_level_follows_the_barometer_where_the_walker_is(seed):
    """A lift ride only a tail of the cloud can follow (through another lift 10.5 m ahead) must not hand that tail
    the whole weight: the rest of the mass goes to the doors on the new level of the lifts beside the cloud."""
    rec, truth, ride = lift_ride_on_a_wrong_level(seed)
    error = np.hypot(rec["x"] - truth[:, 0], rec["y"] - truth[:, 1])
    assert (rec["level"][ride:] == 4).all()
    assert error[ride:ride + 10].mean() < 1.5  # before: 4.2–4.4 m (the cloud spread over 10 m around the estimate)


def test_start_in_a_fan_of_edges_follows_the_walked_one():
    """A start where edges leave in many directions 15° apart (a hall's portal edges), the walker going straight:
    with the default heading-offset prior the cloud does not fan out onto the edges a γ of ±15–30° would fit (the
    offset cannot be told from the graph there; leave-one-walk-out chose γ's prior, docs/filter.md)."""
    lines = [[(X0, Y0), (X0 + 40 * np.cos(np.radians(a)), Y0 + 40 * np.sin(np.radians(a)))]
             for a in range(-45, 46, 15)]
    cross = []
    for seed in range(1, 7):
        steps, truth, _ = walk([(X0, Y0), (X0 + 38, Y0)], heading_noise=np.radians(3), rng=np.random.default_rng(seed))
        rec = filter_on(lines, seed=seed, crs="EPSG:32632").run(steps, (X0, Y0))
        cross.append(np.abs(rec["y"] - truth[:, 1])[-20:].mean())
    assert np.mean(cross) < 0.8  # γ ~ U(−30°, 30°) (before): 1.35 m


def compass_off_after_a_ride(seed, bias_deg=25.0):
    """Level 0: a corridor east to a lift; level 1: from the lift door A east 30 m then north 25 m (the walked way) and
    B, 25° south of A, 30 m to a dead end.  The PDR heading is right on level 0 and ``bias_deg`` off on level 1 (another
    floor's magnetic field): with the old compass offset B fits the heading on level 1 exactly."""
    lift = (X0 + 20, Y0)
    b_end = (lift[0] + 30 * np.cos(np.radians(-bias_deg)), Y0 + 30 * np.sin(np.radians(-bias_deg)))
    flt = filter_on([[(X0, Y0), lift], [lift, lift], [lift, (X0 + 50, Y0)], [(X0 + 50, Y0), (X0 + 50, Y0 + 25)],
                     [lift, b_end]], kinds=["corridor", "elevator", "corridor", "corridor", "corridor"],
                    levels=[0.0, (0.0, 1.0), 1.0, 1.0, 1.0], seed=seed, crs="EPSG:32632")
    rng = np.random.default_rng(seed)
    a, ta, _ = walk([(X0, Y0), (lift[0] - 0.3, Y0)], heading_noise=np.radians(2), rng=rng)
    b, tb, _ = walk([lift, (X0 + 50, Y0), (X0 + 50, Y0 + 25)], heading_noise=np.radians(2),
                    heading_bias=np.radians(bias_deg), t0=a.t[-1] + 30, rng=rng)
    change = np.zeros(len(a) + len(b))
    change[len(a)] = 1
    ride = {"t_change": float(b.t[0]), "mode": "elevator", "levels": 1}
    steps = Steps(t=np.r_[a.t, b.t], length=np.r_[a.length, b.length], frequency=np.r_[a.frequency, b.frequency],
                  heading=np.r_[a.heading, b.heading], height=np.zeros(len(change)), level_change=change,
                  sigma_heading=np.radians(1.0), meta={"vertical_segments": [ride]})
    return flt.run(steps, (X0, Y0), 0.0), np.vstack([ta, tb]), len(a)


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_compass_offset_reopens_at_a_lift_ride(seed):
    """After a lift ride the PDR heading is 25° off: the cloud keeps both ways (A with γ ≈ 25°, B with γ ≈ 0) until
    B's dead end, then follows A round its corner (before, γ stayed at its level-0 value and the cloud lost itself
    at B's dead end, 13 m from A)."""
    rec, truth, ride = compass_off_after_a_ride(seed)
    error = err(rec, truth)
    north = truth[:, 1] > Y0 + 5  # 5 m past A's corner
    assert error[ride:].mean() < 3.5  # before: 4.9–5.9 m (seeds 1–3)
    assert error[north].mean() < 1.5  # before: 1.1–4.7 m
    assert abs(np.degrees(rec["heading_offset"][north] + rec["beta"][north]).mean() - 25.0) < 8.0  # before: 8–9°
