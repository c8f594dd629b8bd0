"""The start (order of sources, GNSS gating, start time), levels from the map (start level, relative reference
levels, storey heights) and the replay without a map: constructed cases, in core and through Processing."""

from dataclasses import replace
from types import SimpleNamespace

import numpy as np
import pytest
from pyproj import Transformer

from pednav.core.errors import InputError
from pednav.core.feature_sets import Feature, FeatureSet
from pednav.core.filter.common import GnssObservations
from pednav.core.filter.params import FilterParams
from pednav.core.filter.synthetic import graph_from_lines, walk
from pednav.core.graphs.navgraph import NavGraph
from pednav.core.pdr.vertical import map_level_changes, map_levels_after
from pednav.core.replay import ReplayConfig, run_replay
from pednav.core.start import choose_start, fix_accuracy, map_level_at
from pednav.core.traces.model import GnssFixes, Reference
from pednav.core.trajectory_evaluation import MetricReference

X0, Y0 = 500000.0, 5930000.0
UTM = "EPSG:32632"
PATH = [(X0, Y0), (X0 + 60, Y0), (X0 + 60, Y0 + 40)]
LINES = [PATH[:2], PATH[1:], [(X0 + 60, Y0), (X0 + 90, Y0)]]
CONFIG = ReplayConfig(particles=500, seed=2)


def one_floor_walk():
    steps, truth, _ = walk(PATH, heading_noise=np.radians(2), rng=np.random.default_rng(3))
    return steps, truth


def fixes_at(t, xy, accuracy, satellites):
    """GnssFixes (WGS 84) at metric UTM positions ``xy``."""
    lon, lat = Transformer.from_crs(UTM, "EPSG:4326", always_xy=True).transform(*np.asarray(xy, dtype=float).T)
    n = len(t)
    nan = np.full(n, np.nan)
    return GnssFixes(t=np.asarray(t, dtype=float), lat=np.asarray(lat), lon=np.asarray(lon), altitude=nan,
                     accuracy=np.asarray(accuracy, dtype=float), hdop=nan, snr=nan,
                     satellites=np.asarray(satellites, dtype=float))


# ------------------------------------------------------------------ start: order, gating, start time
def test_a_gnss_fix_failing_the_test_is_never_a_start():
    steps, _ = one_floor_walk()
    t1 = float(steps.t[0])
    xy = [(X0 + 30, Y0 + 20), (X0 + 20, Y0 + 20), (X0 + 1, Y0 + 1)]
    fixes = fixes_at([t1, t1 + 1, t1 + 2], xy, accuracy=[5.0, np.nan, 6.0], satellites=[0, 10, 8])
    gnss = GnssObservations.from_fixes(fixes, UTM, FilterParams())
    start = choose_start(steps.t, gnss=gnss, gnss_accuracy=fix_accuracy(fixes))
    assert start.source == "gnss" and start.sigma == 6.0  # 0 satellites, then no accuracy: refused
    assert start.x == pytest.approx(X0 + 1, abs=1e-6)
    bad = fixes_at([t1, t1 + 1], xy[:2], accuracy=[5.0, np.nan], satellites=[0, 10])
    with pytest.raises(InputError, match=r"no start position.*refused as a start \(first: 0 satellites < 4\)"):
        choose_start(steps.t, gnss=GnssObservations.from_fixes(bad, UTM, FilterParams()),
                     gnss_accuracy=fix_accuracy(bad))


