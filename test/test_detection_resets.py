"""POI resets in the graph filter on a constructed walk: map-matched POIs, decision lag, consistency
gates; resets must improve accuracy and never jump farther than R."""

from types import SimpleNamespace

import numpy as np
import pytest

from pednav.core.filter.graph_arrays import GraphArrays
from pednav.core.filter.graph_filter import GraphParticleFilter
from pednav.core.filter.params import FilterParams
from pednav.core.filter.synthetic import graph_from_lines, walk
from pednav.core.motion.detection import (
    Candidate,
    DetectionParams,
    POIDatabase,
    POIObserver,
    check_vertical_speed,
)
from pednav.core.traces.model import SensorSeries, Steps

X0, Y0 = 500000.0, 5930000.0
PATH = [(X0, Y0), (X0 + 60, Y0), (X0 + 60, Y0 + 40), (X0, Y0 + 40)]


def replay(steps, observer=None, seed=3, path=PATH):
    g = graph_from_lines([path], crs="EPSG:32632")
    flt = GraphParticleFilter(GraphArrays.from_navgraph(g), FilterParams(), 1000, np.random.default_rng(seed))
    return g, flt.run(steps, PATH[0], observer=observer)


def corner_candidates(steps, truth, lag_s=1.5):
    """A Co event at each corner of the path, decided ``lag_s`` after the walker passed it, plus a false
    door detection in the middle of the first corridor (no door anywhere near)."""
    out = []
    for cx, cy in PATH[1:3]:
        i = int(np.argmin(np.hypot(truth[:, 0] - cx, truth[:, 1] - cy)))
        out.append(Candidate(float(steps.t[i] + lag_s), "Co", "Co", 1.0, 1.975, "class", event_t=float(steps.t[i])))
    out.append(Candidate(float(steps.t[20]), "Do_Entry", "Do", 1.0, 3.47, "class", event_t=float(steps.t[18])))
    return sorted(out, key=lambda c: c.t)


def pois():
    """The map's POIs: the two corners drawn 1.2 m off the corridor axis (map-matching puts them back),
    a corner of another corridor 30 m away, and a door at the far end."""
    return POIDatabase.from_records([
        {"poi_id": "c1", "type": "Co", "level": "0", "x": X0 + 61.2, "y": Y0 - 0.8},
        {"poi_id": "c2", "type": "Co", "level": "0", "x": X0 + 60.9, "y": Y0 + 41.0},
        {"poi_id": "c3", "type": "Co", "level": "0", "x": X0 + 30.0, "y": Y0 + 20.0},
        {"poi_id": "d1", "type": "Do", "level": "0", "x": X0, "y": Y0 + 40.0},
    ])


def test_resets_improve_accuracy_and_never_jump_beyond_r():
    steps, truth, _ = walk(PATH, scale=0.8, heading_noise=np.radians(2))  # PDR overestimates steps by 25 %
    g, plain = replay(steps)
    params = DetectionParams(radius_m=12.0)
    db, dropped = pois().map_matched(g, params.max_match_m)
    assert dropped == ["c3"]  # 20 m from every edge: not a POI of this graph
    assert (db.x[0], db.y[0]) == pytest.approx((X0 + 60, Y0))  # projected onto the edge
    obs = POIObserver(corner_candidates(steps, truth), db, params, steps=steps)
    _, reset = replay(steps, obs)
    rows = obs.detections
    assert len(rows) == 3  # every candidate is a row
    door = next(r for r in rows if r["poi_type"] == "Do")
    assert not door["accepted"] and door["reason"].startswith("no Do POI within R=12 m")
    accepted = [r for r in rows if r["accepted"]]
    assert [r["poi_id"] for r in accepted] == ["c1", "c2"]
    assert all(r["jump"] <= params.radius_m and r["distance"] <= params.radius_m for r in accepted)
    e_plain = np.hypot(plain["x"] - truth[:, 0], plain["y"] - truth[:, 1])
    e_reset = np.hypot(reset["x"] - truth[:, 0], reset["y"] - truth[:, 1])
    assert reset["observations"].sum() == 2
    # the decision lag is walked forward: after each reset the estimate is near the truth, and no worse
    # than without resets (corners alone already tell the graph filter where the walker is, so on this path
    # resets cannot gain much: the gain is shown on a straight corridor below)
    for r in accepted:
        after = slice(r["step"], r["step"] + 10)
        assert e_reset[r["step"]] < 2.5 and e_reset[after].mean() < e_plain[after].mean() + 0.5


