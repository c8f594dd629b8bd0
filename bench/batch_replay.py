"""Batch replay throughput: N walks × 3 runs × 3 seeds with 1 and 2 worker processes and on a Dask
LocalCluster of 2 workers (results compared bit for bit), with the CPU accounting of every process: the figures
of docs/batch.md.

    .venv/bin/python bench/batch_replay.py [--quick] [--walks 90] [--particles 1000] [--data DIR] [--no-dask]
        [--manifest CSV [--subset N]] [--workers 1 2]

Without ``--manifest``: ``--walks`` walks (``--quick``: 18) simulated (core.simulate) along L-shaped corridor
routes (≥ 60 m, one turn) in three synthetic buildings of different graph sizes, a third of the walks in each:
60 × 40 m with 4 m corridors (325 edges), 120 × 80 m at 2 m (4 900 edges) and 120 × 80 m at 1 m (19 400 edges:
~6 s of CPU to prepare, like the real maps' 1–12 s), written as PedNav CSV folders into DIR (default: a folder
under /tmp named after the settings, reused when it exists).  ``--manifest``: the walks of a manifest instead,
e.g. the dataset on the shared real maps that bench/make_batch_dataset.py writes; ``--subset N`` keeps N of its
walks, evenly spread over its lines.  Every configuration writes its results to a GeoPackage in the submitting
process, as a batch does.

Figures per configuration: wall time; CPU time of the worker processes (since they started: imports
included), of which in tasks and in preparing graphs, and per worker; the cores obtained (worker CPU / wall: a
contended machine shows as fewer than the workers); the CPU of the submitting process (the writer's part);
replays (walk × run × seed) per worker CPU-second (trace reading and PDR included); peak memory of a worker
(getrusage of the children); the load average.  Then the 1/2-worker wall and CPU ratios and whether the 2-worker
and Dask results are bit-identical to the 1-worker ones (summary rows and a SHA-256 of every trajectory array,
in job order).
"""

import argparse
import hashlib
import os
import resource
import shutil
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
if "pednav" not in sys.modules:  # run as a script, not imported: bench/_paths.py puts pednav on sys.path
    import _paths  # noqa: F401

from pednav.core.batch import GpkgWriter, make_run, read_manifest, run_batch  # noqa: E402
from pednav.core.batch.output import summary_rows  # noqa: E402

RUNS = ({"name": "default"}, {"name": "uturn05", "p_uturn": 0.05}, {"name": "uniform", "branch_proposal": "uniform"})
SEEDS = (0, 1, 2)
BUILDINGS = (("small", 15, 10, 4.0), ("medium", 60, 40, 2.0), ("large", 120, 80, 1.0))  # name, cells x, y, spacing
QUICK_WALKS = 18
STANDARD_WALKS = 90


def make_dataset(folder, walks, min_length=60.0):
    """``walks`` simulated walks in the BUILDINGS (a third in each), their graphs and a manifest.csv in ``folder``."""
    from shapely.geometry import LineString

    from pednav.bench.make_batch_dataset import write_edges_gpkg
    from pednav.core.filter.synthetic import grid_graph
    from pednav.core.simulate import RoutePart, simulate_walk
    from pednav.core.traces import write_pednav_csv

    folder.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(2026)
    nodes = {}
    for name, nx_cells, ny_cells, spacing in BUILDINGS:
        graph = grid_graph(nx_cells, ny_cells, spacing=spacing)
        write_edges_gpkg(graph, folder / f"{name}.gpkg")
        nodes[name] = graph.node_xy
    lines = []
    for i in range(walks):
        name = BUILDINGS[i % len(BUILDINGS)][0]
        while True:  # an L-shaped corridor route: along x, then along y
            a, b = nodes[name][rng.choice(len(nodes[name]), 2, replace=False)]
            if abs(b[0] - a[0]) + abs(b[1] - a[1]) >= min_length and a[0] != b[0] and a[1] != b[1]:
                break
        route = LineString([tuple(a), (b[0], a[1]), tuple(b)])
        trace = simulate_walk([RoutePart(route, 0, True)], seed=i, crs="EPSG:32632")
        write_pednav_csv(trace, folder / "walks" / f"walk{i:04d}")
        lines.append(f"walk{i:04d},walks/walk{i:04d},{name}.gpkg|layername=edges\n")
    (folder / "manifest.csv").write_text("name,trace,edges\n" + "".join(lines))


class Digest:
    """The summary rows (timings left out) and a SHA-256 of every trajectory array, in job order; the results
    are also written to the GeoPackage ``gpkg`` (in this process, as a batch does)."""

    def __init__(self, gpkg):
        self.rows, self.arrays = {}, {}
        self.gpkg = GpkgWriter(gpkg)
        self.points = 0

    def __call__(self, res):
        self.gpkg(res)
        self.points += sum(len(a["x"]) for a in res.trajectory.values())
        self.rows[res.index] = [{k: v for k, v in r.items() if k not in ("wall_s", "cpu_s")}
                                for r in summary_rows(res)]
        sha = hashlib.sha256()
        for method, arrays in res.trajectory.items():
            sha.update(f"{res.key}{method}".encode())
            for a in arrays.values():
                sha.update(np.ascontiguousarray(a).tobytes())
        self.arrays[res.index] = sha.digest()

    def same(self, other):
        return self.rows == other.rows and self.arrays == other.arrays