def test_order_of_start_sources():
    steps, truth = one_floor_walk()
    ref = MetricReference(t=steps.t, x=truth[:, 0], y=truth[:, 1], level=np.zeros(len(truth)))
    fixes = fixes_at([steps.t[0]], [(X0 + 5, Y0)], accuracy=[4.0], satellites=[9])
    gnss = GnssObservations.from_fixes(fixes, UTM, FilterParams())
    acc = fix_accuracy(fixes)
    given = choose_start(steps.t, (X0, Y0), 2.0, 1.5, ref, gnss, acc)
    assert (given.source, given.sigma, given.level) == ("start", 1.5, 2.0)
    on_ref = choose_start(steps.t, None, np.nan, None, ref, gnss, acc)
    assert (on_ref.source, on_ref.level) == ("reference", 0.0) and np.isnan(on_ref.sigma)  # the filter's σ
    assert choose_start(steps.t, None, np.nan, None, None, gnss, acc).source == "gnss"


def test_steps_before_the_start_time_are_not_integrated():
    """The phone's calibration motions before an IPIN walk: 20 phantom steps before the first landmark."""
    steps, truth = one_floor_walk()
    k = 20
    landmarks = Reference(t=steps.t[k:], x=truth[k:, 0], y=truth[k:, 1], level=np.zeros(len(truth) - k), crs=UTM,
                          kind="landmarks")
    g = graph_from_lines(LINES, crs=UTM)
    r = run_replay(None, g, CONFIG, reference=landmarks, steps=steps)
    assert len(r) == len(steps) - k and r.steps.meta["skipped_before_start"] == k
    assert r.start_source == "reference" and r.start.t == steps.t[k]
    assert r.stats["pdr"]["max"] < 1.0  # launched at the landmark, the phantom steps left out
    early = run_replay(None, g, CONFIG, reference=landmarks, steps=steps, start_time=float(steps.t[5]))
    assert len(early) == len(steps) - 5


# ------------------------------------------------------------------ levels from the map
def relative_reference(steps, truth):
    """A one-floor walk whose levels come from heights: "level 0" whatever the building's numbering."""
    return Reference(t=steps.t, x=truth[:, 0], y=truth[:, 1], level=np.zeros(len(truth)), crs=UTM,
                     levels_relative=True)


def test_one_floor_walk_with_relative_levels_starts_on_the_map_level():
    steps, truth = one_floor_walk()
    g = graph_from_lines(LINES, levels=[3.0] * 3, crs=UTM)
    r = run_replay(None, g, CONFIG, reference=relative_reference(steps, truth), start=(X0, Y0), steps=steps)
    assert r.start_level == 3.0 and r.level_source == "the map"
    assert np.all(r.filtered["level"] == 3.0) and np.all(r.pdr_level == 3.0)
    for run in ("graph", "pdr"):
        assert r.stats[run]["floor_checked"] == len(steps) and r.stats[run]["wrong_floor"] == 0


def test_relative_levels_anchor_at_a_start_in_the_middle_of_the_walk():
    """A START at a later step (the start-anywhere bench): the reference's relative levels are anchored at
    that step's time, not at the reference's first point (which shifted the upper floor by one)."""
    steps, truth = one_floor_walk()
    half = len(steps) // 2
    ref = Reference(t=steps.t, x=truth[:, 0], y=truth[:, 1], level=np.where(np.arange(len(steps)) < half, 0.0, 1.0),
                    crs=UTM, levels_relative=True)
    g = graph_from_lines(LINES, levels=[1.0] * 3, crs=UTM)
    later = steps.select(np.arange(len(steps)) >= half + 2)
    x, y = truth[half + 1]
    r = run_replay(None, g, CONFIG, reference=ref, start=(x, y, 1.0), steps=later)
    assert np.all(r.reference_level[np.isfinite(r.reference_level)] == 1.0)
    assert r.stats["pdr"]["wrong_floor"] == 0 and r.stats["graph"]["wrong_floor"] == 0


