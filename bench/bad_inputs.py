"""The bad-input sweep of issue 15: crafted bad inputs run through the PedNav algorithms in-process, each
classified as a clean error, a warning, a crash, a silent run or a partial output, and the figure printed.

    .venv/bin/python bench/bad_inputs.py [--list] [--case NAME ...]

Every case builds its inputs in a fresh folder (from the sample walk and small constructed layers), runs one
algorithm through ``processing.run`` and checks, as ``test/test_bad_inputs.py`` does with the same list:

- ``error`` cases: a ``QgsProcessingException`` whose message matches the case's pattern (it names the
  file / line / field / feature) and holds no traceback; no output file left behind;
- ``warning`` cases (usable but suspicious input): the run finishes and a warning matching the pattern is in
  the log;
- every case: the input files are byte-identical afterwards (SHA-256 before / after).

A case is *clean* when it meets its expectation; a *crash* is a traceback or an exception that is not a
``QgsProcessingException``; *silent* is a run that finished without the error or warning expected; *partial*
is an error that left an output file.  Needs no data beyond the repository (resources/sample).
"""

import argparse
import hashlib
import json
import math
import re
import shutil
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
WALK = REPO / "resources" / "sample" / "walks" / "campus_tour"
X0, Y0 = 566500.0, 5932800.0  # the constructed plans, UTM 32N


# ----------------------------------------------------------------- inputs
def write_layer(path, geometry_type, crs, fields, rows):
    """A GeoPackage layer at ``path`` from ``rows`` of (WKT, {field: value}) through OGR."""
    from osgeo import ogr, osr

    ogr.UseExceptions()
    ds = ogr.GetDriverByName("GPKG").CreateDataSource(str(path))
    srs = None
    if crs:
        srs = osr.SpatialReference()
        srs.SetFromUserInput(crs)
        srs.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)
    kinds = {str: ogr.OFTString, float: ogr.OFTReal, int: ogr.OFTInteger64}
    layer = ds.CreateLayer(Path(path).stem, srs, geometry_type)
    for name, kind in fields:
        layer.CreateField(ogr.FieldDefn(name, kinds[kind]))
    for wkt, attrs in rows:
        feat = ogr.Feature(layer.GetLayerDefn())
        for name, value in attrs.items():
            feat.SetField(name, value)
        feat.SetGeometry(ogr.CreateGeometryFromWkt(wkt))
        layer.CreateFeature(feat)
    ds = None
    return str(path)


def polygon_wkt(ring, dx=X0, dy=Y0):
    return "POLYGON((" + ", ".join(f"{x + dx} {y + dy}" for x, y in list(ring) + [ring[0]]) + "))"


PLAN = [("Corridor", [(0, 0), (12, 0), (12, 12), (10, 12), (10, 2), (0, 2)]),
        ("Room", [(0, 2.2), (6, 2.2), (6, 6), (0, 6)]), ("Door", [(2, 2), (3, 2), (3, 2.2), (2, 2.2)]),
        ("Wall", [(0, 2), (2, 2), (2, 2.2), (0, 2.2)]), ("Wall", [(3, 2), (10, 2), (10, 2.2), (3, 2.2)]),
        ("Stairs", [(10, 12), (12, 12), (12, 15), (10, 15)])]
BOWTIE = [(0, 2.2), (6, 6), (6, 2.2), (0, 6)]  # a self-intersecting room


def plan(folder, shapes=PLAN, crs="EPSG:32632", dx=X0, dy=Y0, name="plan"):
    from osgeo import ogr

    return write_layer(folder / f"{name}.gpkg", ogr.wkbPolygon, crs, [("Type", str)],
                       [(polygon_wkt(ring, dx, dy), {"Type": kind}) for kind, ring in shapes])


