"""core.replay_tables: the one output schema of a replay (Processing and the dock both write it)."""

from datetime import datetime, timezone

import numpy as np
import pytest
from shapely.geometry import LineString

from pednav.core.filter.synthetic import graph_from_lines, walk
from pednav.core.replay import ReplayConfig, run_replay
from pednav.core.replay_tables import replay_tables, step_datetimes
from pednav.core.traces.model import Reference

X0, Y0 = 500000.0, 5930000.0
UTM = "EPSG:32632"
PATH = [(X0, Y0), (X0 + 40, Y0), (X0 + 40, Y0 + 30)]


@pytest.fixture(scope="module")
def result():
    g = graph_from_lines([PATH[:2], PATH[1:]], crs=UTM)
    steps, truth, _ = walk(PATH, scale=1.05, rng=np.random.default_rng(2))
    ref = Reference(t=steps.t, x=truth[:, 0], y=truth[:, 1], level=np.zeros(len(truth)), crs=UTM)
    walkable = {0.0: LineString(PATH).buffer(1.5)}
    return run_replay(None, g, ReplayConfig(particles=300, seed=1), reference=ref, start=PATH[0], steps=steps,
                      walkable=walkable)


def test_every_table_and_its_values(result):
    tables = {t.name: t for t in replay_tables(result, "walk", t0_unix=1_600_000_000.0)}
    assert list(tables) == ["trajectory", "pdr", "reference", "tracks", "errors", "statistics"]
    n = len(result)
    traj = tables["trajectory"]
    assert len(traj.features) == n and traj.geometry == "point"
    first = traj.features[0].attributes
    assert set(first) == {name for name, _ in traj.fields}
    assert first["datetime"] == datetime.fromtimestamp(1_600_000_000.0 + result.t[0], tz=timezone.utc)
    assert first["x"] == pytest.approx(result.x[0]) and traj.features[0].geometry.x == pytest.approx(result.x[0])
    np.testing.assert_allclose([f.attributes["error"] for f in traj.features], result.error["graph"])
    kinds = [f.attributes["kind"] for f in tables["tracks"].features]
    assert kinds == ["filtered", "pdr", "surface", "reference"]
    pdr_line = tables["tracks"].features[1]
    assert len(pdr_line.geometry.coords) == n + 1  # from the start point
    assert pdr_line.attributes["mean"] == pytest.approx(result.stats["pdr"]["mean"])
    runs = {f.attributes["run"]: f.attributes["mean"] for f in tables["statistics"].features}
    assert runs == pytest.approx({"filtered": result.stats["graph"]["mean"], "pdr": result.stats["pdr"]["mean"],
                                  "surface": result.stats["surface"]["mean"]})


def test_reprojection_keeps_lengths_in_metres(result):
    shift = lambda x, y: (np.asarray(x) / 1000.0, np.asarray(y) / 1000.0)  # noqa: E731 - a fake "CRS"
    plain = {t.name: t for t in replay_tables(result)}
    moved = {t.name: t for t in replay_tables(result, to_output=shift)}
    a, b = plain["tracks"].features[0], moved["tracks"].features[0]
    assert b.attributes["length_m"] == pytest.approx(a.attributes["length_m"])
    assert b.geometry.length == pytest.approx(a.geometry.length / 1000.0)
    assert moved["trajectory"].features[5].attributes["x"] == pytest.approx(result.x[5] / 1000.0)
    assert moved["trajectory"].features[5].attributes["error"] == plain["trajectory"].features[5].attributes["error"]


def test_datetimes_without_an_absolute_clock():
    assert step_datetimes([0.0, 1.5])[1] == datetime(2000, 1, 1, 0, 0, 1, 500000, tzinfo=timezone.utc)
