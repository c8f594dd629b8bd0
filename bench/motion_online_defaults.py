#!/usr/bin/env python3
"""POI-reset replays of the sample walks with motion models trained as `make demo` trains them, one per recipe.

The demo's site (importosm, buildportalgraph, extractpois on resources/sample/campus.osm) and its SIMULATED
training walks (scripts/make_sample_walks.py --training 6); one pednav:trainmotionmodel per recipe (100 trees,
seed 1), then pednav:replay with MODEL and POIS on every sample walk for every filter seed.  Prints the mean and
p75 planimetric error and the accepted / all detections.  Headless, through scripts/qgis-process:

    PEDNAV_VENV=/work/main/.venv nice -n 10 .venv/bin/python bench/motion_online_defaults.py [--seeds 1,2,3]
        [--recipes old,default,physical-rf] [--output DIR]                                    # ~10 min
"""

import argparse
import json
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "scripts"))

import demo  # noqa: E402 - scripts/demo.py: its qgis-process runner and helpers

#: recipe -> trainmotionmodel parameters beyond TRAINING/TREES/SEED (the defaults when empty)
RECIPES = {
    "old": {"CHANNELS": "table6", "CLASSIFIER": 0, "MIRROR": "false"},  # FS-RF on Table 6 (the default before)
    "physical-only": {"CHANNELS": "Vert,Step,Turn", "CLASSIFIER": 2},  # FS-SVM, no magnetometer
    "default": {},  # FS, auto: SVM on the physical channels + Mag, Grad_Mag, mirrored
    "physical-rf": {"CHANNELS": "Vert,Step,Turn,Mag,Grad_Mag", "CLASSIFIER": 0},
}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default="1,2,3")
    ap.add_argument("--recipes", default=",".join(RECIPES))
    ap.add_argument("--particles", type=int, default=2000)
    ap.add_argument("--output", type=Path, default=Path(tempfile.gettempdir()) / "pednav-online-defaults")
    args = ap.parse_args()
    out = args.output
    out.mkdir(parents=True, exist_ok=True)
    log = out / "qgis_process.log"
    site = out / "campus_site.gpkg"
    layer = f"{site}|layername="
    if not site.exists():
        demo.run("importosm", log, INPUT=demo.SAMPLE / "campus.osm", OUTPUT_SCENES=demo.table(site, "scenes"),
                 OUTPUT_PORTALS=demo.table(site, "portals"))
        demo.run("buildportalgraph", log, SCENES=layer + "scenes", PORTALS=layer + "portals",
                 OUTPUT_NODES=demo.table(site, "nodes"), OUTPUT_EDGES=demo.table(site, "edges"))
        demo.run("extractpois", log, SCENES=layer + "scenes", PORTALS=layer + "portals", EDGES=layer + "edges",
                 NODES=layer + "nodes", OUTPUT_POIS=demo.table(site, "pois"))
    folder = out / "training_walks"
    training = (sorted(p for p in folder.iterdir() if (p / "trace.json").exists()) if folder.exists()
                else demo.training_walks(folder, 6))
    walks = sorted(p for p in (demo.SAMPLE / "walks").iterdir() if (p / "trace.json").exists())
    print(f"{'recipe':<14} {'walk':<18} seed  mean    p75   accepted/all")
    for recipe in args.recipes.split(","):
        model = out / f"{recipe}.skops"
        demo.run("trainmotionmodel", log, TRAINING=";".join(str(p) for p in training), TREES=100, SEED=1,
                 EVALUATE_ALL="false", OUTPUT_MODEL=model, OUTPUT_REPORT=out / f"{recipe}.html", **RECIPES[recipe])
        for seed in args.seeds.split(","):
            for walk in walks:
                meta = json.loads((walk / "trace.json").read_text())
                gpkg = out / f"{recipe}_{walk.name}_s{seed}.gpkg"
                demo.run("replay", log, TRACE=walk / "trace.json", EDGES=layer + "edges",
                         HEIGHT=(meta.get("meta") or {}).get("user_height", 1.75), PARTICLES=args.particles,
                         SEED=seed, MODEL=model, POIS=layer + "pois", OUTPUT_TRAJECTORY=demo.table(gpkg, "trajectory"),
                         OUTPUT_LINES=demo.table(gpkg, "lines"), OUTPUT_DETECTIONS=demo.table(gpkg, "detections"),
                         OUTPUT_REPORT=out / f"{recipe}_{walk.name}_s{seed}.html")
                mean, p75 = demo.line_stats(gpkg)["filtered"]
                accepted, found = demo.accepted_detections(gpkg)
                print(f"{recipe:<14} {walk.name:<18} {seed:>4}  {mean:5.2f}  {p75:5.2f}   {accepted}/{found}",
                      flush=True)


if __name__ == "__main__":
    main()
