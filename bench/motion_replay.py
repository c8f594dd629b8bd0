#!/usr/bin/env python3
"""Replay with and without POI resets (§V.3.5) on map-derived POIs: simulated campus walks and the real HCU walk.

Maps and POIs: the sample campus (resources/sample/campus.osm → scenes_from_osm → build_portal_graph →
extract_pois) and the HCU floor plans (PlanEG/1OG/4OG.geojson → scenes_from_plan → build_portal_graph →
extract_pois); the POIs are map-matched onto the graph by the observer.  No POI comes from a ground truth.
Motion model: RF-MI trained on SIMULATED campus walks (seeds 100…, varied users), the real iPhone
CoreMotion set and the two real IPIN 2023 logs labelled from their landmarks (``--no-ipin``: without them),
pressure shifted per training trace, every class at every online window length (core/motion/training.py).
The HCU walk is never trained on.  ``--no-keep --settle 0 --no-ipin`` reproduces the resets before the
consistent-particle reset and the settled top/bottom of stairs.
Test walks: fresh SIMULATED campus walks with other seeds and users (never
trained on) and the real HCU Zero2four walk.  Prints, per walk and filter seed, mean / p75 / max error
without and with resets, accepted / rejected detections and the largest jump, and checks that no accepted
detection moves the estimate to a POI farther than R.

    .venv/bin/python bench/motion_replay.py [--particles 1000] [--seeds 1 2] [--trees 100] [--train-walks 8]
        [--test-walks 4] [--radius 10] [--no-keep] [--settle S] [--no-ipin] [--corner-reset] [--poi-measure]
        [--no-hcu] [--detail]
"""

import argparse
import time

import numpy as np
from _paths import DATA, REPO  # the bench bootstrap: pednav (this checkout), bench/ and scripts/ on sys.path

TRAIN_SEED0, TEST_SEED0 = 100, 300  # walk seeds: the two ranges never overlap


def campus_site():
    """The sample campus graph and its POIs, built from campus.osm by the core importer and builders."""
    from pednav.core.graphs.portal import build_portal_graph
    from pednav.core.maps.osm import read_osm, scenes_from_osm
    from pednav.core.pois import extract_pois
    from pednav.core.profiles import load_profiles

    scenes = scenes_from_osm(read_osm(REPO / "resources" / "sample" / "campus.osm"))
    graph = build_portal_graph(scenes, load_profiles())[0]
    return graph, extract_pois(scenes, graph)


def hcu_site():
    """The HCU portal graph from the floor plans and its POIs (as bench/replay_realdata.py builds it)."""
    from replay_realdata import build_graph, hcu_scenes

    from pednav.core.pois import extract_pois

    scenes = hcu_scenes()
    graph = build_graph("portal", scenes)
    return graph, extract_pois(scenes, graph)


def poi_database(records):
    from pednav.core.motion.detection import POIDatabase

    return POIDatabase.from_records([dict(r, poi_id=f"{r['type']}{i}", level=f"{r['level']:g}")
                                     for i, r in enumerate(records)])


def campus_walk(seed, back):
    """A SIMULATED walk of the sample tour (scripts/make_sample_walks.py's route), user drawn from ``seed``."""
    import make_sample_walks as msw

    from pednav.core.simulate import SimParams, simulate_walk

    rng = np.random.default_rng(seed)
    height, scale, beta = 1.6 + 0.3 * rng.random(), 0.92 + 0.16 * rng.random(), rng.uniform(-10.0, 10.0)
    params = SimParams(rate=50.0, baro_rate=10.0, gnss_rate=1.0, user_height=height, step_scale=scale,
                       misalignment_deg=beta)
    route = msw.reverse(msw.CAMPUS_TOUR) if back else msw.CAMPUS_TOUR
    trace = simulate_walk(msw.route_parts(route), params, seed=seed, crs=msw.UTM)
    trace.name = f"campus {'back' if back else 'tour'} (SIMULATED, seed {seed})"
    trace.meta["user_height"] = height
    return trace


