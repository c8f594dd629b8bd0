"""The bad-input sweep of issue 15: crafted bad inputs run through every PedNav algorithm, each classified as a
clean error, a warning, an accepted variant, a crash, a hang, a silent run or a partial output, and the figure
printed.

    .venv/bin/python bench/bad_inputs.py [--list] [--case NAME ...] [--in-process]

Every case builds its inputs in a fresh folder (from the sample walk and small constructed layers, in this
process) and runs one algorithm through ``scripts/qgis-process`` (a subprocess with the case's time limit; a
user's headless call), or, with ``--in-process`` (what ``test/test_bad_inputs.py`` does), ``processing.run``:

- ``error`` cases: a refusal (``QgsProcessingException``) whose message matches the case's pattern (it names
  the file / line / field / feature) and holds no traceback; no output file left behind;
- ``warning`` cases (usable but suspicious input): the run finishes and a warning matching the pattern is in
  the log;
- ``accept`` cases (variants a reader must take: BOM, CRLF, ...): the run finishes;
- every case: the input files are byte-identical afterwards (SHA-256 before / after; a crafted model's payload
  would write a file there), and the run ends within the case's time limit.

A case is *clean* when it meets its expectation; a *crash* is a traceback or an exception that is not a
``QgsProcessingException``; a *hang* ran past its limit; *silent* is a run that finished without the error or
warning expected; *partial* is an error that left an output file; *refused* is an input to accept that was
refused.  Needs no data beyond the repository (resources/sample, test/data).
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
OTHER_WALK = WALK.parent / "campus_tour_back"  # a second walk: the validation set of the training cases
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
    paths in ``folder / "out"``); ``expect`` is "error", "warning" or "accept", ``match`` a regex the message
    (error) or a warning must match (none for "accept"); ``limit``: seconds the run may take through
    qgis_process (start-up included); ``category``: the issue's kind of bad input (set from its list)."""

    name: str
    alg: str
    build: object
    expect: str
    match: str = ""
    limit: float = 60.0
    category: str = ""


def out(name):
    """An output path placeholder: replaced by a path in the case's output folder."""
    return f"@out/{name}"


TRACE_OUTPUTS = {
    "pdr": {"OUTPUT_STEPS": out("steps.gpkg"), "OUTPUT_TRACK": out("track.gpkg")},
    "replay": {"OUTPUT_TRAJECTORY": out("traj.gpkg"), "PARTICLES": 50},
    "importtrace": {"OUTPUT_GNSS": out("gnss.gpkg"), "OUTPUT_REFERENCE": out("ref.gpkg"),
                    "OUTPUT_SUMMARY": out("summary.html")},
    "labelsegments": {"OUTPUT": out("labels.csv")},
}
TRACE_ALGS = ("importtrace", "pdr", "replay", "detectpois", "labelsegments")  # every algorithm reading one trace
SAMPLE_SITE = REPO / "resources" / "sample" / "campus.gpkg"


def campus(folder, layer):
    """``layer`` of a copy of the sample site's GeoPackage in ``folder``."""
    target = folder / "campus.gpkg"
    if not target.exists():
        shutil.copy(SAMPLE_SITE, target)
    return f"{target}|layername={layer}"


def trace_params(alg, folder, trace):
    """The parameters of ``alg`` (one of TRACE_ALGS) reading the trace file or folder ``trace``."""
    if alg == "detectpois":
        return {"INPUT": str(trace), "POIS": campus(folder, "pois"), "CORNERS": 0,
                "OUTPUT_DETECTIONS": out("detections.gpkg")}
    return {("TRACE" if alg in ("pdr", "replay") else "INPUT"): str(trace), **TRACE_OUTPUTS[alg]}


def trace_case(name, algs, edit, expect, match="", trace_file=None):
    """One corrupted copy of the sample walk, run through each of ``algs``."""
    cases = []
    for alg in algs:
        def build(folder, alg=alg):
            path = walk(folder, edit)
            return trace_params(alg, folder, path / trace_file if trace_file else path)
        cases.append(Case(f"{name}-{alg}", alg, build, expect, match))
    return cases


def file_case(name, algs, make, expect, match=""):
    """A trace file made by ``make(folder)`` (returns its path) run through each of ``algs``."""
    return [Case(f"{name}-{alg}", alg, lambda folder, alg=alg: trace_params(alg, folder, make(folder)), expect, match)
            for alg in algs]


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
]



# --------------------------------------------------- the rest of the matrix: every algorithm, every category
def _text(path, text, encoding="utf-8"):
    Path(path).write_text(text, encoding=encoding)
    return str(path)


def _empty(name):
    return lambda folder: _text(folder / name, "")


def _png(name):
    return lambda folder: png(folder / name)


def _json_list(name):
    return lambda folder: _text(folder / name, json.dumps([1, 2, 3]))


