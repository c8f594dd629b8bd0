"""Processing algorithms of the motion part: labelsegments, trainmotionmodel, evaluatemotionmodel,
detectpois, and the POI resets of pednav:replay (MODEL, POIS, OUTPUT_DETECTIONS)."""

import csv
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parent.parent
WALKS = REPO / "resources" / "sample" / "walks"
CAMPUS = REPO / "resources" / "sample" / "campus.gpkg"


def poi_layer():
    """A POI memory layer at the true corners, doors, stairs ends and elevator of the sample route."""
    from qgis.core import QgsFeature, QgsField, QgsGeometry, QgsPointXY, QgsVectorLayer
    from qgis.PyQt.QtCore import QVariant

    from pednav.core.motion.datasets import from_simulated
    from pednav.core.motion.detection import trace_positions
    from pednav.core.traces import load_trace

    trace = load_trace(WALKS / "campus_tour")
    positions, _, _ = trace_positions(trace)
    rows = []
    for s in from_simulated(trace).segments:
        if s.label in ("Co", "Do_Entry", "Do_Exit", "ED"):
            rows.append(({"Co": "Co", "ED": "E"}.get(s.label, "Do"), (s.t_start + s.t_end) / 2))
        elif s.label == "US":
            rows += [("DS", s.t_start), ("US", s.t_end)]
    layer = QgsVectorLayer("Point?crs=EPSG:32630", "pois", "memory")
    pr = layer.dataProvider()
    pr.addAttributes([QgsField("poi_id", QVariant.String), QgsField("type", QVariant.String),
                      QgsField("level", QVariant.String), QgsField("source", QVariant.String)])
    layer.updateFields()
    x, y, _ = positions(np.array([t for _, t in rows]))
    feats = []
    for i, (ptype, _) in enumerate(rows):
        f = QgsFeature(layer.fields())
        f.setAttributes([f"p{i}", ptype, None, "test"])
        f.setGeometry(QgsGeometry.fromPointXY(QgsPointXY(float(x[i]), float(y[i]))))
        feats.append(f)
    pr.addFeatures(feats)
    return layer


def test_labelsegments_on_a_simulated_walk(run_alg, tmp_path):
    out = tmp_path / "labels.csv"
    res = run_alg("labelsegments", {"INPUT": str(WALKS / "campus_tour" / "trace.json"), "OUTPUT": str(out),
                                    "OUTPUT_TABLE": "memory:"})
    with out.open() as fh:
        rows = list(csv.DictReader(fh))
    classes = {r["class"] for r in rows}
    assert {"NW", "Co", "US", "Static"} <= classes
    assert all(r["simulated"] == "1" for r in rows)  # marked simulated
    table = res["OUTPUT_TABLE"]
    assert table.featureCount() >= len(rows)


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    import processing
    from qgis.core import QgsProcessingContext, QgsProcessingFeedback

    folder = tmp_path_factory.mktemp("motion_alg")
    params = {"TRAINING": str(WALKS / "campus_tour"), "VALIDATION": str(WALKS / "campus_tour_back"),
              "SELECTOR": 2, "CLASSIFIER": 0, "TREES": 10, "EVALUATE_ALL": False,
              "OUTPUT_MODEL": str(folder / "m.skops"), "OUTPUT_REPORT": str(folder / "r.html")}
    return processing.run("pednav:trainmotionmodel", params, context=QgsProcessingContext(),
                          feedback=QgsProcessingFeedback())