def scenes_and_portals(folder, shapes=PLAN):
    """The plan imported by pednav:importplan: (scenes path, portals path)."""
    out = run("importplan", {"INPUT": plan(folder, shapes, name="plan_for_scenes"), "TYPE_FIELD": "Type",
                             "LEVEL": 0, "OUTPUT_SCENES": str(folder / "scenes.gpkg"),
                             "OUTPUT_PORTALS": str(folder / "portals.gpkg")})
    return out["OUTPUT_SCENES"], out["OUTPUT_PORTALS"]


def big_plan(folder, scale=100.0):
    """The plan ``scale`` times as large (a 1.2 km corridor): for the size limits."""
    return scenes_and_portals(folder, [(kind, [(x * scale, y * scale) for x, y in ring]) for kind, ring in PLAN])


def graph(folder, shapes=PLAN):
    """(scenes, portals, nodes, edges) of the portal graph of the plan."""
    scenes, portals = scenes_and_portals(folder, shapes)
    out = run("buildportalgraph", {"SCENES": scenes, "PORTALS": portals, "OUTPUT_NODES": str(folder / "nodes.gpkg"),
                                   "OUTPUT_EDGES": str(folder / "edges.gpkg")})
    return scenes, portals, out["OUTPUT_NODES"], out["OUTPUT_EDGES"]


def walk(folder, edit=None):
    """A copy of the sample walk (PedNav CSV folder); ``edit(folder)`` changes it. Returns the folder."""
    target = folder / "walk"
    shutil.copytree(WALK, target)
    if edit is not None:
        edit(target)
    return target


def rewrite_csv(path, change):
    """Rewrite the CSV ``path``: ``change(header, rows)`` returns the new (header, rows), rows as lists of str."""
    lines = Path(path).read_text().splitlines()
    header, rows = change(lines[0], [line.split(",") for line in lines[1:] if line])
    Path(path).write_text("\n".join([header] + [",".join(r) for r in rows]) + "\n")


def acc_rows(change):
    return lambda folder: rewrite_csv(folder / "acc.csv", lambda h, rows: (h, change(rows)))


def set_cell(rows, index, column, value):
    rows[index][column] = value
    return rows


def standing_still(folder):
    """120 s of a phone lying still (gravity on z and sensor noise), the walk's GNSS and reference kept."""
    import numpy as np

    rng = np.random.default_rng(3)
    t = np.arange(0, 120, 0.02)
    for name, base in (("acc", (0.0, 0.0, 9.81)), ("gyro", (0.0, 0.0, 0.0)), ("mag", (20.0, 0.0, -40.0))):
        values = np.asarray(base) + rng.normal(0, 0.01, (len(t), 3))
        np.savetxt(folder / f"{name}.csv", np.column_stack([t, values]), delimiter=",", fmt="%.5f",
                   header="t,x,y,z", comments="")
    tp = np.arange(0, 120, 0.1)
    np.savetxt(folder / "pressure.csv", np.column_stack([tp, np.full(len(tp), 1013.25)]), delimiter=",",
               fmt="%.4f", header="t,pressure", comments="")
    for name in ("labels.csv", "true_steps.csv"):
        (folder / name).unlink()
    meta = json.loads((folder / "trace.json").read_text())
    meta["labels"] = []
    (folder / "trace.json").write_text(json.dumps(meta))


def png(path):
    Path(path).write_bytes(b"\x89PNG\r\n\x1a\n" + bytes(range(256)) * 4)
    return str(path)


def dxf(path):
    """A one-room DXF with layers WALLS and DOORS."""
    import ezdxf

    doc = ezdxf.new()
    msp = doc.modelspace()
    msp.add_lwpolyline([(0, 0), (10, 0), (10, 8), (0, 8)], close=True, dxfattribs={"layer": "WALLS"})
    msp.add_line((4, 0), (5, 0), dxfattribs={"layer": "DOORS"})
    doc.saveas(path)
    return str(path)


def route(folder, length_m):
    """A straight route layer of ``length_m`` (UTM 32N)."""
    from osgeo import ogr

    return write_layer(folder / "route.gpkg", ogr.wkbLineString, "EPSG:32632", [("level", float)],
                       [(f"LINESTRING({X0} {Y0}, {X0 + length_m} {Y0})", {"level": 0.0})])


