"""Trace readers: real files (counts, rates, value ranges) and constructed problem cases."""

import numpy as np
import pytest
from pyproj import Geod

from pednav.core.errors import InputError
from pednav.core.traces import detect_format, load_trace

IPIN = "ipin2023-track3-nuremberg/logfiles/"
MS = "indoor-location-competition-20-site1-F1/path_data_files/"
HCU = "ipin21data-hcu-hamburg/"
OX = "oxford-step-counter-validation/"


def _kinds(trace):
    return {i.kind for i in trace.issues}


def _norm_median(series):
    return float(np.median(np.linalg.norm(series.values, axis=1)))


# ---------------------------------------------------------------- real data


@pytest.mark.realdata
def test_ipin_trial01(data_dir):
    path = data_dir / IPIN / "IPIN2023_T3_TrainingTrial01_repetition01.txt"
    assert detect_format(path) == "ipin"
    tr = load_trace(path)
    # line counts of the file: 11521 ACCE, 23048 GYRO, 11522 MAGN, 1440 PRES, 475 GNSS (232 repeats), 14 POSI
    assert (len(tr.acc), len(tr.gyro), len(tr.mag), len(tr.pressure)) == (11521, 23048, 11522, 1440)
    assert round(tr.acc.rate) == 50 and round(tr.gyro.rate) == 100
    assert len(tr.gnss) == 475 - 232
    assert any(i.kind == "duplicate" and i.sensor == "gnss" and i.count == 232 for i in tr.issues)
    assert 9.0 < _norm_median(tr.acc) < 10.6
    assert 20 < _norm_median(tr.mag) < 80
    assert 975 < tr.pressure.values.min() < tr.pressure.values.max() < 978
    assert 230 < tr.time_span()[1] < 233
    ref = tr.reference
    assert len(ref) == 14 and ref.kind == "landmarks" and np.all(ref.level == 0)
    assert ref.t[0] == pytest.approx(61.4235) and ref.y[0] == pytest.approx(49.461316433032)
    assert np.all(np.abs(ref.x - 11.111) < 0.001)
    assert np.nanmin(tr.gnss.accuracy) >= 3 and np.nanmax(tr.gnss.accuracy) < 60 and np.nanmax(tr.gnss.satellites) <= 40
    assert abs(tr.meta["t0_unix"] - 1686729677.0) < 5  # GNSS unix time − app time


@pytest.mark.realdata
def test_ipin_trial51_levels(data_dir):
    tr = load_trace(data_dir / IPIN / "IPIN2023_T3_TrainingTrial51_repetition02.txt")
    assert (len(tr.acc), len(tr.gyro), len(tr.mag), len(tr.pressure)) == (15078, 15078, 15078, 3016)
    assert list(tr.reference.level) == [0, -1, -1, -2, -2, -1, -1, 0, 0, -1, -1, -2, -2, -1, -1, 0]
    assert round(tr.pressure.rate) == 10


@pytest.mark.realdata
def test_msilc_trace_and_frame(data_dir):
    path = data_dir / MS / "5dd9ef979191710006b57086.txt"
    assert detect_format(path) == "msilc"
    tr = load_trace(path)
    assert len(tr.acc) == len(tr.gyro) == len(tr.mag) == 5755
    assert round(tr.acc.rate) == 50 and tr.pressure is None and tr.gnss is None
    assert "missing_sensor" in _kinds(tr)
    assert 113 < tr.time_span()[1] < 115
    ref = tr.reference
    assert len(ref) == 17 and ref.crs == "EPSG:4326" and np.all(ref.level == 0)  # F1 = ground floor
    # local (197.70462, 82.66885) m from the SW corner of the GeoJSON box → WGS84 and back
    frame = tr.meta["local_frame"]
    assert frame["width"] == pytest.approx(239.8175, abs=1e-3)
    az, _, dist = Geod(ellps="WGS84").inv(frame["lon0"], frame["lat0"], ref.x[0], ref.y[0])
    east, north = dist * np.sin(np.radians(az)), dist * np.cos(np.radians(az))
    assert np.hypot(east - 197.70462, north - 82.66885) < 1.0
    assert ref.x.min() > 120.07 and ref.x.max() < 120.08 and 30.29 < ref.y.min() < 30.295


@pytest.mark.realdata
def test_hcu_folder_and_ground_truth(data_dir):
    folder = data_dir / HCU / "SensorLog/Zero2fourExperiment"
    assert detect_format(folder) == "hcu"
    assert detect_format(folder / "acc.csv") == "hcu"
    tr = load_trace(folder)
    assert all(len(getattr(tr, s)) == 16640 for s in ("acc", "gyro", "mag", "pressure"))
    assert round(tr.acc.rate) == 100
    assert 1015 < tr.pressure.values.min() < 1016 and tr.pressure.values.max() < 1018.2
    wp = tr.reference
    assert len(wp) == 10 and wp.kind == "landmarks" and wp.crs == "EPSG:32632"  # 9 waypoints, the last repeated
    assert list(wp.level) == [0, 0, 0, 1, 1, 1, 4, 4, 4, 4]  # EG 1.3 m, 1OG 7.6 m, 4OG 19.6 m
    gt = load_trace(folder, reference=data_dir / HCU / "GroundTruthZero2Four.csv")
    assert len(gt.reference) == 182 and gt.reference.kind == "track"
    assert len(gt.meta["waypoints"]) == 10
    assert 566550 < gt.reference.x.min() < gt.reference.x.max() < 566620


