"""pednav:replay and pednav:evaluate through Processing, on the sample campus walk and graph."""

from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
SAMPLE = REPO / "resources" / "sample"
WALK = SAMPLE / "walks" / "campus_tour" / "trace.json"
EDGES = f"{SAMPLE / 'campus.gpkg'}|layername=edges"


@pytest.fixture(scope="module")
def replayed(provider, tmp_path_factory):
    import processing
    from qgis.core import QgsProcessingContext, QgsProcessingFeedback

    out = tmp_path_factory.mktemp("replay")
    context = QgsProcessingContext()
    params = {"TRACE": str(WALK), "EDGES": EDGES, "PARTICLES": 1000, "SEED": 4,
              "OUTPUT_TRAJECTORY": str(out / "trajectory.gpkg"), "OUTPUT_LINES": str(out / "lines.gpkg"),
              "OUTPUT_REPORT": str(out / "report.html")}
    res = processing.run("pednav:replay", params, context=context, feedback=QgsProcessingFeedback())
    return res, out


def layer(path):
    from qgis.core import QgsVectorLayer

    lyr = QgsVectorLayer(str(path), Path(path).stem, "ogr")
    assert lyr.isValid()
    return lyr


def test_replay_outputs(replayed):
    res, out = replayed
    traj = layer(res["OUTPUT_TRAJECTORY"])
    names = traj.fields().names()
    for f in ("time", "x", "y", "spread", "best_x", "edge", "level", "k", "beta_deg", "alpha", "neff",
              "resampled", "recovered", "hypotheses", "gnss_fix", "gnss_indicators", "error", "error_pdr",
              "datetime"):
        assert f in names, f
    feats = list(traj.getFeatures())
    assert len(feats) > 300
    errors = [f["error"] for f in feats if f["error"] is not None]
    pdr = [f["error_pdr"] for f in feats if f["error_pdr"] is not None]
    assert len(errors) > 300
    assert sum(errors) / len(errors) < 4.0 < sum(pdr) / len(pdr)
    assert traj.crs() == layer(EDGES).crs()  # written back in the graph layer's CRS
    runs = {f["kind"]: f for f in layer(res["OUTPUT_LINES"]).getFeatures()}
    assert set(runs) == {"filtered", "pdr", "reference"}
    assert runs["filtered"]["mean"] < runs["pdr"]["mean"]
    html = Path(res["OUTPUT_REPORT"]).read_text(encoding="utf-8")
    assert html.count("data:image/png;base64,") >= 5
    from qgis.core import Qgis

    from pednav.plugin.metadata import plugin_metadata

    assert f"with PedNav {plugin_metadata()['version']}, QGIS {Qgis.QGIS_VERSION}." in html
    assert f"(TRACE)</th><td>{WALK}</td>" in html and f"(EDGES)</th><td>{EDGES}</td>" in html  # the inputs
    assert "<th>Particles (PARTICLES)</th><td>1000</td>" in html and "(SEED)</th><td>4</td>" in html
    assert "(VANISH_LIKELIHOOD)</th><td>1e-08</td>" in html  # defaults too: the run can be repeated


def test_evaluate_compares_layers(replayed, run_alg, tmp_path):
    res, _ = replayed
    ev = run_alg("evaluate", {"INPUT": [res["OUTPUT_TRAJECTORY"]], "REFERENCE": str(WALK),
                              "OUTPUT_TABLE": str(tmp_path / "stats.gpkg"), "OUTPUT_REPORT": str(tmp_path / "e.html")})
    rows = list(layer(ev["OUTPUT_TABLE"]).getFeatures())
    assert len(rows) == 1
    lines = {f["kind"]: f for f in layer(res["OUTPUT_LINES"]).getFeatures()}
    assert rows[0]["mean"] == pytest.approx(lines["filtered"]["mean"], rel=1e-6)  # same error, recomputed
    assert rows[0]["wrong_floor"] == 0 and rows[0]["ipin_score"] >= rows[0]["median"]