def reference_table(folder, bad):
    """A ground-truth table (unix s, E, N) over the sample walk's time with one bad position ``bad``."""
    t0 = json.loads((WALK / "trace.json").read_text())["t0_unix"]
    rows = [f"{t0 + t:.3f} {609850 + t:.3f} 5228402.000" for t in range(0, 60, 2)]
    rows[5] = f"{t0 + 10:.3f} {bad} 5228402.000"
    path = folder / "truth.csv"
    path.write_text("\n".join(rows) + "\n")
    return str(path)


def points(folder, rows, fields, name="points"):
    from osgeo import ogr

    return write_layer(folder / f"{name}.gpkg", ogr.wkbPoint, "EPSG:32630", fields, rows)


# ----------------------------------------------------------------- cases
@dataclass
class Case:
    """One bad input: ``build(folder)`` makes the inputs and returns the algorithm's parameters (outputs as
    paths in ``folder / "out"``); ``expect`` is "error" or "warning", ``match`` a regex the message must match."""

    name: str
    alg: str
    build: object
    expect: str
    match: str
    slow: bool = False
    note: str = ""


def out(name):
    """An output path placeholder: replaced by a path in the case's output folder."""
    return f"@out/{name}"


TRACE_OUTPUTS = {
    "pdr": {"OUTPUT_STEPS": out("steps.gpkg"), "OUTPUT_TRACK": out("track.gpkg")},
    "replay": {"OUTPUT_TRAJECTORY": out("traj.gpkg"), "PARTICLES": 50},
    "importtrace": {"OUTPUT_GNSS": out("gnss.gpkg"), "OUTPUT_REFERENCE": out("ref.gpkg"),
                    "OUTPUT_SUMMARY": out("summary.html")},
}


def trace_case(name, algs, edit, expect, match, trace_file=None):
    """One corrupted copy of the sample walk, run through each of ``algs``."""
    cases = []
    for alg in algs:
        def build(folder, alg=alg):
            path = walk(folder, edit)
            key = "INPUT" if alg == "importtrace" else "TRACE"
            return {key: str(path / trace_file) if trace_file else str(path), **TRACE_OUTPUTS[alg]}
        cases.append(Case(f"{name}-{alg}", alg, build, expect, match))
    return cases


def _list_json(folder):
    (folder / "trace.json").write_text(json.dumps([1, 2, 3]))


def _shuffle(rows):
    import random

    random.Random(4).shuffle(rows)
    return rows


def _acc_in_ms(folder):
    rewrite_csv(folder / "acc.csv", lambda h, rows: (h, [[f"{float(r[0]) * 1000:.1f}"] + r[1:] for r in rows]))


def _header_only(folder):
    (folder / "acc.csv").write_text("t,x,y,z\n")


def _no_acc(folder):
    (folder / "acc.csv").unlink()


def _times(rows, f):
    return [[f(i, r[0])] + r[1:] for i, r in enumerate(rows)]


