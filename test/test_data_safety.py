"""Nothing lost, nothing half-written (issue 21, docs/data_safety.md): inputs are never overwritten, outputs
are written whole or not at all, destinations are checked before any work, GeoPackages warned about."""

import errno
import shutil
import sqlite3
from pathlib import Path

import pytest
from qgis.core import (
    QgsFeature,
    QgsGeometry,
    QgsProcessingContext,
    QgsProcessingException,
    QgsProcessingFeedback,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFile,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterFolderDestination,
    QgsProcessingParameterMultipleLayers,
    QgsVectorLayer,
    QgsWkbTypes,
)
from shapely.geometry import Point

from pednav.core.feature_sets import Feature
from pednav.processing.base import (
    REPLACE,
    PedNavAlgorithm,
    check_cancelled,
    container_layers,
    parse_destination,
    write_features,
)

REPO = Path(__file__).resolve().parent.parent
SAMPLE = REPO / "resources" / "sample"
WALK = SAMPLE / "walks" / "campus_tour"
UNWRITABLE = Path("/sys")  # exists, refuses new files even to root (tests run as root: chmod would not)


class Log(QgsProcessingFeedback):
    """A feedback that keeps the warnings."""

    def __init__(self):
        super().__init__()
        self.warnings, self.infos = [], []

    def pushInfo(self, message):
        self.infos.append(message)
        super().pushInfo(message)

    def pushWarning(self, message):
        self.warnings.append(message)
        super().pushWarning(message)


class Probe(PedNavAlgorithm):
    """A test bed for the base class: a file input, a layer, an HTML file and a folder; ``fail`` makes the
    HTML writer fail with a full disk after writing half of its file."""

    ALG_ID = "probe"
    fail = False

    def initAlgorithm(self, config=None):
        self.addParameter(QgsProcessingParameterFile("INPUT", "input", optional=True))
        self.addParameter(QgsProcessingParameterMultipleLayers("LAYERS", "layers", optional=True))
        self.addParameter(QgsProcessingParameterFeatureSink("OUTPUT_LAYER", "layer", optional=True))
        self.addParameter(QgsProcessingParameterFileDestination("OUTPUT_HTML", "html", "HTML files (*.html)",
                                                                optional=True))
        self.addParameter(QgsProcessingParameterFolderDestination("OUTPUT_FOLDER", "folder", optional=True))
        self.addParameter(QgsProcessingParameterBoolean(REPLACE, "replace", False))

    def process(self, parameters, context, feedback):
        out = {}
        if parameters.get("OUTPUT_LAYER"):
            feats = [Feature(1, Point(1, 2), {"v": 1.0}), Feature(2, Point(float("inf"), 2), {"v": 2.0}),
                     Feature(3, Point(3, 2), {"v": float("-inf")}), Feature(4, Point(4, 2), {"v": float("nan")})]
            out["OUTPUT_LAYER"] = write_features(self, parameters, "OUTPUT_LAYER", context, feats, [("v", float)],
                                                 QgsWkbTypes.Point, "EPSG:25832")
            check_cancelled(feedback)
        folder = self.parameterAsFileOutput(parameters, "OUTPUT_FOLDER", context)
        if folder:
            Path(folder).mkdir()
            (Path(folder) / "new.csv").write_text("t\n1\n")
            out["OUTPUT_FOLDER"], out["FILE"] = folder, f"{folder}/new.csv"
        html = self.parameterAsFileOutput(parameters, "OUTPUT_HTML", context)
        if html:
            with open(html, "w", encoding="utf-8") as fh:
                fh.write("<html><body>half")
                if self.fail:
                    raise OSError(errno.ENOSPC, "No space left on device", html)
                fh.write("</body></html>")
            out["OUTPUT_HTML"] = html
        return out


class FailingProbe(Probe):
    fail = True


def run_probe(params, fail=False):
    alg = FailingProbe() if fail else Probe()  # run() works on a new instance
    alg.initAlgorithm()
    log = Log()
    results, ok = alg.run(params, QgsProcessingContext(), log)
    return results, ok, log


def entries(folder):
    return sorted(p.name for p in Path(folder).iterdir())


