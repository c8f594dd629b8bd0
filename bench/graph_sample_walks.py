"""The graph filter on the simulated sample walks (resources/sample/walks: a lift ride and stairs, exact truth, GNSS
outdoors) on the shipped campus portal graph: mean error per walk and seed, as the graph-filter changes of issue 14
are checked on walks with level changes other than HCU Zero2four.

    .venv/bin/python bench/graph_sample_walks.py [--seeds 1 2 3 4 5 6 7] [--set NAME=VALUE ...]
"""

import argparse

import numpy as np
from _paths import REPO  # the bench bootstrap: pednav (this checkout) on sys.path

from pednav.core.batch.engine import load_graph
from pednav.core.replay import ReplayConfig, run_replay
from pednav.core.traces import load_trace


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4, 5, 6, 7])
    ap.add_argument("--set", nargs="*", default=[], metavar="NAME=VALUE", help="a FilterParams field")
    args = ap.parse_args()
    overrides = {k: float(v) for k, v in (s.split("=", 1) for s in args.set)}
    sample = REPO / "resources" / "sample"
    graph = load_graph(str(sample / "campus.gpkg") + "|layername=edges")
    means = []
    for name in ("campus_tour", "campus_tour_back"):
        trace = load_trace(str(sample / "walks" / name / "trace.json"))
        row = [run_replay(trace, graph, ReplayConfig.of(seed=seed, model="graph", **overrides)).stats["graph"]["mean"]
               for seed in args.seeds]
        means.append(row)
        print(f"{name}: " + " ".join(f"{m:.2f}" for m in row) + f"; mean {np.mean(row):.2f} m", flush=True)
    print(f"both walks, seeds {args.seeds[0]}–{args.seeds[-1]}: mean {np.mean(means):.2f} m")


if __name__ == "__main__":
    main()