def _truncated(path):
    """``path`` cut in the middle of a line, as an interrupted download leaves it."""
    data = Path(path).read_bytes()
    Path(path).write_bytes(data[:len(data) // 2 + 7])


def _bom_crlf(*names):
    """The files ``names`` of a trace folder with a UTF-8 BOM and CRLF line ends (Windows Notepad)."""
    def edit(folder):
        for name in names:
            path = folder / name
            path.write_bytes(b"\xef\xbb\xbf" + path.read_bytes().replace(b"\n", b"\r\n"))
    return edit


def _tabs(name):
    def edit(folder):
        path = folder / name
        path.write_text(path.read_text().replace(",", "\t"))
    return edit


def _gyro_cell(row, column, value):
    return lambda folder: rewrite_csv(folder / "gyro.csv", lambda h, rows: (h, set_cell(rows, row, column, value)))


def _trace_json(**changes):
    def edit(folder):
        meta = json.loads((folder / "trace.json").read_text())
        meta.update(changes)
        (folder / "trace.json").write_text(json.dumps(meta))
    return edit


def _sensor_in_ns(name):
    def edit(folder):
        rewrite_csv(folder / name, lambda h, rows: (h, [[f"{float(r[0]) * 1e9:.0f}"] + r[1:] for r in rows]))
    return edit


def _with_reference(make, alg):
    """A reference file made by ``make(folder)`` given to ``alg`` with the sample walk."""
    def build(folder):
        return {**trace_params(alg, folder, walk(folder)), "REFERENCE": make(folder), "REFERENCE_CRS": "EPSG:32630"}
    return build


def _bom_crlf_reference(folder):
    path = Path(reference_table(folder, "609860.000"))
    path.write_bytes(b"\xef\xbb\xbf" + path.read_bytes().replace(b"\n", b"\r\n"))
    return str(path)


READER_CASES = [
    # unreadable and wrong-format files
    *file_case("png-as-trace", TRACE_ALGS, _png("walk.txt"), "error", r"walk\.txt.*not a text file: a PNG"),
    *file_case("empty-trace", TRACE_ALGS, _empty("walk.txt"), "error", r"walk\.txt"),
    *trace_case("trace-json-list", ("importtrace", "pdr", "replay", "detectpois", "labelsegments"), _list_json,
                "error", r"trace\.json.*expected a JSON object.*found a list", "trace.json"),
    *trace_case("trace-json-truncated", ("importtrace", "pdr"), lambda f: _truncated(f / "trace.json"), "error",
                r"trace\.json", "trace.json"),
    *trace_case("acc-truncated", ("importtrace", "pdr", "replay"), lambda f: _truncated(f / "acc.csv"), "warning",
                r"cut_short.*acc samples end at"),
    *trace_case("header-only-acc", ("pdr", "importtrace", "replay"), _header_only, "error",
                r"acc\.csv.*a header and no sample"),
    *trace_case("no-accelerometer", ("pdr", "replay"), _no_acc, "error", r"no accelerometer"),
    *trace_case("no-accelerometer", ("importtrace",), _no_acc, "warning", r"missing_sensor"),
    # variants a reader must accept
    *trace_case("bom-crlf-sensors", ("importtrace", "pdr", "replay"),
                _bom_crlf("acc.csv", "gyro.csv", "mag.csv", "pressure.csv"), "accept"),
    *trace_case("bom-crlf-trace-json", ("importtrace", "pdr"), _bom_crlf("trace.json"), "accept"),
    *trace_case("tab-separated-acc", ("pdr",), _tabs("acc.csv"), "accept"),
    *[Case(f"bom-crlf-reference-{alg}", alg, _with_reference(_bom_crlf_reference, alg), "accept")
      for alg in ("pdr", "importtrace")],
    # bad values
    *trace_case("timestamp-1e9", ("pdr", "replay", "importtrace"), acc_rows(lambda rows: set_cell(rows, 400, 0, "1e9")),
                "error", r"acc\.csv.*line.*1e\+09.*(gap|after the previous)"),
    *trace_case("acc-in-ms", ("pdr", "replay", "importtrace"), _acc_in_ms, "error", r"acc\.csv.*milliseconds"),
    *trace_case("gyro-in-ns", ("pdr", "importtrace"), _sensor_in_ns("gyro.csv"), "error", r"gyro\.csv"),
    *trace_case("acc-x1e300", ("pdr", "importtrace", "replay"), acc_rows(lambda rows: [[r[0], r[1] + "e300"] + r[2:]
                                                                                      for r in rows]),
                "error", r"acc\.csv.*line 2.*not finite or beyond"),
    *trace_case("acc-nan", ("pdr", "importtrace"), acc_rows(lambda rows: set_cell(rows, 50, 2, "nan")), "error",
                r"acc\.csv.*line 52"),
    *trace_case("gyro-inf", ("pdr", "importtrace"), _gyro_cell(50, 1, "inf"), "error", r"gyro\.csv.*line 52"),
    *trace_case("gyro-1e308", ("pdr",), _gyro_cell(50, 3, "1e308"), "error", r"gyro\.csv.*line 52"),
    *trace_case("gyro-text", ("pdr", "importtrace"), _gyro_cell(10, 1, "fast"), "error",
                r"gyro\.csv.*line 12.*non-numeric"),
    *trace_case("timestamps-duplicated", ("pdr", "importtrace", "replay"),
                acc_rows(lambda rows: [r for r in rows for _ in (0, 1)]), "error", r"acc\.csv.*repeat another"),
    *trace_case("timestamps-equal", ("pdr", "replay", "importtrace"),
                acc_rows(lambda rows: _times(rows, lambda i, t: "5")), "error",
                r"acc\.csv.*all \d+ acc timestamps are equal"),
    *trace_case("rows-shuffled", ("pdr", "importtrace", "replay"), acc_rows(_shuffle), "error",
                r"acc\.csv.*go back in time.*shuffled"),
    *trace_case("text-time", ("pdr", "importtrace", "replay"),
                acc_rows(lambda rows: set_cell(rows, 10, 0, "yesterday")), "error", r"acc\.csv.*line 12.*non-numeric"),
    *trace_case("trace-json-wrong-type", ("pdr", "importtrace"), _trace_json(step_count="many"), "error",
                r"trace\.json.*step_count"),
    *trace_case("trace-json-t0-text", ("pdr",), _trace_json(t0_unix="x"), "error", r"trace\.json.*t0_unix"),
    *trace_case("standing-still", ("pdr",), standing_still, "warning", r"walk, field 'acc': no step detected in 120 s"),
    *trace_case("standing-still", ("replay",), standing_still, "error", r"trace '.*' has no detected step"),
]

REFERENCE_CASES = [
    *[Case(f"{name}-{alg}", alg, _with_reference(make, alg), "error", match)
      for alg in ("pdr", "replay", "importtrace")
      for name, make, match in (("reference-png", _png("truth.csv"), r"truth\.csv.*PNG"),
                                ("reference-empty", _empty("truth.csv"), r"truth\.csv"),
                                ("reference-json-list", _json_list("truth.json"), r"truth\.json"))],
]


# crafted model files (MODEL of detectpois, evaluatemotionmodel, replay)
_MODEL_CACHE = {}


def valid_model():
    """A valid model file, trained once per process by pednav:trainmotionmodel on the sample walks (2 trees)."""
    if "path" not in _MODEL_CACHE:
        import atexit

        folder = Path(tempfile.mkdtemp(prefix="pednav-bad-inputs-model-"))
        atexit.register(shutil.rmtree, folder, True)
        res = run("trainmotionmodel", {"TRAINING": str(WALK), "VALIDATION": str(OTHER_WALK), "TREES": 2,
                                       "EVALUATE_ALL": False,
                                       "OUTPUT_MODEL": str(folder / "valid.skops"),
                                       "OUTPUT_REPORT": str(folder / "report.html")})
        _MODEL_CACHE["path"] = Path(res["OUTPUT_MODEL"])
    return _MODEL_CACHE["path"]


class _OpenOnUnpickle:
    """A pickle payload: unpickling it creates the file ``marker``."""

    def __init__(self, marker):
        self.marker = str(marker)

    def __reduce__(self):
        return (open, (self.marker, "w"))


def _pickle_model(folder):
    import pickle

    path = folder / "model.skops"
    path.write_bytes(pickle.dumps(_OpenOnUnpickle(folder / "payload_ran")))
    return str(path)


def _crafted_model(edit_name):
    """The valid model with its schema edited by test_model_files_safe's ``edit_name`` (a spoofed MethodNode or
    an OperatorFuncNode whose payload writes ``payload_ran`` beside the model)."""
    def make(folder):
        from pednav.test import test_model_files_safe as crafted

        edit = getattr(crafted, edit_name)
        return str(crafted._craft(valid_model(), folder / "model.skops",
                                  lambda schema, entries: edit(schema, entries, folder / "payload_ran")))
    return make


def _truncated_model(folder):
    path = folder / "model.skops"
    shutil.copy(valid_model(), path)
    _truncated(path)
    return str(path)


def _model_params(alg, folder, model):
    if alg == "evaluatemotionmodel":
        return {"MODEL": model, "INPUT": str(walk(folder)), "OUTPUT_TABLE": out("scores.csv"),
                "OUTPUT_REPORT": out("report.html")}
    params = trace_params(alg, folder, walk(folder))
    if alg == "replay":
        params.update(EDGES=campus(folder, "edges"), POIS=campus(folder, "pois"), OUTPUT_DETECTIONS=out("det.gpkg"))
    return {**params, "MODEL": model}


MODEL_CASES = [
    Case(f"model-{name}-{alg}", alg, lambda folder, alg=alg, make=make: _model_params(alg, folder, make(folder)),
         "error", match)
    for alg in ("detectpois", "evaluatemotionmodel", "replay")
    for name, make, match in (("png", _png("model.skops"), r"model\.skops"),
                              ("empty", _empty("model.skops"), r"model\.skops"),
                              ("pickle", _pickle_model, r"model\.skops"),
                              ("truncated", _truncated_model, r"model\.skops"),
                              ("method-node", _crafted_model("spoofed_method_node"), r"MethodNode.*numpy.ndarray"),
                              ("operator-func-node", _crafted_model("operator_func_node"), r"OperatorFuncNode"))
]


# map layers: unreadable files, wrong geometry types, CRS mix-ups, self-intersections, sizes
def relabelled(path, crs, layer=None):
    """A copy of the layer ``layer`` (default: the only one) of the file ``path`` with its CRS replaced by
    ``crs``, coordinates unchanged (``ogr2ogr -a_srs``)."""
    from osgeo import gdal

    gdal.UseExceptions()
    target = Path(path).with_name(f"{layer or Path(path).stem}_relabelled.gpkg")
    gdal.VectorTranslate(str(target), str(path), options=gdal.VectorTranslateOptions(
        options=["-a_srs", crs], layers=[layer] if layer else None))
    return str(target)


def _graph_alg(**extra):
    """The parameters of a graph builder on the plan; ``extra`` values may be callables
    ``f(folder, scenes, portals)``."""
    def build(folder):
        scenes, portals = scenes_and_portals(folder)
        params = {"SCENES": scenes, "PORTALS": portals, "OUTPUT_NODES": out("nodes.gpkg"),
                  "OUTPUT_EDGES": out("edges.gpkg")}
        params.update({k: (v(folder, scenes, portals) if callable(v) else v) for k, v in extra.items()})
        return params
    return build


def _bowtie_scenes(folder, scenes, portals):
    from osgeo import ogr

    return write_layer(folder / "scenes_bowtie.gpkg", ogr.wkbPolygon, "EPSG:32632",
                       [("scene_id", int), ("kind", str), ("level", float), ("indoor", int)],
                       [(polygon_wkt(BOWTIE), {"scene_id": 1, "kind": "room", "level": 0.0, "indoor": 1}),
                        (polygon_wkt([(0, 0), (12, 0), (12, 2), (0, 2)]),
                         {"scene_id": 2, "kind": "corridor", "level": 0.0, "indoor": 1})])


def _points_layer(folder, *_):
    return points(folder, [(f"POINT({X0 + i} {Y0})", {"Type": "Room"}) for i in range(3)], [("Type", str)],
                  name="points_utm32")


def graph_cases(alg, sizes):
    """The map-layer cases of a graph builder: ``sizes`` are its (name, parameter, value, expect, match)."""
    cases = [("self-intersecting-scene", {"SCENES": _bowtie_scenes}, "warning", r"repaired_polygon"),
             ("points-as-scenes", {"SCENES": _points_layer}, "error", r"SCENES"),
             ("scenes-utm-labelled-4326", {"SCENES": lambda f, s, p: relabelled(s, "EPSG:4326")}, "error",
              r"(?i)scenes.*beyond ±180°"),
             ("portals-utm-labelled-3857", {"PORTALS": lambda f, s, p: relabelled(p, "EPSG:3857")},
              "error", r"(?i)portals.*every portal lies at least .* m from the scenes.*CRS"),
             ("png-as-scenes", {"SCENES": lambda f, s, p: png(f / "scenes.gpkg.png")}, "error", r"SCENES")]
    cases += [(name, {parameter: value}, expect, match) for name, parameter, value, expect, match in sizes]
    return [Case(f"{alg}-{name}", alg, _graph_alg(**extra), expect, match) for name, extra, expect, match in cases]


def _osm(edit=None):
    def build(folder):
        path = folder / "flights.osm"
        shutil.copy(REPO / "test" / "data" / "osm" / "flights.osm", path)
        if edit is not None:
            edit(path)
        return {"INPUT": str(path), "OUTPUT_SCENES": out("scenes.gpkg"), "OUTPUT_PORTALS": out("portals.gpkg")}
    return build


def _replace_file(make):
    return lambda path: Path(path).write_bytes(Path(make(path.parent)).read_bytes())


def _cad(edit=None, **extra):
    def build(folder):
        path = Path(dxf(folder / "plan.dxf"))
        if edit is not None:
            edit(path)
        return {"INPUT": str(path), "CRS": "EPSG:32632", "OUTPUT_SCENES": out("scenes.gpkg"),
                "OUTPUT_PORTALS": out("portals.gpkg"), **extra}
    return build


def _bom_crlf_file(path):
    path.write_bytes(b"\xef\xbb\xbf" + path.read_bytes().replace(b"\n", b"\r\n"))


def _importplan_points(folder):
    return {"INPUT": [_points_layer(folder)], "TYPE_FIELD": "Type", "LEVEL": 0, "OUTPUT_SCENES": out("scenes.gpkg"),
            "OUTPUT_PORTALS": out("portals.gpkg")}


IMPORT_CASES = [
    Case("osm-png", "importosm", _osm(_replace_file(_png("x.png"))), "error", r"flights\.osm"),
    Case("osm-empty", "importosm", _osm(lambda p: p.write_text("")), "error", r"flights\.osm"),
    Case("osm-truncated", "importosm", _osm(_truncated), "error", r"flights\.osm"),
    Case("osm-json-list", "importosm", _osm(lambda p: p.write_text("[1, 2, 3]")), "error", r"flights\.osm"),
    Case("osm-bom-crlf", "importosm", _osm(_bom_crlf_file), "accept"),
    Case("cad-png", "importcad", _cad(_replace_file(_png("x.png"))), "error", r"plan\.dxf"),
    Case("cad-empty", "importcad", _cad(lambda p: p.write_text("")), "error", r"plan\.dxf"),
    Case("cad-truncated", "importcad", _cad(_truncated), "error", r"plan\.dxf"),
    Case("cad-text", "importcad", _cad(lambda p: p.write_text("this is not a drawing\n")), "error", r"plan\.dxf"),
    Case("cad-crlf", "importcad", _cad(lambda p: p.write_bytes(p.read_bytes().replace(b"\n", b"\r\n"))), "accept"),
    Case("plan-points", "importplan", _importplan_points, "error", r"INPUT|polygon|Point"),
    Case("plan-no-type-field", "importplan", _importplan(TYPE_FIELD="Kind"), "error", r"Kind"),
    Case("plan-png", "importplan", lambda f: {**_importplan()(f), "INPUT": [png(f / "plan.gpkg.png")]}, "error",
         r"INPUT"),
]

GRAPH_CASES = [
    *graph_cases("buildportalgraph", []),
    *graph_cases("buildcenterlinegraph", [("spacing-0", "SPACING", 0, "error", r"SPACING"),
                                          ("spacing-negative", "SPACING", -1, "error", r"SPACING"),
                                          ("prune-negative", "PRUNE", -1, "error", r"PRUNE"),
                                          ("spacing-1e308", "SPACING", 1e308, "accept", "")]),
    *graph_cases("buildmeshgraph", [("cell-1e308", "CELL_SIZE", 1e308, "accept", "")]),
]


def _site(folder, **layers):
    """The sample site's layers (a copy), ``layers`` replacing some: name -> callable(folder) or path."""
    params = {name: campus(folder, name.lower()) for name in ("SCENES", "PORTALS", "EDGES", "NODES")}
    params.update({k: (v(folder) if callable(v) else v) for k, v in layers.items()})
    return params


def _campus_layer_relabelled(layer, crs):
    """``layer`` of the sample site (in EPSG:4326) reprojected to UTM 30N, then labelled ``crs``."""
    def make(folder):
        from osgeo import gdal

        campus(folder, layer)
        utm = folder / f"{layer}_utm.gpkg"
        gdal.VectorTranslate(str(utm), str(folder / "campus.gpkg"), options=gdal.VectorTranslateOptions(
            options=["-t_srs", "EPSG:32630"], layers=[layer]))
        return relabelled(utm, crs)
    return make


def _campus_bowtie_scenes(folder):
    from osgeo import ogr

    return write_layer(folder / "scenes_bowtie.gpkg", ogr.wkbPolygon, "EPSG:32630",
                       [("scene_id", int), ("kind", str), ("level", float), ("indoor", int)],
                       [(polygon_wkt(BOWTIE, 609840, 5228390), {"scene_id": 1, "kind": "room", "level": 0.0,
                                                              "indoor": 1})])


def _edges_with_null_node(folder):
    from osgeo import ogr

    ogr.UseExceptions()
    campus(folder, "edges")
    target = folder / "edges_null.gpkg"
    shutil.copy(folder / "campus.gpkg", target)
    ds = ogr.Open(str(target), 1)
    ds.ExecuteSQL("UPDATE edges SET node_a = NULL WHERE fid = 3")
    ds = None
    return f"{target}|layername=edges"


START = "609830,5228440 [EPSG:32630]"  # on the sample site's edges
END = "609900,5228470 [EPSG:32630]"


def _planroute(**extra):
    def build(folder):
        params = {"EDGES": campus(folder, "edges"), "NODES": campus(folder, "nodes"), "START": START, "END": END,
                  "OUTPUT_ROUTE": out("route.gpkg")}
        params.update({k: (v(folder) if callable(v) else v) for k, v in extra.items()})
        return params
    return build


def _checklayers(make):
    def build(folder):
        return {"INPUT": [make(folder)], "OUTPUT_HTML": out("check.html"), "OUTPUT_TABLE": out("table.gpkg"),
                "OUTPUT_PROBLEMS": out("problems.gpkg")}
    return build


def _checkgraph(**layers):
    return lambda folder: {**_site(folder, **layers), "OUTPUT_PROBLEMS": out("problems.gpkg"),
                           "OUTPUT_HTML": out("qa.html")}


def _extract(**layers):
    return lambda folder: {**_site(folder, **layers), "OUTPUT_POIS": out("pois.gpkg")}


def _route_layer(wkt, crs="EPSG:32632", geometry="line"):
    def make(folder):
        from osgeo import ogr

        kind = {"line": ogr.wkbLineString, "polygon": ogr.wkbPolygon}[geometry]
        return write_layer(folder / "route.gpkg", kind, crs, [("level", float)], [(wkt, {"level": 0.0})])
    return make


def _simulate_route(make, **extra):
    return lambda folder: {"INPUT": make(folder), "LEVEL_FIELD": "level", "OUTPUT": out("sim"),
                           "OUTPUT_REFERENCE": out("sim_ref.gpkg"), **extra}


def _labelsegments(**layers):
    def build(folder):
        params = {"INPUT": str(walk(folder) / "trace.json"), "OUTPUT": out("labels.csv")}
        params.update({k: (v(folder) if callable(v) else v) for k, v in layers.items()})
        return params
    return build


def _detect(**extra):
    def build(folder):
        params = trace_params("detectpois", folder, walk(folder))
        params.update({k: (v(folder) if callable(v) else v) for k, v in extra.items()})
        return params
    return build


def _replay(**extra):
    """pednav:replay on the sample walk and site (50 particles); ``extra`` values may be callables(folder)."""
    def build(folder):
        params = {**trace_params("replay", folder, walk(folder)), "EDGES": campus(folder, "edges")}
        params.update({k: (v(folder) if callable(v) else v) for k, v in extra.items()})
        return params
    return build


def _batch(**extra):
    def build(folder):
        traces = folder / "traces"
        traces.mkdir()
        shutil.copytree(WALK, traces / "campus_tour")
        params = {"TRACES": str(traces), "EDGES": [campus(folder, "edges")], "PARTICLES": 50, "WORKERS": 1,
                  "OUTPUT_SUMMARY": out("summary.csv")}
        params.update({k: (v(folder) if callable(v) else v) for k, v in extra.items()})
        return params
    return build


def _png_among_traces(folder):
    png(folder / "traces" / "photo.txt")
    return str(folder / "traces")


def _train(**extra):
    def build(folder):
        params = {"TRAINING": str(walk(folder)), "VALIDATION": str(OTHER_WALK), "TREES": 2, "EVALUATE_ALL": False,
                  "OUTPUT_MODEL": out("model.skops"), "OUTPUT_REPORT": out("report.html")}
        params.update({k: (v(folder) if callable(v) else v) for k, v in extra.items()})
        return params
    return build


def _labels(text):
    return lambda folder: _text(folder / "labels.csv", text)


def _labels_bom_crlf(folder):
    """A LABELS file of both sample walks' own labels (trace_id = the trace's name), with a BOM and CRLF."""
    import csv

    path = folder / "labels.csv"
    with path.open("w", newline="", encoding="utf-8-sig") as handle:
        writer = csv.writer(handle, lineterminator="\r\n")
        writer.writerow(["trace_id", "t_start", "t_end", "class"])
        for trace in (WALK, OTHER_WALK):
            name = json.loads((trace / "trace.json").read_text())["name"]
            with (trace / "labels.csv").open(newline="") as labels:
                writer.writerows([name, row["t_start"], row["t_end"], row["class"]] for row in csv.DictReader(labels))
    return str(path)


def _evaluate_motion(**extra):
    def build(folder):
        params = {"MODEL": str(valid_model()), "INPUT": str(walk(folder)), "OUTPUT_TABLE": out("scores.csv")}
        params.update({k: (v(folder) if callable(v) else v) for k, v in extra.items()})
        return params
    return build


def _evaluate(make_points, **extra):
    def build(folder):
        params = {"INPUT": [make_points(folder)], "TIME_FIELD": "time", "REFERENCE": str(walk(folder) / "trace.json"),
                  "OUTPUT_TABLE": out("eval.csv")}
        params.update({k: (v(folder) if callable(v) else v) for k, v in extra.items()})
        return params
    return build


def _empty_folder(folder):
    (folder / "none").mkdir()
    return str(folder / "none")


def _track_points(crs="EPSG:32630", dx=609850, dy=5228402, fields=(("time", float),)):
    def make(folder):
        from osgeo import ogr

        return write_layer(folder / "track.gpkg", ogr.wkbPoint, crs, list(fields),
                           [(f"POINT({dx + i} {dy})", {"time": float(i)} if fields else {}) for i in range(10)])
    return make


LABELS_HEADER = "trace_id,t_start,t_end,class\n"
ALGORITHM_CASES = [
    # checklayers
    Case("checklayers-self-intersecting", "checklayers", _checklayers(lambda f: plan(f, PLAN + [("Room", BOWTIE)])),
         "warning", r"invalid|Self-intersection"),
    Case("checklayers-utm-labelled-4326", "checklayers", _checklayers(lambda f: plan(f, crs="EPSG:4326")), "error",
         r"plan.*beyond ±180°"),
    Case("checklayers-png", "checklayers", _checklayers(lambda f: png(f / "layer.gpkg")), "error", r"INPUT"),
    # checkgraph
    Case("checkgraph-self-intersecting-scene", "checkgraph", _checkgraph(SCENES=_campus_bowtie_scenes), "warning",
         r"repaired_polygon|invalid"),
    Case("checkgraph-points-as-edges", "checkgraph", _checkgraph(EDGES=lambda f: campus(f, "pois")), "error",
         r"EDGES"),
    Case("checkgraph-edges-null-node", "checkgraph", _checkgraph(EDGES=_edges_with_null_node), "error",
         r"(?i)edges.*feature 3.*node_a"),
    Case("checkgraph-edges-utm-labelled-4326", "checkgraph",
         _checkgraph(EDGES=_campus_layer_relabelled("edges", "EPSG:4326")), "error", r"(?i)edges.*beyond ±180°"),
    # extractpois
    Case("extractpois-self-intersecting-scene", "extractpois", _extract(SCENES=_campus_bowtie_scenes), "warning",
         r"repaired_polygon|invalid"),
    Case("extractpois-edges-null-node", "extractpois", _extract(EDGES=_edges_with_null_node), "error",
         r"(?i)edges.*feature 3.*node_a"),
    Case("extractpois-polygons-as-edges", "extractpois", _extract(EDGES=lambda f: campus(f, "scenes")), "error",
         r"EDGES"),
    # planroute
    Case("planroute-start-far-away", "planroute", _planroute(START="619830,5228440 [EPSG:32630]"), "error",
         r"START|start"),
    Case("planroute-edges-null-node", "planroute", _planroute(EDGES=_edges_with_null_node), "error",
         r"(?i)edges.*feature 3.*node_a"),
    Case("planroute-start-level-99", "planroute", _planroute(START_LEVEL=99), "error", r"level 99|START_LEVEL"),
    Case("planroute-polygons-as-edges", "planroute", _planroute(EDGES=lambda f: campus(f, "scenes")), "error",
         r"EDGES"),
    Case("planroute-edges-utm-labelled-4326", "planroute",
         _planroute(EDGES=_campus_layer_relabelled("edges", "EPSG:4326")), "error", r"(?i)edges.*beyond ±180°"),
    Case("planroute-tolerance-1e308", "planroute", _planroute(TOLERANCE=1e308), "accept"),
    # simulatewalk
    Case("simulate-zero-length-route", "simulatewalk",
         _simulate_route(_route_layer(f"LINESTRING({X0} {Y0}, {X0} {Y0})")), "error", r"INPUT|route"),
    Case("simulate-lonlat-labelled-utm", "simulatewalk",
         _simulate_route(_route_layer("LINESTRING(9.99 53.54, 9.99001 53.54001)")), "error",
         r"longitude/latitude labelled as metres"),
    Case("simulate-polygon-route", "simulatewalk",
         _simulate_route(_route_layer(polygon_wkt([(0, 0), (10, 0), (10, 10)]), geometry="polygon")), "error",
         r"INPUT"),
    Case("simulate-self-crossing-route", "simulatewalk",
         _simulate_route(_route_layer(f"LINESTRING({X0} {Y0}, {X0 + 30} {Y0 + 30}, {X0 + 30} {Y0}, {X0} {Y0 + 30})")),
         "accept"),
    # labelsegments
    Case("labelsegments-points-as-buildings", "labelsegments", _labelsegments(BUILDINGS=lambda f: campus(f, "pois")),
         "error", r"BUILDINGS"),
    Case("labelsegments-buildings-utm-labelled-4326", "labelsegments",
         _labelsegments(BUILDINGS=_campus_layer_relabelled("scenes", "EPSG:4326")), "error",
         r"(?i)scenes.*beyond ±180°"),
    Case("labelsegments-turn-1e308", "labelsegments", _labelsegments(TURN_DEG=1e308), "accept"),
    # detectpois
    Case("detectpois-hop-0", "detectpois", _detect(HOP=0), "error", r"(?i)hop"),
    Case("detectpois-radius-1e308", "detectpois", _detect(RADIUS=1e308), "accept"),
    Case("detectpois-confirm-1e308", "detectpois", _detect(CONFIRM=1e308), "error", r"CONFIRM"),
    Case("detectpois-lines-as-pois", "detectpois", _detect(POIS=lambda f: campus(f, "edges")), "error", r"POIS"),
    Case("detectpois-pois-utm-labelled-4326", "detectpois",
         _detect(POIS=_campus_layer_relabelled("pois", "EPSG:4326")), "error", r"(?i)pois"),
    # replay parameters and layers
    Case("replay-particles-max", "replay", _replay(PARTICLES=1000000), "error", r"PARTICLES.*particle-steps"),
    Case("replay-init-radius-negative", "replay", _replay(INIT_RADIUS=-1), "error", r"INIT_RADIUS|init_radius"),
    Case("replay-k-min-above-k-max", "replay", _replay(K_MIN=2, K_MAX=1), "error", r"K_MIN|k_min"),
    Case("replay-resample-threshold-2", "replay", _replay(RESAMPLE_THRESHOLD=2), "error",
         r"RESAMPLE_THRESHOLD|resample_threshold"),
    Case("replay-gnss-sigma-0", "replay", _replay(GNSS_SIGMA=0), "error", r"GNSS_SIGMA|gnss_sigma"),
    Case("replay-lost-window-0", "replay", _replay(LOST_WINDOW=0), "error", r"LOST_WINDOW|lost_window"),
    Case("replay-start-far-from-graph", "replay", _replay(START="619830,5228440 [EPSG:32630]"), "error",
         r"START|start"),
    Case("replay-polygons-as-edges", "replay", _replay(EDGES=lambda f: campus(f, "scenes")), "error", r"EDGES"),
    Case("replay-lines-as-walkable", "replay", _replay(WALKABLE=lambda f: campus(f, "edges")), "error", r"WALKABLE"),
    Case("replay-edges-utm-labelled-4326", "replay", _replay(EDGES=_campus_layer_relabelled("edges", "EPSG:4326")),
         "error", r"(?i)edges.*beyond ±180°"),
    Case("replay-edges-null-node", "replay", _replay(EDGES=_edges_with_null_node), "error",
         r"(?i)edges.*feature 3.*node_a"),
    # batchreplay
    Case("batch-png-among-traces", "batchreplay", _batch(TRACES=_png_among_traces), "warning", r"photo\.txt"),
    Case("batch-empty-folder", "batchreplay", _batch(TRACES=_empty_folder),
         "error", r"none|TRACES"),
    Case("batch-manifest-png", "batchreplay", _batch(TRACES=None, MANIFEST=_png("manifest.csv")), "error",
         r"manifest\.csv"),
    Case("batch-runs-png", "batchreplay", _batch(RUNS=_png("runs.csv")), "error", r"runs\.csv"),
    Case("batch-runs-json-list", "batchreplay", _batch(RUNS=_json_list("runs.json")), "error", r"runs\.json"),
    Case("batch-seeds-text", "batchreplay", _batch(SEEDS="one;two"), "error", r"SEEDS"),
    Case("batch-workers-1e308", "batchreplay", _batch(WORKERS=1e308), "accept"),
    Case("batch-particles-max", "batchreplay", _batch(PARTICLES=1000000), "warning", r"PARTICLES.*particle-steps"),
    # trainmotionmodel
    Case("png-as-labels", "trainmotionmodel", _train(LABELS=_png("labels.png")), "error", r"LABELS"),
    Case("png-named-csv-as-labels", "trainmotionmodel", _train(LABELS=_png("labels.csv")), "error",
         r"labels\.csv.*PNG"),
    Case("train-trees-1e308", "trainmotionmodel", _train(TREES=1e308), "error", r"TREES"),
    Case("train-missing-folder", "trainmotionmodel", _train(TRAINING=lambda f: str(f / "no_such_walk")), "error",
         r"no_such_walk"),
    Case("train-png-training", "trainmotionmodel", _train(TRAINING=_png("walk.txt")), "error", r"walk\.txt"),
    Case("train-labels-empty", "trainmotionmodel", _train(LABELS=_labels("")), "error", r"labels\.csv"),
    Case("train-labels-header-only", "trainmotionmodel", _train(LABELS=_labels(LABELS_HEADER)), "error",
         r"labels\.csv"),
    Case("train-labels-text-time", "trainmotionmodel",
         _train(LABELS=_labels(LABELS_HEADER + "campus_tour,soon,12,Walk\n")), "error", r"labels\.csv.*line 2"),
    Case("train-labels-unknown-class", "trainmotionmodel",
         _train(LABELS=_labels(LABELS_HEADER + "campus_tour,1,12,Dancing\n")), "error", r"labels\.csv.*Dancing"),
    Case("train-labels-bom-crlf", "trainmotionmodel", _train(LABELS=_labels_bom_crlf), "accept", limit=120),
    # evaluatemotionmodel
    Case("evalmodel-png-input", "evaluatemotionmodel", _evaluate_motion(INPUT=_png("walk.txt")), "error",
         r"walk\.txt"),
    Case("evalmodel-labels-png", "evaluatemotionmodel", _evaluate_motion(LABELS=_png("labels.csv")), "error",
         r"labels\.csv.*PNG"),
    Case("evalmodel-labels-unknown-class", "evaluatemotionmodel",
         _evaluate_motion(LABELS=_labels(LABELS_HEADER + "campus_tour,1,12,Dancing\n")), "error",
         r"labels\.csv.*Dancing"),
    # evaluate
    Case("evaluate-reference-png", "evaluate", _evaluate(_track_points(), REFERENCE=_png("truth.csv")), "error",
         r"truth\.csv.*PNG"),
    Case("evaluate-no-time-field", "evaluate", _evaluate(_track_points(fields=())), "error", r"time"),
    Case("evaluate-utm-labelled-4326", "evaluate", _evaluate(_track_points(crs="EPSG:4326")), "error",
         r"track.*beyond ±180°"),
]

#: The cases by the issue's categories of bad input.
CATEGORIES = {
    "trace files and values": READER_CASES,
    "references": REFERENCE_CASES + [c for c in OTHER_CASES if c.name.startswith("reference-")],
    "model files": MODEL_CASES,
    "map imports": IMPORT_CASES + [c for c in MAP_CASES if c.alg in ("importplan", "importcad", "importosm")],
    "graphs and sizes": GRAPH_CASES + [c for c in MAP_CASES if c.alg not in ("importplan", "importcad", "importosm")],
    "other algorithms": ALGORITHM_CASES + [c for c in OTHER_CASES if not c.name.startswith("reference-")],
}
for _category, _cases in CATEGORIES.items():
    for _case in _cases:
        _case.category = _category
CASES = [c for cases in CATEGORIES.values() for c in cases]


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
            for k, v in params.items() if v is not None}


@dataclass
class Execution:
    """What one run did: ``error`` the refusal's message (None: it finished), ``crash`` an exception that is
    not a QgsProcessingException, ``log`` everything it logged, ``warnings`` its warnings."""

    error: object = None
    crash: object = None
    log: str = ""
    warnings: list = field(default_factory=list)
    seconds: float = 0.0
    timed_out: bool = False


def execute_in_process(alg, params, limit):
    """Run through ``processing.run`` in this process (``limit`` is checked afterwards: it cannot interrupt)."""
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

    log = Log()
    start = time.perf_counter()
    result = Execution()
    try:
        run(alg, params, log)
    except QgsProcessingException as exc:
        result.error = str(exc)
    except Exception as exc:  # noqa: BLE001 - a crash is what the sweep looks for
        result.crash = f"{type(exc).__name__}: {exc}"
    result.seconds = time.perf_counter() - start
    result.timed_out = result.seconds > limit
    result.log, result.warnings = "\n".join(log.text + log.warnings), log.warnings
    return result


def cli_arguments(params):
    """``params`` as qgis_process ``NAME=value`` arguments (a list repeats its name)."""
    args = []
    for name, value in params.items():
        for item in value if isinstance(value, list) else [value]:
            args.append(f"{name}={str(item).lower() if isinstance(item, bool) else item}")
    return args


def qgis_process_errors(stderr):
    """The error messages qgis_process printed: ``ERROR:<TAB>message`` and the tab-indented lines after it (GDAL's
    and QGIS's own ``ERROR: Status …`` log lines, without the tab, are not messages of the run)."""
    errors, inside = [], False
    for line in stderr.splitlines():
        if line.startswith("ERROR:\t"):
            errors.append(line[7:])
            inside = True
        elif inside and line.startswith("\t"):
            errors.append(line[1:])
        else:
            inside = False
    return errors


def execute_qgis_process(alg, params, limit):
    """Run through ``scripts/qgis-process run`` (a subprocess killed, with its children, after ``limit`` s)."""
    import os
    import signal
    import subprocess

    command = [str(REPO / "scripts" / "qgis-process"), "run", f"pednav:{alg}", "--", *cli_arguments(params)]
    env = dict(os.environ, QT_QPA_PLATFORM="offscreen")
    start = time.perf_counter()
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
                               start_new_session=True)
    result = Execution()
    try:
        stdout, stderr = process.communicate(timeout=limit)
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        stdout, stderr = process.communicate()
        result.timed_out = True
    result.seconds = time.perf_counter() - start
    result.log = stdout + stderr
    result.warnings = [line.split("\t", 1)[-1] for line in result.log.splitlines() if line.startswith("WARNING")]
    errors = qgis_process_errors(stderr)
    if process.returncode and not result.timed_out:
        if errors:
            result.error = "\n".join(errors)
        else:
            result.crash = stderr.strip()[-2000:] or f"exit status {process.returncode}"
    return result


