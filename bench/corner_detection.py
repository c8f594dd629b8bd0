#!/usr/bin/env python3
"""Corner detection on the real walks and the simulator: turns of the PDR heading vs the reference's turns,
and the replay with and without corner resets (docs/motion.md, "Corners").

Ground truth: the turns ≥ 60° of each walk's reference (core.motion.turns.reference_turns), counted only where
the reference proves the heading (reference_spans): the dense HCU per-step track everywhere but in gaps > 3 s;
the landmark references (IPIN 2023 logs 01 and 51, Microsoft site1) only on legs between two landmarks of one
level walked at ≥ 0.3 m/s, with a 1 s margin (a detection or a true turn outside those spans is not scored:
stairwells and stops hide turns the landmarks do not show).  A detection matches a true turn of the same sign
within ±3 s (one to one).  SIMULATED: fresh campus walks (bench/motion_replay.py's seeds 300…, its users).

"turns": every turn (confidence ≥ turn_min_confidence); "corner events": those not during a barometric
vertical move (stairwell landings, lifts: rejected as corners); "accepted": the corner events matched to a map
corner of the same angle and side within R around the reference position (detect_pois with the reference;
maps: HCU floor plans → portal graph, the mall → centerline graph, the campus → portal graph; IPIN has no map).
Replay: mean error of pednav's graph filter without and with corner resets (no motion model: corners only;
``--classifier`` adds the classifier's POIs as bench/motion_replay.py trains it), over ``--seeds``.

    .venv/bin/python bench/corner_detection.py [--seeds 1 2 … 10] [--particles 1000] [--sim-walks 4]
        [--every N --start-sigma S] [--no-replay] [--classifier] [--detail]
"""

import argparse
import sys
import time

import numpy as np
from _paths import DATA  # the bench bootstrap: pednav (this checkout), bench/ and scripts/ on sys.path

TOLERANCE_S = 3.0  # a detection matches a true turn within this time
MARGIN_S = 1.0  # scored only this far inside a span the reference proves


def walks(n_sim):
    """(name, trace, height, site) of every walk: site is "hcu", "mall", "campus" or None (no map)."""
    from motion_replay import TEST_SEED0, campus_walk
    from replay_realdata import HCU, MS

    from pednav.core.traces import load_trace

    out = [("HCU Zero2four", load_trace(HCU / "SensorLog" / "Zero2fourExperiment",
                                        reference=HCU / "GroundTruthZero2Four.csv"), 1.75, "hcu")]
    for path in sorted((DATA / "ipin2023-track3-nuremberg" / "logfiles").glob("*.txt")):
        out.append((f"IPIN 2023 {path.stem.split('Trial')[1][:2]}", load_trace(path), 1.75, None))
    for path in sorted((MS / "path_data_files").glob("*.txt")):
        out.append((f"MS site1 {path.stem[-6:]}", load_trace(path), 1.75, "mall"))
    for i in range(n_sim):
        trace = campus_walk(TEST_SEED0 + i, i % 2 == 1)
        out.append((f"campus {i} (SIMULATED)", trace, trace.meta["user_height"], "campus"))
    return out


def sites(needed):
    """site → (metric graph, POIDatabase of its map POIs)."""
    from motion_replay import campus_site, hcu_site, poi_database
    from replay_realdata import build_graph, ms_scenes

    from pednav.core.pois import extract_pois

    out = {}
    if "hcu" in needed:
        graph, records = hcu_site()
        out["hcu"] = graph, poi_database(records)
    if "mall" in needed:
        mall = ms_scenes()
        graph = build_graph("centerline", mall)
        out["mall"] = graph, poi_database(extract_pois(mall, graph))
    if "campus" in needed:
        graph, records = campus_site()
        out["campus"] = graph, poi_database(records)
    return out