TRACE_CASES = [
    *trace_case("trace-json-list", ("importtrace", "pdr", "replay"), _list_json, "error",
                r"trace\.json.*expected a JSON object.*found a list", "trace.json"),
    *trace_case("timestamp-1e9", ("pdr", "replay"), acc_rows(lambda rows: set_cell(rows, 400, 0, "1e9")), "error",
                r"acc\.csv.*line.*1e\+09.*(gap|after the previous)"),
    *trace_case("acc-in-ms", ("pdr",), _acc_in_ms, "error", r"acc\.csv.*milliseconds"),
    *trace_case("acc-x1e300", ("pdr", "importtrace", "replay"), acc_rows(lambda rows: [[r[0], r[1] + "e300"] + r[2:]
                                                                             for r in rows]),
                "error", r"acc\.csv.*line 2.*not finite or beyond"),
    *trace_case("timestamps-duplicated", ("pdr",), acc_rows(lambda rows: [r for r in rows for _ in (0, 1)]), "error",
                r"acc\.csv.*repeat another"),
    *trace_case("timestamps-equal", ("pdr", "replay"), acc_rows(lambda rows: _times(rows, lambda i, t: "5")), "error",
                r"acc\.csv.*all \d+ acc timestamps are equal"),
    *trace_case("rows-shuffled", ("pdr", "importtrace", "replay"), acc_rows(_shuffle), "error",
                r"acc\.csv.*go back in time.*shuffled"),
    *trace_case("no-accelerometer", ("pdr", "replay"), _no_acc, "error", r"no accelerometer"),
    *trace_case("no-accelerometer", ("importtrace",), _no_acc, "warning", r"missing_sensor"),
    *trace_case("header-only-acc", ("pdr", "importtrace"), _header_only, "error", r"acc\.csv.*a header and no sample"),
    *trace_case("text-time", ("pdr", "importtrace"), acc_rows(lambda rows: set_cell(rows, 10, 0, "yesterday")), "error",
                r"acc\.csv.*line 12.*non-numeric"),
    *trace_case("standing-still", ("pdr",), standing_still, "warning", r"walk, field 'acc': no step detected in 120 s"),
    *trace_case("standing-still", ("replay",), standing_still, "error", r"trace '.*' has no detected step"),
]


def _reference_cases(name, bad):
    cases = []
    for alg in ("pdr", "replay", "importtrace"):
        def build(folder, alg=alg):
            return {"INPUT" if alg == "importtrace" else "TRACE": str(walk(folder)),
                    "REFERENCE": reference_table(folder, bad), "REFERENCE_CRS": "EPSG:32630", **TRACE_OUTPUTS[alg]}
        cases.append(Case(f"{name}-{alg}", alg, build, "error", r"truth\.csv.*line 6.*not finite or beyond"))
    return cases


def _evaluate_text_time(folder):
    layer = points(folder, [(f"POINT({609850 + i} 5228402)", {"time": "yesterday" if i == 3 else str(i)})
                            for i in range(10)], [("time", str)])
    return {"INPUT": [layer], "TIME_FIELD": "time", "REFERENCE": str(walk(folder) / "trace.json"),
            "OUTPUT_TABLE": out("eval.csv")}


def _labelsegments_bowtie(folder):
    from osgeo import ogr

    buildings = write_layer(folder / "buildings.gpkg", ogr.wkbPolygon, "EPSG:32630", [],
                            [(polygon_wkt(BOWTIE, 609840, 5228390), {})])
    return {"INPUT": str(walk(folder) / "trace.json"), "BUILDINGS": buildings, "OUTPUT": out("labels.csv")}


def _replay_bowtie(folder):
    from osgeo import ogr

    walkable = write_layer(folder / "walkable.gpkg", ogr.wkbPolygon, "EPSG:32630", [("level", float)],
                           [(polygon_wkt([(0, 0), (200, 200), (200, 0), (0, 200)], 609800, 5228300),
                             {"level": 0.0})])
    return {"TRACE": str(walk(folder)), "WALKABLE": walkable, **TRACE_OUTPUTS["replay"]}


def _train_png_labels(name):
    def build(folder):
        return {"TRAINING": str(walk(folder)), "LABELS": png(folder / name), "TREES": 5,
                "OUTPUT_MODEL": out("model.skops"), "OUTPUT_REPORT": out("report.html")}
    return build


def _importplan(shapes=PLAN, crs="EPSG:32632", dx=X0, dy=Y0, **extra):
    def build(folder):
        return {"INPUT": plan(folder, shapes, crs, dx, dy), "TYPE_FIELD": "Type", "LEVEL": 0,
                "OUTPUT_SCENES": out("scenes.gpkg"), "OUTPUT_PORTALS": out("portals.gpkg"), **extra}
    return build


