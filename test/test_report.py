"""The HTML replay / evaluation report: the map shows each level's scenes and graph with the runs on that level
in the dock's colours, the report names its inputs, parameters, versions and date, and lists the POI detections."""

import re
from datetime import datetime, timezone

import numpy as np
import pytest
from shapely.geometry import LineString, box

from pednav.core.palette import palette, run_colour
from pednav.core.report import ReportContext, TraceReport, _map_figure, html_report

T = np.arange(6.0)
X = np.array([0.0, 5, 10, 10, 5, 0])
Y = np.array([0.0, 0, 0, 4, 4, 4])
LEVEL = np.array([0.0, 0, 0, 1, 1, 1])
LAYERS = {0.0: {"scenes": box(-2, -2, 12, 2), "edges": [LineString([(0, 0), (10, 0)])]},
          1.0: {"scenes": box(-2, 2, 12, 6), "edges": [LineString([(10, 4), (0, 4)])]}}
DETECTIONS = [
    {"step": 2, "t": 2.0, "cls": "US", "poi_type": "US", "rho": 0.91, "search_x": 10.0, "search_y": 0.5,
     "found": True, "poi_id": "17", "poi_x": 10.0, "poi_y": 0.0, "distance": 0.5, "accepted": True, "jump": 0.5,
     "reason": ""},
    {"step": 4, "t": 4.0, "cls": "Co", "poi_type": "Co", "rho": 0.55, "search_x": 5.0, "search_y": 4.0,
     "found": False, "poi_id": None, "poi_x": None, "poi_y": None, "distance": None, "accepted": False,
     "jump": None, "reason": "no Co POI within R = 10 m"},
]


def walk():
    runs = {"graph": (T, X, Y, LEVEL), "pdr": (T, X + 1.0, Y, LEVEL)}
    return TraceReport("walk", runs, {"graph": (T, np.full(6, 0.5))}, {}, {}, (X, Y, LEVEL), [], DETECTIONS)


def test_map_has_one_panel_per_level_with_its_scenes_and_runs_in_the_dock_colours():
    fig = _map_figure(walk(), LAYERS)
    try:
        axes = fig.axes
        assert [ax.get_title() for ax in axes] == ["walk: level 0", "walk: level 1"]
        for ax, level in zip(axes, (0.0, 1.0)):
            assert len(ax.patches) == 1  # the level's walkable scene, filled
            scene = ax.patches[0].get_path().vertices
            assert scene[:, 1].min() == pytest.approx(-2.0 if level == 0 else 2.0)
            lines = {ln.get_label(): ln for ln in ax.get_lines()}
            assert lines["graph"].get_color() == run_colour("graph")
            assert lines["pdr"].get_color() == run_colour("pdr")
            y = lines["graph"].get_ydata()
            assert np.isnan(y[level != LEVEL]).all() and np.isfinite(y[level == LEVEL]).all()
            ax.figure.canvas.draw()
            assert ax.xaxis.get_major_formatter().get_offset() == ""  # plain coordinates, no "+6.098e5"
            assert ax.get_xlabel() == "easting (m)"
        accepted = [ln for ln in axes[0].get_lines() if ln.get_label() == "POI detection, accepted"]
        rejected = [ln for ln in axes[1].get_lines() if ln.get_label() == "POI detection, rejected"]
        assert accepted[0].get_color() == palette()["detections"]["accepted"]
        assert rejected[0].get_color() == palette()["detections"]["rejected"]
        assert not [ln for ln in axes[0].get_lines() if ln.get_label() == "POI detection, rejected"]
    finally:
        import matplotlib.pyplot as plt

        plt.close(fig)


def test_report_names_inputs_parameters_versions_date_and_lists_detections():
    context = ReportContext({"Trace": "walks/a/trace.json", "Graph edges": "campus.gpkg|layername=edges"},
                            {"Particles (Np)": 500, "Seed": 3}, {"PedNav": "9.9.0", "QGIS": "3.22.16"},
                            datetime(2026, 1, 2, 3, 4, 5, tzinfo=timezone.utc))
    text = html_report([walk()], "PedNav replay: walk", LAYERS, context)
    assert "Made on 2026-01-02 03:04:05 UTC with PedNav 9.9.0, QGIS 3.22.16." in text
    assert "<th>Trace</th><td>walks/a/trace.json</td>" in text
    assert "<th>Particles (Np)</th><td>500</td>" in text and "<th>Seed</th><td>3</td>" in text
    assert "POI detections: 1 accepted of 2" in text
    rows = re.findall(r"<tr class='(accepted|rejected)'>(.*?)</tr>", text)
    assert [cls for cls, _ in rows] == ["accepted", "rejected"]
    assert "<td>17</td><td>0.50</td><td>yes</td>" in rows[0][1]
    assert "<td>–</td><td>no</td><td>–</td><td>no Co POI within R = 10 m</td>" in rows[1][1]


def test_report_without_context_is_dated_now():
    text = html_report([walk()])
    assert f"Made on {datetime.now(timezone.utc):%Y-%m-%d}" in text and "Inputs" not in text
