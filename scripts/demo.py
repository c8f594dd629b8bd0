#!/usr/bin/env python3
"""PedNav's main job on the built-in sample (``make demo``), headless with ``scripts/qgis-process``.

1. builds the sample campus's scenes, portals, portal graph and POIs from
   ``resources/sample/campus.osm`` (pednav:importosm, buildportalgraph, extractpois);
2. replays every sample walk of ``resources/sample/walks/`` with the default
   filter (pednav:replay with WALKABLE: the map model; surface-filter baseline
   on the scenes);
3. trains a motion model (pednav:trainmotionmodel) on SIMULATED walks of the
   same route by other walkers and seeds — the sample walks stay unseen — and
   replays the sample walks again with POI resets (pednav:replay MODEL, POIS);
4. writes the GeoPackages (site, trajectories, lines, detections) and HTML
   reports into a fresh folder, prints where, and the headline figures: mean
   and 75th-percentile planimetric error of PDR only vs the filters, without
   and with POI resets.
"""

import argparse
import json
import subprocess
import sys
import time
from datetime import datetime
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
SAMPLE = REPO / "resources" / "sample"
QGIS_PROCESS = REPO / "scripts" / "qgis-process"
RUN_NAMES = {"pdr": "PDR only", "surface": "surface particle filter", "filtered": "default replay (map model)"}


def run(alg, log, **params):
    """``scripts/qgis-process run pednav:<alg>``; its output goes to ``log``. Exits with the message on failure."""
    cmd = [str(QGIS_PROCESS), "run", f"pednav:{alg}", "--"] + [f"{k}={v}" for k, v in params.items()]
    started = time.monotonic()
    done = subprocess.run(cmd, capture_output=True, text=True)
    with open(log, "a", encoding="utf-8") as fh:
        fh.write(f"$ {' '.join(cmd)}\n{done.stdout}\n{done.stderr}\n")
    if done.returncode != 0:
        tail = "\n".join((done.stdout + done.stderr).strip().splitlines()[-15:])
        sys.exit(f"pednav:{alg} failed (exit {done.returncode}); full log in {log}:\n{tail}")
    print(f"  pednav:{alg:<18} {time.monotonic() - started:5.1f} s")
    return done.stdout


def table(gpkg, name):
    return f"ogr:dbname='{gpkg}' table=\"{name}\" (geom)"


def available_algorithms():
    done = subprocess.run([str(QGIS_PROCESS), "list"], capture_output=True, text=True)
    return {line.split()[0] for line in done.stdout.splitlines() if line.strip().startswith("pednav:")}


def line_stats(gpkg):
    """run → (mean, p75) from the lines layer of a replay (osgeo.ogr: no QGIS needed here)."""
    from osgeo import ogr

    ds = ogr.Open(str(gpkg))
    out = {}
    for feat in ds.GetLayerByName("lines"):
        if feat.GetField("mean") is not None:
            out[feat.GetField("kind")] = (feat.GetField("mean"), feat.GetField("p75"))
    return out


def training_walks(folder, count):
    """``count`` SIMULATED walks of the sample route by other walkers (scripts/make_sample_walks.py --training,
    in its own process: shapely's GEOS and GDAL's must not meet in this one), as PedNav CSV folders."""
    subprocess.run([sys.executable, str(REPO / "scripts" / "make_sample_walks.py"), "--training", str(count),
                    "--output", str(folder)], check=True, capture_output=True)
    return sorted(p for p in folder.iterdir() if (p / "trace.json").exists())


def accepted_detections(gpkg):
    """(accepted, all) detections in the detections layer of a replay."""
    from osgeo import ogr

    ds = ogr.Open(str(gpkg))  # kept while the layer is read: the layer does not hold its dataset
    layer = ds.GetLayerByName("detections")
    flags = [bool(f.GetField("accepted")) for f in layer] if layer is not None else []
    return sum(flags), len(flags)


