#!/usr/bin/env python3
"""Replay with and without POI resets (§V.3.5): the simulated campus walk and the real HCU walk.

Model: RF-MI trained on the simulated ``campus_tour`` walk (SIMULATED: the only source of doors and of
flat walking with a barometer) plus the real iPhone CoreMotion set (stairs, lifts, static), on their
common channels; neither replayed walk is used in training.  POI databases: the true positions of the
corners, doors, stairs ends and lift of each walk, taken from its ground truth (simulator labels;
labels derived from the HCU reference by pednav:labelsegments' rules) — i.e. a surveyed POI layer.
Graphs: the sample campus edges (resources/sample/campus.gpkg) and the HCU portal graph built from
the floor plans (as bench/replay_realdata.py does).  Prints mean / p75 / max error of the graph
filter per seed with and without resets, accepted detections and the largest jump.

    .venv/bin/python bench/motion_replay.py [--particles 1000] [--seeds 1 2 3] [--trees 100]
"""

import argparse
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
if "pednav" not in sys.modules:
    _PARENT = Path(tempfile.mkdtemp(prefix="pednav-bench-"))
    (_PARENT / "pednav").symlink_to(REPO, target_is_directory=True)
    sys.path.insert(0, str(_PARENT))
sys.path.insert(0, str(HERE))

DATA = REPO.parent / "shared" / "data"
WALKS = REPO / "resources" / "sample" / "walks"


def poi_db(segments, positions):
    """POIs at the true positions of the labelled events of a walk."""
    from pednav.core.motion.detection import POIDatabase

    rows = []
    for s in segments:
        mid = (s.t_start + s.t_end) / 2
        if s.label == "Co" or s.label.startswith("Do_"):
            rows.append(("Co" if s.label == "Co" else "Do", mid))
        elif s.label in ("EU", "ED"):
            rows.append(("E", mid))
        elif s.label in ("US", "DS"):  # bottom (DS POI) and top (US POI) of the flight
            lo, hi = (s.t_start, s.t_end) if s.label == "US" else (s.t_end, s.t_start)
            rows += [("DS", lo), ("US", hi)]
    x, y, lv = positions(np.array([t for _, t in rows]))
    return POIDatabase.from_records([{"poi_id": f"{ty}{i}", "type": ty,
                                      "level": None if not np.isfinite(lv[i]) else f"{lv[i]:g}",
                                      "x": x[i], "y": y[i]} for i, (ty, _) in enumerate(rows)])


def compare(name, trace, graph, model, pois, particles, seeds, steps, params):
    from pednav.core.motion.detection import POIObserver, candidates_for
    from pednav.core.replay import ReplayConfig, run_replay

    cands = candidates_for(trace, model, params)
    print(f"\n{name}: {len(cands)} candidates, {sum(not c.reason for c in cands)} events; {len(pois)} POIs; "
          f"R = {params.radius_m:g} m")
    print(f"{'seed':>4} | {'no resets: mean':>15} {'p75':>6} {'max':>6} | {'resets: mean':>12} {'p75':>6} "
          f"{'max':>6} | accepted  max jump")
    table = []
    for seed in seeds:
        cfg = ReplayConfig(particles=particles, seed=seed)
        base = run_replay(trace, graph, cfg, steps=steps).stats["graph"]
        obs = POIObserver(list(cands), pois, params)
        res = run_replay(trace, graph, cfg, steps=steps, observer=obs).stats["graph"]
        acc = [r for r in obs.detections if r["accepted"]]
        jump = max((r["jump"] for r in acc), default=0.0)
        assert jump <= params.radius_m, "an accepted detection beyond R"
        table.append((base["mean"], res["mean"]))
        print(f"{seed:>4} | {base['mean']:>15.2f} {base['p75']:>6.2f} {base['max']:>6.2f} | {res['mean']:>12.2f} "
              f"{res['p75']:>6.2f} {res['max']:>6.2f} | {len(acc):>8} {jump:>9.2f}")
        for r in acc:
            print(f"       t={r['t']:7.1f} {r['cls']:>7} → {r['poi_type']:<2} {r['poi_id']:<5} jump {r['jump']:.1f} m")
    b, r = np.mean(table, axis=0)
    print(f"mean over seeds: {b:.2f} m without, {r:.2f} m with POI resets")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--particles", type=int, default=1000)
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    ap.add_argument("--trees", type=int, default=100)
    ap.add_argument("--min-probability", type=float, default=None)
    ap.add_argument("--confirm", type=int, default=None)
    args = ap.parse_args()
    from pednav.core.motion.detection import DetectionParams

    params = DetectionParams()
    if args.min_probability is not None:
        params.min_probability = args.min_probability
    if args.confirm is not None:
        params.confirm = args.confirm
    from pednav.core.features import read_ogr
    from pednav.core.motion.datasets import from_reference, from_simulated, read_iphone_coremotion
    from pednav.core.motion.detection import trace_positions
    from pednav.core.motion.training import train_model
    from pednav.core.navgraph import NavGraph
    from pednav.core.pdr import run_pdr
    from pednav.core.traces import load_trace

    t0 = time.perf_counter()
    train = [from_simulated(load_trace(WALKS / "campus_tour"))] + read_iphone_coremotion(
        DATA / "iphone-coremotion-change-floor")
    model, evs, S, _, _ = train_model(train, None, "MI", "RF", selectors=["MI"], classifiers=["RF"],
                                      n_trees=args.trees)
    print(f"model {model.meta['selector']}-{model.meta['classifier']} on {', '.join(model.channels)}: "
          f"{len(S)} windows ({int(S.simulated.sum())} SIMULATED), classes {model.classes}, "
          f"CV OA {100 * evs[0].cv['classes'].oa:.1f} %, {time.perf_counter() - t0:.0f} s")

    back = load_trace(WALKS / "campus_tour_back")
    positions, _, _ = trace_positions(back)
    graph = NavGraph.from_edge_features(read_ogr(REPO / "resources" / "sample" / "campus.gpkg", "edges"))
    compare("simulated campus walk back (SIMULATED)", back, graph, model,
            poi_db(from_simulated(back).segments, positions), args.particles, args.seeds, run_pdr(back, 1.86), params)

    from replay_realdata import HCU, hcu_portal_graph

    hcu = load_trace(HCU / "SensorLog" / "Zero2fourExperiment", reference=HCU / "GroundTruthZero2Four.csv")
    waypoints = load_trace(HCU / "SensorLog" / "Zero2fourExperiment")
    labelled, report = from_reference(waypoints)
    print(f"\nHCU labels from its reference: {report.summary()}")
    positions, _, _ = trace_positions(hcu)
    pois = poi_db(labelled.segments, positions)
    graph = hcu_portal_graph()
    compare("HCU Zero2four (real)", hcu, graph, model, pois, args.particles, args.seeds, run_pdr(hcu, 1.75),
            params)


if __name__ == "__main__":
    main()