def test_door_resets_remove_the_along_track_drift_of_a_straight_corridor():
    """Along a 90 m corridor the graph cannot correct a 25 % step-length overestimate (no turn, no GNSS);
    doors detected at 30 m and 60 m reset the along-track error: lower mean error on every seed."""
    path = [(X0, Y0), (X0 + 90.0, Y0)]
    steps, truth, _ = walk(path, scale=0.8, heading_noise=np.radians(2))
    doors = POIDatabase.from_records([{"poi_id": f"d{i}", "type": "Do", "level": "0", "x": X0 + x, "y": Y0 + 1.0}
                                      for i, x in enumerate((30.0, 60.0))])
    params = DetectionParams(radius_m=15.0)  # the walker is ~7.5 m behind the estimate after 30 m
    gains = []
    for seed in range(1, 6):
        g, plain = replay(steps, seed=seed, path=path)
        db, dropped = doors.map_matched(g, params.max_match_m)
        assert dropped == []
        cands = []
        for x in (30.0, 60.0):
            i = int(np.argmin(np.abs(truth[:, 0] - (X0 + x))))
            cands.append(Candidate(float(steps.t[i] + 2.0), "Do_Entry", "Do", 1.0, 3.47, "class",
                                   event_t=float(steps.t[i])))
        obs = POIObserver(cands, db, params, steps=steps)
        _, reset = replay(steps, obs, seed=seed, path=path)
        assert [r["accepted"] for r in obs.detections] == [True, True]
        assert all(r["jump"] <= params.radius_m for r in obs.detections)
        e_plain = np.hypot(plain["x"] - truth[:, 0], plain["y"] - truth[:, 1])
        e_reset = np.hypot(reset["x"] - truth[:, 0], reset["y"] - truth[:, 1])
        assert e_reset.mean() < 0.8 * e_plain.mean(), f"seed {seed}: {e_reset.mean():.2f} vs {e_plain.mean():.2f}"
        gains.append(e_plain.mean() - e_reset.mean())
    assert min(gains) > 0.5


def test_a_poi_beyond_r_is_never_accepted():
    steps, truth, _ = walk(PATH, scale=0.8, heading_noise=np.radians(2))
    g, _ = replay(steps)
    params = DetectionParams(radius_m=3.0)  # the 25 % overestimate puts the estimate > 3 m past c1
    db, _ = pois().map_matched(g)
    obs = POIObserver(corner_candidates(steps, truth, lag_s=4.0), db, params, steps=steps)
    replay(steps, obs)
    for r in obs.detections:
        assert not r["accepted"] or r["jump"] <= 3.0
        if r["found"] and not r["accepted"]:
            assert r["reason"].endswith("> R")


def test_barometer_rejects_a_lift_without_climb_and_a_landing():
    t = np.arange(0.0, 60.0, 0.1)
    height = np.concatenate([np.zeros(200), 0.2 * (t[200:400] - 20.0), np.full(200, 4.0)])  # stairs 20–40 s
    trace = SimpleNamespace(pressure=SensorSeries(t, 1000.0 - height / 8.3, "hPa"))
    params = DetectionParams()
    cands = [Candidate(30.0, "EU", "E", 1.0, 1.5, "class"),  # 0.2 m/s: a staircase, not a lift
             Candidate(23.0, "NW>US", "DS", 1.0, 1.5, "sequence", event_t=20.5),  # foot of the flight
             Candidate(33.0, "NW>US", "DS", 1.0, 1.5, "sequence", event_t=31.0),  # a landing mid-flight
             Candidate(42.0, "US>NW", "US", 1.0, 1.5, "sequence", event_t=40.0),  # top: 4 m climbed
             Candidate(50.0, "DS>NW", "DS", 1.0, 1.5, "sequence", event_t=48.0),  # no descent at all
             Candidate(35.0, "US>NW", "US", 1.0, 1.5, "sequence", event_t=33.0)]  # a pause, then 1.4 m more
    out = check_vertical_speed(cands, trace, params)
    assert [bool(c.reason) for c in out] == [True, False, True, False, True, True]
    assert "not a lift" in out[0].reason and "landing" in out[2].reason and "no flight" in out[4].reason
    assert "climbs 0.8 m more" in out[5].reason
    assert out[3].t == 40.0 + params.settle_s  # the top is decided once the height stayed flat
    lift = [Candidate(30.0, "EU", "E", 1.0, 1.5, "class")]
    trace.pressure = SensorSeries(t, 1000.0 - np.clip(t - 28.0, 0, None) / 8.3, "hPa")  # 1 m/s from 28 s
    assert not check_vertical_speed(lift, trace, params)[0].reason


def test_a_reset_keeps_the_particles_already_at_the_poi():
    """keep_consistent: the weight share m within the radius is resampled from those particles (their
    direction kept), 1 − m is re-initialised there; with no particle inside it is the thesis's reset."""
    g = graph_from_lines([[(X0, Y0), (X0 + 100.0, Y0)]], crs="EPSG:32632")
    arrays = GraphArrays.from_navgraph(g)
    flt = GraphParticleFilter(arrays, FilterParams(), 3000, np.random.default_rng(1))
    flt.initialise(X0 + 20.0, Y0, 0.0, start_sigma=1.0)  # the cloud well inside the 4 m radius (σ² + σp²: 1.4 m)
    far = np.arange(flt.n) % 3 == 0  # a third of the cloud 60 m away
    flt.dp[far] = flt.dp[far] + 60.0
    flt.delta[:] = 1.0
    assert flt.reset_at(X0 + 20.0, Y0, 4.0, 0.0, keep_consistent=True)
    x, _, _, _ = flt.g.positions(flt.seg, flt.dp)
    assert np.abs(x - (X0 + 20.0)).max() < 10.0  # the far third is gone
    kept = np.mean(flt.delta == 1.0)  # the consistent 2/3 kept δ = +1, the fresh third is ±1 at random
    assert 2 / 3 + 1 / 6 - 0.05 < kept < 2 / 3 + 1 / 6 + 0.05
    flt.delta[:] = 1.0
    assert flt.reset_at(X0 + 70.0, Y0, 4.0, 0.0, keep_consistent=True)  # nobody there: re-initialised
    x, _, _, _ = flt.g.positions(flt.seg, flt.dp)
    assert np.abs(np.median(x) - (X0 + 70.0)) < 1.0 and 0.45 < np.mean(flt.delta == 1.0) < 0.55