def _portal_graph_bowtie(folder):
    from osgeo import ogr

    scenes, portals = scenes_and_portals(folder)
    bowtie = write_layer(folder / "scenes_bowtie.gpkg", ogr.wkbPolygon, "EPSG:32632",
                         [("scene_id", int), ("kind", str), ("level", float), ("indoor", int)],
                         [(polygon_wkt(BOWTIE), {"scene_id": 1, "kind": "room", "level": 0.0, "indoor": 1}),
                          (polygon_wkt([(0, 0), (12, 0), (12, 2), (0, 2)]),
                           {"scene_id": 2, "kind": "corridor", "level": 0.0, "indoor": 1})])
    return {"SCENES": bowtie, "PORTALS": portals, "OUTPUT_NODES": out("nodes.gpkg"),
            "OUTPUT_EDGES": out("edges.gpkg")}


def _sizes(parameter, value):
    def build(folder):
        scenes, portals = big_plan(folder)
        return {"SCENES": scenes, "PORTALS": portals, parameter: value, "OUTPUT_NODES": out("nodes.gpkg"),
                "OUTPUT_EDGES": out("edges.gpkg")}
    return build


def _simulate(length):
    def build(folder):
        return {"INPUT": route(folder, length), "LEVEL_FIELD": "level", "OUTPUT": out("sim"),
                "OUTPUT_REFERENCE": out("sim_ref.gpkg")}
    return build


def _extractpois(**extra):
    def build(folder):
        scenes, portals, nodes, edges = graph(folder)
        params = {"SCENES": scenes, "PORTALS": portals, "EDGES": edges, "NODES": nodes,
                  "OUTPUT_POIS": out("pois.gpkg")}
        params.update({k: (v(folder, params) if callable(v) else v) for k, v in extra.items()})
        return params
    return build


def _pois_as_nodes(folder, params):
    pois = run("extractpois", {**params, "OUTPUT_POIS": str(folder / "pois.gpkg")})
    return pois["OUTPUT_POIS"]


def _importcad_roles(folder):
    return {"INPUT": dxf(folder / "plan.dxf"), "LAYER_ROLES": "MAUER*=walls;TUER*=doors", "CRS": "EPSG:32632",
            "OUTPUT_SCENES": out("scenes.gpkg"), "OUTPUT_PORTALS": out("portals.gpkg")}


def _importosm_levels(folder):
    src = REPO / "test" / "data" / "osm" / "flights.osm"
    shutil.copy(src, folder / "flights.osm")
    return {"INPUT": str(folder / "flights.osm"), "LEVELS": "ground;;-;1e309", "OUTPUT_SCENES": out("scenes.gpkg"),
            "OUTPUT_PORTALS": out("portals.gpkg")}


def _importosm_level_tag(folder):
    params = _importosm_levels(folder)
    osm = Path(params["INPUT"])
    osm.write_text(osm.read_text().replace("<tag k='level' v='0'/>", "<tag k='level' v='ground;;-;1e309'/>", 1))
    return {**params, "LEVELS": ""}


def _importosm_inf_level(folder):
    params = _importosm_levels(folder)
    return {**params, "LEVELS": "0;1e309"}


