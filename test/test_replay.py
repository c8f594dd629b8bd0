"""run_replay on constructed cases: outputs, baselines, determinism, progress/cancel, bad inputs."""

import numpy as np
import pytest
from pyproj import CRS, Transformer
from shapely.geometry import LineString

from pednav.core.errors import CancelledError, InputError
from pednav.core.filter.synthetic import graph_from_lines, walk
from pednav.core.replay import PER_STEP_FIELDS, ReplayConfig, run_replay
from pednav.core.report import from_replay, html_report, level_map
from pednav.core.traces.model import Reference, Steps

X0, Y0 = 500000.0, 5930000.0
UTM = "EPSG:32632"
PATH = [(X0, Y0), (X0 + 60, Y0), (X0 + 60, Y0 + 40)]


@pytest.fixture(scope="module")
def case():
    g = graph_from_lines([PATH[:2], PATH[1:], [(X0 + 60, Y0), (X0 + 90, Y0)]], crs=UTM)
    steps, truth, _ = walk(PATH, scale=1.1, heading_bias=np.radians(10), heading_noise=np.radians(3),
                           rng=np.random.default_rng(5))
    ref = Reference(t=steps.t, x=truth[:, 0], y=truth[:, 1], level=np.zeros(len(truth)), crs=UTM)
    return g, steps, truth, ref


def replay(case, **kw):
    g, steps, _, ref = case
    kw.setdefault("config", ReplayConfig(particles=1000, seed=3))
    return run_replay(None, kw.pop("graph", g), reference=kw.pop("reference", ref), start=PATH[0], steps=steps, **kw)


def test_outputs_and_baselines(case):
    g, steps, truth, _ = case
    walkable = {0.0: LineString(PATH + [(X0 + 90, Y0)]).buffer(1.5)}
    r = replay(case, walkable=walkable)
    n = len(steps)
    assert len(r) == n and r.start_source == "start"
    for name in PER_STEP_FIELDS:
        assert r.filtered[name].shape == (n,)
    assert r.cloud_xy.shape == (n, 200, 2) and r.cloud_xy.dtype == np.float64  # UTM coordinates to the mm
    assert r.cloud_w.shape == (n, 200) and r.cloud_w.dtype == np.float32
    assert set(r.stats) == {"graph", "pdr", "surface"}
    assert r.stats["graph"]["mean"] < 3.0
    assert r.stats["pdr"]["mean"] > 2 * r.stats["graph"]["mean"]  # heading bias and scale hurt PDR only
    assert r.stats["surface"]["mean"] < r.stats["pdr"]["mean"]
    np.testing.assert_allclose(r.pdr_xy[0], np.array(PATH[0]) + steps.length[0] * np.array(
        [np.sin(steps.heading[0]), np.cos(steps.heading[0])]))
    for arr in list(r.filtered.values()) + list(r.surface.values()):
        if arr.dtype.kind == "f":
            assert np.isfinite(arr).all()
    text = html_report([from_replay("L", r)], layers=level_map(r.crs, g))
    assert "surface" in text and text.count("base64") >= 5


def test_same_seed_same_result(case):
    a, b = replay(case), replay(case)
    for k in a.filtered:
        np.testing.assert_array_equal(a.filtered[k], b.filtered[k])
    np.testing.assert_array_equal(a.cloud_xy, b.cloud_xy)


def test_progress_and_cancel(case):
    seen = []
    replay(case, progress=lambda f, m=None: seen.append(f))
    assert seen[-1] == 1.0 and len(seen) > len(case[1]) and all(np.diff(seen) >= 0)

    def cancel(f, m=None):
        if f > 0.3:
            raise CancelledError("stop")

    with pytest.raises(CancelledError):
        replay(case, progress=cancel)


def test_graph_in_geographic_crs_is_reprojected(case):
    g, steps, truth, ref = case
    to_geo = Transformer.from_crs(UTM, "EPSG:4326", always_xy=True)
    geo = graph_from_lines([np.column_stack(to_geo.transform(*np.asarray(line.coords).T))
                            for line in g.edge_geometry], crs="EPSG:4326")
    r = replay(case, graph=geo)
    assert CRS.from_user_input(r.crs).to_epsg() == 32632
    assert r.stats["graph"]["mean"] < 3.0  # START and reference (UTM) met the reprojected graph


def test_start_from_reference_when_nothing_else(case):
    g, steps, _, ref = case
    r = run_replay(None, g, ReplayConfig(particles=500), reference=ref, steps=steps)
    assert r.start_source == "reference"


def test_bad_inputs(case):
    g, steps, _, ref = case
    e = np.zeros(0)
    with pytest.raises(InputError, match="no detected step"):
        run_replay(None, g, ReplayConfig(), start=PATH[0], steps=Steps(e, e, e, e, e, e))
    late = Reference(t=ref.t + 1e4, x=ref.x, y=ref.y, level=ref.level, crs=UTM)
    with pytest.raises(InputError, match="no time overlap"):
        run_replay(None, g, ReplayConfig(), reference=late, start=PATH[0], steps=steps)
    with pytest.raises(InputError, match=r"nearest is 200\.0 m away"):
        run_replay(None, g, ReplayConfig(), start=(X0 + 30, Y0 - 200), steps=steps)
    with pytest.raises(InputError, match="no start position"):
        run_replay(None, g, ReplayConfig(), steps=steps)
    with pytest.raises(InputError, match="p_uturn"):
        run_replay(None, g, ReplayConfig.of(p_uturn=2.0), start=PATH[0], steps=steps)