def timed(entries, runs, workers=None, scheduler=None):
    """Run the batch; (outcome, digest, wall s, peak RSS of a worker in MB, GeoPackage size in MB)."""
    gpkg = Path(tempfile.mkdtemp(prefix="pednav-bench-batch-out-")) / "results.gpkg"
    digest = Digest(gpkg)
    t0 = time.perf_counter()
    outcome = run_batch(entries, runs, SEEDS, workers=workers, scheduler=scheduler, writer=digest)
    t1 = time.process_time()
    digest.gpkg.close()
    outcome.writer_cpu_s += time.process_time() - t1  # the summary and the last transaction, at close
    outcome.parent_cpu_s += time.process_time() - t1
    wall = time.perf_counter() - t0
    rss = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024.0
    size = gpkg.stat().st_size / 1e6
    shutil.rmtree(gpkg.parent, ignore_errors=True)
    return outcome, digest, wall, rss, size


def report(label, outcome, digest, wall, rss, size, jobs):
    cpu = outcome.worker_cpu_s
    tasks = sum(w.task_cpu_s for w in outcome.workers.values())
    print(f"{label}: {wall:.1f} s wall; workers' CPU {cpu:.1f} s (in tasks {tasks:.1f} s, of which preparing graphs "
          f"{outcome.prepare_s:.1f} s), cores obtained {cpu / wall:.2f}; submitting process "
          f"{outcome.parent_cpu_s:.1f} s CPU (writer {outcome.writer_cpu_s:.1f} s: {digest.points} trajectory points, "
          f"{size:.0f} MB); "
          f"{jobs / cpu:.2f} replays per worker CPU-second; {outcome.failed} failed; peak worker RSS {rss:.0f} MB; "
          f"load average {os.getloadavg()[0]:.1f}", flush=True)
    for name, w in sorted(outcome.workers.items()):
        print(f"    worker {name}: {w.tasks} tasks, {w.jobs} replays, {w.cpu_s:.1f} s CPU (tasks "
              f"{w.task_cpu_s:.1f} s), {len(w.graphs)} graph(s), prepared in {w.prepare_s:.1f} s", flush=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help=f"{QUICK_WALKS} walks (a check, not the figures)")
    ap.add_argument("--walks", type=int, help=f"simulated walks (default {STANDARD_WALKS}; --quick: {QUICK_WALKS})")
    ap.add_argument("--manifest", type=Path, help="replay the walks of this manifest (default: simulated walks)")
    ap.add_argument("--subset", type=int, help="with --manifest: only this many of its walks, evenly spread")
    ap.add_argument("--particles", type=int, default=1000)
    ap.add_argument("--data", type=Path)
    ap.add_argument("--workers", type=int, nargs="+", default=[1, 2], help="process pools to measure")
    ap.add_argument("--no-dask", action="store_true")
    args = ap.parse_args()
    manifest = args.manifest
    if manifest is None:
        walks = args.walks or (QUICK_WALKS if args.quick else STANDARD_WALKS)
        data = args.data or Path(tempfile.gettempdir()) / f"pednav-bench-batch-{len(BUILDINGS)}b-{walks}"
        manifest = data / "manifest.csv"
        if not manifest.exists():
            t0 = time.perf_counter()
            make_dataset(data, walks)
            print(f"simulated {walks} walks into {data} in {time.perf_counter() - t0:.0f} s")
    entries = read_manifest(manifest)
    if args.subset and args.subset < len(entries):
        entries = [entries[i] for i in np.linspace(0, len(entries) - 1, args.subset).round().astype(int)]
        print(f"subset: {len(entries)} walks of the manifest's {len(read_manifest(manifest))}, evenly spread")
    runs = [make_run(r["name"], {"particles": args.particles, **{k: v for k, v in r.items() if k != "name"}})
            for r in RUNS]
    jobs = len(entries) * len(runs) * len(SEEDS)
    print(f"{len(entries)} walks on {len({e.edges for e in entries})} graphs × {len(runs)} runs × {len(SEEDS)} seeds "
          f"= {jobs} replays, {args.particles} particles; {os.cpu_count()} cores, load average before: "
          f"{', '.join(f'{v:.1f}' for v in os.getloadavg())}", flush=True)
    results = {}
    for workers in args.workers:
        outcome, digest, wall, rss, size = timed(entries, runs, workers=workers)
        results[workers] = (digest, wall, outcome.worker_cpu_s)
        report(f"{workers} worker(s)", outcome, digest, wall, rss, size, jobs)
    first = results[args.workers[0]][0]
    messages = sorted({r["error"] for rows in first.rows.values() for r in rows if r["error"]})
    for message in messages[:10]:
        print(f"  failed: {message}")
    if {1, 2} <= set(results):
        (d1, w1, c1), (d2, w2, c2) = results[1], results[2]
        print(f"1/2 workers: wall time ratio {w1 / w2:.2f}, workers' CPU 2/1 {c2 / c1:.2f} ({c2:.1f} / {c1:.1f} s); "
              f"results identical: {d1.same(d2)}")
    if not args.no_dask:
        from distributed import LocalCluster

        with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                          dashboard_address=None) as cluster:
            outcome, digest, wall, rss, size = timed(entries, runs, scheduler=cluster.scheduler_address)
        report("Dask LocalCluster, 2 workers", outcome, digest, wall, rss, size, jobs)
        print(f"  bit-identical to the process pool: {digest.same(first)}")


if __name__ == "__main__":
    main()