def test_trainmotionmodel_online_options(run_alg, trained, tmp_path):
    """PRESSURE_OFFSET_HPA, ONLINE_LENGTHS, MIRROR and CHANNELS reach train_model: the defaults (40 hPa, on, on,
    the physical channels) are recorded in the model; turned off, the model has fewer windows (no extra lengths,
    no mirrored copies), no offset, and CHANNELS=table6 gives the thesis's channels."""
    from pednav.core.motion.model import load_model

    default = load_model(trained["OUTPUT_MODEL"])
    assert default.meta["pressure_offset_hpa"] == 40.0 and default.meta["online_lengths"] is True
    assert default.meta["mirror"] is True  # and the physical channels, with the magnetometer the walk has:
    assert default.channels == ("Mag", "Grad_Mag", "Vert", "Step", "Turn")
    res = run_alg("trainmotionmodel", {"TRAINING": str(WALKS / "campus_tour"),
                                       "VALIDATION": str(WALKS / "campus_tour_back"), "SELECTOR": 2, "CLASSIFIER": 0,
                                       "TREES": 5, "EVALUATE_ALL": False, "PRESSURE_OFFSET_HPA": 0,
                                       "ONLINE_LENGTHS": False, "MIRROR": False, "CHANNELS": "table6",
                                       "OUTPUT_MODEL": str(tmp_path / "m.skops"),
                                       "OUTPUT_REPORT": str(tmp_path / "r.html")})
    off = load_model(res["OUTPUT_MODEL"])
    assert off.meta["pressure_offset_hpa"] == 0.0 and off.meta["online_lengths"] is False and not off.meta["mirror"]
    assert off.meta["windows_total"] < default.meta["windows_total"]
    assert off.channels[:2] == ("Acc", "Mag") and len(off.definition.columns()) == 10 * len(off.channels)


def test_trainmotionmodel_defaults_to_the_winner_of_grouped_validation(provider):
    """FS, classifier auto (the SVM on the physical channels with a barometer, else the RF on Table 6), mirrored
    (docs/motion.md, "Physical channels"); the thesis's pairs stay selectable."""
    from pednav.core.motion import CLASSIFIER_NAMES, SELECTOR_NAMES

    alg = provider.algorithm("trainmotionmodel")
    assert SELECTOR_NAMES[alg.parameterDefinition("SELECTOR").defaultValue()] == "FS"
    assert [*CLASSIFIER_NAMES, "auto"][alg.parameterDefinition("CLASSIFIER").defaultValue()] == "auto"
    assert alg.parameterDefinition("MIRROR").defaultValue() is True
    assert not alg.parameterDefinition("CHANNELS").defaultValue()  # empty: the physical channels


def test_trainmotionmodel_writes_model_and_report(provider, trained):
    assert Path(trained["OUTPUT_MODEL"]).stat().st_size > 0
    html = Path(trained["OUTPUT_REPORT"]).read_text()
    assert "MI: sensitivity (%), validation on unseen traces" in html and "SIMULATED" in html
    assert "contiguous time blocks" in html  # one training trace: CV over time blocks


def test_evaluatemotionmodel(run_alg, trained, tmp_path):
    res = run_alg("evaluatemotionmodel", {"MODEL": trained["OUTPUT_MODEL"], "INPUT": str(WALKS / "campus_tour_back"),
                                          "OUTPUT_TABLE": "memory:", "OUTPUT_REPORT": str(tmp_path / "e.html")})
    rows = {(f["merged"], f["class"]): f for f in res["OUTPUT_TABLE"].getFeatures()}
    assert (True, "Do") in rows and (False, "Do_Entry") in rows
    assert 0 <= rows[(False, "NW")]["sensitivity"] <= 1
    assert "Evaluated traces" in Path(res["OUTPUT_REPORT"]).read_text()


def test_detectpois_and_bad_model(run_alg, trained, tmp_path):
    from qgis.core import QgsProcessingException

    back = str(WALKS / "campus_tour_back" / "trace.json")
    res = run_alg("detectpois", {"INPUT": back, "MODEL": trained["OUTPUT_MODEL"], "POIS": poi_layer(),
                                 "OUTPUT_DETECTIONS": "memory:"})
    feats = list(res["OUTPUT_DETECTIONS"].getFeatures())
    accepted = [f for f in feats if f["accepted"]]
    assert accepted and all(f["distance"] <= 10.0 for f in accepted)
    assert any(not f["accepted"] for f in feats)  # rejected candidates are rows too
    bad = tmp_path / "bad.skops"
    bad.write_bytes(b"junk")
    with pytest.raises(QgsProcessingException, match="not a skops model"):
        run_alg("detectpois", {"INPUT": back, "MODEL": str(bad), "POIS": poi_layer(), "OUTPUT_DETECTIONS": "memory:"})


