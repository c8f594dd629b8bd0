"""Batch replay (core.batch and pednav:batchreplay) on a small constructed dataset: a grid graph and walks
simulated along it, written as PedNav CSV folders, plus an unreadable file and a walk far from the graph."""

import csv
import json
import multiprocessing
import os
import signal
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import shapely
import shapely.geometry
from shapely.geometry import LineString

from pednav.core.batch import (
    CollectingWriter,
    ManifestEntry,
    make_run,
    plan_tasks,
    read_manifest,
    read_runs,
    run_batch,
)
from pednav.core.batch.__main__ import main as batch_cli
from pednav.core.batch.engine import Task, TaskQueue, TaskResult
from pednav.core.errors import CancelledError, InputError
from pednav.core.feature_sets import read_ogr
from pednav.core.filter.synthetic import grid_graph
from pednav.core.graphs.navgraph import NavGraph
from pednav.core.replay import ReplayConfig, run_replay
from pednav.core.simulate import RoutePart, simulate_walk
from pednav.core.traces import load_trace, write_pednav_csv

X0, Y0 = 500000.0, 5930000.0
CRS = "EPSG:32632"
ROUTES = {"walk0": [(X0, Y0), (X0 + 25, Y0), (X0 + 25, Y0 + 15)],
          "walk1": [(X0, Y0 + 20), (X0 + 15, Y0 + 20), (X0 + 15, Y0 + 5)]}
FAR = [(X0 + 5000, Y0), (X0 + 5030, Y0)]  # 5 km from the graph: no edge near the start
RUNS = [make_run("default", {"particles": 150}), make_run("uturn", {"particles": 150, "p_uturn": 0.1})]
SEEDS = [0, 3]