# ------------------------------------------------------------------ the mechanism, on the test bed
def test_outputs_are_written_whole_under_their_names(qgis_app, tmp_path):
    results, ok, log = run_probe({"OUTPUT_LAYER": str(tmp_path / "l.gpkg"), "OUTPUT_HTML": str(tmp_path / "r.html"),
                                  "OUTPUT_FOLDER": str(tmp_path / "f")})
    assert ok
    assert results["OUTPUT_HTML"] == str(tmp_path / "r.html") and results["FILE"] == str(tmp_path / "f" / "new.csv")
    assert (tmp_path / "r.html").read_text() == "<html><body>half</body></html>"
    assert entries(tmp_path) == ["f", "l.gpkg", "r.html"]  # no staging file left


def test_non_finite_values_and_geometries_are_written_as_null_and_counted(qgis_app, tmp_path):
    gpkg = tmp_path / "l.gpkg"
    _, ok, log = run_probe({"OUTPUT_LAYER": str(gpkg)})
    assert ok
    rows = {f.id(): f for f in QgsVectorLayer(str(gpkg), "l", "ogr").getFeatures()}
    assert rows[2].geometry().isNull() and rows[3]["v"] is None or str(rows[3]["v"]) == "NULL"
    assert [w for w in log.warnings if "non-finite" in w] == [
        "OUTPUT_LAYER: non-finite values written as NULL: geometry: 1 (features 2); v: 1 (features 3)"]
    with sqlite3.connect(gpkg) as db:  # was: inf in the extent, a GDAL SQL error on the written file
        extent = db.execute("SELECT min_x, max_x FROM gpkg_contents").fetchone()
    assert extent == (1.0, 4.0)


def test_a_writer_failing_mid_run_leaves_nothing(qgis_app, tmp_path):
    """The layer is written first, then the HTML fails half-way (full disk): neither is left."""
    _, ok, _ = run_probe({"OUTPUT_LAYER": str(tmp_path / "l.gpkg"), "OUTPUT_HTML": str(tmp_path / "r.html")},
                         fail=True)
    assert not ok
    assert entries(tmp_path) == []


def test_a_cancelled_run_leaves_nothing(qgis_app, tmp_path):
    """Cancelled after the layer was written (the HTML comes later)."""
    alg = Probe()
    alg.initAlgorithm()
    log = Log()
    log.cancel()
    with pytest.raises(QgsProcessingException, match="Cancelled by the user; no output was written"):
        alg.processAlgorithm({"OUTPUT_LAYER": str(tmp_path / "l.gpkg"), "OUTPUT_HTML": str(tmp_path / "r.html")},
                             QgsProcessingContext(), log)
    assert entries(tmp_path) == []


def test_input_layers_in_different_crs_are_logged(qgis_app):
    layers = [QgsVectorLayer(f"Point?crs={crs}", crs, "memory") for crs in ("EPSG:25832", "EPSG:4326")]
    _, ok, log = run_probe({"LAYERS": layers})
    assert ok and "input layers in different CRS (LAYERS EPSG:25832/EPSG:4326)" in " ".join(log.infos)


def test_a_failed_run_keeps_the_layers_already_in_a_geopackage(qgis_app, tmp_path):
    gpkg = tmp_path / "site.gpkg"
    shutil.copy(SAMPLE / "campus.gpkg", gpkg)
    before = container_layers(gpkg)
    _, ok, _ = run_probe({"OUTPUT_LAYER": f"ogr:dbname='{gpkg}' table=\"traj\" (geom)",
                          "OUTPUT_HTML": str(tmp_path / "r.html")}, fail=True)
    assert not ok and container_layers(gpkg) == before  # the new layer dropped, the others untouched
    assert entries(tmp_path) == ["site.gpkg"]


@pytest.mark.parametrize("where, message", [
    ("missing/r.html", "folder .*missing does not exist"),
    ("afile/r.html", "afile is not a folder"),
    (str(UNWRITABLE / "r.html"), "cannot write in /sys"),
])
def test_unwritable_destination_fails_before_any_work(qgis_app, tmp_path, where, message):
    (tmp_path / "afile").write_text("x")
    alg = Probe()
    alg.initAlgorithm()
    with pytest.raises(QgsProcessingException, match=message):
        alg.processAlgorithm({"OUTPUT_LAYER": str(tmp_path / "l.gpkg"), "OUTPUT_HTML": str(tmp_path / where)},
                             QgsProcessingContext(), Log())
    assert entries(tmp_path) == ["afile"]  # the layer (written first by the run) was never started