MAP_CASES = [
    Case("plan-self-intersecting-room", "importplan", _importplan(PLAN + [("Room", BOWTIE)]), "warning",
         r"repaired_polygon"),
    Case("plan-lonlat-labelled-utm", "importplan", _importplan(dx=9.99, dy=53.54,
                                                                shapes=[(k, [(x * 1e-5, y * 1e-5) for x, y in r])
                                                                        for k, r in PLAN]),
         "error", r"INPUT: coordinates .* longitude/latitude labelled as metres"),
    Case("plan-utm-labelled-4326", "importplan", _importplan(crs="EPSG:4326"), "error",
         r"INPUT: coordinates .* beyond ±180° / ±90°, but the CRS WGS 84 is in degrees"),
    Case("plan-role-map-matches-nothing", "importplan", _importplan(ROLE_MAP="Gallery=corridor"), "warning",
         r"unused_role"),
    Case("cad-layer-roles-match-no-layer", "importcad", _importcad_roles, "warning", r"unused_layer_role"),
    Case("osm-level-tag-garbage", "importosm", _importosm_level_tag, "warning", r"bad_level"),
    Case("osm-levels-not-numbers", "importosm", _importosm_levels, "error", r"LEVELS.*ground"),
    Case("osm-levels-infinite", "importosm", _importosm_inf_level, "error", r"LEVELS.*1e309"),
    Case("portalgraph-self-intersecting-scene", "buildportalgraph", _portal_graph_bowtie, "warning",
         r"repaired_polygon"),
    Case("centerline-spacing-0.001", "buildcenterlinegraph", _sizes("SPACING", 0.001),
         "error", r"SPACING.*about"),
    Case("mesh-cell-0.05", "buildmeshgraph", _sizes("CELL_SIZE", 0.05), "error",
         r"CELL_SIZE.*about"),
    Case("simulate-10000-km", "simulatewalk", _simulate(1e7), "error", r"INPUT.*10,000\.0 km"),
    Case("corner-merge-1e12", "extractpois", _extractpois(CORNER_MERGE=1e12), "error", r"CORNER_MERGE"),
    Case("pois-as-nodes", "extractpois", _extractpois(NODES=_pois_as_nodes), "error", r"NODES"),
]

OTHER_CASES = [
    *_reference_cases("reference-inf", "inf"),
    *_reference_cases("reference-1e308", "1e308"),
    Case("evaluate-text-time", "evaluate", _evaluate_text_time, "error", r"feature \d+.*field 'time'.*yesterday"),
    Case("labelsegments-self-intersecting-buildings", "labelsegments", _labelsegments_bowtie, "warning",
         r"BUILDINGS: 1 invalid polygon.*feature 1.*Self-intersection"),
    Case("replay-self-intersecting-walkable", "replay", _replay_bowtie, "warning",
         r"WALKABLE: 1 invalid polygon.*feature 1.*Self-intersection"),
    Case("png-as-labels", "trainmotionmodel", _train_png_labels("labels.png"), "error", r"LABELS"),
    Case("png-named-csv-as-labels", "trainmotionmodel", _train_png_labels("labels.csv"), "error",
         r"labels\.csv.*PNG"),
]

CASES = TRACE_CASES + MAP_CASES + OTHER_CASES


# ----------------------------------------------------------------- running
def run(alg, params, feedback=None):
    """``pednav:<alg>`` through ``processing.run`` in this process."""
    import processing
    from qgis.core import QgsProcessingContext, QgsProcessingFeedback

    return processing.run(f"pednav:{alg}", params, context=QgsProcessingContext(),
                          feedback=feedback or QgsProcessingFeedback())


def file_hashes(folder):
    """SHA-256 of every file under ``folder`` (path → digest)."""
    return {str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(Path(folder).rglob("*")) if p.is_file()}


def resolve_outputs(params, out_dir):
    return {k: ([resolve_outputs({0: x}, out_dir)[0] for x in v] if isinstance(v, list) else
                str(out_dir / v[5:]) if isinstance(v, str) and v.startswith("@out/") else v)
            for k, v in params.items()}


@dataclass
class Outcome:
    case: Case
    verdict: str  # clean, crash, silent, partial, wrong-message, changed-input
    message: str = ""
    warnings: list = field(default_factory=list)
    seconds: float = 0.0