def ipin_labelled():
    """The IPIN 2023 training logs (real phones with a barometer) labelled from their landmarks."""
    from pednav.core.motion.datasets import from_reference
    from pednav.core.traces import load_trace

    out = []
    for path in sorted((DATA / "ipin2023-track3-nuremberg" / "logfiles").glob("*.txt")):
        lt, report = from_reference(load_trace(path), group=f"ipin:{path.stem}")
        print(f"  {report.summary()}")
        out.append(lt)
    return out


def train(n_walks, trees, real=True):
    from pednav.core.motion.datasets import from_simulated, read_iphone_coremotion
    from pednav.core.motion.training import train_model

    walks = [from_simulated(campus_walk(TRAIN_SEED0 + i, i % 2 == 1)) for i in range(n_walks)]
    labelled = walks + read_iphone_coremotion(DATA / "iphone-coremotion-change-floor")
    if real:
        labelled += ipin_labelled()
    model, evs, S, _, _ = train_model(labelled, None, "MI", "RF", selectors=["MI"], classifiers=["RF"],
                                      n_trees=trees, pressure_offset_hpa=40.0, online_lengths=True)
    print(f"model {model.meta['selector']}-{model.meta['classifier']} on {', '.join(model.channels)}: "
          f"{len(S)} windows ({int(S.simulated.sum())} SIMULATED, from {n_walks} walks, seeds "
          f"{TRAIN_SEED0}–{TRAIN_SEED0 + n_walks - 1}), CV OA {100 * evs[0].cv['classes'].oa:.1f} %")
    return model


def compare(name, trace, graph, model, pois, seeds, particles, params, height, detail):
    """Rows (walk, seed, no-reset stats, reset stats, accepted, rejected, max jump) for ``trace``."""
    from pednav.core.motion.detection import POIObserver, candidates_for
    from pednav.core.pdr import run_pdr
    from pednav.core.replay import ReplayConfig, run_replay

    db, dropped = pois.map_matched(graph, params.max_match_m)
    cands = candidates_for(trace, model, params)
    steps = run_pdr(trace, height)
    rows = []
    for seed in seeds:
        cfg = ReplayConfig(particles=particles, seed=seed, height=height)
        base = run_replay(trace, graph, cfg, steps=steps).stats["graph"]
        obs = POIObserver(list(cands), db, params, steps=steps)
        res = run_replay(trace, graph, cfg, steps=steps, observer=obs).stats["graph"]
        acc = [r for r in obs.detections if r["accepted"]]
        jump = max((r["jump"] for r in acc), default=0.0)
        beyond = [r for r in acc if r["jump"] > params.radius_m]
        assert not beyond, f"{name}: accepted detection(s) beyond R: {beyond}"
        rows.append((name, seed, base, res, len(acc), len(obs.detections) - len(acc), jump))
        if detail:
            for r in obs.detections:
                if r["accepted"] or r["reason"].startswith("no "):
                    print(f"    t={r['t']:6.1f} {r['cls']:>8} → {r['poi_type']:<2} {str(r['poi_id']):<5} "
                          f"{('ACCEPTED jump ' + format(r['jump'], '.1f') + ' m') if r['accepted'] else r['reason']}")
    print(f"  {name}: {len(cands)} candidates ({sum(not c.reason for c in cands)} events), {len(db)} POIs "
          f"map-matched ({len(dropped)} farther than {params.max_match_m:g} m from the graph: left out)")
    return rows