def test_start_level_overrides_and_relative_levels_follow_it():
    """Issue 15: START_LEVEL=4 on a one-floor walk reported 11 wrong floors for every run."""
    steps, truth = one_floor_walk()
    g = graph_from_lines(LINES + [[(X0, Y0 + 3), (X0 + 60, Y0 + 3)]], levels=[4.0] * 3 + [5.0], crs=UTM)
    walkable = {4.0: g.edge_geometry[0].union(g.edge_geometry[1]).union(g.edge_geometry[2]).buffer(1.5)}
    r = run_replay(None, g, CONFIG, reference=relative_reference(steps, truth), start=(X0, Y0, 4.0), steps=steps,
                   walkable=walkable)
    assert r.level_source == "START_LEVEL"
    assert {run: st["wrong_floor"] for run, st in r.stats.items()} == {"graph": 0, "pdr": 0, "surface": 0}
    assert np.isnan(map_level_at(g, X0, Y0, 10.0))  # levels 4 and 5 both within 10 m: ambiguous
    no_point = run_replay(None, g, CONFIG, reference=relative_reference(steps, truth), steps=steps, start_level=4.0)
    assert no_point.start_source == "reference" and no_point.start_level == 4.0
    assert no_point.stats["graph"]["wrong_floor"] == 0 and np.all(no_point.filtered["level"] == 4.0)


def test_level_mismatch_is_named_as_such():
    steps, truth = one_floor_walk()
    g = graph_from_lines(LINES, levels=[4.0] * 3, crs=UTM)
    absolute = Reference(t=steps.t, x=truth[:, 0], y=truth[:, 1], level=np.zeros(len(truth)), crs=UTM)
    with pytest.raises(InputError, match=r"level mismatch.*start is on level 0 \(from the reference\).*nearest, "
                                         r"0\.0 m away, on level 4\): set START_LEVEL"):
        run_replay(None, g, CONFIG, reference=absolute, start=(X0, Y0), steps=steps)


def test_a_storey_of_another_height_counts_one_level():
    """Storeys of 5.8 m: a 5.8 m flight is one level and two flights (11.6 m) are two, not round(11.6 / 4) = 3;
    HCU (floors at 1.3, 7.6 and 19.6 m): the 6.3 m EG → 1OG flight is one level, the 12 m lift ride 1OG → 4OG."""
    storeys = {float(k): 5.8 * k for k in range(5)}
    assert map_levels_after([{"dh": 5.7}, {"dh": 11.4}, {"dh": -17.5}], 0.0, storeys) == [1.0, 3.0, 0.0]
    hcu = {0.0: 1.3, 1.0: 7.6, 4.0: 19.6}
    assert map_levels_after([{"dh": 6.0}, {"dh": 11.8}, {"dh": -12.3}], 0.0, hcu) == [1.0, 4.0, 1.0]
    change, segs = map_level_changes(np.arange(10.0), [{"dh": 11.4, "t_change": 3.2, "levels": 3}], 0.0, storeys)
    assert change.tolist() == [0, 0, 0, 0, 2, 0, 0, 0, 0, 0] and segs[0]["levels"] == 2


def edge_layer(graph, elevation):
    """The graph's edges as a FeatureSet with a floor_elevation field (what a map with storey heights carries)."""
    feats = []
    for f in graph.edge_features():
        lv = f.attributes["level_from"]
        attrs = dict(f.attributes, floor_elevation=elevation[lv] if lv == f.attributes["level_to"] else None)
        feats.append(Feature(f.fid, f.geometry, attrs))
    return FeatureSet("edges", graph.crs, feats)


