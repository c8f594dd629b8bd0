#!/usr/bin/env python3
"""Motion recognition on every labelled real set plus simulated walks: grouped cross-validation against
leave-one-dataset-out, per selector × classifier, with or without augmentation and attitude channels.

Data sets (each its own phone): the iPhone CoreMotion change-floor recordings (groups: days), the Galaxy S8
HAR walks (users; no barometer), the two IPIN 2023 Track-3 logs (SM-A520F, SM-G930F; labels from their
landmarks), the HCU Zero2four walk (Samsung S10; labels derived from its per-step ground truth) and
``--walks`` SIMULATED campus walks (seeds 100…).  ``--pool baro`` (default) uses the sets with a barometer
(channels Acc, Gyro, Pres, Grad_Pres, AccUpEnv, Grad_AccUpEnv); ``--pool all`` adds the Galaxy set and
drops the barometer channels.  The pressure of every trace is shifted by a seeded ±40 hPa offset
(``train_model``'s default for online use), so the site altitude cannot tell the sets apart.

For each pair: grouped CV (``cross_validate``, grouping auto, leave-one-group-out up to 10 groups) and
leave-one-dataset-out (LODO: trained on every other set, simulated walks included, tested on the real set
left out).  OA on real windows; per-class sensitivity of US/DS/EU/ED over the LODO predictions.
``--augment N`` adds N augmented copies per trace (training side only, never tested); ``--attitude``
adds AccVert, AccHor, GyroVert.

``--splits``: the earlier fixed splits instead (iPhone sessions from 2022-09-28 on held out, Galaxy users 5
and 6 held out; models iphone, galaxy and both mixed; ``--only`` one of them), every pair's grouped CV on the
training part and its OA on the held-out part; HTML reports in ``--out``.

    nice -n 10 .venv/bin/python bench/motion_recognition.py [--trees 100] [--pool baro|all] [--walks 4]
        [--pairs MI-SVM,PCA-RF,...] [--augment 0] [--attitude] [--channels Gyro,Pres,...] [--grouping auto] [--seed 0]
    nice -n 10 .venv/bin/python bench/motion_recognition.py --splits [--trees 500] [--only iphone] [--out DIR]
        [--channels Vert,Step,Turn] [--mirror]
"""

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
DATA = REPO.parent / "shared" / "data"
HCU = DATA / "ipin21data-hcu-hamburg"
BARO = ("Acc", "Gyro", "Pres", "Grad_Pres", "AccUpEnv", "Grad_AccUpEnv")
NO_BARO = ("Acc", "Gyro", "AccUpEnv", "Grad_AccUpEnv")
ALL_PAIRS = [f"{s}-{c}" for s in ("PCA", "FS", "MI") for c in ("RF", "NN", "SVM")]
VERTICAL = ("US", "DS", "EU", "ED")


def import_pednav():
    import _paths  # noqa: F401 - the bench bootstrap: pednav (this checkout), bench/ and scripts/ on sys.path


def pct(v):
    return "  ND " if v is None else f"{100 * v:5.1f}"


def load_sets(pool, n_walks):
    """The labelled traces of the pool (LabelledTrace list)."""
    from motion_replay import TRAIN_SEED0, campus_walk

    from pednav.core.motion.datasets import from_reference, from_simulated, read_galaxy_har, read_iphone_coremotion
    from pednav.core.traces import load_trace

    out = read_iphone_coremotion(DATA / "iphone-coremotion-change-floor")
    for path in sorted((DATA / "ipin2023-track3-nuremberg" / "logfiles").glob("*.txt")):
        lt, _ = from_reference(load_trace(path), group=f"ipin:{path.stem}")
        out.append(lt)
    hcu, _ = from_reference(load_trace(HCU / "SensorLog" / "Zero2fourExperiment",
                                       reference=HCU / "GroundTruthZero2Four.csv"), group="hcu")
    hcu.keys["phone"] = "Samsung S10"  # SOURCE.md; the CSV carries no header
    hcu.dataset = "hcu"
    out.append(hcu)
    for lt in out:
        if lt.dataset == "derived":
            lt.dataset = "ipin"
    if pool == "all":
        out += read_galaxy_har(DATA / "galaxy-s8-har-walk-stairs")
    out += [from_simulated(campus_walk(TRAIN_SEED0 + i, i % 2 == 1)) for i in range(n_walks)]
    return out