def run_case(case, folder):
    """Build and run ``case`` in ``folder``; the Outcome (a verdict and what was seen)."""
    from qgis.core import QgsProcessingException, QgsProcessingFeedback

    class Log(QgsProcessingFeedback):
        def __init__(self):
            super().__init__()
            self.warnings, self.text = [], []

        def pushWarning(self, message):
            self.warnings.append(message)
            super().pushWarning(message)

        def reportError(self, error, fatalError=False):
            self.text.append(error)
            super().reportError(error, fatalError)

        def pushInfo(self, info):
            self.text.append(info)
            super().pushInfo(info)

        def pushConsoleInfo(self, info):
            self.text.append(info)
            super().pushConsoleInfo(info)

    folder = Path(folder)
    inputs, out_dir = folder / "in", folder / "out"
    inputs.mkdir(parents=True)
    out_dir.mkdir()
    params = resolve_outputs(case.build(inputs), out_dir)
    before = file_hashes(inputs)
    log = Log()
    start = time.perf_counter()
    try:
        run(case.alg, params, log)
        error = None
    except QgsProcessingException as exc:
        error = str(exc)
    except Exception as exc:  # noqa: BLE001 - a crash is what the sweep looks for
        return Outcome(case, "crash", f"{type(exc).__name__}: {exc}", log.warnings, time.perf_counter() - start)
    seconds = time.perf_counter() - start
    logged = "\n".join(log.text + log.warnings + [error or ""])
    left = [str(p.relative_to(out_dir)) for p in out_dir.rglob("*") if p.is_file()]
    if "Traceback" in logged or (error or "").startswith("There were errors executing"):
        verdict, message = "crash", "\n".join(log.text[-5:]) or error
    elif file_hashes(inputs) != before:
        verdict, message = "changed-input", error or ""
    elif error is not None:
        verdict = "partial" if left else "clean" if case.expect == "error" and re.search(case.match, error) \
            else "wrong-message"
        message = error + (f" (left: {', '.join(left)})" if left else "")
    else:
        matched = [w for w in log.warnings if re.search(case.match, w)]
        verdict = "clean" if case.expect == "warning" and matched else "silent"
        message = matched[0] if matched else "; ".join(log.warnings[:3])
    return Outcome(case, verdict, message, log.warnings, seconds)


def start_qgis():
    """A headless QGIS with Processing and the PedNav provider (for running this file as a script)."""
    import os

    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    if "pednav" not in sys.modules:
        import _paths  # noqa: F401 - the bench bootstrap: pednav (this checkout) on sys.path
    from qgis.core import QgsApplication

    app = QgsApplication([], False)
    app.initQgis()
    sys.path.append(str(Path(QgsApplication.pkgDataPath()) / "python" / "plugins"))
    from processing.core.Processing import Processing

    Processing.initialize()
    from pednav.processing.provider import PedNavProvider

    provider = PedNavProvider()
    QgsApplication.processingRegistry().addProvider(provider)
    return app, provider


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--case", nargs="*", help="run only these cases (names, or a prefix)")
    parser.add_argument("--list", action="store_true", help="list the cases and exit")
    args = parser.parse_args(argv)
    cases = [c for c in CASES if not args.case or any(c.name.startswith(p) for p in args.case)]
    if args.list:
        for c in cases:
            print(f"{c.name:48s} {c.alg:22s} {c.expect}")
        return 0
    app, provider = start_qgis()  # noqa: F841 - kept alive while the cases run
    counts = {}
    with tempfile.TemporaryDirectory(prefix="pednav-bad-inputs-") as tmp:
        for i, case in enumerate(cases):
            outcome = run_case(case, Path(tmp) / str(i))
            counts[outcome.verdict] = counts.get(outcome.verdict, 0) + 1
            kind = "error" if case.expect == "error" else "warning"
            print(f"{outcome.verdict:13s} {outcome.seconds:5.1f} s  {case.name} ({case.alg}, {kind}): "
                  f"{outcome.message[:200]}", flush=True)
    errors = sum(c.expect == "error" for c in cases)
    print(f"\n{len(cases)} cases over {len({c.alg for c in cases})} algorithms ({errors} bad inputs to refuse, "
          f"{len(cases) - errors} usable but suspicious to warn about): "
          f"{counts.get('clean', 0)} clean ({math.floor(100 * counts.get('clean', 0) / len(cases))} %), "
          + ", ".join(f"{counts.get(k, 0)} {k}" for k in ("crash", "silent", "partial", "wrong-message",
                                                            "changed-input")))
    return 0 if counts.get("clean", 0) == len(cases) else 1


if __name__ == "__main__":
    sys.exit(main())
