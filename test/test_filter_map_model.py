"""The replay's default with walkable polygons: the "map" model (surface particles with the graph as a prior).

Constructed cases: a corridor whose graph was drawn 5 m beside it (the graph filter must follow the edges; the map
model stays between the walls), the model switch, the prior's likelihood and the outputs of the map model (every
per-step field, finite); the recovery of the surface filter and the map model (a PDR heading error that jumps, a
cloud confidently in the wrong corridor with GNSS fixes)."""

from dataclasses import replace

import numpy as np
import pytest
import shapely
from shapely.geometry import LineString

from pednav.core.errors import InputError
from pednav.core.filter.common import GnssObservations
from pednav.core.filter.graph_arrays import GraphArrays
from pednav.core.filter.params import FilterParams
from pednav.core.filter.surface_filter import GraphPrior, SurfaceParticleFilter, walkable_by_level
from pednav.core.filter.synthetic import graph_from_lines, walk
from pednav.core.replay import PER_STEP_FIELDS, ReplayConfig, run_replay
from pednav.core.traces.model import Reference

X0, Y0 = 500000.0, 5930000.0
UTM = "EPSG:32632"


def corridor_case(offset):
    """An L-shaped corridor 2 m wide (60 m east, then 30 m north) whose graph was drawn ``offset`` m to the side of
    it (outside its walls); the walker goes along its middle with a heading bias of 6° and a scale of 1.08."""
    path = [(X0, Y0), (X0 + 60, Y0), (X0 + 60, Y0 + 30)]
    corridor = LineString(path).buffer(1.0, cap_style="flat", join_style="mitre")
    g = graph_from_lines([[(X0, Y0 - offset), (X0 + 60 + offset, Y0 - offset)],
                          [(X0 + 60 + offset, Y0 - offset), (X0 + 60 + offset, Y0 + 30)]], crs=UTM)
    steps, truth, _ = walk(path, scale=1.08, heading_bias=np.radians(6), heading_noise=np.radians(2),
                           rng=np.random.default_rng(4))
    ref = Reference(t=steps.t, x=truth[:, 0], y=truth[:, 1], level=np.zeros(len(truth)), crs=UTM)
    return g, steps, ref, {0.0: corridor}, path[0]


def replay(case, **config):
    g, steps, ref, walkable, start = case
    config = {"model": "auto", **config}
    return run_replay(None, g, ReplayConfig(particles=1000, seed=2, **config), reference=ref, start=start,
                      start_sigma=1.5, steps=steps, walkable=walkable)


@pytest.fixture(scope="module")
def hall():
    return corridor_case(5.0)


def test_a_graph_drawn_off_the_corridor_does_not_pull_the_map_model_off_it(hall):
    """The map model ("auto" with WALKABLE) stays in the corridor whose graph edges were drawn 5 m beside it (the
    walls decide where the particles may go; beyond ~2σ of the graph its prior is the same floor for all of them);
    the graph filter can only be on the edges, 5 m off."""
    default = replay(hall)
    graph = replay(hall, model="graph")
    assert graph.stats["graph"]["mean"] > 4.0
    assert default.stats["graph"]["mean"] < 1.6
    assert default.stats["graph"]["mean"] <= min(default.stats["surface"]["mean"], default.stats["pdr"]["mean"]) + 0.2


def test_the_map_model_gives_every_per_step_field(hall):
    r = replay(hall)
    n = len(r.t)
    for name in PER_STEP_FIELDS:
        assert r.filtered[name].shape == (n,)
        assert np.isfinite(r.filtered[name]).all(), name
    assert r.cloud_xy.shape == (n, 200, 2) and r.cloud_w.shape == (n, 200)
    assert np.isfinite(r.cloud_xy).all() and np.isfinite(r.cloud_w).all()
    assert (r.filtered["hypotheses"] >= 1).all()
    assert set(np.unique(r.filtered["edge"])) <= set(hall[0].edge_id.tolist())  # the edge nearest to the estimate
    a = replay(hall)
    np.testing.assert_array_equal(a.filtered["x"], r.filtered["x"])  # same seed, same run


def test_graph_prior_likelihood():
    g = graph_from_lines([[(X0, Y0), (X0 + 20, Y0)]], crs=UTM)
    prior = GraphPrior(GraphArrays.of(g), sigma=1.0, floor=0.1)
    ll = prior.log_likelihood(np.array([X0 + 10, X0 + 10, X0 + 10]), np.array([Y0, Y0 + 1.5, Y0 + 50.0]), 0.0)
    assert ll[0] == pytest.approx(0.0, abs=0.3)  # the nearest cell centre is ≤ 0.71 m from the point
    assert ll[2] == pytest.approx(np.log(0.1), abs=1e-6)  # far off: the floor
    assert ll[0] > ll[1] > ll[2]
    assert (prior.log_likelihood(np.array([X0]), np.array([Y0]), 3.0) == 0).all()  # no graph on level 3: flat