def print_table(rows, radius):
    print(f"\n{'walk':<34} {'seed':>4} | {'no resets mean':>14} {'p75':>6} {'max':>6} | {'resets mean':>11} "
          f"{'p75':>6} {'max':>6} | {'acc':>3} {'rej':>4} {'max jump':>8}")
    for name, seed, b, r, acc, rej, jump in rows:
        print(f"{name:<34} {seed:>4} | {b['mean']:>14.2f} {b['p75']:>6.2f} {b['max']:>6.2f} | {r['mean']:>11.2f} "
              f"{r['p75']:>6.2f} {r['max']:>6.2f} | {acc:>3} {rej:>4} {jump:>8.2f}")
    for label, sel in (("SIMULATED campus walks", [x for x in rows if "SIMULATED" in x[0]]),
                       ("HCU Zero2four (real)", [x for x in rows if "HCU" in x[0]])):
        if sel:
            b = np.mean([[x[2]["mean"], x[2]["p75"], x[2]["max"]] for x in sel], axis=0)
            r = np.mean([[x[3]["mean"], x[3]["p75"], x[3]["max"]] for x in sel], axis=0)
            print(f"{label}: mean/p75/max {b[0]:.2f}/{b[1]:.2f}/{b[2]:.2f} m without, {r[0]:.2f}/{r[1]:.2f}/"
                  f"{r[2]:.2f} m with POI resets; {sum(x[4] for x in sel)} accepted, {sum(x[5] for x in sel)} "
                  f"rejected; largest jump {max(x[6] for x in sel):.2f} m ≤ R = {radius:g} m")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--particles", type=int, default=1000)
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--trees", type=int, default=100)
    ap.add_argument("--train-walks", type=int, default=8)
    ap.add_argument("--test-walks", type=int, default=4)
    ap.add_argument("--radius", type=float, default=10.0)
    ap.add_argument("--min-probability", type=float, default=None)
    ap.add_argument("--confirm", type=int, default=None)
    ap.add_argument("--no-keep", action="store_true", help="resets re-initialise every particle (thesis §V.3.5)")
    ap.add_argument("--settle", type=float, default=None, help="settle_s of a top/bottom of stairs (0: off)")
    ap.add_argument("--corner-reset", action="store_true", help="a turn resets the filter at its nearest corner "
                    "(DetectionParams.corner_measure off: before the corner measurement)")
    ap.add_argument("--poi-measure", action="store_true", help="the other POIs (lifts, stairs, doors) as "
                    "measurements too (DetectionParams.poi_measure)")
    ap.add_argument("--no-hcu", action="store_true")
    ap.add_argument("--no-ipin", action="store_true", help="train without the real IPIN 2023 logs")
    ap.add_argument("--detail", action="store_true", help="print every accepted / no-POI detection")
    args = ap.parse_args()
    from pednav.core.motion.detection import DetectionParams

    given = {"min_probability": args.min_probability, "settle_s": args.settle, "confirm": args.confirm}
    params = DetectionParams(radius_m=args.radius, keep_consistent=not args.no_keep,
                             corner_measure=not args.corner_reset, poi_measure=args.poi_measure,
                             **{k: v for k, v in given.items() if v is not None})
    t0 = time.perf_counter()
    model = train(args.train_walks, args.trees, not args.no_ipin)
    graph, records = campus_site()
    counts = {t: sum(r["type"] == t for r in records) for t in ("Co", "US", "DS", "E", "Do")}
    print(f"campus: {graph.n_edges} edges, {len(records)} POIs from the map {counts}")
    pois = poi_database(records)
    rows = []
    for i in range(args.test_walks):
        trace = campus_walk(TEST_SEED0 + i, i % 2 == 1)
        rows += compare(trace.name, trace, graph, model, pois, args.seeds, args.particles, params,
                        trace.meta["user_height"], args.detail)
    if not args.no_hcu:
        from replay_realdata import HCU

        from pednav.core.traces import load_trace

        graph, records = hcu_site()
        print(f"HCU: {graph.n_edges} edges, {len(records)} POIs from the floor plans")
        hcu = load_trace(HCU / "SensorLog" / "Zero2fourExperiment", reference=HCU / "GroundTruthZero2Four.csv")
        rows += compare("HCU Zero2four (real)", hcu, graph, model, poi_database(records), args.seeds,
                        args.particles, params, 1.75, args.detail)
    print_table(rows, params.radius_m)
    print(f"({time.perf_counter() - t0:.0f} s)")


if __name__ == "__main__":
    main()
