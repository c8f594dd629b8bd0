"""Property-based tests of the trace readers: arbitrary bytes, truncated and corrupted files never crash
(only InputError), never hang (a deadline per example), never give NaN times, values or positions."""

import tempfile
from datetime import timedelta
from pathlib import Path

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from pednav.core.errors import InputError
from pednav.core.traces import load_reference, load_trace, write_pednav_csv

FAST = settings(max_examples=100, deadline=timedelta(seconds=2), derandomize=True)


def _valid_files():
    """One small valid file of each text format, as bytes."""
    t = np.arange(150) / 50.0
    ipin = "% LogFile created by the 'GetSensorData' App for Android.\n" + "".join(
        f"ACCE;{tk:.3f};{tk + 100:.3f};0.1;0.2;{9.8 + 0.5 * np.sin(9 * tk):.3f};3\n"
        f"GYRO;{tk:.3f};{tk + 100:.3f};0.01;0.0;0.02;3\n" for tk in t) + \
        "GNSS;1.0;1686729678.0;49.46;11.11;300.0;0.0;5.0;0.0;12;10\nPOSI;1.5;1;49.4613;11.1112;0;1\n"
    msilc = "#\tSiteID:x\tFloorName:F1\n#\tstartTime:1574000000000\n" + "".join(
        f"{1574000000000 + int(tk * 1000)}\tTYPE_ACCELEROMETER\t0.1\t0.2\t9.8\t3\n"
        f"{1574000000000 + int(tk * 1000)}\tTYPE_GYROSCOPE\t0.0\t0.0\t0.01\t3\n" for tk in t) + \
        "1574000001000\tTYPE_WAYPOINT\t10.5\t20.25\n"
    truth = "".join(f"{1606391913755 + 1000 * k}\t{566578.0 + k:.3f}\t{5932830.0 + k:.3f}\t19.6\n" for k in range(30))
    sensors = "".join(f"{1606391913755 + 10 * k} 0.1 0.2 9.8\n" for k in range(150))
    gpx = ('<?xml version="1.0"?><gpx version="1.1" xmlns="http://www.topografix.com/GPX/1/1"><trk><trkseg>'
           + "".join(f'<trkpt lat="53.54{k}" lon="9.99{k}"><time>2021-03-17T05:17:1{k}Z</time></trkpt>'
                     for k in range(10)) + "</trkseg></trk></gpx>")
    return {"ipin.txt": ipin.encode(), "msilc.txt": msilc.encode(), "truth.csv": truth.encode(),
            "acc.csv": sensors.encode(), "walk.gpx": gpx.encode()}


VALID = _valid_files()


def _pednav_single():
    from pednav.core.traces.model import SensorSeries, Trace

    t = np.arange(100) / 50.0
    trace = Trace(name="w", source="w", acc=SensorSeries(t, np.tile([0.1, 0.2, 9.8], (100, 1)), "m/s²"))
    with tempfile.TemporaryDirectory() as folder:
        path = write_pednav_csv(trace, Path(folder) / "walk.csv")
        return path.read_bytes()


VALID["pednav.csv"] = _pednav_single()


def _assert_clean(trace):
    for name in trace.SENSORS:
        series = getattr(trace, name)
        if series is not None:
            assert np.isfinite(series.t).all() and np.isfinite(series.values).all(), name
    for ref in (trace.reference, trace.meta.get("waypoints")):
        if ref is not None:
            assert np.isfinite(ref.t).all() and np.isfinite(ref.x).all() and np.isfinite(ref.y).all()
    if trace.gnss is not None:
        assert np.isfinite(trace.gnss.lat).all() and np.isfinite(trace.gnss.lon).all()


def _read(name, data, folder_file=False):
    """Write ``data`` and read it (a lone file, or ``acc.csv`` of a sensor folder); only InputError may escape."""
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / name
        path.write_bytes(data)
        if folder_file:
            (Path(folder) / "gyr.csv").write_bytes(VALID["acc.csv"])
        try:
            trace = load_trace(path.parent if folder_file else path)
        except InputError as exc:
            assert exc.source is not None, exc  # every refusal names its file
            return None
        _assert_clean(trace)
        return trace


@FAST
@given(st.binary(max_size=4096), st.sampled_from(["walk.txt", "walk.csv", "walk.gpx"]))
def test_arbitrary_bytes_never_crash(data, name):
    _read(name, data)


@FAST
@given(st.binary(max_size=2048))
def test_arbitrary_bytes_as_a_sensor_file_never_crash(data):
    _read("acc.csv", data, folder_file=True)


@FAST
@given(st.sampled_from(sorted(VALID)), st.floats(0, 1))
def test_truncated_files_never_crash(name, where):
    data = VALID[name]
    _read(name, data[:int(where * len(data))], folder_file=name == "acc.csv")


@FAST
@given(st.sampled_from(sorted(VALID)), st.floats(0, 1), st.binary(min_size=1, max_size=12))
def test_corrupted_files_never_crash(name, where, junk):
    data = VALID[name]
    at = int(where * len(data))
    _read(name, data[:at] + junk + data[at + len(junk):], folder_file=name == "acc.csv")


@FAST
@given(st.floats(0, 1), st.binary(min_size=1, max_size=12))
def test_corrupted_ground_truth_as_a_reference_never_gives_nan(where, junk):
    data = VALID["truth.csv"]
    at = int(where * len(data))
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "truth.csv"
        path.write_bytes(data[:at] + junk + data[at + len(junk):])
        try:
            ref = load_reference(path)
        except InputError:
            return
        assert np.isfinite(ref.t).all() and np.isfinite(ref.x).all() and np.isfinite(ref.y).all()