def test_model_choice_and_its_errors(hall):
    g, steps, ref, walkable, start = hall
    auto = ReplayConfig()  # the default: the map model with WALKABLE, else the graph filter
    assert auto.model == "auto" and auto.filter_model(True) == "map" and auto.filter_model(False) == "graph"
    assert ReplayConfig(model="graph").filter_model(True) == "graph"
    with pytest.raises(InputError, match="walkable"):
        run_replay(None, g, ReplayConfig(particles=100, model="map"), start=start, steps=steps)
    with pytest.raises(InputError, match=r"model='surface' is out of range \(expected one of auto, graph, map\)"):
        ReplayConfig(model="surface")
    no_walkable = run_replay(None, g, ReplayConfig(particles=300, seed=1), reference=ref, start=start, steps=steps)
    assert no_walkable.surface is None and np.isfinite(no_walkable.stats["graph"]["mean"])


def test_the_map_model_starts_with_the_stated_start_uncertainty(hall):
    """START_SIGMA (or a GNSS fix's accuracy) sets the map model's start scatter, as it does the graph filter's."""
    g, steps, ref, walkable, start = hall

    def first_spread(sigma):
        r = run_replay(None, g, ReplayConfig(particles=1000, seed=2, model="map"), start=start, start_sigma=sigma,
                       steps=steps, walkable=walkable)
        return float(r.filtered["spread"][0]), float(r.surface["spread"][0])

    narrow, wide = first_spread(0.5), first_spread(6.0)
    assert wide[0] > 2.5 * narrow[0] and wide[1] > 2.5 * narrow[1]


def straight_corridors(*offsets):
    """Corridors 2 m wide and 80 m long running east at these northern offsets (m), one walkable level, and PDR steps
    along the first one (true heading east, 2° noise) with their true positions."""
    lines = [LineString([(X0, Y0 + dy), (X0 + 80, Y0 + dy)]) for dy in offsets]
    walkable = walkable_by_level({0.0: shapely.union_all([ln.buffer(1.0, cap_style="flat") for ln in lines])}, UTM)
    steps, truth, _ = walk(list(lines[0].coords), heading_noise=np.radians(2), rng=np.random.default_rng(3))
    return walkable, steps, truth


@pytest.mark.parametrize("with_prior, max_error", [(False, 4.5), (True, 7.5)], ids=["surface filter", "map model"])
def test_a_heading_error_that_jumps_does_not_collapse_the_step_scale(with_prior, max_error):
    """After 40 steps the PDR heading turns 25° off (a magnetic disturbance), beyond what the cloud's heading offsets
    γ hold.  The walls kill the particles drifting into them, and the shortest steps drift least: without fresh
    motion parameters (augmented MCL on k and γ) the walls select small k and the cloud lags along the corridor
    (before: mean error after the jump over seeds 1-5 8.1 m for the surface filter, k down to 0.70; 10.6 m for the
    map model, whose graph prior selects small k too, k down to 0.64; now 2.8 and 6.0 m)."""
    walkable, steps, truth = straight_corridors(0.0)
    jump = 40
    steps = replace(steps, heading=np.mod(steps.heading + np.radians(25.0) * (np.arange(len(steps)) >= jump),
                                          2 * np.pi))
    prior = GraphPrior(GraphArrays.of(graph_from_lines([[(X0, Y0), (X0 + 80, Y0)]], crs=UTM)), 1.0, 0.1) \
        if with_prior else None
    errors, scales = [], []
    for seed in range(1, 6):
        r = SurfaceParticleFilter(walkable, FilterParams(), 1000, np.random.default_rng(seed), prior=prior).run(
            steps, (X0, Y0), 0.0)
        errors.append(np.hypot(r["x"] - truth[:, 0], r["y"] - truth[:, 1])[jump:].mean())
        scales.append(r["k"][-1])
    assert np.mean(errors) < max_error, errors
    assert min(scales) > 0.88, scales