def test_replay_graph_far_from_start_is_a_clear_error(provider, tmp_path):
    import processing
    from qgis.core import QgsFeature, QgsGeometry, QgsProcessingException, QgsVectorLayer

    far = QgsVectorLayer("LineString?crs=EPSG:32630&field=node_a:integer&field=node_b:integer", "far", "memory")
    f = QgsFeature(far.fields())
    f.setGeometry(QgsGeometry.fromWkt("LINESTRING(100000 100000, 100010 100000)"))
    f.setAttributes([1, 2])
    far.dataProvider().addFeatures([f])
    with pytest.raises(QgsProcessingException, match="nearest is .* m away"):
        processing.run("pednav:replay", {"TRACE": str(WALK), "EDGES": far, "OUTPUT_TRAJECTORY": "TEMPORARY_OUTPUT",
                                         "OUTPUT_LINES": "TEMPORARY_OUTPUT"})


def test_toolbox_and_dock_write_one_schema(replayed):
    """The toolbox's layers have the dock's fields (core/replay_tables.py), so one QML styles both."""
    from pednav.core.replay_tables import TRACK_FIELDS, TRAJECTORY_FIELDS

    res, _ = replayed
    for output, spec in (("OUTPUT_TRAJECTORY", TRAJECTORY_FIELDS), ("OUTPUT_LINES", TRACK_FIELDS)):
        names = [n for n in layer(res[output]).fields().names() if n != "fid"]
        assert names == [n for n, _ in spec], output
    first = next(layer(res["OUTPUT_TRAJECTORY"]).getFeatures())
    assert first["datetime"].isValid() and first["trace"]


def test_toolbox_outputs_load_styled_and_temporal(provider, tmp_path):
    """An output loaded on completion gets PedNav's style and temporal properties, as in the dock."""
    import processing
    from qgis.core import QgsCategorizedSymbolRenderer, QgsProject, QgsRuleBasedRenderer

    params = {"TRACE": str(WALK), "EDGES": EDGES, "PARTICLES": 200, "SEED": 1,
              "OUTPUT_TRAJECTORY": str(tmp_path / "trajectory.gpkg"), "OUTPUT_LINES": str(tmp_path / "lines.gpkg")}
    try:
        processing.runAndLoadResults("pednav:replay", params)
        loaded = {Path(lyr.source().split("|")[0]).name: lyr for lyr in QgsProject.instance().mapLayers().values()}
        traj, lines = loaded["trajectory.gpkg"], loaded["lines.gpkg"]
        assert isinstance(traj.renderer(), QgsRuleBasedRenderer)  # trajectory.qml: graduated error
        assert traj.temporalProperties().isActive()
        assert isinstance(lines.renderer(), QgsCategorizedSymbolRenderer)  # tracks.qml: one colour per kind
    finally:
        QgsProject.instance().clear()


def test_replay_filter_model_map_with_walkable(provider, tmp_path):
    """With WALKABLE and no FILTER_MODEL (auto) the map model runs (particles inside the walkable polygons, the graph
    as a prior); FILTER_MODEL=graph runs the graph filter on the same inputs."""
    import processing
    from qgis.core import QgsProcessingContext, QgsProcessingFeedback

    lines = {}
    for name, extra in (("auto", {}), ("graph", {"FILTER_MODEL": 1})):
        params = {"TRACE": str(WALK), "EDGES": EDGES, "WALKABLE": f"{SAMPLE / 'campus.gpkg'}|layername=scenes",
                  "PARTICLES": 500, "SEED": 4, "OUTPUT_TRAJECTORY": str(tmp_path / f"{name}.gpkg"),
                  "OUTPUT_LINES": str(tmp_path / f"{name}_lines.gpkg"), **extra}
        res = processing.run("pednav:replay", params, context=QgsProcessingContext(),
                             feedback=QgsProcessingFeedback())
        lines[name] = {f["kind"]: f for f in layer(res["OUTPUT_LINES"]).getFeatures()}
    assert set(lines["auto"]) == {"filtered", "pdr", "surface", "reference"}
    assert lines["auto"]["filtered"]["mean"] < lines["auto"]["pdr"]["mean"]
    assert lines["auto"]["surface"]["mean"] == lines["graph"]["surface"]["mean"]  # the same baseline
    assert lines["auto"]["filtered"]["mean"] != lines["graph"]["filtered"]["mean"]
