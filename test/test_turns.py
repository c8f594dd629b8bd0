"""Corners from the turns of the PDR heading (core/motion/turns.py) and their match to the map's corners."""

import numpy as np
import pytest
from shapely.geometry import Point, Polygon

from pednav.core.crs import LocalFrame
from pednav.core.errors import InputError
from pednav.core.filter.graph_arrays import GraphArrays
from pednav.core.filter.graph_filter import GraphParticleFilter
from pednav.core.filter.params import FilterParams
from pednav.core.filter.synthetic import (
    graph_from_lines,
    walk,  # noqa: I001
)
from pednav.core.graphs.portal import build_portal_graph
from pednav.core.maps.scenes import Portal, Scene, SceneSet
from pednav.core.motion.detection import (
    DetectionParams,
    POIDatabase,
    POIObserver,
    candidates_for,
    detect_pois,
)
from pednav.core.motion.turns import Turn, detect_turns, match_turns, reference_turns
from pednav.core.pois import extract_pois
from pednav.core.profiles import load_profiles
from pednav.core.traces.model import Steps

X0, Y0 = 500000.0, 5930000.0
PATH = [(X0, Y0), (X0 + 60, Y0), (X0 + 60, Y0 + 40), (X0, Y0 + 40)]  # east, north, west: two left turns


def replay(steps, observer=None, seed=3):
    g = graph_from_lines([PATH], crs="EPSG:32632")
    flt = GraphParticleFilter(GraphArrays.from_navgraph(g), FilterParams(), 1000, np.random.default_rng(seed))
    return g, flt.run(steps, PATH[0], observer=observer)


def l_corridor():
    """An L-shaped corridor from an end at (0, 1) east to x = 9, then north to an entrance at (9, 10)."""
    frame = LocalFrame.for_data("EPSG:32632", [500000.0], [5000000.0])
    corridor = Scene("L0", "corridor", frozenset({0.0}), True,
                     Polygon([(0, 0), (10, 0), (10, 10), (8, 10), (8, 2), (0, 2)]))
    portals = [Portal("in", "building_entrance", 0.0, Point(9, 10), ["L0"]),
               Portal("x0", "corridor_end", 0.0, Point(0, 1), ["L0"])]
    return SceneSet(frame, [corridor], portals)


def heading_walk(turns_deg, leg_s=20.0, turn_s=1.5, dt=0.55, drift_deg_s=0.8, noise_deg=6.0, seed=4):
    """Step times and headings (rad) of a walk of straight legs joined by smooth turns of ``turns_deg``
    (+ right), with a gyro drift and a per-step noise; also the true turn times."""
    rng = np.random.default_rng(seed)
    n = int((leg_s * (len(turns_deg) + 1) + turn_s * len(turns_deg)) / dt)
    t = 10.0 + dt * np.arange(n)
    heading = np.zeros(n)
    centres = []
    for i, turn in enumerate(turns_deg):
        start = 10.0 + leg_s * (i + 1) + turn_s * i
        heading += turn * np.clip((t - start) / turn_s, 0.0, 1.0)
        centres.append(start + turn_s / 2)
    heading += drift_deg_s * (t - t[0]) + noise_deg * rng.standard_normal(n)
    return t, np.radians(heading), centres


def test_left_and_right_turns_with_drift_and_noise_are_found_with_their_sign_and_angle():
    t, heading, centres = heading_walk([-90.0, 90.0, 180.0, -60.0])
    turns = [tr for tr in detect_turns(t, heading, DetectionParams()) if tr.confidence >= 0.5]
    assert [round(tr.angle / 10) * 10 for tr in turns] == pytest.approx([-90, 90, 180, -60], abs=15)
    assert [tr.t for tr in turns] == pytest.approx(centres, abs=1.0)
    assert all(tr.decided > tr.t and tr.confidence > 0.6 for tr in turns)


def test_no_turn_on_a_straight_drifting_noisy_walk():
    t, heading, _ = heading_walk([], leg_s=120.0, drift_deg_s=2.0, noise_deg=8.0)
    assert detect_turns(t, heading, DetectionParams()) == []


def test_a_turn_while_standing_is_not_a_corner():
    """Turning on the spot at the start (no steps before): no walking before the turn, no corner."""
    t, heading, _ = heading_walk([90.0], leg_s=20.0, noise_deg=0.0)
    walking = t[t > 31.0]  # the walker starts walking only after the turn
    assert detect_turns(t, heading, DetectionParams(), walking_t=walking) == []
    with pytest.raises(InputError, match="increasing"):
        detect_turns(t[::-1], heading, DetectionParams())