def datasets_of(S):
    """The data set of every window (the prefix of its recording group)."""
    per_trace = {tid: g["recording"].split(":", 1)[0] for tid, g in S.trace_groups.items()}
    return np.array([per_trace[t] for t in S.trace_ids], dtype=object)


def run_pair(pair, S, dataset, seed, trees, grouping="auto"):
    """Grouped CV and LODO scores of one selector-classifier pair."""
    from pednav.core.motion.classifiers import make_pipeline
    from pednav.core.motion.validation import cross_validate, leave_one_dataset_out, score

    sel, clf = pair.split("-")
    pipe = make_pipeline(sel, clf, seed, trees)
    cv = cross_validate(pipe, S, grouping=grouping)
    real = cv.tested & ~S.simulated
    out = {"cv": score(S.y[real], cv.pred[real]), "grouping": cv.grouping, "folds": cv.folds}
    pred, out["lodo"] = leave_one_dataset_out(pipe, S, dataset)
    tested = pred != None  # noqa: E711 - elementwise on an object array
    out["lodo_all"] = score(S.y[tested], pred[tested])
    return out


def held_out(lt):
    """The unseen validation groups of ``--splits``, fixed in advance."""
    if lt.group.startswith("iphone:"):
        return lt.group >= "iphone:2022-09-28"
    return lt.group in ("galaxy:user05", "galaxy:user06")