def scored(trace):
    """(truth turns, spans) of a walk's reference."""
    from pednav.core.motion.detection import DetectionParams
    from pednav.core.motion.turns import reference_spans, reference_turns, within

    ref = trace.reference
    x, y, _ = ref.to_metric()
    spans = reference_spans(ref.t, x, y, ref.level, landmarks=ref.kind == "landmarks")
    truth = reference_turns(ref.t, x, y, DetectionParams(turn_min_deg=60.0))
    return [tr for tr, ok in zip(truth, within([tr.t for tr in truth], spans, MARGIN_S)) if ok], spans


def as_turns(cands, keep):
    from pednav.core.motion.turns import Turn

    return [Turn(c.event_t if c.event_t is not None else c.t, c.t, c.t, c.angle if c.angle is not None else 0.0,
                 c.confidence or 1.0, c.t) for c, k in zip(cands, keep) if k]


def corner_distances(trace, truth, graph, db, params):
    """Distance (m) from each true turn (the reference's position at it) to the nearest map corner on its level
    whose angle is within ``angle_tolerance_deg`` of the turn's size (inf: none)."""
    from pednav.core.trajectory_evaluation import MetricReference

    x, y, lv, _ = MetricReference.from_reference(trace.reference, graph.crs).at(np.array([tr.t for tr in truth]))
    out = []
    for tr, px, py, level in zip(truth, x, y, lv):
        _, d = db.matching("Co", px, py, level, (tr.angle, np.nan, params.angle_tolerance_deg))
        out.append(float(d[0]) if len(d) else np.inf)
    return np.array(out)


def reference_positions(trace, crs):
    from pednav.core.trajectory_evaluation import MetricReference

    ref = MetricReference.from_reference(trace.reference, crs)

    def positions(q):
        x, y, lv, inside = ref.at(np.asarray(q, float))
        return np.where(inside, x, np.nan), np.where(inside, y, np.nan), np.where(inside, lv, np.nan)

    return positions


def score(name, trace, steps, site, params, model, detail):
    """Detection row: walk, truth, detected, P, R, accepted, P, R (+ the classifier's corners with a model)."""
    from pednav.core.motion.detection import candidates_for, detect_pois
    from pednav.core.motion.turns import match_turns, within

    truth, spans = scored(trace)
    cands = candidates_for(trace, None, params, steps)
    turns = [c for c in cands if not c.reason or c.reason.startswith("turn during a vertical move")]
    inside = within([c.event_t for c in turns], spans, MARGIN_S)
    _, pt, rt = match_turns(as_turns(turns, inside), truth, TOLERANCE_S)
    events = [c for c in cands if not c.reason]
    inside = within([c.event_t for c in events], spans, MARGIN_S)
    detected = as_turns(events, inside)
    _, p, r = match_turns(detected, truth, TOLERANCE_S)
    row = {"walk": name, "truth": len(truth), "turns": len(as_turns(turns, within([c.event_t for c in turns], spans,
                                                                                      MARGIN_S))),
           "Pt": pt, "Rt": rt, "detected": len(detected), "P": p, "R": r, "outside": int(np.count_nonzero(~inside))}
    if site is not None:
        graph, pois = site
        db, _ = pois.map_matched(graph, params.max_match_m)
        row["corner_m"] = corner_distances(trace, truth, graph, db, params)
        rows = detect_pois(trace, None, db, reference_positions(trace, graph.crs), params, steps=steps)
        ok = [not c.reason and rw["accepted"] for c, rw in zip(cands, rows)]
        acc = [c for c, k in zip(cands, ok) if k]
        accepted = as_turns(acc, within([c.event_t for c in acc], spans, MARGIN_S))
        _, pa, ra = match_turns(accepted, truth, TOLERANCE_S)
        row.update(accepted=len(accepted), Pa=pa, Ra=ra)
        if detail:
            for c, rw in zip(cands, rows):
                if not c.reason:
                    print(f"    t={c.event_t:6.1f} {c.angle:+5.0f}° conf {c.confidence:.2f}: {rw['reason']}")
    if model is not None:
        from pednav.core.errors import InputError
        from pednav.core.motion.detection import DetectionParams

        try:
            cls = candidates_for(trace, model, DetectionParams(corners="classifier"))
        except InputError as exc:  # the model's channels need a sensor the trace lacks (MS: no barometer)
            print(f"  {name}: classifier not run: {exc}")
            cls = None
        if cls is None:
            row.update(classifier="–", Pc=np.nan, Rc=np.nan)
        else:
            co = [c for c in cls if c.poi_type == "Co" and not c.reason]
            ok = within([c.event_t if c.event_t is not None else c.t for c in co], spans, MARGIN_S)
            _, pc, rc = match_turns(as_turns(co, ok), truth, TOLERANCE_S, same_sign=False)
            row.update(classifier=int(ok.sum()), Pc=pc, Rc=rc)
    if detail:
        print(f"  {name}: truth {[(round(t.t), round(t.angle)) for t in truth]}")
        print(f"  {name}: detected {[(round(t.t), round(t.angle)) for t in detected]}")
    return row


