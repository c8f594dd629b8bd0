"""Fingerprints of the filters' outputs, to show a refactoring bit-identical: the SHA-256 (16 hex digits) of every
per-step array (and the drawn clouds) of the graph filter and of the surface baseline, per seed, on the sample
walk (resources/sample/walks/campus_tour on campus.gpkg, the scenes as walkable space) and a synthetic grid walk.

Usage: python bench/filter_fingerprint.py [--seeds 1 2 3] [--particles 300]; run it on two checkouts and diff."""

import argparse
import hashlib

import numpy as np
from _paths import REPO  # the bench bootstrap: pednav (this checkout) on sys.path

from pednav.core.batch.engine import load_graph, read_layer
from pednav.core.filter.synthetic import grid_graph, walk
from pednav.core.replay import ReplayConfig, run_replay
from pednav.core.traces import load_trace


def digest(result):
    """SHA-256 of a replay's filtered and surface arrays and its particle clouds."""
    h = hashlib.sha256()
    for run in (result.filtered or {}, result.surface or {}):
        for key in sorted(run):
            h.update(key.encode())
            h.update(np.ascontiguousarray(run[key]).tobytes())
    if result.cloud_xy is not None:
        h.update(result.cloud_xy.tobytes())
        h.update(result.cloud_w.tobytes())
    return h.hexdigest()[:16]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    ap.add_argument("--particles", type=int, default=300)
    args = ap.parse_args()
    gpkg = str(REPO / "resources" / "sample" / "campus.gpkg")
    graph = load_graph(gpkg + "|layername=edges")
    trace = load_trace(str(REPO / "resources" / "sample" / "walks" / "campus_tour" / "trace.json"))
    walkable = read_layer(gpkg + "|layername=scenes")
    grid = grid_graph(6, 5, spacing=3.0)
    path = [(500000.0, 5930000.0), (500018.0, 5930000.0), (500018.0, 5930015.0), (500003.0, 5930015.0)]
    steps = walk(path, heading_noise=0.03, length_noise=0.05, rng=np.random.default_rng(0))[0]
    for seed in args.seeds:
        config = ReplayConfig.of(seed=seed, particles=args.particles)
        print(f"seed {seed}: sample walk {digest(run_replay(trace, graph, config))}, "
              f"with the surface baseline {digest(run_replay(trace, graph, config, walkable=walkable))}, "
              f"synthetic grid {digest(run_replay(None, grid, config, steps=steps, start=path[0]))}", flush=True)


if __name__ == "__main__":
    main()
