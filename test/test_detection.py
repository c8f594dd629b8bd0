"""Model files and online POI detection (candidates, ρ, sequences, POI search, filter observer)."""

import json
from pathlib import Path

import numpy as np
import pytest
import skops.io as sio

from pednav.core.errors import InputError
from pednav.core.motion.datasets import from_simulated
from pednav.core.motion.detection import (
    DetectionParams,
    POIDatabase,
    POIObserver,
    WindowDecisions,
    candidates_for,
    find_candidates,
    segmentation_lengths,
)
from pednav.core.motion.model import load_model, save_model
from pednav.core.motion.training import train_model

REPO = Path(__file__).resolve().parent.parent
WALKS = REPO / "resources" / "sample" / "walks"


class Sneaky:
    """A type no allow-list knows: loading it would run its code."""

    def __reduce__(self):
        return (print, ("pwned",))


def decisions(labels, length=1.5, hop=0.5, mean=None):
    mean = mean or {}
    labels = np.array(labels, dtype=object)
    t_end = length + hop * np.arange(len(labels))
    rho = np.array([length / mean.get(c, length) for c in labels])
    return WindowDecisions(t_end - length, t_end, np.full(len(labels), length), labels, rho)


def test_sequences_name_top_and_bottom_of_stairs():
    labels = ["NW"] * 4 + ["US"] * 6 + ["NW"] * 4 + ["Static"] * 3 + ["DS"] * 4 + ["NW"] * 3
    cands = [c for c in find_candidates(decisions(labels), DetectionParams(confirm=2)) if not c.reason]
    assert [(c.cls, c.poi_type) for c in cands] == [("NW>US", "DS"), ("US>NW", "US"), ("NW>DS", "US"),
                                                    ("DS>NW", "DS")]
    assert cands[0].t == pytest.approx(1.5 + 0.5 * 5)  # confirmed by the 2nd US window (causal)


def test_direct_classes_rho_band_confirmation_and_repeats():
    mean = {"Co": 1.8, "EU": 1.5}
    labels = ["NW", "Co", "Co", "NW", "EU", "EU", "EU", "EU", "NW", "Co", "NW"]
    params = DetectionParams(refractory_s=10.0, confirm=2)
    out = find_candidates(decisions(labels, length=1.8, mean={"NW": 1.5, **mean}), params)
    kinds = [(c.cls, c.reason.split(" ")[0] if c.reason else "event") for c in out]
    assert ("Co", "event") in kinds and ("Co", "unconfirmed") in kinds
    eu = [c for c in out if c.cls == "EU"]
    assert len(eu) == 1 and eu[0].rho == pytest.approx(1.2) and not eu[0].reason  # inside [0.75, 1.25]
    narrow = find_candidates(decisions(labels, length=1.8, mean={"NW": 1.5, **mean}),
                             DetectionParams(rho_band=0.1, confirm=2))
    assert [c.reason.startswith("rho") for c in narrow if c.cls == "EU"] == [True]


def test_rho_band_rejects_a_class_seen_on_a_window_of_the_wrong_length():
    mean = {"Do_Entry": 3.5}
    out = find_candidates(decisions(["Do_Entry"] * 4, length=1.5, mean=mean))
    assert out and all(c.reason.startswith("rho") for c in out)
    out = find_candidates(decisions(["Do_Entry"] * 4, length=3.5, mean=mean))
    assert [c.poi_type for c in out if not c.reason] == ["Do"]


def pois():
    return POIDatabase.from_records([
        {"poi_id": "c1", "type": "Co", "level": "0", "x": 10.0, "y": 0.0},
        {"poi_id": "c2", "type": "Co", "level": "1", "x": 3.0, "y": 0.0},
        {"poi_id": "e1", "type": "E", "level": "0;1;2", "x": 0.0, "y": 30.0},
    ])


def test_poi_search_nearest_of_type_within_radius_and_level():
    db = pois()
    assert db.nearest("Co", 0, 0, 12.0, level=0) == (0, 10.0)  # c2 is nearer but on level 1
    assert db.nearest("Co", 0, 0, 5.0, level=1) == (1, 3.0)
    idx, d = db.nearest("Co", 0, 0, 5.0, level=0)
    assert idx is None and d == pytest.approx(10.0)
    assert db.nearest("Do", 0, 0, 50.0) == (None, None)
    with pytest.raises(InputError, match="field 'type' is 'X'"):
        POIDatabase.from_records([{"poi_id": 1, "type": "X", "x": 0, "y": 0}])


