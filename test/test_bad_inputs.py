"""The bad-input sweep of issue 15 as tests: a representative subset of bench/bad_inputs.py's cases (the first
of each category × algorithm × expectation, every case the issue names and every case fixed here) run
in-process through its algorithm must give a clean QgsProcessingException naming the file / line / field /
feature (or, for a usable but suspicious input, a warning; for a variant to accept, a finished run), no
traceback, no output file left behind and the inputs byte-identical.  The bench runs every case through
scripts/qgis-process."""

import pytest
from pyproj import CRS

from pednav.bench.bad_inputs import CASES, execute_qgis_process, provider_algorithms, run_case
from pednav.core.crs import check_coordinates_fit
from pednav.core.errors import InputError
from pednav.core.levels import storey_level
from pednav.processing.algorithms.importosm import parse_levels_param

ISSUE_CASES = ("trace-json-list-importtrace", "timestamp-1e9-pdr", "acc-in-ms-pdr", "evaluate-text-time",
               "labelsegments-self-intersecting-buildings", "replay-self-intersecting-walkable",
               "png-named-csv-as-labels", "centerline-spacing-0.001", "mesh-cell-0.05", "simulate-10000-km",
               "plan-lonlat-labelled-utm", "plan-utm-labelled-4326", "cad-layer-roles-match-no-layer",
               "osm-level-tag-garbage", "acc-x1e300-pdr", "timestamps-duplicated-pdr", "timestamps-equal-pdr",
               "rows-shuffled-pdr", "no-accelerometer-pdr", "header-only-acc-pdr", "reference-inf-pdr",
               "reference-1e308-replay", "standing-still-pdr", "corner-merge-1e12", "pois-as-nodes",
               "model-method-node-detectpois", "model-pickle-replay", "replay-particles-max", "train-trees-1e308")

# The cases that failed on main fa91e96 (crash, hang, silent, wrong message: docs/data_safety.md), each fixed here.
FIXED_CASES = ("acc-truncated-importtrace", "acc-truncated-pdr", "acc-truncated-replay", "model-png-detectpois",
               "model-empty-detectpois", "model-pickle-detectpois", "model-truncated-detectpois",
               "model-method-node-detectpois", "model-operator-func-node-detectpois", "osm-truncated",
               "buildportalgraph-portals-utm-labelled-3857", "buildcenterlinegraph-portals-utm-labelled-3857",
               "buildmeshgraph-portals-utm-labelled-3857", "buildmeshgraph-cell-1e308",
               "checkgraph-self-intersecting-scene", "extractpois-self-intersecting-scene", "simulate-polygon-route",
               "labelsegments-points-as-buildings", "detectpois-hop-0", "detectpois-radius-1e308",
               "detectpois-confirm-1e308", "detectpois-lines-as-pois", "detectpois-pois-utm-labelled-4326",
               "replay-particles-max", "replay-polygons-as-edges", "replay-lines-as-walkable", "batch-png-among-traces",
               "batch-manifest-png", "batch-runs-png", "batch-particles-max", "train-trees-1e308",
               "train-labels-header-only")


def _representative(cases):
    seen, chosen = set(), []
    for case in cases:
        key = (case.category, case.alg, case.expect)
        if key not in seen or case.name in ISSUE_CASES + FIXED_CASES:
            seen.add(key)
            chosen.append(case)
    return chosen


SUBSET = _representative(CASES)


@pytest.mark.parametrize("case", SUBSET, ids=[c.name for c in SUBSET])
def test_bad_input_is_refused_or_warned_cleanly(provider, tmp_path, case):
    outcome = run_case(case, tmp_path)
    assert outcome.verdict == "clean", (f"{case.name} ({case.alg}): {outcome.verdict}, expected {case.expect} "
                                        f"matching {case.match!r}; got: {outcome.message}")


def test_the_sweep_covers_every_algorithm_of_the_provider(provider):
    assert {c.alg for c in CASES} == set(provider_algorithms())
    assert len({c.name for c in CASES}) == len(CASES)


@pytest.mark.parametrize("name", ["trace-json-list-pdr", "no-accelerometer-importtrace"])
def test_a_case_through_qgis_process(provider, tmp_path, name):
    """The bench's own path: the case run by scripts/qgis-process (a refusal, then a warning)."""
    case = next(c for c in CASES if c.name == name)
    outcome = run_case(case, tmp_path, execute_qgis_process)
    assert outcome.verdict == "clean", f"{name}: {outcome.verdict}: {outcome.message}"


def test_the_sweep_covers_the_issue_list():
    names = {c.name for c in CASES}
    assert set(ISSUE_CASES + FIXED_CASES) <= names, set(ISSUE_CASES + FIXED_CASES) - names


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


