"""The graph filter on HCU Zero2four from many starts: a quick look at where and how it fails.

    .venv/bin/python bench/hcu_starts.py [--graph portal] [--seeds 6] [--every 20] [--set NAME=VALUE ...]

Runs ``run_replay`` (graph filter, ``model="graph"``) on the walk's portal (or centerline / mesh) graph from every
``--every``-th step leaving ≥ 30 steps, its stated start the reference there plus N(0, 2²) m per axis (as
bench/replay_anywhere.py states its starts), for seeds 1..``--seeds``; prints each start's mean error per seed,
the mean over all runs and the worst start (mean over seeds); then the replay from the walk's first point (the
reference's, no stated start: what ``pednav:replay`` does) for seeds 0–9.  Graphs come from replay_anywhere's
cache.  ``--set`` overrides a FilterParams field.  Needs ../shared/data.
"""

import argparse
import tempfile
from pathlib import Path

import _paths  # noqa: F401, E402 - the bench bootstrap: pednav (this checkout) on sys.path
import numpy as np

from pednav.bench import replay_anywhere as rw  # noqa: E402
from pednav.bench.anywhere import slice_steps  # noqa: E402
from pednav.core.replay import ReplayConfig, run_replay  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--graph", choices=rw.KINDS, default="portal")
    ap.add_argument("--seeds", type=int, default=6)
    ap.add_argument("--every", type=int, default=20)
    ap.add_argument("--set", nargs="*", default=[], metavar="NAME=VALUE")
    ap.add_argument("--cache", type=Path, default=Path(tempfile.gettempdir()) / "pednav-bench-cache")
    args = ap.parse_args()
    overrides = {k: float(v) for k, v in (s.split("=", 1) for s in args.set)}
    site = rw.load_site("HCU", args.cache)
    hcu = rw.realdata.HCU
    trace = rw.load_trace(hcu / "SensorLog" / "Zero2fourExperiment", reference=hcu / "GroundTruthZero2Four.csv")
    walk = rw.Walk("HCU Zero2four", "", trace, rw.replay_steps(trace, ReplayConfig()),
                   rw.MetricReference.from_reference(trace.reference, rw.site_crs(site)), site)
    graph = site.graphs[args.graph]
    means = []
    for i in range(0, len(walk.steps) - 30, args.every):
        steps = slice_steps(walk.steps, i)
        row = [run_replay(trace, graph, ReplayConfig.of(seed=seed, model="graph", **overrides), steps=steps,
                          start=rw.stated_start(walk, i, seed, 2.0)).stats["graph"]["mean"]
               for seed in range(1, args.seeds + 1)]
        means.append(row)
        print(f"start {i:3d}: " + " ".join(f"{m:5.2f}" for m in row), flush=True)
    means = np.array(means)
    print(f"{args.graph}, starts every {args.every} steps × seeds 1–{args.seeds}: mean {means.mean():.2f} m, "
          f"worst start {means.mean(axis=1).max():.2f} m")
    first = [run_replay(trace, graph, ReplayConfig.of(seed=seed, model="graph", **overrides),
                        steps=walk.steps).stats["graph"]["mean"] for seed in range(10)]
    print("from the first point, seeds 0–9: " + " ".join(f"{m:.2f}" for m in first) + f"; mean {np.mean(first):.2f} m")


if __name__ == "__main__":
    main()