def print_summary(site, results, resets, model, out, log):
    """The headline figures of the replays and the list of what was written."""
    print("\nHeadline figures (planimetric error against the simulated ground truth, metres):")
    print(f"  {'walk':<18} {'run':<34} {'mean':>6} {'p75':>6}")
    for walk, (stats, _, _) in results.items():
        for run_name in ("pdr", "surface", "filtered"):
            if run_name in stats:
                mean, p75 = stats[run_name]
                print(f"  {walk:<18} {RUN_NAMES[run_name]:<34} {mean:6.2f} {p75:6.2f}")
        (mean, p75), (accepted, candidates), _, _ = resets[walk]
        print(f"  {walk:<18} {'graph particle filter + POI resets':<34} {mean:6.2f} {p75:6.2f}"
              f"   ({accepted} of {candidates} detections accepted)")
    print("\nWritten:")
    print(f"  {site}  (scenes, portals, nodes, edges, pois)")
    for _, gpkg, report in results.values():
        print(f"  {gpkg}  (trajectory, lines)\n  {report}")
    print(f"  {model}  (motion model) and {out / 'motion_model.html'}  (its evaluation)")
    for _, _, gpkg, report in resets.values():
        print(f"  {gpkg}  (trajectory, lines, detections)\n  {report}")
    print(f"  {log}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", type=Path, help="output folder (default: demo-output/<date-time>)")
    parser.add_argument("--particles", type=int, default=2000)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--training-walks", type=int, default=6, help="SIMULATED walks the motion model learns from")
    parser.add_argument("--trees", type=int, default=100, help="random-forest trees of the motion model")
    args = parser.parse_args()
    out = args.output or REPO / "demo-output" / datetime.now().strftime("%Y%m%d-%H%M%S")
    out.mkdir(parents=True, exist_ok=False)
    log = out / "qgis_process.log"
    print(f"PedNav demo: outputs in {out}")

    needed = {f"pednav:{a}" for a in ("importosm", "buildportalgraph", "extractpois", "replay", "trainmotionmodel")}
    missing = needed - available_algorithms()
    if missing:
        sys.exit(f"not available in this checkout yet: {', '.join(sorted(missing))} (see scripts/qgis-process list)")

    print("1. sample site → scenes, portals, portal graph, POIs")
    site = out / "campus_site.gpkg"
    layer = f"{site}|layername="
    run("importosm", log, INPUT=SAMPLE / "campus.osm", OUTPUT_SCENES=table(site, "scenes"),
        OUTPUT_PORTALS=table(site, "portals"))
    run("buildportalgraph", log, SCENES=layer + "scenes", PORTALS=layer + "portals",
        OUTPUT_NODES=table(site, "nodes"), OUTPUT_EDGES=table(site, "edges"))
    run("extractpois", log, SCENES=layer + "scenes", PORTALS=layer + "portals", EDGES=layer + "edges",
        NODES=layer + "nodes", OUTPUT_POIS=table(site, "pois"))

    print("2. replays of the sample walks (PDR only, surface filter, the default: the map model with WALKABLE)")
    results = {}
    for walk in sorted(p for p in (SAMPLE / "walks").iterdir() if (p / "trace.json").exists()):
        meta = json.loads((walk / "trace.json").read_text())
        height = (meta.get("meta") or {}).get("user_height", 1.75)
        gpkg, report = out / f"replay_{walk.name}.gpkg", out / f"report_{walk.name}.html"
        run("replay", log, TRACE=walk / "trace.json", EDGES=layer + "edges", WALKABLE=layer + "scenes", HEIGHT=height,
            PARTICLES=args.particles, SEED=args.seed, OUTPUT_TRAJECTORY=table(gpkg, "trajectory"),
            OUTPUT_LINES=table(gpkg, "lines"), OUTPUT_REPORT=report)
        results[walk.name] = (line_stats(gpkg), gpkg, report)

    print(f"3. motion model from {args.training_walks} SIMULATED walks by other walkers, replays with POI resets")
    started = time.monotonic()
    training = training_walks(out / "training_walks", args.training_walks)
    print(f"  {'simulated training walks':<26} {time.monotonic() - started:5.1f} s")
    model = out / "motion_model.skops"
    run("trainmotionmodel", log, TRAINING=";".join(str(p) for p in training), TREES=args.trees, SEED=args.seed,
        OUTPUT_MODEL=model, OUTPUT_REPORT=out / "motion_model.html")
    resets = {}
    for walk in sorted(results):
        meta = json.loads((SAMPLE / "walks" / walk / "trace.json").read_text())
        height = (meta.get("meta") or {}).get("user_height", 1.75)
        gpkg, report = out / f"replay_{walk}_poi_resets.gpkg", out / f"report_{walk}_poi_resets.html"
        run("replay", log, TRACE=SAMPLE / "walks" / walk / "trace.json", EDGES=layer + "edges", HEIGHT=height,
            PARTICLES=args.particles, SEED=args.seed, MODEL=model, POIS=layer + "pois",
            OUTPUT_TRAJECTORY=table(gpkg, "trajectory"), OUTPUT_LINES=table(gpkg, "lines"),
            OUTPUT_DETECTIONS=table(gpkg, "detections"), OUTPUT_REPORT=report)
        resets[walk] = (line_stats(gpkg)["filtered"], accepted_detections(gpkg), gpkg, report)

    print_summary(site, results, resets, model, out, log)


if __name__ == "__main__":
    main()
