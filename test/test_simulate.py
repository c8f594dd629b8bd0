"""Walk simulator: determinism, ground truth, GNSS indoors/outdoors, labels, file round trip, PDR round trip."""

import numpy as np
import pytest
from shapely.geometry import LineString, Point

from pednav.core.errors import InputError
from pednav.core.feature_sets import Feature
from pednav.core.pdr import run_pdr
from pednav.core.pdr.reference_errors import reference_errors
from pednav.core.simulate import RoutePart, SimParams, route_parts_from_features, simulate_walk
from pednav.core.traces import load_trace, write_pednav_csv
from pednav.core.vocabulary import CLASSES

X0, Y0 = 566000.0, 5932000.0
CRS = "EPSG:32632"


def _route():
    return [
        RoutePart(LineString([(X0, Y0), (X0 + 60, Y0), (X0 + 60, Y0 + 40)]), 0, False),
        RoutePart(LineString([(X0 + 60, Y0 + 40), (X0 + 60, Y0 + 70), (X0 + 30, Y0 + 70)]), 0, True),
        RoutePart(LineString([(X0 + 30, Y0 + 70), (X0 + 30, Y0 + 76)]), [0, 1], True, "stairs"),
        RoutePart(LineString([(X0 + 30, Y0 + 76), (X0 + 10, Y0 + 76)]), 1, True),
        RoutePart(Point(X0 + 10, Y0 + 76), (1, 3), True, "elevator"),
        RoutePart(LineString([(X0 + 10, Y0 + 76), (X0 + 10, Y0 + 100)]), 3, True),
    ]


@pytest.fixture(scope="module")
def walk():
    return simulate_walk(_route(), SimParams(), seed=3, crs=CRS)


def test_same_seed_same_trace_other_seed_differs(walk):
    again = simulate_walk(_route(), SimParams(), seed=3, crs=CRS)
    other = simulate_walk(_route(), SimParams(), seed=4, crs=CRS)
    assert np.array_equal(walk.acc.values, again.acc.values) and np.array_equal(walk.gnss.lat, again.gnss.lat)
    assert walk.meta["labels"] == again.meta["labels"]
    assert len(other.acc) != len(walk.acc) or not np.allclose(walk.acc.values, other.acc.values)


def test_ground_truth_and_sensors(walk):
    assert walk.simulated and walk.sensors() == ["acc", "gyro", "mag", "pressure"]
    assert walk.acc.rate == pytest.approx(100.0) and walk.pressure.rate == pytest.approx(25.0)
    ts = walk.meta["true_steps"]
    assert ts["length"].sum() == pytest.approx(60 + 40 + 30 + 30 + 6 + 20 + 24, abs=1e-6)
    ref = walk.reference
    assert ref.x[-1] == pytest.approx(X0 + 10, abs=0.01) and ref.y[-1] == pytest.approx(Y0 + 100, abs=0.01)
    assert ref.level[0] == 0 and ref.level[-1] == 3 and ref.height[-1] == pytest.approx(12.0, abs=0.01)
    assert 9.0 < np.median(np.linalg.norm(walk.acc.values, axis=1)) < 10.6
    assert walk.pressure.values[-1] < walk.pressure.values[0] - 1.3  # 12 m up ≈ 1.45 hPa


def test_gnss_only_outdoors_and_degraded_near_the_building(walk):
    g = walk.gnss
    outdoor_end = min(s for s, e, c in walk.meta["labels"] if c == "Do_Entry") + 1.0
    assert len(g) > 30 and g.t.max() < outdoor_end + 1.0
    first, last = slice(0, 10), slice(-5, None)  # far from the building vs at its door
    assert np.mean(g.hdop[last]) > np.mean(g.hdop[first]) and np.mean(g.snr[last]) < np.mean(g.snr[first])
    assert np.isfinite(g.accuracy).all() and (g.satellites >= 4).all()