def test_a_lift_is_found_on_the_current_level_only():
    # one shaft drawn on two floors: its 4th-floor POI is 3 cm nearer, the walker is on the 1st floor
    db = POIDatabase.from_records([
        {"poi_id": "e4", "type": "E", "level": "4", "x": 0.0, "y": 0.0},
        {"poi_id": "e1", "type": "E", "level": "1", "x": 0.03, "y": 0.0},
        {"poi_id": "far", "type": "E", "level": "1", "x": 30.0, "y": 0.0},
    ])
    assert db.nearest("E", -0.5, 0.0, 10.0, level=1)[0] == 1
    assert db.nearest("E", -0.5, 0.0, 10.0, level=4)[0] == 0
    # no lift POI on this level, or the one on it out of reach: none (a reset elsewhere would change the level)
    assert db.nearest("E", -0.5, 0.0, 10.0, level=2) == (None, None)
    assert db.nearest("E", 25.0, 0.0, 10.0, level=4) == (None, pytest.approx(25.0))


def test_observer_returns_observations_and_records_every_candidate():
    from pednav.core.motion.detection import Candidate

    cands = [Candidate(5.0, "Co", "Co", 1.0, 1.8, "class"), Candidate(6.0, "Co", "Co", 2.0, 3.5, "class", "rho x"),
             Candidate(9.0, "EU", "E", 1.0, 1.5, "class"), Candidate(12.0, "Co", "Co", 1.0, 1.8, "class")]
    obs = POIObserver(cands, pois(), DetectionParams(radius_m=12.0))
    assert obs.observe(0, 4.0, (0.0, 0.0), 0.0) == []
    out = obs.observe(1, 6.5, (1.0, 0.0), 0.0)  # a corner: a measurement of every corner within R, c1 only here
    assert [(o.step, o.x, o.y, o.radius, o.level, o.source, o.points) for o in out] == [
        (1, 10.0, 0.0, 1.5, 0.0, "poi:Co:c1", ((10.0, 0.0),))]
    out = obs.observe(2, 9.5, (0.0, 0.0), 0.0)
    assert out == []  # the elevator is 30 m away: outside R
    out = obs.observe(3, 20.0, (40.0, 0.0), 0.0)
    assert out == []
    rows = obs.detections
    assert [r["accepted"] for r in rows] == [True, False, False, False]
    assert rows[0]["jump"] == pytest.approx(9.0) and rows[0]["distance"] <= 12.0
    assert rows[1]["reason"] == "rho x" and rows[2]["reason"].startswith("no E POI within R=12 m (nearest 30.0")
    assert all(r["distance"] is None or not r["accepted"] or r["distance"] <= 12.0 for r in rows)


def test_a_lift_event_resets_on_the_level_the_ride_has_reached():
    # the lift ride was recognised at t = 8 s, 6 s after it began on level 1; by then the barometer has
    # taken the filter to level 4: the reset uses the lift's POI on level 4, not the departure level's
    from pednav.core.motion.detection import Candidate

    db = POIDatabase.from_records([{"poi_id": "e1", "type": "E", "level": "1", "x": 0.0, "y": 0.0},
                                   {"poi_id": "e4", "type": "E", "level": "4", "x": 0.03, "y": 0.0}])
    obs = POIObserver([Candidate(8.0, "EU", "E", 1.0, 1.5, "class", event_t=2.0)], db, DetectionParams())
    assert obs.observe(0, 2.0, (0.0, 0.0), 1.0) == []
    out = obs.observe(1, 8.5, (0.0, 0.0), 4.0)
    assert [(o.level, o.source) for o in out] == [(4.0, "poi:E:e4")]


@pytest.fixture(scope="module")
def sim_model(tmp_path_factory):
    """A small model trained on the simulated sample walk (10 trees, RF-MI only)."""
    from pednav.core.traces import load_trace

    train = [from_simulated(load_trace(WALKS / "campus_tour"))]
    val = [from_simulated(load_trace(WALKS / "campus_tour_back"))]
    model, evs, S, V, report = _train_with_split(train, val)
    path = tmp_path_factory.mktemp("model") / "sim.skops"
    save_model(model, path)
    return model, path, evs, S, V, report