def write_edges_geojson(graph, path):
    """The graph's edge layer as GeoJSON (with its CRS), readable by OGR and QGIS."""
    feats = [{"type": "Feature", "properties": f.attributes,
              "geometry": {"type": "LineString", "coordinates": [list(c) for c in f.geometry.coords]}}
             for f in graph.edge_features()]
    crs = {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::32632"}}
    path.write_text(json.dumps({"type": "FeatureCollection", "crs": crs, "features": feats}), encoding="utf-8")
    return path


def write_walkable_geojson(graph, path):
    """The corridors (edges buffered by 1.5 m) as one walkable polygon of level 0 (surface-filter baseline)."""
    area = shapely.union_all(shapely.buffer(np.asarray(graph.edge_geometry, dtype=object), 1.5))
    crs = {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::32632"}}
    feature = {"type": "Feature", "properties": {"level": 0}, "geometry": shapely.geometry.mapping(area)}
    path.write_text(json.dumps({"type": "FeatureCollection", "crs": crs, "features": [feature]}), encoding="utf-8")
    return path


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    root = tmp_path_factory.mktemp("batch")
    graph = grid_graph(6, 4, spacing=5.0)
    write_edges_geojson(graph, root / "edges.geojson")
    write_walkable_geojson(graph, root / "walkable.geojson")
    walks = root / "walks"
    for i, (name, route) in enumerate({**ROUTES, "far": FAR}.items()):
        trace = simulate_walk([RoutePart(LineString(route), 0, True)], seed=i, crs=CRS)
        write_pednav_csv(trace, walks / name)
    (walks / "broken.txt").write_text("not a trace\n", encoding="utf-8")
    manifest = root / "manifest.csv"
    manifest.write_text("name,trace,edges,walkable\nwalk0,walks/walk0,edges.geojson,\n"
                        "walk1,walks/walk1,edges.geojson,walkable.geojson\n"  # with the surface-filter baseline
                        "broken,walks/broken.txt,edges.geojson,\nfar,walks/far,edges.geojson,\n", encoding="utf-8")
    return root


def batch(dataset, workers, **kw):
    writer = CollectingWriter()
    outcome = run_batch(read_manifest(dataset / "manifest.csv"), RUNS, SEEDS, workers=workers, writer=writer, **kw)
    return outcome, writer


def comparable(writer):
    """The summary rows (in job order) without the timings (which vary from one run to the next), and the
    trajectory points by key (trace, run, seed, method, step): they come as the replays finish."""
    summary = [{k: v for k, v in r.items() if k not in ("wall_s", "cpu_s")} for r in writer.summary]
    return summary, sorted(writer.trajectories, key=lambda point: point[2][:5])


@pytest.fixture(scope="module")
def two_workers(dataset):
    return batch(dataset, 2)


def test_batch_equals_single_replays(dataset, two_workers):
    outcome, writer = two_workers
    assert outcome.jobs == outcome.done == 4 * len(RUNS) * len(SEEDS) and not outcome.cancelled
    graph = NavGraph.from_edge_features(read_ogr(dataset / "edges.geojson"))
    rows = {(r["trace"], r["run"], r["seed"], r["method"]): r for r in writer.summary}
    points = {}
    for x, _y, row in writer.trajectories:
        points.setdefault(row[:4], []).append(x)  # keyed by (trace, run, seed, method)
    for name in ROUTES:
        trace = load_trace(dataset / "walks" / name)
        walkable = read_ogr(dataset / "walkable.geojson") if name == "walk1" else None
        for run in RUNS:
            for seed in SEEDS:
                single = run_replay(trace, graph, ReplayConfig.of(seed=seed, **run.params), walkable=walkable)
                for method, stats in single.stats.items():
                    row = rows[(name, run.name, seed, method)]
                    assert {k: row[k] for k in stats} == stats  # bit-identical statistics
                    assert row["error"] is None and row["steps"] == len(single.t)
                assert np.array_equal(points[(name, run.name, seed, "graph")], single.filtered["x"])
                assert np.array_equal(points[(name, run.name, seed, "pdr")], single.pdr_xy[:, 0])
                if walkable is not None:
                    assert np.array_equal(points[(name, run.name, seed, "surface")], single.surface["x"])
    assert {r["method"] for r in writer.summary if r["trace"] == "walk1"} == {"graph", "pdr", "surface"}


def test_failed_traces_are_recorded_and_the_batch_goes_on(two_workers):
    outcome, writer = two_workers
    failed = [r for r in writer.summary if r["error"]]
    assert outcome.failed == len(failed) == 2 * len(RUNS) * len(SEEDS)
    assert {r["trace"] for r in failed} == {"broken", "far"}
    broken = next(r for r in failed if r["trace"] == "broken")
    assert "broken.txt" in broken["error"] and "unknown trace format" in broken["error"]
    far = next(r for r in failed if r["trace"] == "far")
    assert "m away" in far["error"] and far["method"] is None and far["mean"] is None
    assert sum(r["error"] is None for r in writer.summary) == (2 + 3) * len(RUNS) * len(SEEDS)  # walk1: + surface


def test_one_worker_same_results_as_two(dataset, two_workers):
    outcome, writer = batch(dataset, 1)
    assert outcome.done == two_workers[0].done
    assert comparable(writer) == comparable(two_workers[1])


@pytest.mark.slow
def test_dask_local_cluster_same_results(dataset, two_workers):
    distributed = pytest.importorskip("distributed", reason="dask.distributed is not installed "
                                                            "(pip install \"dask[distributed]\")")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                                  dashboard_address=None) as cluster:
        outcome, writer = batch(dataset, 2, scheduler=cluster.scheduler_address)
    assert outcome.done == two_workers[0].done
    assert comparable(writer) == comparable(two_workers[1])


def test_cancel_keeps_the_finished_replays(dataset, two_workers):
    walk0 = read_manifest(dataset / "manifest.csv")[0]
    entries = [replace(walk0, name=f"copy{i}") for i in range(6)]  # 6 tasks of 4 jobs, one worker: 2 submitted

    def progress(fraction, message=None):
        if fraction > 0:  # cancel at the first finished task: the one submitted behind it still runs
            raise CancelledError("cancelled")

    writer = CollectingWriter()
    outcome = run_batch(entries, RUNS, SEEDS, workers=1, writer=writer, progress=progress)
    assert outcome.cancelled and 0 < outcome.done <= 12 < outcome.jobs == 24
    full = {(r["run"], r["seed"], r["method"]): r for r in comparable(two_workers[1])[0] if r["trace"] == "walk0"}
    kept = comparable(writer)[0]
    assert len(kept) == 2 * outcome.done and all(r["error"] is None for r in kept)
    assert all({**r, "trace": "walk0"} == full[(r["run"], r["seed"], r["method"])] for r in kept)


def test_manifest_and_runs_errors_name_the_line_and_field(tmp_path):
    bad = tmp_path / "m.csv"
    bad.write_text("trace,edge\nw,e.gpkg\n", encoding="utf-8")
    with pytest.raises(InputError, match=r"m.csv, line 1: columns edge not understood"):
        read_manifest(bad)
    bad.write_text("trace,height\nw,tall\n", encoding="utf-8")
    with pytest.raises(InputError, match=r"line 2, field 'height': expected a number, got 'tall'"):
        read_manifest(bad)
    runs = tmp_path / "runs.csv"
    runs.write_text("name,p_uturn,particle\na,0.1,100\n", encoding="utf-8")
    with pytest.raises(InputError, match=r"line 2, field 'particle': unknown run parameter"):
        read_runs(runs)
    runs.write_text("name,p_uturn\na,2\n", encoding="utf-8")
    with pytest.raises(InputError, match="p_uturn=2.0 is out of range"):
        read_runs(runs)
    runs.write_text('[{"name": "a", "p_uturn": 0.05, "particles": 300}, {"name": "b", "branch_proposal": "uniform"}]',
                    encoding="utf-8")
    runs = runs.rename(tmp_path / "runs.json")
    assert [(r.name, r.params) for r in read_runs(runs)] == [("a", {"p_uturn": 0.05, "particles": 300}),
                                                             ("b", {"branch_proposal": "uniform"})]


def test_cli_writes_a_geopackage(dataset, two_workers, tmp_path):
    runs = tmp_path / "runs.csv"
    runs.write_text("name,particles\ndefault,150\n", encoding="utf-8")
    out = tmp_path / "results.gpkg"
    code = batch_cli([str(dataset / "manifest.csv"), "--out", str(out), "--workers", "2", "--runs", str(runs),
                      "--seeds", "3", "--report", str(tmp_path / "report.html")])
    assert code == 0
    features = read_ogr(out, "summary")
    traces = [f.attributes["trace"] for f in features]
    assert list(dict.fromkeys(traces)) == ["walk0", "walk1", "broken", "far"]  # in job order, however they finished
    summary = {(f.attributes["trace"], f.attributes["method"]): f.attributes for f in features}
    expected = {(r["trace"], r["method"]): r for r in two_workers[1].summary
                if r["run"] == "default" and r["seed"] == 3}
    assert summary.keys() == expected.keys()
    for key, row in expected.items():
        assert {k: summary[key][k] for k in ("mean", "p75", "ipin_score", "error")} == \
            {k: row[k] for k in ("mean", "p75", "ipin_score", "error")}
    traj = read_ogr(out, "trajectories")
    assert len(traj) == sum(r["steps"] for r in expected.values() if r["steps"])
    assert "Ranking" in (tmp_path / "report.html").read_text(encoding="utf-8")


def test_processing_algorithm_matches_pednav_replay(dataset, two_workers, run_alg, tmp_path):
    from qgis.core import QgsVectorLayer

    edges = str(dataset / "edges.geojson")
    res = run_alg("batchreplay", {"TRACES": str(dataset / "walks"), "EDGES": [edges], "PARTICLES": 150,
                                  "SEEDS": "3", "WORKERS": 2, "OUTPUT_SUMMARY": str(tmp_path / "summary.gpkg"),
                                  "OUTPUT_TRAJECTORIES": str(tmp_path / "traj.gpkg"),
                                  "OUTPUT_REPORT": str(tmp_path / "report.html")})
    summary = list(QgsVectorLayer(res["OUTPUT_SUMMARY"], "s", "ogr").getFeatures())
    failed = {f["trace"]: f["error"] for f in summary if f["error"]}
    assert set(failed) == {"far"} and "m away" in failed["far"]  # broken.txt: not a trace, skipped by the search
    traj = QgsVectorLayer(res["OUTPUT_TRAJECTORIES"], "t", "ogr")
    batch_x = [f["x"] for f in traj.getFeatures() if f["trace"] == "walk0" and f["method"] == "graph"]
    single = run_alg("replay", {"TRACE": str(dataset / "walks" / "walk0" / "trace.json"), "EDGES": edges,
                                "PARTICLES": 150, "SEED": 3, "OUTPUT_TRAJECTORY": str(tmp_path / "single.gpkg"),
                                "OUTPUT_LINES": "TEMPORARY_OUTPUT"})
    single_x = [f["x"] for f in QgsVectorLayer(single["OUTPUT_TRAJECTORY"], "r", "ogr").getFeatures()]
    assert len(batch_x) > 20 and batch_x == single_x  # the same replay as pednav:replay, bit for bit
    assert "data:image/png;base64," in Path(res["OUTPUT_REPORT"]).read_text(encoding="utf-8")


def test_processing_algorithm_takes_a_list_of_trace_files(dataset, two_workers, run_alg, tmp_path):
    from qgis.core import QgsVectorLayer

    files = [str(dataset / "walks" / "walk0"), str(dataset / "walks" / "broken.txt")]  # a trace folder and a file
    res = run_alg("batchreplay", {"TRACE_FILES": files, "EDGES": [str(dataset / "edges.geojson")], "PARTICLES": 150,
                                  "SEEDS": "3", "WORKERS": 1, "OUTPUT_SUMMARY": str(tmp_path / "summary.gpkg")})
    rows = {(f["trace"], f["method"] or None): f  # a failed replay has no method (NULL)
            for f in QgsVectorLayer(res["OUTPUT_SUMMARY"], "s", "ogr").getFeatures()}
    assert {trace for trace, _ in rows} == {"walk0", "broken.txt"}  # named relative to their common folder
    broken = rows[("broken.txt", None)]["error"]  # listed explicitly: a failed replay, not a skipped file
    assert "broken.txt" in broken and "unknown trace format" in broken
    expected = {r["method"]: r for r in two_workers[1].summary if r["trace"] == "walk0" and r["run"] == "default"
                and r["seed"] == 3}
    assert {m for t, m in rows if t == "walk0"} == set(expected) == {"graph", "pdr"}
    for method, row in expected.items():
        assert [rows[("walk0", method)][k] for k in ("mean", "p75", "ipin_score")] == \
            [row[k] for k in ("mean", "p75", "ipin_score")]


def _task(graph, cost, index):
    return Task(entry=None, jobs=((index, None, 0),), graph=graph, cost=cost)


def test_task_queue_graph_by_graph_longest_first():
    queue = TaskQueue([_task("A", 1, 0), _task("B", 5, 1), _task("A", 4, 2), _task("A", 3, 3), _task("B", 2, 4)])
    # worker 0 claims the group with the most work (A: 8 > B: 7), worker 1 the other; each its longest first
    assert [(t.graph, t.cost) for t in (queue.take(0), queue.take(1), queue.take(0), queue.take(1))] == \
        [("A", 4), ("B", 5), ("A", 3), ("B", 2)]
    # B done: worker 1 shares A's last task (nothing measured yet to say it is not worth preparing A)
    assert queue.take(1).cost == 1 and queue.take(0) is None and queue.take(1) is None
    # Dask: one stream, graph by graph (the largest group first), each graph's longest first
    order = TaskQueue([_task("A", 1, 0), _task("B", 5, 1), _task("A", 4, 2), _task("A", 3, 3), _task("B", 2, 4)])
    assert [(t.graph, t.cost) for t in order.in_order()] == [("A", 4), ("A", 3), ("A", 1), ("B", 5), ("B", 2)]


def test_task_queue_shares_a_graph_only_when_worth_its_preparation():
    def queue_after_first_task(prepare_s):
        tasks = [_task("A", 4, 0), _task("A", 3, 1), _task("A", 3, 2), _task("B", 1, 3)]
        queue = TaskQueue(tasks)
        first = queue.take(0)
        queue.take(1)  # B, the only task there
        # A's first task took 4 s of replays (1 s per unit of cost) and prepare_s to prepare A
        queue.finished(first, TaskResult([], "w0", 4.0 + prepare_s, prepare_s, 5.0 + prepare_s))
        return queue

    cheap = queue_after_first_task(prepare_s=0.5)  # 6 s left on A > 2 × 0.5 s: worker 1 takes its share
    assert cheap.take(1).graph == "A"
    dear = queue_after_first_task(prepare_s=10.0)  # 6 s left on A < 2 × 10 s: worker 1 stays idle
    assert dear.take(1) is None and dear.take(0).graph == "A"


def test_plan_cuts_long_traces_into_chunks_and_tasks_by_graph(tmp_path):
    def trace(name, size):
        path = tmp_path / name
        path.write_bytes(b"x" * size)
        return ManifestEntry(name=name, trace=str(path), edges="a.gpkg")

    entries = [trace("long", 8000)] + [trace(f"short{i}", 1000) for i in range(7)]
    runs = [make_run("r", {"particles": 100})]
    tasks = plan_tasks(entries, runs, seeds=[0, 1, 2, 3], workers=2)
    # the long trace is half the work: cut so that no task holds more than 1/(4 × 2) of it where it can
    assert [len(t.jobs) for t in tasks if t.entry.name == "long"] == [1, 1, 1, 1]
    assert all(len(t.jobs) == 4 for t in tasks if t.entry.name != "long")
    assert sorted(i for t in tasks for i, _, _ in t.jobs) == list(range(32))  # every job once, in job order
    assert tasks[0].cost == pytest.approx(8000 * 100 / 1e9) and tasks[-1].cost == pytest.approx(4 * 1000 * 100 / 1e9)
    # a run on its own graph: the trace's jobs are cut by graph, so that a task needs one graph
    other = make_run("other", {"particles": 100}, edges="b.gpkg")
    tasks = plan_tasks(entries[1:2], [runs[0], other], seeds=[0], workers=1)
    assert sorted((t.graph, [i for i, _, _ in t.jobs]) for t in tasks) == [("a.gpkg", [0]), ("b.gpkg", [1])]


def test_cpu_accounting_per_worker_and_graph(dataset, tmp_path):
    """Two graphs (two files): one worker prepares each once; with two workers every task is accounted for
    and the results are the same."""
    (dataset / "edges_b.geojson").write_bytes((dataset / "edges.geojson").read_bytes())
    manifest = tmp_path / "two_graphs.csv"
    manifest.write_text(f"name,trace,edges\nwalk0,{dataset}/walks/walk0,{dataset}/edges.geojson\n"
                        f"walk1,{dataset}/walks/walk1,{dataset}/edges_b.geojson\n", encoding="utf-8")
    entries = read_manifest(manifest)
    outcomes, writers = {}, {}
    for workers in (1, 2):
        writers[workers] = CollectingWriter()
        outcomes[workers] = run_batch(entries, RUNS, SEEDS, workers=workers, writer=writers[workers])
    one, two = outcomes[1], outcomes[2]
    (only,) = one.workers.values()
    assert only.graphs == {e.edges for e in entries} and only.jobs == one.jobs == 8
    assert only.cpu_s >= only.task_cpu_s > only.prepare_s > 0  # since the process started ≥ in tasks ≥ preparing
    assert one.parent_cpu_s >= one.writer_cpu_s > 0
    assert len(two.workers) == 2 and sum(w.jobs for w in two.workers.values()) == two.jobs == 8
    assert sum(w.tasks for w in two.workers.values()) == len(plan_tasks(entries, RUNS, SEEDS, 2))
    assert [r.index for r in two.results] == list(range(8))  # job order, whatever order they finished in
    assert comparable(writers[1]) == comparable(writers[2])


def test_cli_takes_a_list_of_traces(dataset, two_workers, tmp_path):
    out = tmp_path / "results"  # a folder: summary.csv, trajectories.csv
    code = batch_cli([str(dataset / "walks" / "walk0"), str(dataset / "walks" / "broken.txt"), "--out", str(out),
                      "--edges", str(dataset / "edges.geojson"), "--particles", "150", "--seeds", "3",
                      "--workers", "1"])
    assert code == 0
    with open(out / "summary.csv", encoding="utf-8") as fh:
        rows = {(r["trace"], r["method"]): r for r in csv.DictReader(fh)}
    assert {trace for trace, _ in rows} == {"walk0", "broken.txt"}  # named relative to their common folder
    assert "unknown trace format" in rows[("broken.txt", "")]["error"]  # listed: a failed replay, not skipped
    expected = {r["method"]: r for r in two_workers[1].summary if r["trace"] == "walk0" and r["run"] == "default"
                and r["seed"] == 3}
    assert {m for t, m in rows if t == "walk0"} == set(expected) == {"graph", "pdr"}
    for method, row in expected.items():
        assert float(rows[("walk0", method)]["p75"]) == row["p75"]
    assert batch_cli([str(dataset / "walks" / "walk0"), str(tmp_path / "nowhere"), "--out", str(out)]) == 2


def test_a_worker_that_dies_is_replaced_and_the_batch_goes_on(dataset):
    """A worker process killed (as the kernel's out-of-memory killer would) after the first task: the tasks it
    held are failed replays with the message, a new worker replays the rest."""
    walk0 = read_manifest(dataset / "manifest.csv")[0]
    entries = [replace(walk0, name=f"copy{i}") for i in range(5)]  # 5 tasks, one worker holding 2 at a time
    killed = []

    def progress(fraction, message=None):
        if fraction > 0 and not killed:
            killed.extend(p.pid for p in multiprocessing.active_children())
            for pid in killed:
                os.kill(pid, signal.SIGKILL)

    writer = CollectingWriter()
    outcome = run_batch(entries, RUNS, SEEDS, workers=1, writer=writer, progress=progress)
    assert killed and outcome.done == outcome.jobs == 5 * len(RUNS) * len(SEEDS)
    failed = {r["trace"] for r in writer.summary if r["error"]}
    assert 1 <= len(failed) <= 2  # the tasks the killed worker held
    assert all(r["error"].startswith("worker failed: BrokenProcessPool") for r in writer.summary if r["error"])
    assert len({r["trace"] for r in writer.summary if not r["error"]}) == 5 - len(failed)