def test_a_confidently_wrong_cloud_recovers_at_the_gnss_fixes():
    """The start is stated in the parallel corridor 20 m north of the walker: the walls never kill the cloud there.
    GNSS fixes (σ 4 m, every other step from step 40) on the true corridor make its step evidence fall; the cloud is
    lost (geometric mean over ``lost_window`` below ``lost_likelihood``) and re-spread at the fix (before: the fixes
    only re-weighted a cloud 20 m off, 19.3 m error to the end)."""
    walkable, steps, truth = straight_corridors(0.0, 20.0)
    at = np.arange(40, len(steps), 2)
    m = len(at)
    gnss = GnssObservations(t=steps.t[at], x=truth[at, 0], y=truth[at, 1], sigma=np.full(m, 4.0),
                            accepted=np.ones(m, bool), indicators=np.full(m, "accuracy", dtype=object),
                            reason=np.full(m, "", dtype=object))
    for seed in (1, 2):
        r = SurfaceParticleFilter(walkable, FilterParams(), 1000, np.random.default_rng(seed)).run(
            steps, (X0, Y0 + 20), 0.0, gnss=gnss, start_sigma=1.0)
        error = np.hypot(r["x"] - truth[:, 0], r["y"] - truth[:, 1])
        assert error[:40].mean() > 15.0  # in the wrong corridor until the fixes come
        assert error[-40:].mean() < 2.0 and r["recovered"][40:].sum() >= 1


def test_doors_the_walkable_polygons_leave_closed_are_opened_at_the_graph_nodes():
    """Two rooms with a 0.3 m wall between them, as OSM rooms are drawn: their union has no door, so every particle
    following the walker through it crossed a wall (the sample campus walks: 7 doors each; map model 4.1 / 5.0 m
    before, 1.3 / 1.5 m after).  The graph's node in the door opens it (a disc of DOOR_RADIUS), and the map model
    and the surface filter follow the walker from one room into the other."""
    rooms = [shapely.box(X0, Y0 - 2, X0 + 10, Y0 + 2), shapely.box(X0 + 10.3, Y0 - 2, X0 + 20, Y0 + 2)]
    door = (X0 + 10.15, Y0)
    g = graph_from_lines([[(X0 + 2, Y0), door], [door, (X0 + 18, Y0)]], crs=UTM)
    path = [(X0 + 1, Y0), (X0 + 19, Y0)]
    steps, truth, _ = walk(path, heading_noise=np.radians(2), rng=np.random.default_rng(5))
    ref = Reference(t=steps.t, x=truth[:, 0], y=truth[:, 1], level=np.zeros(len(truth)), crs=UTM)
    closed = walkable_by_level({0.0: shapely.union_all(rooms)}, UTM)[0.0]
    opened = walkable_by_level({0.0: shapely.union_all(rooms)}, UTM, (g.node_xy, g.node_level))[0.0]
    x0, y0, x1, y1 = np.array([X0 + 9.8]), np.array([Y0]), np.array([X0 + 10.5]), np.array([Y0])
    assert closed.crossing(x0, y0, x1, y1)[0] and not opened.crossing(x0, y0, x1, y1)[0]
    r = run_replay(None, g, ReplayConfig(particles=500, seed=1), reference=ref, start=path[0], start_sigma=0.5,
                   steps=steps, walkable={0.0: shapely.union_all(rooms)})
    assert r.filtered["recovered"].sum() == 0 and r.surface["recovered"].sum() == 0
    assert r.stats["graph"]["mean"] < 1.0 and r.stats["surface"]["mean"] < 1.0



def test_a_good_pdr_along_a_wall_does_not_teach_the_cloud_a_heading_offset():
    """An exact PDR (scale 1, no bias, 2° noise) walked 0.5 m from the north
    wall of a hall 10 m wide: the wall cuts the start cloud, and among heading offsets γ ~ U(−30°, 30°) it kills
    those steering north, so γ̂ learnt 10–20° from the wall alone and the surface filter ended 4.3 m off (seeds 1–4,
    max |γ̂| 12.5° on average; PDR only 0.06 m).  γ now starts from the PDR's stated heading uncertainty: γ̂ stays
    within a few degrees, the surface filter 2.7 m (the wall still cuts the cloud's position)."""
    hall = shapely.box(X0 - 1, Y0 - 9.5, X0 + 61, Y0 + 0.5)
    g = graph_from_lines([[(X0, Y0 - 4.5), (X0 + 60, Y0 - 4.5)]], crs=UTM)
    offsets, surface = [], []
    for seed in range(1, 5):
        steps, truth, _ = walk([(X0, Y0), (X0 + 60, Y0)], heading_noise=np.radians(2),
                               rng=np.random.default_rng(seed))
        ref = Reference(t=steps.t, x=truth[:, 0], y=truth[:, 1], level=np.zeros(len(truth)), crs=UTM)
        r = run_replay(None, g, ReplayConfig(particles=1000, seed=seed), reference=ref, start=(X0, Y0),
                       start_sigma=1.5, steps=steps, walkable={0.0: hall})
        offsets.append(np.degrees(np.abs(r.filtered["heading_offset"])).max())
        surface.append(r.stats["surface"]["mean"])
    assert np.mean(offsets) < 6.0 and max(offsets) < 10.0, offsets
    assert np.mean(surface) < 3.5, surface