def test_replay_with_poi_resets(run_alg, trained, tmp_path):
    from qgis.core import QgsVectorLayer

    edges = QgsVectorLayer(f"{CAMPUS}|layername=edges", "edges", "ogr")
    assert edges.isValid()
    res = run_alg("replay", {"TRACE": str(WALKS / "campus_tour_back" / "trace.json"), "EDGES": edges, "PARTICLES": 300,
                             "MODEL": trained["OUTPUT_MODEL"], "POIS": poi_layer(), "POI_RADIUS": 10.0,
                             "OUTPUT_TRAJECTORY": "memory:", "OUTPUT_LINES": "memory:",
                             "OUTPUT_DETECTIONS": "memory:", "OUTPUT_REPORT": str(tmp_path / "report.html")})
    det = list(res["OUTPUT_DETECTIONS"].getFeatures())
    accepted = [f for f in det if f["accepted"]]
    assert accepted and all(f["jump"] <= 10.0 for f in accepted)
    html = Path(res["OUTPUT_REPORT"]).read_text(encoding="utf-8")  # the report lists every detection
    assert f"POI detections: {len(accepted)} accepted of {len(det)}" in html
    assert html.count("<tr class='accepted'>") == len(accepted)
    assert html.count("<tr class='rejected'>") == len(det) - len(accepted)
    traj = list(res["OUTPUT_TRAJECTORY"].getFeatures())
    assert sum(f["observations"] for f in traj) >= 1


def test_detectpois_corners_from_turns_without_a_model(run_alg):
    """No MODEL: the corners come from the turns of the PDR heading (CORNERS=turns, the default), with their
    angle and confidence; the classifier's corners need a model."""
    from qgis.core import QgsProcessingException

    back = str(WALKS / "campus_tour_back" / "trace.json")
    res = run_alg("detectpois", {"INPUT": back, "POIS": poi_layer(), "OUTPUT_DETECTIONS": "memory:"})
    turns = [f for f in res["OUTPUT_DETECTIONS"].getFeatures() if f["kind"] == "turn"]
    accepted = [f for f in turns if f["accepted"]]
    assert len(accepted) >= 3 and all(f["type"] == "Co" and f["distance"] <= 10.0 for f in accepted)
    assert all(abs(f["angle"]) >= 50.0 and 0.0 < f["confidence"] <= 1.0 for f in turns)
    with pytest.raises(QgsProcessingException, match="needs a MODEL"):
        run_alg("detectpois", {"INPUT": back, "POIS": poi_layer(), "CORNERS": 1, "OUTPUT_DETECTIONS": "memory:"})


def test_replay_corner_resets_from_turns_without_a_model(run_alg):
    """CORNERS=turns (index 0): POIS alone give corner resets; the default (the classifier's corners) needs MODEL."""
    from qgis.core import QgsProcessingException

    # EDGES by path: a refused run given a layer object that no project owns crashes the process at its exit
    # (SIGSEGV in QGIS 3.22's teardown, after every test passed)
    edges = f"{CAMPUS}|layername=edges"
    trace = str(WALKS / "campus_tour_back" / "trace.json")
    with pytest.raises(QgsProcessingException, match="need a MODEL"):
        run_alg("replay", {"TRACE": trace, "EDGES": edges, "PARTICLES": 50, "POIS": poi_layer(),
                           "OUTPUT_TRAJECTORY": "memory:"})
    res = run_alg("replay", {"TRACE": trace, "EDGES": edges, "PARTICLES": 300, "POIS": poi_layer(), "CORNERS": 0,
                             "OUTPUT_TRAJECTORY": "memory:", "OUTPUT_DETECTIONS": "memory:"})
    det = list(res["OUTPUT_DETECTIONS"].getFeatures())
    assert det and {f["kind"] for f in det} == {"turn"}
    assert any(f["accepted"] for f in det) and all(f["jump"] <= 10.0 for f in det if f["accepted"])
