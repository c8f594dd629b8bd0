#!/usr/bin/env python3
"""Motion recognition on the real labelled sets, validated on traces never seen in training.

Splits (fixed by group): Galaxy HAR users 5 and 6 held out (users 1–4 train); iPhone
CoreMotion sessions from 2022-09-28 on held out (earlier days train).  Three models:
iPhone with its barometer (Acc, Gyro, Pres, Grad_Pres, AccUpEnv, Grad_AccUpEnv), Galaxy
(no barometer, no magnetometer), and both sets mixed (their common channels only).
Then leave-one-user-out on Galaxy.  Prints OA / merged OA / geometric macro-means per
selector × classifier and writes one HTML report per model.

    .venv/bin/python bench/motion_recognition.py [--trees 500] [--out /tmp/pednav-motion] [--only iphone]
"""

import argparse
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
DATA = REPO.parent / "shared" / "data"


def import_pednav():
    parent = Path(tempfile.mkdtemp(prefix="pednav-bench-"))
    (parent / "pednav").symlink_to(REPO, target_is_directory=True)
    sys.path.insert(0, str(parent))


def pct(v):
    return "  ND " if v is None else f"{100 * v:5.1f}"


def held_out(lt):
    """The unseen validation groups, fixed in advance."""
    if lt.group.startswith("iphone:"):
        return lt.group >= "iphone:2022-09-28"
    return lt.group in ("galaxy:user05", "galaxy:user06")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--trees", type=int, default=500)
    ap.add_argument("--out", type=Path, default=Path(tempfile.gettempdir()) / "pednav-motion")
    ap.add_argument("--only", default="", help="iphone, galaxy, mixed or loso")
    args = ap.parse_args()
    import_pednav()
    from pednav.core.motion.classifiers import make_pipeline
    from pednav.core.motion.datasets import read_galaxy_har, read_iphone_coremotion
    from pednav.core.motion.evaluation import cross_validate, score
    from pednav.core.motion.samples import build_samples
    from pednav.core.motion.training import train_model

    args.out.mkdir(parents=True, exist_ok=True)
    iphone = read_iphone_coremotion(DATA / "iphone-coremotion-change-floor")
    galaxy = read_galaxy_har(DATA / "galaxy-s8-har-walk-stairs")
    runs = {"iphone": iphone, "galaxy": galaxy, "mixed": iphone + galaxy}
    for name, sets in runs.items():
        if args.only and name != args.only:
            continue
        t0 = time.time()
        train = [lt for lt in sets if not held_out(lt)]
        val = [lt for lt in sets if held_out(lt)]
        model, evs, S, V, report = train_model(train, val, "MI", "RF", n_trees=args.trees)
        (args.out / f"{name}.html").write_text(report, encoding="utf-8")
        print(f"\n== {name}: channels {', '.join(S.definition.channels)}; train {len(S)} windows "
              f"({len(set(S.groups))} groups), validation {len(V)} windows ({len(set(V.groups))} groups); "
              f"{time.time() - t0:.0f} s; report {args.out / (name + '.html')}")
        print("model     |  CV OA  merged  MAvGs  MAvGp | VAL OA  merged  MAvGs  MAvGp")
        for ev in evs:
            c, cm, v, vm = ev.cv["classes"], ev.cv["merged"], ev.validation["classes"], ev.validation["merged"]
            print(f"{ev.selector:>3}-{ev.classifier:<5} | {pct(c.oa)}  {pct(cm.oa)}  {pct(c.mavg_sensitivity)}  "
                  f"{pct(c.mavg_precision)} | {pct(v.oa)}  {pct(vm.oa)}  {pct(v.mavg_sensitivity)}  "
                  f"{pct(v.mavg_precision)}")
        for ev in evs:
            v = ev.validation["classes"]
            print(f"  {ev.selector}-{ev.classifier} validation per class (sens/prec): " +
                  ", ".join(f"{k} {pct(v.sensitivity[k])}/{pct(v.precision[k])}" for k in v.sensitivity))
    if not args.only or args.only == "loso":
        S = build_samples(galaxy)
        for sel, clf in (("MI", "RF"), ("MI", "SVM"), ("FS", "RF")):
            pred = cross_validate(make_pipeline(sel, clf, 0, args.trees), S, n_splits=6)
            s = score(S.y, pred)
            print(f"galaxy leave-one-user-out {sel}-{clf}: OA {pct(s.oa)}, MAvG sens {pct(s.mavg_sensitivity)}, "
                  "per class " + ", ".join(f"{k} {pct(s.sensitivity[k])}/{pct(s.precision[k])}"
                                           for k in s.sensitivity))


if __name__ == "__main__":
    main()
