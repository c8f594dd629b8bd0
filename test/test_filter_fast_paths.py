"""The optimised pieces of the graph filter against the model they implement: the ragged branch choice
samples the heading branch model's probabilities exactly, the systematic resampling is the textbook one."""

import numpy as np
import pytest

from pednav.core.filter.common import systematic_resample
from pednav.core.filter.graph_arrays import GraphArrays
from pednav.core.filter.graph_filter import GraphParticleFilter
from pednav.core.filter.params import FilterParams
from pednav.core.filter.synthetic import graph_from_lines

X0, Y0 = 500000.0, 5930000.0
AZIMUTHS = [0.0, 10.0, 75.0, 180.0, 250.0, 345.0]  # degrees, clockwise from north, leaving the centre
SIGMAS = [15.0, 10.0, 15.0, 15.0, 10.0, 15.0]  # σθ of each branch


def star(kinds=None, levels=None, azimuths=AZIMUTHS, sigmas=SIGMAS, lengths=None):
    """Branches (default: six of 20 m) leaving the centre node, each with its own heading σ."""
    lengths = lengths or [20.0] * len(azimuths)
    lines = [[(X0, Y0), (X0 + d * np.sin(np.radians(a)), Y0 + d * np.cos(np.radians(a)))]
             for a, d in zip(azimuths, lengths)]
    g = graph_from_lines(lines, kinds=kinds, levels=levels)
    g.edge_sigma_heading = np.array(sigmas)
    return GraphArrays.from_navgraph(g)


def aimed(ga, n, seed, aim_deg=5.0, sigma_pdr_deg=3.0):
    """A filter of ``n`` particles without misalignment or heading offset, aiming at ``aim_deg`` (σ_PDR)."""
    flt = GraphParticleFilter(ga, FilterParams(), n, np.random.default_rng(seed))
    flt.beta = np.zeros(n, dtype=np.float32)
    flt.gamma = np.zeros(n, dtype=np.float32)
    flt._aim = (np.radians(aim_deg), np.radians(sigma_pdr_deg) ** 2)
    return flt


def choices(ga, aim_deg, sigma_pdr_deg, arrival, n=200_000, seed=4, use_levels=False, target=0.0):
    """Branches (edge index) taken at the centre by n particles arriving on branch ``arrival``."""
    flt = aimed(ga, n, seed, aim_deg, sigma_pdr_deg)
    flt.target = np.full(n, target, dtype=np.float32)
    flt.use_levels = use_levels
    centre = int(ga.segments.a[0])
    end = 2 * arrival  # end A of the arrival branch is the centre
    seg = flt._choose(np.full(n, centre), np.full(n, end), np.arange(n), guided=True)
    return np.bincount(ga.segments.edge_row[seg], minlength=len(ga.segments.edge_id)) / n


def expected(aim_deg, sigma_pdr_deg, arrival, factor=None, azimuths=AZIMUTHS, sigmas=SIGMAS):
    r = (aim_deg - np.array(azimuths) + 180.0) % 360.0 - 180.0
    w = np.exp(-0.5 * r ** 2 / (np.array(sigmas) ** 2 + sigma_pdr_deg ** 2))
    w[arrival] = 0.0
    if factor is not None:
        w *= factor
    return w / w.sum()


def assert_close(freq, p, n=200_000):
    tol = 4.5 * np.sqrt(p * (1 - p) / n) + 1e-9
    assert np.all(np.abs(freq - p) <= tol), (freq, p)


def test_branch_choice_follows_the_heading_model_exactly():
    ga = star()
    for aim, sigma_pdr, arrival in [(5.0, 3.0, 3), (350.0, 12.0, 1), (120.0, 25.0, 2), (200.0, 0.0, 0)]:
        assert_close(choices(ga, aim, sigma_pdr, arrival), expected(aim, sigma_pdr, arrival))


def test_overlapping_branches_are_drawn_as_bundles_with_the_same_probabilities():
    # three branches leave along 10° (one bundle of three segments), two along 250°: the arrival on one of
    # the 10° ones leaves two there; each segment keeps its own probability
    azimuths, sigmas = [0.0, 10.0, 10.0, 10.0, 250.0, 250.0], [15.0, 10.0, 10.0, 10.0, 12.0, 12.0]
    ga = star(azimuths=azimuths, sigmas=sigmas, lengths=[20.0, 20.0, 25.0, 30.0, 20.0, 35.0])
    assert ga.bundles.degree[int(ga.segments.a[0])] == 3
    for aim, sigma_pdr, arrival in [(5.0, 3.0, 2), (300.0, 30.0, 4), (10.0, 0.0, 0)]:
        freq = choices(ga, aim, sigma_pdr, arrival)
        assert freq[arrival] == 0.0
        assert_close(freq, expected(aim, sigma_pdr, arrival, azimuths=azimuths, sigmas=sigmas))