@dataclass
class Outcome:
    case: Case
    verdict: str  # clean, crash, hang, silent, partial, wrong-message, refused, changed-input
    message: str = ""
    warnings: list = field(default_factory=list)
    seconds: float = 0.0


VERDICTS = ("clean", "crash", "hang", "silent", "partial", "wrong-message", "refused", "changed-input")


def classify(case, result, inputs_changed, left):
    """The verdict and message of ``case`` from its Execution, whether its inputs changed and the output files
    ``left``."""
    error = result.error
    if result.timed_out:
        return "hang", f"still running after {case.limit:g} s"
    if result.crash is not None or "Traceback" in result.log + (error or "") or \
            (error or "").startswith("There were errors"):
        return "crash", result.crash or result.log[-1000:]
    if inputs_changed:
        return "changed-input", error or ""
    if error is not None:
        message = error + (f" (left: {', '.join(left)})" if left else "")
        if left:
            return "partial", message
        if case.expect != "error":
            return "refused", message
        return ("clean" if re.search(case.match, error) else "wrong-message"), message
    if case.expect == "accept":
        return "clean", "; ".join(result.warnings[:3])
    matched = [w for w in result.warnings if re.search(case.match, w)]
    return ("clean" if case.expect == "warning" and matched else "silent"), \
        (matched[0] if matched else "; ".join(result.warnings[:3]))