def _train_with_split(train, val):
    # one trace per group would give a single group: cut the training walk in two halves for the grouped CV
    lt = train[0]
    mid = 0.5 * (lt.segments[0].t_start + lt.segments[-1].t_end)
    from dataclasses import replace

    a = replace(lt, segments=[s for s in lt.segments if s.t_end <= mid], group="sim:first-half")
    b = replace(lt, segments=[s for s in lt.segments if s.t_start >= mid], group="sim:second-half")
    return train_model([a, b], val, "MI", "RF", selectors=["MI"], classifiers=["RF"], n_trees=10, n_splits=2,
                       hop=0.5)


def test_simulated_training_is_marked_and_model_roundtrips(sim_model, tmp_path):
    model, path, evs, S, V, report = sim_model
    assert S.simulated.all() and "SIMULATED" in report
    assert {"Do_Entry", "Do_Exit", "Co", "NW"} <= set(model.classes)
    loaded = load_model(path)
    assert loaded.classes == model.classes and loaded.definition == model.definition
    assert loaded.mean_durations == pytest.approx(model.mean_durations)
    np.testing.assert_array_equal(loaded.predict(V.X[:20]), model.predict(V.X[:20]))
    assert evs[0].validation["classes"].oa > 0.5


def test_model_with_other_feature_definition_or_types_is_refused(sim_model, tmp_path):
    model, path, *_ = sim_model
    obj = sio.load(path, trusted=sio.get_untrusted_types(file=path))
    header = json.loads(obj["header"])
    header["definition"]["cutoff_hz"] = 4.0
    bad = tmp_path / "bad.skops"
    sio.dump({"header": json.dumps(header), "pipeline": obj["pipeline"]}, bad)
    with pytest.raises(InputError, match="feature definition differs.*cutoff_hz"):
        load_model(bad)
    header["definition"]["cutoff_hz"] = 5.0
    header["classes"] = header["classes"] + ["Jump"]
    sio.dump({"header": json.dumps(header), "pipeline": obj["pipeline"]}, bad)
    with pytest.raises(InputError, match="classes"):
        load_model(bad)
    sio.dump({"header": obj["header"], "pipeline": Sneaky()}, bad)
    with pytest.raises(InputError, match="allow-list.*Sneaky"):
        load_model(bad)
    from sklearn.linear_model import LogisticRegression

    from pednav.core.motion.classifiers import make_pipeline

    sio.dump({"header": obj["header"], "pipeline": LogisticRegression()}, bad)
    with pytest.raises(InputError, match="allow-list.*LogisticRegression"):  # not a type of PedNav's pipelines
        load_model(bad)
    sio.dump({"header": obj["header"], "pipeline": make_pipeline("FS", "RF")}, bad)
    with pytest.raises(InputError, match="classes"):  # not fitted on the model's classes
        load_model(bad)
    bad.write_bytes(b"not a zip")
    with pytest.raises(InputError, match="not a skops model"):
        load_model(bad)


def test_detection_on_the_simulated_walk_back(sim_model):
    from pednav.core.motion.detection import detect_pois, trace_positions
    from pednav.core.traces import load_trace

    model, *_ = sim_model
    trace = load_trace(WALKS / "campus_tour_back")
    lengths = segmentation_lengths(model)
    assert 1.5 in lengths and any(abs(v - model.mean_durations["Do_Entry"]) < 1e-3 for v in lengths)
    positions, crs, used = trace_positions(trace)
    assert used == "reference"
    # POIs at the true door / corner positions of the walk (from its ground-truth labels)
    segs = from_simulated(trace).segments
    t_mid = np.array([(s.t_start + s.t_end) / 2 for s in segs if s.label in ("Do_Entry", "Do_Exit", "Co")])
    types = ["Do" if s.label.startswith("Do") else "Co" for s in segs if s.label in ("Do_Entry", "Do_Exit", "Co")]
    x, y, _ = positions(t_mid)
    db = POIDatabase.from_records([{"poi_id": i, "type": ty, "level": None, "x": x[i], "y": y[i]}
                                   for i, ty in enumerate(types)])
    params = DetectionParams(radius_m=8.0, confirm=2, min_probability=0.0)  # a 10-tree model: low votes
    rows = detect_pois(trace, model, db, positions, params)
    accepted = [r for r in rows if r["accepted"]]
    assert accepted, "no POI detected on the simulated walk"
    assert all(r["distance"] <= params.radius_m for r in accepted)
    doors = [r for r in accepted if r["poi_type"] == "Do"]
    assert len(doors) >= 2  # the walk crosses 4 doors
    assert len(candidates_for(trace, model, params)) == len(rows)