def test_a_heading_far_from_every_branch_is_shared_exactly_between_the_least_bad_ones():
    # σθ 2°: the two branches 52.5° off (75° and 180°) have likelihoods ~1e-150, below float32's range, and the
    # others are ~1e-300 times less likely still: the exact model sends half the particles down each of the two
    ga = star()
    ga.bundles.leave_var[:, 1] = -2.0 * np.radians(2.0) ** 2
    assert_close(choices(ga, 127.5, 0.0, 0), np.r_[0.0, 0.0, 0.5, 0.5, 0.0, 0.0])


def test_particles_far_from_every_branch_keep_their_share_beside_particles_that_fit():
    # particles alternate between an aim on branch 1 (likelihood 1) and one 52.5° from branches 2 and 3 (all
    # likelihoods far below float32's range): the first kind must not swallow the second's draw in the
    # cumulated sum over all particles
    ga = star()
    ga.bundles.leave_var[:, 1] = -2.0 * np.radians(2.0) ** 2
    n = 100_000
    flt = GraphParticleFilter(ga, FilterParams(), n, np.random.default_rng(5))
    flt.beta = np.where(np.arange(n) % 2 == 0, np.radians(-10.0), np.radians(-127.5)).astype(np.float32)
    flt.gamma = np.zeros(n, dtype=np.float32)
    flt.use_levels = False
    flt._aim = (0.0, 0.0)
    seg = flt._choose(np.full(n, int(ga.segments.a[0])), np.full(n, 0), np.arange(n), guided=True)  # arriving on 0
    assert (ga.segments.edge_row[seg[0::2]] == 1).all()
    assert_close(np.bincount(ga.segments.edge_row[seg[1::2]], minlength=6) / (n // 2),
                 np.r_[0.0, 0.0, 0.5, 0.5, 0.0, 0.0], n // 2)


def test_a_dead_end_among_branching_particles_bounces_only_its_own():
    # particles at the centre (five ways on) and at the far end of branch 0 (arrival on its only segment: no way
    # on) are drawn together: the dead end gives −1, the others keep the heading model's probabilities
    ga = star()
    n = 100_000
    flt = aimed(ga, n, seed=6)
    dead = np.arange(n) % 4 == 0
    node = np.where(dead, int(ga.segments.b[0]), int(ga.segments.a[0]))
    end = np.where(dead, 1, 2 * 3)  # end B of branch 0 / end A of branch 3
    seg = flt._choose_weighted(node, end, np.arange(n), guided=True, vertical=False)
    assert (seg[dead] == -1).all()
    assert_close(np.bincount(ga.segments.edge_row[seg[~dead]], minlength=6) / (~dead).sum(), expected(5.0, 3.0, 3),
                 int((~dead).sum()))


class ExtremeUniforms:
    """A generator stand-in whose uniforms are all ``u`` (the ends of float32's [0, 1) range)."""

    def __init__(self, u):
        self.u = u

    def random(self, size, dtype=np.float64):
        return np.full(size, self.u, dtype=dtype)


@pytest.mark.parametrize("u", [0.0, 1.0 - 2.0 ** -24])
def test_extreme_uniforms_still_draw_a_way_on(u):
    # arriving at the centre on branch 0, whose bundle holds only the arrival segment (log weight −∞): the
    # Gumbel keys of the other ways on must stay finite (no −∞ for U = 0, no NaN beside the −∞ for U near 1),
    # so every particle takes a way on
    ga = star()
    n = 8
    flt = aimed(ga, n, seed=7)
    flt.rng = ExtremeUniforms(u)
    seg = flt._choose_weighted(np.full(n, int(ga.segments.a[0])), np.full(n, 0), np.arange(n), guided=True,
                               vertical=False)
    assert (seg >= 0).all() and (ga.segments.edge_row[seg] != 0).all()


@pytest.mark.parametrize("target, away", [(1.0, [4]), (2.0, [4]), (0.0, [1, 4]), (-1.0, [1]), (0.5, [4])])
def test_stairs_away_from_the_barometric_level_are_less_likely(target, away):
    # branch 1 climbs to level 1, branch 4 goes down to level −1: a flight is away from the target level unless
    # it ends strictly nearer to it than the centre (level 0) is
    ga = star(kinds=["corridor", "stairs", "corridor", "corridor", "stairs", "corridor"],
              levels=[0.0, (0.0, 1.0), 0.0, 0.0, (0.0, -1.0), 0.0])
    factor = np.ones(6)
    factor[away] = FilterParams().vertical_wrong_weight
    freq = choices(ga, 200.0, 20.0, 3, use_levels=True, target=target)
    assert_close(freq, expected(200.0, 20.0, 3, factor))


def test_systematic_resample_is_the_textbook_definition():
    rng = np.random.default_rng(2)
    for n in (1, 7, 1000):
        w = rng.random(n) ** 6
        w[rng.random(n) < 0.3] = 0.0
        w[0] += 1e-3
        w /= w.sum()
        keep = systematic_resample(w, np.random.default_rng(n))
        r = np.random.default_rng(n).random()
        cum = np.cumsum(w)
        cum[-1] = 1.0
        reference = np.minimum(np.searchsorted(cum, (r + np.arange(n)) / n, side="right"), n - 1)
        np.testing.assert_array_equal(keep, reference)
        assert (w[keep] > 0).all()