def run_case(case, folder, execute=execute_in_process):
    """Build ``case`` in ``folder`` and run it with ``execute`` (in-process or qgis_process); its Outcome."""
    folder = Path(folder)
    inputs, out_dir = folder / "in", folder / "out"
    inputs.mkdir(parents=True)
    out_dir.mkdir()
    params = resolve_outputs(case.build(inputs), out_dir)
    before = file_hashes(inputs)
    result = execute(case.alg, params, case.limit)
    left = [str(p.relative_to(out_dir)) for p in out_dir.rglob("*") if p.is_file()]
    verdict, message = classify(case, result, file_hashes(inputs) != before, left)
    return Outcome(case, verdict, message, result.warnings, result.seconds)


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


def provider_algorithms():
    """The ids of every algorithm of the PedNav provider."""
    from pednav.processing.provider import algorithm_classes

    return sorted(cls.ALG_ID for cls in algorithm_classes())


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--case", nargs="*", help="run only these cases (names, or a prefix)")
    parser.add_argument("--list", action="store_true", help="list the cases and exit")
    parser.add_argument("--in-process", action="store_true",
                        help="run each case through processing.run in this process instead of scripts/qgis-process")
    args = parser.parse_args(argv)
    cases = [c for c in CASES if not args.case or any(c.name.startswith(p) for p in args.case)]
    if args.list:
        for c in cases:
            print(f"{c.name:52s} {c.alg:22s} {c.expect:8s} {c.category}")
        return 0
    app, provider = start_qgis()  # noqa: F841 - kept alive while the cases run (inputs are built in-process)
    execute = execute_in_process if args.in_process else execute_qgis_process
    counts, by_category = {}, {}
    with tempfile.TemporaryDirectory(prefix="pednav-bad-inputs-") as tmp:
        for i, case in enumerate(cases):
            outcome = run_case(case, Path(tmp) / str(i), execute)
            counts[outcome.verdict] = counts.get(outcome.verdict, 0) + 1
            tally = by_category.setdefault(case.category, {})
            tally[outcome.verdict] = tally.get(outcome.verdict, 0) + 1
            print(f"{outcome.verdict:13s} {outcome.seconds:5.1f} s  {case.name} ({case.alg}, {case.expect}): "
                  f"{outcome.message[:200]}", flush=True)
    algorithms = {c.alg for c in cases}
    missing = sorted(set(provider_algorithms()) - algorithms)
    kinds = {k: sum(c.expect == k for c in cases) for k in ("error", "warning", "accept")}
    print(f"\n{len(cases)} cases over {len(algorithms)} algorithms"
          + (f" (not covered: {', '.join(missing)})" if missing else " (every algorithm of the provider)")
          + f", through {'processing.run' if args.in_process else 'scripts/qgis-process'}: "
          f"{kinds['error']} to refuse, {kinds['warning']} to warn about, {kinds['accept']} to accept")
    for category, tally in by_category.items():
        print(f"  {category}: {sum(tally.values())} cases, " + ", ".join(f"{n} {k}" for k, n in tally.items()))
    print(f"{counts.get('clean', 0)} clean ({math.floor(100 * counts.get('clean', 0) / len(cases))} %), "
          + ", ".join(f"{counts.get(k, 0)} {k}" for k in VERDICTS[1:]))
    return 0 if counts.get("clean", 0) == len(cases) else 1


if __name__ == "__main__":
    sys.exit(main())