def test_labels(walk):
    labels = walk.meta["labels"]
    classes = {c for _, _, c in labels}
    assert classes <= set(CLASSES)
    assert {"Static", "NW", "Co", "US", "EU", "Do_Entry"} <= classes
    assert all(a < b for a, b, _ in labels)
    (us0, us1, _), = [x for x in labels if x[2] == "US"]
    ts = walk.meta["true_steps"]
    on_stairs = ts["t"][(ts["t"] > us0 + 1e-3) & (ts["t"] <= us1 + 1e-3)]  # steps end at their time; labels in ms
    assert len(on_stairs) == 20  # 6 m of stairs at 0.30 m per step


def test_pdr_round_trip_follows_the_route(walk):
    sp = SimParams()
    steps = run_pdr(walk, sp.user_height, sp.pdr_params())
    ts = walk.meta["true_steps"]
    assert abs(len(steps) - len(ts["t"])) <= 0.02 * len(ts["t"])
    assert steps.length.sum() == pytest.approx(ts["length"].sum(), rel=0.03)
    modes = [(s["mode"], s["levels"]) for s in steps.meta["vertical_segments"]]
    assert modes == [("stairs", 1), ("elevator", 2)]
    # heading offset = the simulated mean hand misalignment; what is left is the simulated drift
    err = reference_errors(walk, steps, heading_offset=-np.radians(walk.meta["misalignment_mean_deg"]))
    walked = np.concatenate([[0], np.cumsum(ts["length"])])[np.searchsorted(ts["t"], err.t)]
    assert np.all(err.error <= 0.03 * walked + 2.0), float(np.max(err.error - 0.03 * walked))
    assert err.pdr_level[-1] == 3


def test_pednav_csv_round_trip_folder_and_single_file(walk, tmp_path):
    folder = write_pednav_csv(walk, tmp_path / "walk")
    back = load_trace(folder)
    assert back.simulated and back.meta["labels"] == [tuple(x) for x in walk.meta["labels"]]
    assert np.allclose(back.acc.values, walk.acc.values, atol=1e-6) and len(back.gnss) == len(walk.gnss)
    assert np.allclose(back.reference.x, walk.reference.x, atol=1e-3)
    assert np.isnan(back.gnss.altitude).sum() == 0
    assert len(back.meta["true_steps"]["t"]) == len(walk.meta["true_steps"]["t"])
    single = write_pednav_csv(walk, tmp_path / "walk.csv")
    one = load_trace(single)
    assert len(one.acc) == len(walk.acc) and len(one.pressure) == len(walk.pressure)
    assert np.allclose(one.gnss.lon, walk.gnss.lon, atol=1e-7) and one.simulated
    assert "nan" not in single.read_text()[:200000].lower()


def test_route_from_features_and_bad_parts():
    feats = [Feature(1, LineString([(0, 0), (20, 0)]), {"level": "0", "indoor": "no", "kind": "footway"}),
             Feature(2, LineString([(20, 6), (20, 0)]), {"level": "0;1", "indoor": "yes", "kind": "steps"}),
             Feature(3, LineString([(20, 6), (0, 6)]), {"level": "1", "indoor": 1, "kind": None})]
    parts = route_parts_from_features(feats, "level", "indoor", "kind")
    assert [p.kind for p in parts] == ["walk", "stairs", "walk"]
    assert parts[1].geometry.coords[0] == (20.0, 0.0)  # reversed to join the previous part
    assert list(parts[1].levels) == [0.0, 1.0] and parts[0].indoor is False and parts[2].levels == 1.0
    with pytest.raises(InputError, match="feature 9"):
        route_parts_from_features([Feature(9, LineString([(0, 0), (1, 0)]), {"indoor": "maybe"})], None, "indoor")
    with pytest.raises(InputError, match="CRS"):
        simulate_walk([RoutePart(LineString([(0, 0), (30, 0)]), 0, False)], seed=1)
    with pytest.raises(InputError, match="kind"):
        simulate_walk([RoutePart(LineString([(0, 0), (30, 0)]), 0, True, "ladder")], seed=1)
