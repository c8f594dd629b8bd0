"""Batch replay throughput: N walks × 3 runs × 3 seeds with 1 and 2 worker processes and on a Dask
LocalCluster of 2 workers (results compared bit for bit), the figures of docs/batch.md.

    .venv/bin/python bench/batch_replay.py [--manifest CSV [--subset N]] [--walks 200] [--particles 1000]
        [--data DIR] [--no-dask]

``--manifest``: the walks of a manifest, e.g. the dataset on the shared real maps that
bench/make_batch_dataset.py writes; ``--subset N`` keeps N of its walks, evenly spread over its lines.  Without
it, ``--walks`` walks simulated (core.simulate) along random shortest paths of a synthetic building (a grid graph
of 4 m corridors, 60 × 40 m), written as PedNav CSV folders into DIR (default: a folder under /tmp named after
the settings, reused when it exists).  Figures: replays (walk × run × seed) per CPU-second of the workers
(trace reading and PDR included), wall time with 1 and 2 workers and their ratio, peak memory of a worker
(getrusage of the children), the load average of the machine, and the Dask run.
"""

import argparse
import hashlib
import os
import resource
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


def make_dataset(folder, walks, min_length=60.0):
    """``walks`` simulated walks on a grid building, a manifest.csv and edges.gpkg in ``folder``."""
    from shapely.geometry import LineString

    from pednav.bench.make_batch_dataset import write_edges_gpkg
    from pednav.core.filter.synthetic import grid_graph
    from pednav.core.simulate import RoutePart, simulate_walk
    from pednav.core.traces import write_pednav_csv

    folder.mkdir(parents=True, exist_ok=True)
    graph = grid_graph(15, 10, spacing=4.0)
    write_edges_gpkg(graph, folder / "edges.gpkg")
    import networkx as nx

    g = graph.to_networkx()
    xy = {int(n): graph.node_xy[i] for i, n in enumerate(graph.node_id)}
    rng = np.random.default_rng(2026)
    lines = []
    for i in range(walks):
        while True:
            a, b = (int(v) for v in rng.choice(graph.node_id, 2, replace=False))
            path = nx.shortest_path(g, a, b, weight="weight")
            if sum(np.hypot(*(xy[p] - xy[q])) for p, q in zip(path, path[1:])) >= min_length:
                break
        trace = simulate_walk([RoutePart(LineString([xy[p] for p in path]), 0, True)], seed=i, crs="EPSG:32632")
        write_pednav_csv(trace, folder / "walks" / f"walk{i:04d}")
        lines.append(f"walk{i:04d},walks/walk{i:04d},edges.gpkg|layername=edges\n")
    (folder / "manifest.csv").write_text("name,trace,edges\n" + "".join(lines))


class Digest:
    """The summary rows (timings left out) and a SHA-256 of every trajectory array, in job order; with
    ``gpkg``, the results are also written there and the writer's time (in this process) is counted."""

    def __init__(self, gpkg=None):
        self.rows, self.sha = [], hashlib.sha256()
        self.gpkg = GpkgWriter(gpkg) if gpkg else None
        self.write_s, self.points = 0.0, 0

    def __call__(self, res):
        if self.gpkg is not None:
            t0 = time.perf_counter()
            self.gpkg(res)
            self.write_s += time.perf_counter() - t0
            self.points += sum(len(a["x"]) for a in res.trajectory.values())
        self.rows += [{k: v for k, v in r.items() if k not in ("wall_s", "cpu_s")} for r in summary_rows(res)]
        for method, arrays in res.trajectory.items():
            self.sha.update(f"{res.key}{method}".encode())
            for a in arrays.values():
                self.sha.update(np.ascontiguousarray(a).tobytes())


def children_usage():
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    return ru.ru_utime + ru.ru_stime, ru.ru_maxrss / 1024.0