# ------------------------------------------------------------------ one command per dataset (docs/formats.md)

@pytest.mark.parametrize("name, level", [("PlanEG", 0.0), ("Plan1OG", 1.0), ("Plan4OG", 4.0), ("planEG_polygon", 0.0),
                                         ("2.OG", 2.0), ("UG", -1.0), ("2UG", -2.0), ("F1", 0.0), ("B1", -1.0),
                                         ("plan", None), ("Gallery", None), ("BUG", None), ("EG_and_1OG", None)])
def test_storey_from_a_file_or_layer_name(name, level):
    assert storey_level(name) == level


def test_importplan_takes_one_layer_per_floor_with_levels_from_their_names(run_alg, tmp_path):
    """PlanEG and Plan1OG (the HCU naming) imported in one run: scenes on levels 0 and 1, stairs on both."""
    from qgis.core import QgsProcessingException

    from pednav.bench.bad_inputs import PLAN, plan
    from pednav.core.feature_sets import read_ogr

    paths = [plan(tmp_path, PLAN, name=name) for name in ("PlanEG", "Plan1OG")]
    res = run_alg("importplan", {"INPUT": paths, "OUTPUT_SCENES": str(tmp_path / "scenes.gpkg"),
                                 "OUTPUT_PORTALS": str(tmp_path / "portals.gpkg")})
    scenes = read_ogr(res["OUTPUT_SCENES"])
    kinds = sorted((f.attributes["kind"], str(f.attributes["level"])) for f in scenes)
    assert kinds == [("corridor", "0"), ("corridor", "1"), ("room", "0"), ("room", "1"), ("stairs", "0"),
                     ("stairs", "1")]

    with pytest.raises(QgsProcessingException, match=r"layer 'plan' names no storey .*give LEVEL or LEVEL_FIELD"):
        run_alg("importplan", {"INPUT": [plan(tmp_path, PLAN, name="plan")], "OUTPUT_SCENES": "memory:",
                               "OUTPUT_PORTALS": "memory:"})


@pytest.mark.slow
def test_pdr_logs_the_oxford_ground_truth_step_count(run_alg, data_dir, tmp_path):
    from qgis.core import QgsProcessingFeedback

    class Log(QgsProcessingFeedback):
        infos = []

        def pushInfo(self, info):
            self.infos.append(info)

    res = run_alg("pdr", {"TRACE": str(data_dir / "oxford-step-counter-validation" / "user1_hand_1506421989895.csv"),
                          "OUTPUT_STEPS": str(tmp_path / "s.gpkg"), "OUTPUT_TRACK": str(tmp_path / "t.gpkg")}, Log())
    assert res["STEP_COUNT"] == 328
    assert "ground-truth step count 326: 328 steps detected, +0.61 %" in Log.infos


def test_role_map_star_and_a_map_without_doors(run_alg, tmp_path):
    """The Microsoft mall's shape: a floor typed 'floor', a shop with no type. ROLE_MAP 'floor=hall;*=obstacle'
    cuts the shop out of the floor (one hall, no portal), and that map without doors builds a centerline graph."""
    from osgeo import ogr

    from pednav.bench.bad_inputs import polygon_wkt, write_layer
    from pednav.core.feature_sets import read_ogr

    mall = write_layer(tmp_path / "mall.gpkg", ogr.wkbPolygon, "EPSG:32632", [("type", str)],
                       [(polygon_wkt([(0, 0), (40, 0), (40, 20), (0, 20)]), {"type": "floor"}),
                        (polygon_wkt([(10, 5), (20, 5), (20, 15), (10, 15)]), {})])
    res = run_alg("importplan", {"INPUT": [mall], "TYPE_FIELD": "type", "ROLE_MAP": "floor=hall;*=obstacle",
                                 "LEVEL": 0, "OUTPUT_SCENES": str(tmp_path / "scenes.gpkg"),
                                 "OUTPUT_PORTALS": str(tmp_path / "portals.gpkg")})
    scenes = read_ogr(res["OUTPUT_SCENES"])
    assert [f.attributes["kind"] for f in scenes] == ["hall"]
    assert scenes.features[0].geometry.area == pytest.approx(800 - 100, rel=1e-6)
    graph = run_alg("buildcenterlinegraph", {"SCENES": res["OUTPUT_SCENES"], "PORTALS": res["OUTPUT_PORTALS"],
                                             "OUTPUT_NODES": str(tmp_path / "nodes.gpkg"),
                                             "OUTPUT_EDGES": str(tmp_path / "edges.gpkg")})
    assert len(read_ogr(graph["OUTPUT_EDGES"])) > 0