def replay_errors(trace, steps, height, site, params, seeds, particles, model, every=0, sigma=0.0, diagnose=None):
    """(mean errors without, with corner resets, accepted resets per run) over ``seeds`` and, with ``every``
    > 0, over starts every ``every`` steps (bench/anywhere.py: the reference there plus a seeded N(0, σ²)
    start error per axis; the replay starts there).  ``diagnose``: a walk name: print every accepted corner
    detection of the runs from the reference's start (:func:`print_diagnosis`)."""
    from anywhere import slice_steps, start_error, start_indices

    from pednav.core.motion.detection import replay_observer
    from pednav.core.replay import ReplayConfig, run_replay
    from pednav.core.trajectory_evaluation import MetricReference

    graph, pois = site
    ref = MetricReference.from_reference(trace.reference, graph.crs)
    starts = start_indices(steps.t, every, 60, since=ref.t[0]) if every > 0 else [None]
    base, reset, acc = [], [], []
    for i in starts:
        run_steps = steps if i is None else slice_steps(steps, i)
        for seed in seeds:
            start = None
            if i is not None:
                x, y, lv, _ = ref.at(np.array([steps.t[i]]))
                dx, dy = start_error(seed, i, sigma)
                start = (float(x[0]) + dx, float(y[0]) + dy, float(lv[0]))
            cfg = ReplayConfig(particles=particles, seed=seed, height=height)
            without = run_replay(trace, graph, cfg, steps=run_steps, start=start)
            obs, _ = replay_observer(trace, graph, pois, model, params, steps)
            with_resets = run_replay(trace, graph, cfg, steps=run_steps, start=start, observer=obs)
            base.append(without.stats["graph"]["mean"])
            reset.append(with_resets.stats["graph"]["mean"])
            acc.append(sum(r["accepted"] for r in obs.detections))
            if diagnose and i is None:
                print_diagnosis(diagnose, seed, ref, obs, without.error["graph"], with_resets.error["graph"], params)
    return np.array(base), np.array(reset), np.array(acc)


def print_diagnosis(name, seed, ref, obs, err_without, err_with, params, before=3, after=10):
    """One line per accepted corner detection: the error (m) over the ``before`` steps before its decision and
    the ``after`` steps from it, without and with the corner measurements (the runs are the same until the first
    one), its matching corners and consistency, and whether its nearest corner (to the estimate at the turn)
    is the right one: the matching corner nearest the reference at the turn."""
    for r in obs.detections:
        if r["kind"] != "turn" or not r["accepted"]:
            continue
        k = int(r["step"])
        x, y, lv, _ = ref.at(np.array([r["event_t"]]))
        idx, d = obs.pois.matching("Co", x[0], y[0], lv[0], (r["angle"], np.nan, params.angle_tolerance_deg))
        right = obs.pois.ids[idx[0]] if len(idx) else None
        print(f"    {name} seed {seed} t={r['t']:6.1f} {r['angle']:+4.0f}° step {k}: error before "
              f"{np.nanmean(err_without[max(k - before, 0):k]):.2f}, after without "
              f"{np.nanmean(err_without[k:k + after]):.2f} / with {np.nanmean(err_with[k:k + after]):.2f} m; "
              f"nearest {r['poi_id']} of {r.get('matches')} "
              f"(consistency {r.get('consistency') or float('nan'):.3f}); "
              + (f"right corner {right} ({d[0]:.1f} m from the truth): {'yes' if right == r['poi_id'] else 'NO'}"
                 if right is not None else "no matching corner near the truth"))