def lift_building():
    """Two stacked floors: on level 1 a corridor east to a lift, and on levels 0 and 1 a corridor north from it;
    the map's corner of level 1 is at the lift, level 0 has none."""
    lift = (X0 + 30.0, Y0)
    north = [lift, (X0 + 30.0, Y0 + 30.0)]
    g = graph_from_lines([[(X0, Y0), lift], [lift, lift], north, north],
                         kinds=["corridor", "elevator", "corridor", "corridor"],
                         levels=[1.0, (0.0, 1.0), 0.0, 1.0], crs="EPSG:32632")
    corner = POIDatabase.from_records([{"poi_id": "c1", "type": "Co", "level": "1", "x": lift[0], "y": lift[1]}])
    return g, corner


def test_a_reset_never_puts_the_cloud_back_on_the_level_a_lift_ride_left():
    """The campus_tour regression (make demo, 2.01 → 14.51 m): a Co event passed just after a lift ride down,
    decided after the first steps on the new floor, searched where the estimate was at the last step before the
    event (before the ride, on level 1) and reset onto level 1's corner: the rest of the walk on the wrong floor.
    A reset is applied on the filter's current level only, and a corner whose level is behind is rejected."""
    g, corner = lift_building()
    a, ta, _ = walk([(X0, Y0), (X0 + 29.5, Y0)], heading_noise=np.radians(2), rng=np.random.default_rng(1))
    b, tb, _ = walk([(X0 + 30.0, Y0), (X0 + 30.0, Y0 + 25.0)], heading_noise=np.radians(2), t0=a.t[-1] + 20.0,
                    rng=np.random.default_rng(2))
    change = np.zeros(len(a) + len(b))
    change[len(a)] = -1  # the barometer: one level down, counted at the first step after the ride
    steps = Steps(t=np.r_[a.t, b.t], length=np.r_[a.length, b.length], frequency=np.r_[a.frequency, b.frequency],
                  heading=np.r_[a.heading, b.heading], height=np.zeros(len(change)), level_change=change,
                  sigma_heading=np.radians(1.0),
                  meta={"vertical_segments": [{"t_start": a.t[-1] + 2.0, "t_end": a.t[-1] + 15.0,
                                               "mode": "elevator"}]})
    # the classifier's corner, passed after the ride ended and before the first step on level 0
    cand = Candidate(float(b.t[3]), "Co", "Co", 1.0, 1.975, "class", event_t=float(b.t[0] - 0.5))
    obs = POIObserver([cand], corner, DetectionParams(), steps=steps)
    flt = GraphParticleFilter(GraphArrays.from_navgraph(g), FilterParams(), 1000, np.random.default_rng(3))
    rec = flt.run(steps, (X0, Y0), 1.0, observer=obs)
    (row,) = obs.detections
    assert not row["accepted"] and rec["observations"].sum() == 0
    assert (rec["level"][len(a):] == 0).all(), "a reset put the cloud back on the level the lift left"
    truth = np.vstack([ta, tb])
    assert np.hypot(rec["x"] - truth[:, 0], rec["y"] - truth[:, 1])[len(a) + 5:].mean() < 3.0


def test_a_stairs_poi_is_searched_on_the_filter_level_only():
    """A stacked flight's DS POI on level 1 lies 2 m away, this flight's on level 0 8 m away: the walker on
    level 0 gets the level-0 one; with only the level-1 one there is no POI (a reset would change the level)."""
    db = POIDatabase.from_records([{"poi_id": "up", "type": "DS", "level": "1", "x": X0 + 2.0, "y": Y0},
                                   {"poi_id": "here", "type": "DS", "level": "0", "x": X0 + 8.0, "y": Y0},
                                   {"poi_id": "e", "type": "E", "level": "1;2", "x": X0 + 1.0, "y": Y0}])
    idx, dist = db.nearest("DS", X0, Y0, 10.0, level=0.0)
    assert db.ids[idx] == "here" and dist == pytest.approx(8.0)
    assert db.nearest("DS", X0, Y0, 5.0, level=0.0) == (None, pytest.approx(8.0))
    assert db.nearest("E", X0, Y0, 10.0, level=0.0) == (None, None)  # the lift does not stop on level 0
    assert db.ids[db.nearest("E", X0, Y0, 10.0, level=2.0)[0]] == "e"