def test_reference_turns_and_matching_by_time_and_sign():
    """North 30 m then east 30 m at 1.25 m/s: one right turn of 90° at 23.2 s in the reference."""
    x = np.concatenate([np.zeros(30), np.arange(1, 31) * 1.0])
    y = np.concatenate([np.arange(30) * 1.0, np.full(30, 29.0)])
    t = np.arange(60) * 0.8
    truth = reference_turns(t, x, y, DetectionParams(turn_min_deg=60.0))
    assert len(truth) == 1 and truth[0].angle == pytest.approx(90.0, abs=10) and truth[0].t == pytest.approx(23.2, 1)
    right, left, late = Turn(24.0, 23, 25, 85.0, 0.9, 27), Turn(23.5, 23, 25, -90.0, 0.9, 27), \
        Turn(40.0, 39, 41, 90.0, 0.9, 43)
    assert match_turns([right, late], truth, 3.0) == ([(0, 0)], 0.5, 1.0)
    assert match_turns([left], truth, 3.0) == ([], 0.0, 0.0)  # the wrong side is no match
    pairs, p, r = match_turns([], [], 3.0)
    assert pairs == [] and np.isnan(p) and np.isnan(r)


def test_map_corners_carry_their_angle_and_arms():
    ss = l_corridor()
    graph, _, _ = build_portal_graph(ss, load_profiles())
    pois = extract_pois(ss, graph, corner_angle=60)
    corners = [p for p in pois if p["type"] == "Co"]
    assert corners and all(60 < p["angle"] <= 180 - 20 and np.isfinite([p["arm_a"], p["arm_b"]]).all()
                           for p in corners)
    assert all(p["angle"] is None for p in pois if p["type"] != "Co")


def corner_db(arms_c1=(270.0, 0.0), arms_c2=(180.0, 270.0)):
    """The two corners of PATH (east 60 m, north 40 m, west 60 m: two left turns), with their arms."""
    def corner(pid, x, y, arms):
        a, b = arms
        angle = abs((b - (a + 180.0) + 180.0) % 360.0 - 180.0)
        return {"poi_id": pid, "type": "Co", "level": "0", "x": x, "y": y, "angle": angle, "arm_a": a, "arm_b": b}
    return POIDatabase.from_records([corner("c1", X0 + 60, Y0, arms_c1), corner("c2", X0 + 60, Y0 + 40, arms_c2),
                                     {"poi_id": "x", "type": "Co", "level": "0", "x": X0 + 58, "y": Y0 + 2,
                                      "angle": 30.0, "arm_a": 0.0, "arm_b": 150.0}])


def test_a_left_turn_matches_a_corner_turning_left_not_one_turning_right_or_by_another_angle():
    db = corner_db()
    near = np.array([0, 2])
    # arriving heading east (90°) at c1, whose arms go west (back) and north: a 90° left turn
    assert db.corner_mismatch(near, -90.0, 90.0) == pytest.approx([0.0, 60.0])
    assert db.corner_mismatch(near[:1], 90.0, 90.0)[0] == pytest.approx(180.0)  # right turn: other side
    assert db.corner_mismatch(near[:1], 90.0, np.nan)[0] == pytest.approx(0.0)  # direction unknown: size only
    tol = DetectionParams().angle_tolerance_deg
    idx, _ = db.nearest("Co", X0 + 58, Y0 + 2, 10.0, 0.0, turn=(-90.0, 90.0, tol))
    assert db.ids[idx] == "c1"  # not the 30° corner right where the walker is
    assert db.nearest("Co", X0 + 58, Y0 + 2, 10.0, 0.0, turn=(90.0, 90.0, tol))[0] is None
    assert db.nearest("Co", X0 + 58, Y0 + 2, 10.0, 0.0, turn=(-35.0, 90.0, tol))[0] == 2


def test_turns_of_the_pdr_reset_the_filter_at_the_map_corners_turning_the_same_way():
    steps, truth, _ = walk(PATH, scale=0.8, heading_noise=np.radians(4), rng=np.random.default_rng(2))
    drift = np.radians(0.1) * (steps.t - steps.t[0])
    steps = Steps(steps.t, steps.length, steps.frequency, np.mod(steps.heading + drift, 2 * np.pi), steps.height,
                  steps.level_change)
    params = DetectionParams(radius_m=12.0)
    cands = candidates_for(None, None, params, steps)  # no motion model: corners from the turns alone
    events = [c for c in cands if not c.reason]
    assert [(c.poi_type, c.kind) for c in events] == [("Co", "turn")] * 2
    assert [c.angle for c in events] == pytest.approx([-90.0, -90.0], abs=15)
    obs = POIObserver(cands, corner_db(), params, steps=steps)
    _, reset = replay(steps, obs)
    assert [r["poi_id"] for r in obs.detections if r["accepted"]] == ["c1", "c2"]
    assert reset["observations"].sum() == 2
    # the same corners drawn turning right (arms swapped to the other side): no match, no reset
    wrong = POIObserver(cands, corner_db((270.0, 180.0), (180.0, 90.0)), params, steps=steps)
    replay(steps, wrong)
    assert not any(r["accepted"] for r in wrong.detections), wrong.detections
    assert all("turning -" in r["reason"] for r in wrong.detections if r["kind"] == "turn")