def fmt(v, pct=True):
    return "–" if v is None or not np.isfinite(v) else (f"{100 * v:.0f} %" if pct else f"{v:.2f}")


def main():
    args = _arguments()
    if not DATA.is_dir():
        sys.exit(f"no real data at {DATA}")
    from pednav.core.motion.detection import DetectionParams
    from pednav.core.pdr import run_pdr

    t0 = time.perf_counter()
    given = {"turn_min_deg": args.turn_min_deg, "corner_max_jump_m": args.corner_max_jump,
             "corner_sigma_m": args.corner_sigma, "corner_share": args.corner_share, "corner_floor": args.corner_floor,
             "corner_min_consistency": args.min_consistency, "corner_reset_radius_m": args.corner_spread}
    params = DetectionParams(corner_measure=not args.reset, **{k: v for k, v in given.items() if v is not None})
    model = None
    if args.classifier:
        from motion_replay import train

        model = train(8, 100)
    all_walks = walks(args.sim_walks)
    if args.walks:
        all_walks = [w for w in all_walks if any(word in w[0] for word in args.walks.split(","))]
    maps = sites({s for *_, s in all_walks if s is not None})
    print("maps: " + ", ".join(f"{k}: {g.n_edges} edges, {int(np.sum(p.types == 'Co'))} Co POIs"
                                for k, (g, p) in maps.items()))
    rows = []
    for name, trace, height, site in all_walks:
        steps = run_pdr(trace, height)
        row = score(name, trace, steps, maps.get(site), params, model, args.detail)
        if site is not None and not args.no_replay:
            base, reset, acc = replay_errors(trace, steps, height, maps[site], params, args.seeds, args.particles,
                                             model, args.every, args.start_sigma, args.diagnose and name)
            if len(base):  # a walk too short for any start (--every) has no replay row
                row.update(base=base.mean(), reset=reset.mean(), better=int(np.sum(reset < base)), runs=len(base),
                           resets=acc.mean())
        rows.append(row)
        print(f"  {name}: " + ", ".join(f"{k} {_value(v)}" for k, v in row.items()), flush=True)
    _print_table(rows, model is not None, not args.no_replay)
    _print_pooled(rows)
    print(f"({time.perf_counter() - t0:.0f} s; R = {params.radius_m:g} m, turn_min_deg {params.turn_min_deg:g}, "
          + (f"corner measurement σ {params.corner_sigma_m:g} m, floor {params.corner_floor:g}, share "
             f"{params.corner_share:g}, min consistency {params.corner_min_consistency:g}, spread "
             f"{params.corner_reset_radius_m:g} m" if params.corner_measure else
             f"corner resets, corner_max_jump_m {params.corner_max_jump_m:g}")
          + f", seeds {args.seeds}, {args.particles} particles)")