def timed(entries, runs, workers=None, scheduler=None, gpkg=None):
    digest = Digest(gpkg)
    cpu0, _ = children_usage()
    t0 = time.perf_counter()
    outcome = run_batch(entries, runs, SEEDS, workers=workers, scheduler=scheduler, writer=digest)
    wall = time.perf_counter() - t0
    cpu1, rss = children_usage()
    if digest.gpkg is not None:
        t0 = time.perf_counter()
        digest.gpkg.close()
        digest.write_s += time.perf_counter() - t0
    return outcome, digest, wall, cpu1 - cpu0, rss


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--manifest", type=Path, help="replay the walks of this manifest (default: simulated walks)")
    ap.add_argument("--subset", type=int, help="with --manifest: only this many of its walks, evenly spread")
    ap.add_argument("--walks", type=int, default=200, help="without --manifest: walks simulated on a grid building")
    ap.add_argument("--particles", type=int, default=1000)
    ap.add_argument("--data", type=Path)
    ap.add_argument("--workers", type=int, nargs="+", default=[1, 2], help="process pools to measure")
    ap.add_argument("--no-dask", action="store_true")
    args = ap.parse_args()
    manifest = args.manifest
    if manifest is None:
        data = args.data or Path(tempfile.gettempdir()) / f"pednav-bench-batch-{args.walks}"
        manifest = data / "manifest.csv"
        if not manifest.exists():
            t0 = time.perf_counter()
            make_dataset(data, args.walks)
            print(f"simulated {args.walks} walks into {data} in {time.perf_counter() - t0:.0f} s")
    entries = read_manifest(manifest)
    if args.subset and args.subset < len(entries):
        entries = [entries[i] for i in np.linspace(0, len(entries) - 1, args.subset).round().astype(int)]
        print(f"subset: {len(entries)} walks of the manifest's {len(read_manifest(manifest))}, evenly spread")
    runs = [make_run(r["name"], {"particles": args.particles, **{k: v for k, v in r.items() if k != "name"}})
            for r in RUNS]
    jobs = len(entries) * len(runs) * len(SEEDS)
    print(f"{len(entries)} walks × {len(runs)} runs × {len(SEEDS)} seeds = {jobs} replays, {args.particles} "
          f"particles; {os.cpu_count()} cores, load average before: {', '.join(f'{v:.1f}' for v in os.getloadavg())}")
    results = {}
    for workers in args.workers:
        outcome, digest, wall, cpu, rss = timed(entries, runs, workers=workers)
        results[workers] = (digest, wall)
        print(f"{workers} worker(s): {wall:.1f} s wall, {cpu:.1f} s CPU in the workers ({cpu / wall:.2f} cores "
              f"obtained), {jobs / cpu:.2f} replays (walk × run × seed) per CPU-second, {outcome.failed} failed; "
              f"peak worker RSS {rss:.0f} MB; load average {os.getloadavg()[0]:.1f}", flush=True)
    first = results[args.workers[0]][0]
    messages = sorted({r["error"] for r in first.rows if r["error"]})
    for message in messages[:10]:
        print(f"  failed: {message}")
    if {1, 2} <= set(results):
        same = results[1][0].rows == results[2][0].rows and results[1][0].sha.digest() == results[2][0].sha.digest()
        print(f"wall time ratio 1/2 workers: {results[1][1] / results[2][1]:.2f}; results identical: {same}")
    if not args.no_dask:
        from distributed import LocalCluster

        cpu0, _ = children_usage()
        with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                          dashboard_address=None) as cluster:
            gpkg = Path(tempfile.mkdtemp(prefix="pednav-bench-batch-out-")) / "results.gpkg"
            outcome, digest, wall, _, _ = timed(entries, runs, scheduler=cluster.scheduler_address, gpkg=gpkg)
        cpu1, rss = children_usage()  # the cluster's worker processes are counted once they have ended
        same = digest.rows == first.rows and digest.sha.digest() == first.sha.digest()
        print(f"Dask LocalCluster, 2 workers: {wall:.1f} s wall, {cpu1 - cpu0:.1f} s CPU in its processes (start-up "
              f"included), {outcome.failed} failed; bit-identical to the process pool: {same}; load average "
              f"{os.getloadavg()[0]:.1f}")
        print(f"  its results written to a GeoPackage in the submitting process as they came: {digest.write_s:.1f} s "
              f"for {digest.points} trajectory points ({digest.points / digest.write_s:.0f} points/s, "
              f"{gpkg.stat().st_size / 1e6:.0f} MB)")


if __name__ == "__main__":
    main()