@pytest.mark.realdata
@pytest.mark.parametrize("name,steps,app", [("user1_hand_1506421989895.csv", 326, 311),
                                             ("user1_frontpocket_1506422223341.csv", 327, 338)])
def test_oxford(data_dir, name, steps, app):
    path = data_dir / OX / name
    assert detect_format(path) == "oxford"
    tr = load_trace(path)
    assert tr.step_count == steps and tr.meta["app_step_count"] == app
    assert len(tr.meta["step_times"]) == steps
    assert round(tr.acc.rate) == 100 and 190 < tr.time_span()[1] < 195
    assert tr.sensors() == ["acc"]
    assert 9.0 < _norm_median(tr.acc) < 10.5


# ------------------------------------------------------------ constructed


IPIN_HEAD = "% LogFile created by the 'GetSensorData' App for Android.\n"


def _ipin_lines(n=200, rate=50.0, g_units=False):
    t = np.arange(n) / rate
    acc = (np.array([0.1, 0.2, 1.0]) if g_units else np.array([0.5, 1.0, 9.7]))
    lines = [IPIN_HEAD]
    for k, tk in enumerate(t):
        z = acc[2] + 0.01 * (k % 3)
        lines.append(f"ACCE;{tk + 0.003:.4f};{tk + 100:.4f};{acc[0]:.4f};{acc[1]:.4f};{z:.4f};3\n")
        lines.append(f"GYRO;{tk + 0.003:.4f};{tk + 100:.4f};0.01;0.02;0.0;3\n")
    return lines


def test_ipin_bad_line_reported_with_line_number(tmp_path):
    lines = _ipin_lines()
    lines.insert(10, "ACCE;1.0;101.0;0.5;oops;9.7;3\n")
    path = tmp_path / "trial.log"  # extension says nothing: the content decides
    path.write_text("".join(lines))
    with pytest.raises(InputError, match="line 11"):
        load_trace(path)
    tr = load_trace(path, skip_bad_lines=True)
    bad = [i for i in tr.issues if i.kind == "bad_line"]
    assert len(bad) == 1 and bad[0].count == 1 and "line 11" in bad[0].message
    assert len(tr.acc) == 200
    assert {"mag", "pressure"} <= {i.sensor for i in tr.issues if i.kind == "missing_sensor"}


def test_acceleration_in_g_is_converted(tmp_path):
    path = tmp_path / "g.txt"
    path.write_text("".join(_ipin_lines(g_units=True)))
    tr = load_trace(path)
    assert "unit" in _kinds(tr)
    assert 9.5 < _norm_median(tr.acc) < 10.5


def test_out_of_order_duplicates_and_gaps(tmp_path):
    folder = tmp_path / "walk"
    folder.mkdir()
    t_ms = 1.6e12 + np.concatenate([np.arange(0, 1000, 10), np.arange(3000, 4000, 10)])  # 2 s gap
    t_ms = np.concatenate([t_ms[:50], t_ms[51:52], t_ms[50:51], t_ms[52:], t_ms[-1:]])  # swap + duplicate
    rows = "\n".join(f"{t:.0f} 0.1 0.2 9.8" for t in t_ms)
    (folder / "acc.csv").write_text(rows + "\n")
    tr = load_trace(folder)
    kinds = {i.kind: i for i in tr.issues}
    assert kinds["out_of_order"].count == 1 and kinds["duplicate"].count == 1
    assert kinds["gap"].count == 1 and "2.01 s" in kinds["gap"].message
    assert np.all(np.diff(tr.acc.t) > 0) and len(tr.acc) == 200


def test_gpx_gnss_and_reference(tmp_path):
    gpx = tmp_path / "track.xml"
    gpx.write_text("""<?xml version="1.0"?>
<gpx version="1.1" creator="test" xmlns="http://www.topografix.com/GPX/1/1"><trk><trkseg>
<trkpt lat="53.54" lon="9.99"><ele>5</ele><time>2021-03-17T05:17:11Z</time><hdop>1.2</hdop><sat>9</sat></trkpt>
<trkpt lat="53.5401" lon="9.9901"><ele>5.5</ele><time>2021-03-17T05:17:12Z</time><hdop>1.4</hdop><sat>8</sat></trkpt>
<trkpt lat="53.5402" lon="9.9902"><time>2021-03-17T05:17:13Z</time></trkpt>
</trkseg></trk></gpx>""")
    assert detect_format(gpx) == "gpx"
    tr = load_trace(gpx)
    assert len(tr.gnss) == 3 and list(tr.gnss.t) == [0, 1, 2]
    assert tr.gnss.hdop[1] == pytest.approx(1.4) and np.isnan(tr.gnss.hdop[2]) and tr.gnss.satellites[0] == 9
    assert tr.meta["t0_unix"] == pytest.approx(1615958231.0)
    ref = load_trace(gpx, kind="reference").reference
    assert len(ref) == 3 and ref.crs == "EPSG:4326" and ref.y[2] == pytest.approx(53.5402)
    bad = tmp_path / "bad.gpx"
    bad.write_text('<gpx><trk><trkseg><trkpt lat="1" lon="2"></trkpt></trkseg></trk></gpx>')
    with pytest.raises(InputError, match="time"):
        load_trace(bad)


def test_unknown_format_names_the_file(tmp_path):
    path = tmp_path / "notes.csv"
    path.write_text("hello, world\n")
    with pytest.raises(InputError, match="notes.csv.*unknown trace format"):
        load_trace(path)
    with pytest.raises(InputError, match="not found"):
        load_trace(tmp_path / "missing.txt")