def test_replay_counts_barometric_changes_against_the_map_storeys():
    """Five floors 5.8 m apart joined by stairs; the barometer climbs 11.6 m, which the PDR (4 m a storey)
    counts as 3 levels: on the map it is two storeys, level 0 → 2."""
    a, b = (X0, Y0), (X0 + 40, Y0)
    lines = [[a, b] for _ in range(5)] + [[b, b] for _ in range(4)]
    levels = [float(k) for k in range(5)] + [(float(k), float(k + 1)) for k in range(4)]
    g = graph_from_lines(lines, kinds=["corridor"] * 5 + ["stairs"] * 4, levels=levels, crs=UTM)
    graph = NavGraph.from_edge_features(edge_layer(g, {float(k): 5.8 * k for k in range(5)}))
    assert graph.level_elevation == {float(k): pytest.approx(5.8 * k) for k in range(5)}
    steps, truth, _ = walk([a, b, a], rng=np.random.default_rng(1))
    half = len(steps) // 2
    change = np.zeros(len(steps), dtype=int)
    change[half] = 3  # round(11.6 / 4.0)
    steps = replace(steps, level_change=change, height=np.where(np.arange(len(steps)) >= half, 11.6, 0.0),
                    meta={"vertical_segments": [{"dh": 11.6, "t_change": float(steps.t[half]), "levels": 3,
                                                 "mode": "stairs"}]})
    ref = Reference(t=steps.t, x=truth[:, 0], y=truth[:, 1], level=np.where(np.arange(len(steps)) >= half, 2.0, 0.0),
                    crs=UTM)
    r = run_replay(None, graph, CONFIG, reference=ref, start=(X0, Y0, 0.0), steps=steps)
    assert r.pdr_level[-1] == 2.0 and r.filtered["level"][-1] == 2.0
    assert r.stats["pdr"]["wrong_floor"] == 0 and r.stats["graph"]["wrong_floor"] <= 2  # the change's step


# ------------------------------------------------------------------ replay without a map
def test_replay_without_a_map_is_the_pdr_baseline():
    steps, truth = one_floor_walk()
    ref = Reference(t=steps.t, x=truth[:, 0], y=truth[:, 1], level=np.zeros(len(truth)), crs=UTM)
    r = run_replay(SimpleNamespace(name="walk", gnss=None, reference=ref), None, CONFIG, reference=ref,
                   start=(X0, Y0), steps=steps)
    assert not r.has_graph and set(r.stats) == {"pdr"} and r.cloud_xy is None
    assert r.stats["pdr"]["n"] == len(steps) and r.stats["pdr"]["floor_checked"] == len(steps)
    from pednav.core.report import from_replay, html_report

    assert "no graph given: PDR baseline" in html_report([from_replay("walk", r)])


# ------------------------------------------------------------------ through Processing
SAMPLE_WALK = "resources/sample/walks/campus_tour/trace.json"


def _layer(path):
    from qgis.core import QgsVectorLayer

    lyr = QgsVectorLayer(str(path), "layer", "ogr")
    assert lyr.isValid(), path
    return lyr


def test_processing_replay_without_edges_and_lines(run_alg, tmp_path):
    from pathlib import Path

    walk_file = Path(__file__).resolve().parent.parent / SAMPLE_WALK
    res = run_alg("replay", {"TRACE": str(walk_file), "OUTPUT_TRAJECTORY": str(tmp_path / "t.gpkg"),
                             "OUTPUT_REPORT": str(tmp_path / "r.html")})
    assert "OUTPUT_LINES" not in res or not res["OUTPUT_LINES"]
    feats = list(_layer(res["OUTPUT_TRAJECTORY"]).getFeatures())
    assert len(feats) > 300
    f = feats[10]
    assert f["x"] == pytest.approx(f["pdr_x"]) and f["error"] == pytest.approx(f["error_pdr"])
    assert f["k"] is None or f["k"] != f["k"] or str(f["k"]) == "NULL"
    assert "no graph given: PDR baseline" in (tmp_path / "r.html").read_text(encoding="utf-8")


