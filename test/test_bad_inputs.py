"""The bad-input sweep of issue 15 as tests: every case of bench/bad_inputs.py (the issue's tracebacks, hangs
and silent inputs) run in-process through its algorithm must give a clean QgsProcessingException naming the
file / line / field / feature (or, for a usable but suspicious input, a warning), no traceback, no output file
left behind and the inputs byte-identical."""

import pytest
from pyproj import CRS

from pednav.bench.bad_inputs import CASES, run_case
from pednav.core.crs import check_coordinates_fit
from pednav.core.errors import InputError
from pednav.processing.algorithms.importosm import parse_levels_param


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_bad_input_is_refused_or_warned_cleanly(provider, tmp_path, case):
    outcome = run_case(case, tmp_path)
    assert outcome.verdict == "clean", (f"{case.name} ({case.alg}): {outcome.verdict}, expected {case.expect} "
                                        f"matching {case.match!r}; got: {outcome.message}")


def test_the_sweep_covers_the_issue_list():
    names = {c.name for c in CASES}
    for expected in ("trace-json-list-importtrace", "timestamp-1e9-pdr", "acc-in-ms-pdr", "evaluate-text-time",
                     "labelsegments-self-intersecting-buildings", "replay-self-intersecting-walkable",
                     "png-named-csv-as-labels", "centerline-spacing-0.001", "mesh-cell-0.05", "simulate-10000-km",
                     "plan-lonlat-labelled-utm", "plan-utm-labelled-4326", "cad-layer-roles-match-no-layer",
                     "osm-level-tag-garbage", "acc-x1e300-pdr", "timestamps-duplicated-pdr", "timestamps-equal-pdr",
                     "rows-shuffled-pdr", "no-accelerometer-pdr", "header-only-acc-pdr", "reference-inf",
                     "reference-1e308", "standing-still-pdr", "corner-merge-1e12", "pois-as-nodes"):
        assert expected in names


UTM = CRS.from_epsg(32632)
WGS84 = CRS.from_epsg(4326)


@pytest.mark.parametrize("crs, bounds", [
    (UTM, (566500.0, 5932800.0, 566512.0, 5932815.0)),  # a plan in UTM
    (UTM, (0.0, 0.0, 40.0, 13.0)),  # local metres near the origin, 40 m wide
    (UTM, (5.0, 5.0, 5.0, 5.0)),  # one point
    (WGS84, (9.99, 53.54, 9.9901, 53.5402)),  # lon/lat
    (UTM, (float("nan"),) * 4),  # no coordinates
])
def test_coordinates_that_fit_their_crs_pass(crs, bounds):
    check_coordinates_fit(crs, bounds, "layer")


def test_coordinates_that_cannot_be_in_their_crs_are_refused():
    with pytest.raises(InputError, match=r"^plan: .*0\.00012 m × 0\.00015 m .*longitude/latitude labelled as"):
        check_coordinates_fit(UTM, (9.99, 53.54, 9.99012, 53.54015), "plan")
    with pytest.raises(InputError, match=r"^plan: coordinates up to \(566512, 5\.93282e\+06\) are beyond ±180°"):
        check_coordinates_fit(WGS84, (566500.0, 5932800.0, 566512.0, 5932815.0), "plan")


def test_levels_parameter_must_be_finite_numbers():
    assert parse_levels_param("0; 1,2") == [0.0, 1.0, 2.0]
    assert parse_levels_param("") is None
    for text in ("0;1e309", "ground;;-;1e309", "nan"):
        with pytest.raises(InputError, match=r"field 'LEVELS'.*finite numbers"):
            parse_levels_param(text)