def test_non_empty_folder_refused_then_replaced_whole(qgis_app, tmp_path):
    folder = tmp_path / "f"
    folder.mkdir()
    (folder / "gnss.csv").write_text("a real GNSS log")
    _, ok, _ = run_probe({"OUTPUT_FOLDER": str(folder)})
    assert not ok and entries(folder) == ["gnss.csv"]
    _, ok, _ = run_probe({"OUTPUT_FOLDER": str(folder), REPLACE: True})
    assert ok and entries(folder) == ["new.csv"] and entries(tmp_path) == ["f"]  # no stale gnss.csv


def test_an_input_is_never_an_output(qgis_app, tmp_path):
    html = tmp_path / "in.html"
    html.write_text("mine")
    alg = Probe()
    alg.initAlgorithm()
    with pytest.raises(QgsProcessingException, match="OUTPUT_HTML and INPUT are the same file"):
        alg.processAlgorithm({"INPUT": str(html), "OUTPUT_HTML": str(html)}, QgsProcessingContext(), Log())
    with pytest.raises(QgsProcessingException, match="OUTPUT_FOLDER and INPUT .* hold the input"):
        alg.processAlgorithm({"INPUT": str(html), "OUTPUT_FOLDER": str(tmp_path), REPLACE: True},
                             QgsProcessingContext(), Log())
    assert html.read_text() == "mine"


def test_layername_in_an_output_is_refused(qgis_app, tmp_path):
    """QGIS 3.22 would write a file named 'l.gpkg|layername=traj.gpkg'."""
    alg = Probe()
    alg.initAlgorithm()
    with pytest.raises(QgsProcessingException, match="does not read '\\|layername=' .* ogr:dbname="):
        alg.processAlgorithm({"OUTPUT_LAYER": f"{tmp_path / 'l.gpkg'}|layername=traj"}, QgsProcessingContext(), Log())
    assert entries(tmp_path) == []


def test_parse_destination():
    assert parse_destination("ogr:dbname='/d/it''s.gpkg' table=\"tr aj\" (geom)") == ("/d/it's.gpkg", "tr aj")
    assert parse_destination("TEMPORARY_OUTPUT") == (None, None)
    assert parse_destination("/d/a.geojson") == ("/d/a.geojson", None)


# ------------------------------------------------------------------ the sweep's cases, on the algorithms
@pytest.fixture()
def site(tmp_path):
    """A copy of the sample graph GeoPackage (edges, nodes, ...) and of the sample walk."""
    shutil.copy(SAMPLE / "campus.gpkg", tmp_path / "site.gpkg")
    shutil.copytree(WALK, tmp_path / "walk")
    return tmp_path


def _replay(tmp, **outputs):
    import processing

    params = {"TRACE": str(tmp / "walk" / "trace.json"), "EDGES": f"{tmp / 'site.gpkg'}|layername=edges",
              "PARTICLES": 100, "OUTPUT_TRAJECTORY": str(tmp / "traj.gpkg"), "OUTPUT_LINES": str(tmp / "lines.gpkg")}
    params.update(outputs)
    return processing.run("pednav:replay", params, feedback=Log())


def test_importtrace_summary_onto_its_input_is_refused(provider, site):
    import processing

    trace = site / "walk" / "trace.json"
    before = trace.read_bytes()
    with pytest.raises(QgsProcessingException, match="OUTPUT_SUMMARY and INPUT are the same file"):
        processing.run("pednav:importtrace", {"INPUT": str(trace), "OUTPUT_GNSS": "TEMPORARY_OUTPUT",
                                              "OUTPUT_REFERENCE": "TEMPORARY_OUTPUT", "OUTPUT_SUMMARY": str(trace)})
    assert trace.read_bytes() == before


@pytest.mark.parametrize("destination, message", [
    ("{gpkg}|layername=edges", "does not read '\\|layername='"),
    ("ogr:dbname='{gpkg}' table=\"edges\" (geom)", "OUTPUT_TRAJECTORY and EDGES are the same layer"),
    ("{gpkg}", "OUTPUT_TRAJECTORY and EDGES are the same file"),
])
def test_replay_onto_its_graph_is_refused(provider, site, destination, message):
    gpkg = site / "site.gpkg"
    before = gpkg.read_bytes()
    with pytest.raises(QgsProcessingException, match=message):
        _replay(site, OUTPUT_TRAJECTORY=destination.format(gpkg=gpkg))
    assert gpkg.read_bytes() == before