def test_offline_detection_of_turns_without_a_model():
    steps, truth, _ = walk(PATH, heading_noise=np.radians(3), rng=np.random.default_rng(5))

    def positions(q):
        q = np.asarray(q, float)
        inside = (q >= steps.t[0]) & (q <= steps.t[-1])
        x, y = np.interp(q, steps.t, truth[:, 0]), np.interp(q, steps.t, truth[:, 1])
        return np.where(inside, x, np.nan), np.where(inside, y, np.nan), np.where(inside, 0.0, np.nan)

    rows = detect_pois(None, None, corner_db(), positions, DetectionParams(), steps=steps)
    assert [(r["poi_id"], r["accepted"]) for r in rows] == [("c1", True), ("c2", True)]
    assert all(r["poi_angle"] == pytest.approx(90.0) and r["angle"] < 0 for r in rows)
    with pytest.raises(InputError, match="needs a motion model"):
        candidates_for(None, None, DetectionParams(corners="both"), steps)
    with pytest.raises(InputError, match="corners"):
        DetectionParams(corners="gyro")


def test_turns_on_stairs_or_across_a_level_change_give_no_corner_reset():
    """A stairwell's landings turn the walker too: a turn during a barometric vertical move is rejected, and
    so is a corner whose level the walker left (a lift ride) before the reset could be applied."""
    steps, _, _ = walk(PATH, heading_noise=np.radians(3), rng=np.random.default_rng(5))
    first, second = [c for c in candidates_for(None, None, DetectionParams(), steps) if not c.reason]
    ride = steps.t > second.t  # the walker stands 20 s in a lift right after the second turn was decided
    steps.t[ride] += 20.0
    steps.meta["vertical_segments"] = [{"t_start": first.event_t - 1.0, "t_end": first.event_t + 5.0,
                                        "mode": "stairs"},
                                       {"t_start": second.t + 2.0, "t_end": second.t + 15.0, "mode": "elevator"}]
    cands = candidates_for(None, None, DetectionParams(), steps)
    assert [c.reason for c in cands] == ["turn during a vertical move (stairs)", ""]
    obs = POIObserver(cands, corner_db(), DetectionParams(radius_m=12.0), steps=steps)
    replay(steps, obs)
    assert [(r["accepted"], r["reason"]) for r in obs.detections] == [
        (False, "turn during a vertical move (stairs)"), (False, "a vertical move (elevator) since the corner")]


def test_a_replay_started_after_a_turn_does_not_reset_at_it():
    steps, _, _ = walk(PATH, heading_noise=np.radians(3), rng=np.random.default_rng(5))
    cands = candidates_for(None, None, DetectionParams(), steps)
    later = steps.select(steps.t > cands[0].event_t + 1.0)
    obs = POIObserver(cands, corner_db(), DetectionParams(radius_m=12.0), steps=later)
    g = graph_from_lines([PATH], crs="EPSG:32632")
    flt = GraphParticleFilter(GraphArrays.from_navgraph(g), FilterParams(), 500, np.random.default_rng(1))
    i = int(np.searchsorted(steps.t, later.t[0]))
    flt.run(later, tuple(walk(PATH, rng=np.random.default_rng(5))[1][i]), observer=obs)
    assert [r["poi_id"] for r in obs.detections] == ["c2"]  # c1 was passed before the first step


def test_corners_cut_by_the_walker_are_turns():
    """Microsoft trace b57090: the walker cuts a zigzag's 73–98° corners, the PDR heading turns by 45–53°, 4–6 s
    apart. Such turns count from turn_min_deg = 40° (with 50° most were lost)."""
    for seed in (5, 7):
        t, heading, centres = heading_walk([46.0, -53.0, 47.0], leg_s=4.0, seed=seed)
        turns = [tr for tr in detect_turns(t, heading, DetectionParams()) if tr.confidence >= 0.5]
        assert [tr.t for tr in turns] == pytest.approx(centres, abs=1.0)
        assert np.sign([tr.angle for tr in turns]).tolist() == [1.0, -1.0, 1.0]