def test_processing_evaluate_takes_pdr_steps(run_alg, tmp_path):
    from pathlib import Path

    from qgis.core import QgsProcessingFeedback

    walk_file = Path(__file__).resolve().parent.parent / SAMPLE_WALK
    pdr = run_alg("pdr", {"TRACE": str(walk_file), "OUTPUT_STEPS": str(tmp_path / "steps.gpkg"),
                          "OUTPUT_TRACK": "TEMPORARY_OUTPUT"})
    # a step layer without a level field (as pednav:pdr wrote it before): floors not checked, and said
    from qgis.core import QgsVectorLayer

    steps = _layer(pdr["OUTPUT_STEPS"])
    bare = QgsVectorLayer(f"Point?crs={steps.crs().authid()}&field=time:double", "bare", "memory")
    bare.dataProvider().addFeatures(list(steps.getFeatures()))
    infos = []

    class Feedback(QgsProcessingFeedback):
        def pushInfo(self, info):
            infos.append(info)

    for layer, floors in ((pdr["OUTPUT_STEPS"], "points with a floor on both sides"),
                          (bare, "no field 'level': floors not checked")):
        infos.clear()
        ev = run_alg("evaluate", {"INPUT": [layer], "REFERENCE": str(walk_file),
                                  "OUTPUT_TABLE": str(tmp_path / f"e{len(floors)}.gpkg")}, feedback=Feedback())
        row = next(_layer(ev["OUTPUT_TABLE"]).getFeatures())
        assert row["n"] > 200 and 0 < row["mean"] < 50
        assert any(floors in i for i in infos), infos


@pytest.mark.realdata
@pytest.mark.parametrize("trial,skipped", [("IPIN2023_T3_TrainingTrial01_repetition01.txt", 50),
                                           ("IPIN2023_T3_TrainingTrial51_repetition02.txt", 41)])
def test_ipin_pdr_with_only_the_log_gives_the_api_figure(run_alg, data_dir, tmp_path, trial, skipped):
    """pednav:pdr with the log alone starts at the first POSI landmark, leaves out the calibration steps
    before it and, evaluated by pednav:evaluate, gives the API's error at the same landmarks, the floor right
    at every landmark evaluated (0 → −1 → −2 → −1 → 0 twice in trial 51)."""
    from pednav.core.pdr import run_pdr
    from pednav.core.start import steps_from
    from pednav.core.traces import load_trace
    from pednav.core.traces.model import dead_reckon
    from pednav.core.trajectory_evaluation import MetricReference, error_stats, evaluate

    log = data_dir / "ipin2023-track3-nuremberg/logfiles" / trial
    pdr = run_alg("pdr", {"TRACE": str(log), "OUTPUT_STEPS": str(tmp_path / "steps.gpkg"),
                          "OUTPUT_TRACK": str(tmp_path / "track.gpkg")})
    track = next(_layer(pdr["OUTPUT_TRACK"]).getFeatures())
    assert track["start"] == "reference" and track["skipped_steps"] == skipped
    ev = run_alg("evaluate", {"INPUT": [pdr["OUTPUT_STEPS"]], "REFERENCE": str(log),
                              "OUTPUT_TABLE": str(tmp_path / "e.gpkg")})
    row = next(_layer(ev["OUTPUT_TABLE"]).getFeatures())
    # the API: the same PDR launched at the first landmark, evaluated by core.trajectory_evaluation
    trace = load_trace(log)
    steps = run_pdr(trace, 1.75)
    _, _, frame = trace.reference.to_metric()
    ref = MetricReference.from_reference(trace.reference, frame.metric)
    after = steps_from(steps, ref.t[0])
    xy = dead_reckon(after, (ref.x[0], ref.y[0]))[1:]
    api = error_stats(evaluate(after.t, xy[:, 0], xy[:, 1], np.cumsum(after.level_change) + ref.level[0], ref))
    print(f"\n{trial}: Processing mean {row['mean']:.2f} m over {row['n']} landmarks, API {api['mean']:.2f} m; "
          f"floors {row['wrong_floor']} wrong of {row['floor_checked']}")
    assert row["n"] == api["n"] >= len(ref) - 2 and row["mean"] == pytest.approx(api["mean"], abs=0.2)
    assert row["floor_checked"] == row["n"] and row["wrong_floor"] == 0
