"""Core plumbing: angles, levels, CRS, errors, features (no QGIS needed)."""

import math
import re
from pathlib import Path

import numpy as np
import pytest
import shapely
from shapely.geometry import Point, Polygon

from pednav.core.angles import azimuth, azimuth_deg, circular_mean, heading_vector, wrap_angle
from pednav.core.crs import LocalFrame, parse_crs, utm_crs_for_lonlat
from pednav.core.errors import InputError, InternalError, PedNavError
from pednav.core.feature_sets import Feature, FeatureSet, parse_hstore
from pednav.core.levels import format_levels, parse_levels

CORE = Path(__file__).resolve().parent.parent / "core"


def test_core_never_imports_qgis():
    offenders = []
    for path in CORE.rglob("*.py"):
        for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            if re.match(r"\s*(import qgis|from qgis)", line):
                offenders.append(f"{path.relative_to(CORE.parent)}:{n}")
    assert offenders == []


@pytest.mark.parametrize("angle,expected", [
    (0.0, 0.0), (math.pi, math.pi), (-math.pi, math.pi), (3 * math.pi, math.pi),
    (-3 * math.pi / 2, math.pi / 2), (2 * math.pi + 0.1, 0.1), (-0.1, -0.1)])
def test_wrap_angle_interval(angle, expected):
    assert wrap_angle(angle) == pytest.approx(expected)


def test_wrap_angle_vectorised_stays_in_half_open_interval():
    out = wrap_angle(np.linspace(-20, 20, 10001))
    assert np.all(out > -math.pi) and np.all(out <= math.pi)


def test_azimuth_from_grid_north_clockwise():
    assert azimuth_deg(0, 1) == pytest.approx(0)
    assert azimuth_deg(1, 0) == pytest.approx(90)
    assert azimuth_deg(0, -1) == pytest.approx(180)
    assert azimuth_deg(-1, 0) == pytest.approx(270)
    assert azimuth(1, 1) == pytest.approx(math.pi / 4)
    np.testing.assert_allclose(heading_vector(math.pi / 2), [1, 0], atol=1e-12)


def test_circular_mean_across_the_cut():
    assert circular_mean([math.radians(179), math.radians(-179)]) == pytest.approx(math.pi)
    assert circular_mean([0.1, 0.3], weights=[3, 1]) == pytest.approx(math.atan2(
        3 * math.sin(0.1) + math.sin(0.3), 3 * math.cos(0.1) + math.cos(0.3)))
    with pytest.raises(ValueError):
        circular_mean([0.0, math.pi])
    with pytest.raises(ValueError):
        circular_mean([])


@pytest.mark.parametrize("value,expected", [
    ("0", {0.0}), ("-1", {-1.0}), ("0.5", {0.5}), ("0;1", {0.0, 1.0}), ("-2--1", {-2.0, -1.0}),
    ("1-3", {1.0, 2.0, 3.0}), ("-1-1", {-1.0, 0.0, 1.0}), ("0.5-2", {0.5, 1.0, 2.0}), ("1,5", {1.5}),
    (" 2 ; 3 ", {2.0, 3.0}), ("", set()), (None, set())])
def test_parse_levels(value, expected):
    assert parse_levels(value) == expected


def test_parse_levels_repeat_on_and_format():
    assert parse_levels("0", repeat_on="1;2") == {0.0, 1.0, 2.0}
    assert format_levels(parse_levels("-2--1;0.5")) == "-2;-1;0.5"


@pytest.mark.parametrize("garbage", ["ground", "1;x", "--", "1-", "0..5"])
def test_parse_levels_rejects_garbage_naming_it(garbage):
    with pytest.raises(InputError, match=re.escape(garbage)):
        parse_levels(garbage)


def test_utm_zone_choice():
    assert utm_crs_for_lonlat(13.72, 51.03).to_epsg() == 32633  # Dresden
    assert utm_crs_for_lonlat(10.0, 53.5).to_epsg() == 32632  # Hamburg
    assert utm_crs_for_lonlat(-58.4, -34.6).to_epsg() == 32721  # Buenos Aires
    with pytest.raises(InputError):
        utm_crs_for_lonlat(0.0, 88.0)


def test_local_frame_round_trip_and_metric_lengths():
    frame = LocalFrame.for_data("EPSG:4326", [13.72, 13.73], [51.02, 51.03])
    assert frame.metric.to_epsg() == 32633
    x, y = frame.to_metric([13.72, 13.73], [51.02, 51.02])
    assert math.hypot(x[1] - x[0], y[1] - y[0]) == pytest.approx(700.5, abs=1.0)  # 0.01° lon at 51°N
    lon, lat = frame.to_source(x, y)
    np.testing.assert_allclose(lon, [13.72, 13.73], atol=1e-9)
    poly = frame.geometry_to_metric(Polygon([(13.72, 51.02), (13.7201, 51.02), (13.7201, 51.0201)]))
    assert frame.geometry_to_source(poly).equals_exact(
        Polygon([(13.72, 51.02), (13.7201, 51.02), (13.7201, 51.0201)]), 1e-9)


def test_local_frame_keeps_projected_metric_crs():
    frame = LocalFrame.for_geometries("EPSG:25832", [Point(565000, 5933000)])
    assert frame.is_identity
    assert frame.geometry_to_metric(Point(1, 2)).equals(Point(1, 2))


def test_missing_crs_is_a_clear_error():
    with pytest.raises(InputError, match="has no coordinate reference system"):
        LocalFrame.for_data(None, [0], [0], what="layer 'rooms'")
    with pytest.raises(InputError, match="unreadable CRS"):
        parse_crs("EPSG:999999")


def test_error_hierarchy_and_location_in_message():
    err = InputError("expected a number", source="walk.csv", line=12, field="ax")
    assert str(err) == "walk.csv, line 12, field 'ax': expected a number"
    assert isinstance(err, PedNavError) and isinstance(err, ValueError)
    assert isinstance(InternalError("x"), PedNavError)
    assert not issubclass(InternalError, InputError)


def test_parse_hstore():
    tags = parse_hstore('"indoor"=>"room","level"=>"0;1","name"=>"a \\"b\\" c"')
    assert tags == {"indoor": "room", "level": "0;1", "name": 'a "b" c'}
    assert parse_hstore(None) == {}
    with pytest.raises(InputError):
        parse_hstore('indoor=>"room"')


def test_check_layer_reports_invalid_empty_and_tags():
    from pednav.core.checks import check_layer, tag_summary

    bowtie = Polygon([(0, 0), (1, 1), (1, 0), (0, 1)])
    fs = FeatureSet("rooms", "EPSG:25832", [
        Feature(1, bowtie, {"indoor": "room", "other_tags": '"level"=>"1","door"=>"hinged"'}),
        Feature(2, shapely.Polygon(), {"indoor": "corridor"}),
        Feature(3, None, {}),
        Feature(4, Point(0, 0).buffer(1), {"highway": "footway"}),
    ])
    report = check_layer(fs)
    assert report.feature_count == 4
    assert [p.fid for p in report.invalid] == [1]
    assert "Self-intersection" in report.invalid[0].reason
    assert sorted(p.fid for p in report.empty) == [2, 3]
    assert report.tag_counts["indoor"] == 2 and report.tag_counts["level"] == 1
    assert report.tag_counts["door"] == 1 and report.tag_counts["highway"] == 1
    assert "indoor: room (1), corridor (1)" in tag_summary(report)
    assert report.crs.startswith("EPSG:25832")