def _arguments():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, nargs="+", default=list(range(1, 11)))
    ap.add_argument("--particles", type=int, default=1000)
    ap.add_argument("--sim-walks", type=int, default=4)
    ap.add_argument("--no-replay", action="store_true")
    ap.add_argument("--every", type=int, default=0, help="start anywhere: a start every N steps (0: the "
                    "reference's start only)")
    ap.add_argument("--start-sigma", type=float, default=3.0, help="start error σ (m) with --every")
    ap.add_argument("--classifier", action="store_true", help="also score the classifier's Co class "
                    "(model trained as bench/motion_replay.py does) and use its other POIs in the replay")
    ap.add_argument("--detail", action="store_true")
    ap.add_argument("--diagnose", action="store_true", help="print the error before / after every accepted corner "
                    "detection of the replays from the reference's start, and whether its corner is the right one")
    ap.add_argument("--turn-min-deg", type=float, help="DetectionParams.turn_min_deg (default: its default)")
    ap.add_argument("--corner-max-jump", type=float, help="DetectionParams.corner_max_jump_m (default: its default)")
    ap.add_argument("--walks", help="only the walks whose name contains one of these comma-separated words")
    ap.add_argument("--reset", action="store_true", help="a turn resets the filter at its nearest corner (before "
                    "the corner measurement: DetectionParams.corner_measure off)")
    for name, what in (("corner-sigma", "corner_sigma_m"), ("corner-share", "corner_share"),
                       ("corner-floor", "corner_floor"), ("min-consistency", "corner_min_consistency"),
                       ("corner-spread", "corner_reset_radius_m")):
        ap.add_argument(f"--{name}", type=float, help=f"DetectionParams.{what} (default: its default)")
    return ap.parse_args()


def _print_table(rows, classifier, replay):
    """The Markdown table of the walks: turns, corner events, accepted ones (and the classifier's Co, and the
    replay errors)."""
    head = ("| walk | true turns | turns | precision | recall | corner events | precision | recall | accepted |"
            " precision | recall | turn → map corner (m), median / max |"
            + (" classifier Co | precision | recall |" if classifier else "")
            + (" replay mean, no resets (m) | with corner resets (m) | runs better | resets/run |" if replay
               else ""))
    print("\n" + head)
    print("|" + "---|" * (head.count("|") - 1))
    for r in rows:
        line = (f"| {r['walk']} | {r['truth']} | {r['turns']} | {fmt(r['Pt'])} | {fmt(r['Rt'])} | "
                f"{r['detected']} | {fmt(r['P'])} | {fmt(r['R'])} | "
                f"{r.get('accepted', '–')} | {fmt(r.get('Pa'))} | {fmt(r.get('Ra'))} | "
                f"{_distances(r.get('corner_m'))} |")
        if classifier:
            line += f" {r['classifier']} | {fmt(r['Pc'])} | {fmt(r['Rc'])} |"
        if replay:
            line += (f" {fmt(r.get('base'), False)} | {fmt(r.get('reset'), False)} | "
                     + (f"{r['better']}/{r['runs']} | {r['resets']:.1f} |" if "base" in r else "– | – |"))
        print(line)


def _value(v):
    return f"{v:.2f}" if isinstance(v, float) else _distances(v) if isinstance(v, np.ndarray) else str(v)


def _distances(d):
    if d is None or not len(d):
        return "–"
    return f"{np.median(d):.1f} / {np.max(d):.1f}"


def _print_pooled(rows):
    """Precision and recall pooled over the real walks, then over the simulated ones."""
    real = [r for r in rows if "SIMULATED" not in r["walk"]]
    for label, sel in (("real walks", real), ("SIMULATED", [r for r in rows if r not in real])):
        n_true = sum(r["truth"] for r in sel)
        for what, n, p, rc in (("turns", "turns", "Pt", "Rt"), ("corner events", "detected", "P", "R")):
            tp_p = sum(r[p] * r[n] for r in sel if np.isfinite(r[p]))
            tp_r = sum(r[rc] * r["truth"] for r in sel if np.isfinite(r[rc]))
            n_det = sum(r[n] for r in sel)
            if sel:
                print(f"{label}: {n_true} true turns, {n_det} {what}, precision "
                      f"{fmt(tp_p / n_det if n_det else np.nan)}, recall {fmt(tp_r / n_true if n_true else np.nan)} "
                      "(pooled)")


if __name__ == "__main__":
    main()