def test_two_outputs_on_one_plain_path_are_refused(provider, site):
    import processing

    out = site / "out.gpkg"
    with pytest.raises(QgsProcessingException, match="OUTPUT_GNSS and OUTPUT_REFERENCE both write"):
        processing.run("pednav:importtrace", {"INPUT": str(site / "walk" / "trace.json"), "OUTPUT_GNSS": str(out),
                                              "OUTPUT_REFERENCE": str(out), "OUTPUT_SUMMARY": str(site / "s.html")})
    assert not out.exists()


def test_plain_path_to_a_geopackage_with_layers_warns(provider, site):
    import processing

    gpkg = site / "site.gpkg"
    log = Log()
    processing.run("pednav:importtrace", {"INPUT": str(site / "walk" / "trace.json"), "OUTPUT_GNSS": str(gpkg),
                                          "OUTPUT_REFERENCE": str(site / "reference.gpkg"),
                                          "OUTPUT_SUMMARY": str(site / "s.html")}, feedback=log)
    (warning,) = [w for w in log.warnings if "plain path" in w]
    assert "OUTPUT_GNSS" in warning and "edges" in warning and "nodes" in warning and "ogr:dbname=" in warning


def test_replay_with_a_missing_report_folder_writes_no_layer(provider, site):
    """Was: traj.gpkg and lines.gpkg written, then a FileNotFoundError traceback for the report."""
    with pytest.raises(QgsProcessingException, match="folder .*nofolder does not exist"):
        _replay(site, OUTPUT_REPORT=str(site / "nofolder" / "report.html"))
    assert not (site / "traj.gpkg").exists() and not (site / "lines.gpkg").exists()


def test_replay_report_failing_on_a_full_disk_leaves_nothing(provider, site, monkeypatch):
    """Was: the layers kept, a half-written report and an OSError traceback."""
    import pednav.processing.algorithms.replay as replay

    def full_disk(path, *args, **kwargs):
        Path(path).write_text("<html>half")
        raise OSError(errno.ENOSPC, "No space left on device", str(path))

    monkeypatch.setattr(replay, "write_report", full_disk)
    with pytest.raises(QgsProcessingException, match="No space left on device.*nothing was kept"):
        _replay(site, OUTPUT_REPORT=str(site / "report.html"))
    assert entries(site) == ["site.gpkg", "walk"]


def test_simulatewalk_refuses_a_trace_folder_then_replaces_it_whole(run_alg, site, monkeypatch):
    """Was: sensor CSVs and trace.json rewritten, the real gnss.csv kept beside them."""
    folder = site / "walk"
    route = QgsVectorLayer("LineString?crs=EPSG:32632", "route", "memory")
    feature = QgsFeature()
    feature.setGeometry(QgsGeometry.fromWkt("LINESTRING(566000 5932000, 566030 5932000, 566030 5932010)"))
    route.dataProvider().addFeatures([feature])
    params = {"INPUT": route, "SEED": 5, "OUTPUT": str(folder),
              "OUTPUT_REFERENCE": "TEMPORARY_OUTPUT"}
    before = {p.name: p.read_bytes() for p in folder.iterdir()}
    with pytest.raises(QgsProcessingException, match=f"folder .*walk is not empty .* set {REPLACE}=true"):
        run_alg("simulatewalk", params)
    assert {p.name: p.read_bytes() for p in folder.iterdir()} == before

    import pednav.processing.algorithms.simulate_walk as sim

    real = sim.write_pednav_csv

    def full_disk(trace, out):
        real(trace, out)
        raise OSError(errno.ENOSPC, "No space left on device", str(Path(out) / "acc.csv"))

    monkeypatch.setattr(sim, "write_pednav_csv", full_disk)
    with pytest.raises(QgsProcessingException, match="No space left"):
        run_alg("simulatewalk", dict(params, REPLACE=True))
    assert {p.name: p.read_bytes() for p in folder.iterdir()} == before  # a failed replacement loses nothing
    monkeypatch.setattr(sim, "write_pednav_csv", real)

    res = run_alg("simulatewalk", dict(params, REPLACE=True))
    assert res["TRACE"] == f"{folder}/trace.json" and (folder / "trace.json").exists()
    assert "gnss.csv" not in entries(folder)  # an indoor-only route: the old GNSS log went with the folder
    assert not [p for p in site.iterdir() if p.name.startswith(".~pednav")]