def fixed_splits(args):
    from pednav.core.motion.datasets import read_galaxy_har, read_iphone_coremotion
    from pednav.core.motion.training import train_model

    args.out.mkdir(parents=True, exist_ok=True)
    iphone = read_iphone_coremotion(DATA / "iphone-coremotion-change-floor")
    galaxy = read_galaxy_har(DATA / "galaxy-s8-har-walk-stairs")
    for name, sets in {"iphone": iphone, "galaxy": galaxy, "mixed": iphone + galaxy}.items():
        if args.only and name != args.only:
            continue
        t0 = time.time()
        train = [lt for lt in sets if not held_out(lt)]
        val = [lt for lt in sets if held_out(lt)]
        channels = [c.strip() for c in args.channels.split(",") if c.strip()] or None
        _, evs, S, V, report = train_model(train, val, "MI", "RF", channels, n_trees=args.trees, seed=args.seed,
                                           mirror=args.mirror)
        (args.out / f"{name}.html").write_text(report, encoding="utf-8")
        print(f"\n== {name}: channels {', '.join(S.definition.channels)}; train {len(S)} windows, CV grouped by "
              f"{evs[0].grouping} ({len(evs[0].folds)} folds); validation {len(V)} windows "
              f"({len(set(V.groups))} groups); {time.time() - t0:.0f} s; report {args.out / (name + '.html')}")
        print("model     |  CV OA (fold min–max)  merged | VAL OA  merged  MAvGs  MAvGp")
        for ev in evs:
            c, cm, v, vm = ev.cv["classes"], ev.cv["merged"], ev.validation["classes"], ev.validation["merged"]
            lo, hi = ev.fold_spread()
            print(f"{ev.selector:>3}-{ev.classifier:<5} | {pct(c.oa)} ({pct(lo)}–{pct(hi)})  {pct(cm.oa)} | "
                  f"{pct(v.oa)}  {pct(vm.oa)}  {pct(v.mavg_sensitivity)}  {pct(v.mavg_precision)}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--trees", type=int, default=100)
    ap.add_argument("--pool", choices=("baro", "all"), default="baro")
    ap.add_argument("--walks", type=int, default=4, help="SIMULATED campus walks in the pool")
    ap.add_argument("--pairs", default=",".join(ALL_PAIRS))
    ap.add_argument("--augment", type=int, default=0, help="augmented copies per trace (training only)")
    ap.add_argument("--mirror", action="store_true",
                    help="add a vertically mirrored copy of every trace (US<->DS, EU<->ED; training only)")
    ap.add_argument("--attitude", action="store_true", help="add the AccVert, AccHor, GyroVert channels")
    ap.add_argument("--channels", default="", help="comma-separated channels instead of the pool's")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--grouping", default="auto", help="the CV grouping: auto, phone, user, day or recording")
    ap.add_argument("--splits", action="store_true", help="the fixed unseen-day / unseen-user splits instead")
    ap.add_argument("--only", default="", help="with --splits: iphone, galaxy or mixed")
    ap.add_argument("--out", type=Path, default=Path(tempfile.gettempdir()) / "pednav-motion")
    args = ap.parse_args()
    import_pednav()
    if args.splits:
        return fixed_splits(args)
    from pednav.core.motion.datasets import class_counts
    from pednav.core.motion.descriptors import ATTITUDE_CHANNELS
    from pednav.core.motion.samples import build_samples
    from pednav.core.motion.training import augment, mirror_vertical, shift_pressure

    t0 = time.time()
    labelled = shift_pressure(load_sets(args.pool, args.walks), 40.0, args.seed)
    if args.augment:
        labelled = labelled + augment(labelled, args.augment, seed=args.seed)
    if args.mirror:
        labelled = labelled + mirror_vertical(labelled)
    channels = tuple(c.strip() for c in args.channels.split(",") if c.strip()) or (
        BARO if args.pool == "baro" else NO_BARO) + (ATTITUDE_CHANNELS if args.attitude else ())
    S = build_samples(labelled, channels)
    dataset = datasets_of(S)
    augmented = np.array([S.trace_groups[t]["augmented"] for t in S.trace_ids])
    print(f"pool {args.pool}, channels {', '.join(channels)}; {len(S)} windows ({int(augmented.sum())} augmented, "
          f"{int(S.simulated.sum())} SIMULATED); {time.time() - t0:.0f} s to load")
    for name, per in class_counts([lt for lt in labelled if not lt.keys.get("augmented")]).items():
        print(f"  {name}: " + ", ".join(f"{c} {n}/{s:.0f} s" for c, (n, s) in per.items()))
    print("pair     | grouping  folds  CV OA (fold min–max) | LODO OA: " + "  ".join(
        sorted(set(dataset[~S.simulated]))) + " | all  | sens. " + " ".join(VERTICAL))
    for pair in args.pairs.split(","):
        t1 = time.time()
        r = run_pair(pair, S, dataset, args.seed, args.trees, args.grouping)
        oas = [f.oa for f in r["folds"]]
        sens = r["lodo_all"].sensitivity
        print(f"{pair:<8} | {r['grouping']:<9} {len(oas):>4}  {pct(r['cv'].oa)} ({pct(min(oas))}–{pct(max(oas))}) | "
              + "  ".join(pct(s.oa) for _, s in sorted(r["lodo"].items()))
              + f" | {pct(r['lodo_all'].oa)} | " + " ".join(pct(sens.get(c)) for c in VERTICAL)
              + f"  ({time.time() - t1:.0f} s)", flush=True)
        if pair == args.pairs.split(",")[0]:
            print("  folds: " + ", ".join(f"{'+'.join(g.split(':', 1)[1] for g in f.groups)} {pct(f.oa)}"
                                          for f in r["folds"]))
            for d, s in sorted(r["lodo"].items()):
                print(f"  LODO {d}: " + ", ".join(f"{k} {pct(s.sensitivity[k])}/{pct(s.precision[k])}"
                                                  for k in s.sensitivity))


if __name__ == "__main__":
    main()