@pytest.mark.parametrize("measure", [True, False])
def test_a_turn_corner_far_from_the_estimate_is_not_a_reset(measure):
    """The map's corner of the first turn is drawn 9 m up the next corridor (within R = 12 m, turning the same
    way): it disagrees with the cloud (as a measurement: the cloud holds too little near it; as a reset: its
    reset point is farther than corner_max_jump_m), so it is rejected; the second is used."""
    steps, _, _ = walk(PATH, heading_noise=np.radians(3), rng=np.random.default_rng(5))
    db = corner_db()
    db.y[0] += 9.0
    params = DetectionParams(radius_m=12.0, corner_measure=measure)
    obs = POIObserver(candidates_for(None, None, params, steps), db, params, steps=steps)
    _, rec = replay(steps, obs)
    first, second = obs.detections
    assert first["poi_id"] == "c1" and not first["accepted"] and first["jump"] > params.corner_max_jump_m
    assert "disagrees with the cloud" in first["reason"]
    assert second["poi_id"] == "c2" and second["accepted"] and rec["observations"].sum() == 1


def test_a_wrong_corner_does_not_move_a_right_cloud():
    """The map lacks the first turn's corner but has one 7 m before it on the corridor, turning the same way
    (under corner_max_jump_m, so a reset accepted it): as a reset, the cloud moved onto it and the error of
    the next 15 steps grew from 0.1 to 2.6–2.9 m; as a measurement (the default) the cloud keeps its place."""
    steps, truth, _ = walk(PATH, heading_noise=np.radians(3), rng=np.random.default_rng(5))
    wrong = POIDatabase.from_records([{"poi_id": "w", "type": "Co", "level": "0", "x": X0 + 53, "y": Y0,
                                       "angle": 90.0, "arm_a": 270.0, "arm_b": 0.0}])

    def error_after(params, seed):
        cands = candidates_for(None, None, params, steps)
        obs = POIObserver(cands, wrong, params, steps=steps)
        _, rec = replay(steps, obs, seed)
        k = int(np.searchsorted(steps.t, cands[0].t))
        assert obs.detections[0]["poi_id"] == "w" and obs.detections[0]["jump"] == pytest.approx(7.0, abs=0.5)
        return float(np.hypot(rec["x"] - truth[:, 0], rec["y"] - truth[:, 1])[k:k + 15].mean()), obs.detections[0]

    for seed in (1, 2):
        err, row = error_after(DetectionParams(radius_m=12.0), seed)
        assert err < 0.5 and row["accepted"] and row["matches"] == 1 and 0.05 < row["consistency"] < 0.1
        assert error_after(DetectionParams(radius_m=12.0, corner_measure=False), seed)[0] > 2.0  # the reset


def test_a_turn_measures_every_matching_corner_and_gives_a_lost_cloud_a_foothold():
    """Two corners turning like the walker, 6 m apart: the measurement weighs the cloud toward both (the
    nearest alone was the reset's); a cloud 4 m off a lone right corner gets a share of particles there."""
    from pednav.core.motion.detection import POIMeasurement

    g = graph_from_lines([PATH], crs="EPSG:32632")
    flt = GraphParticleFilter(GraphArrays.from_navgraph(g), FilterParams(), 2000, np.random.default_rng(1))
    flt.initialise(X0 + 30, Y0, start_sigma=20.0)  # spread along the first corridor, x 0…60
    corners = ((X0 + 20, Y0), (X0 + 26, Y0))
    row = {}
    assert POIMeasurement(0, *corners[0], 3.0, 0.0, "test", points=corners, sigma=2.0, floor=0.01, share=0.0,
                             min_consistency=0.05, row=row).apply_to(flt)
    x = flt._positions()[0] + flt.g.origin[0]
    w = np.exp(flt.logw.astype(float))
    near = [w[np.abs(x - cx) < 2.0].sum() for cx, _ in corners]
    assert min(near) > 0.25 and sum(near) > 0.6  # both corners hold the weight (within 1 σ), about equally
    lost = GraphParticleFilter(GraphArrays.from_navgraph(g), FilterParams(), 2000, np.random.default_rng(2))
    lost.initialise(X0 + 40, Y0, start_sigma=0.5)
    row = {}
    assert POIMeasurement(0, X0 + 36, Y0, 2.0, 0.0, "test", points=((X0 + 36, Y0),), sigma=1.0, floor=0.05,
                             share=0.3, min_consistency=0.0, row=row).apply_to(lost)
    x = lost._positions()[0] + lost.g.origin[0]
    at_corner = np.mean(np.abs(x - (X0 + 36)) <= 2.0)
    assert 0.2 < at_corner < 0.45 and row["consistency"] < 0.05  # ≈ 0.3 × (1 − consistency) re-drawn there
