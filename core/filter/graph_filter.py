"""The particle filter on the navigation graph (thesis §V.3, E. 116–131).

Particle state ``[seg, Dp, δ, k, α, β, γ, ω]``: straight segment of the graph
(see :mod:`.graph_arrays`), abscissa on it from end A, travel direction δ
(+1 = A→B), step-length scale k, step-detection correction α, misalignment β,
heading offset γ of the magnetometer (addition), log weight.  Everything is
vectorised over particles; the only Python loops are over steps and over the
few node-overrun passes of one step.  Each particle also carries the level
the barometer says it should be on (its start level plus the level changes
seen since), so an unknown start level is never a problem.

Speed (bench/particle_filter.py): the per-particle state is float32 (abscissae, δ, k, β, γ, levels and the
log weights, renormalised at every step), positions are computed relative to the graph's ``origin``, and
node crossings are handled on the overrunning particles only.
"""

from typing import NamedTuple

import numpy as np
from scipy.spatial import cKDTree

from ..errors import InputError
from ..log import get_logger
from ..progress import no_progress
from .common import (
    GAUSS16,
    StepRecorder,
    count_hypotheses,
    normalise_log,
    random_fields,
    sigma_heading_pdr,
    snap_level_change,
    systematic_resample,
)
from .graph_arrays import PLACE_CELL

LOG = get_logger("filter")
MAX_PASSES = 64  # node transitions per particle and step (a step never crosses more in a real graph)
F32 = np.float32
TINY32 = np.finfo(F32).tiny  # float32's smallest normal number
STATE = ("seg", "dp", "delta", "k", "alpha", "beta", "gamma", "target")
CARRIED = ("seg", "dp", "delta", "k", "gamma", "target")  # α and β are redrawn before their next use
TWO_PI = 2.0 * np.pi


class GraphParticleFilter:
    """Particles on a :class:`~pednav.core.filter.graph_arrays.GraphArrays`."""

    def __init__(self, arrays, params, n_particles, rng):
        if n_particles < 1:
            raise InputError(f"the number of particles must be ≥ 1 (got {n_particles})", field="PARTICLES")
        self.g = arrays
        self.p = params
        self.n = int(n_particles)
        # SFC64, seeded from ``rng``: same seed, same run; its raw bits come twice as fast as PCG64's
        self.rng = np.random.Generator(np.random.SFC64(rng.integers(0, 2 ** 63)))
        alpha_cum = np.cumsum(np.asarray(params.alpha_probs, dtype=float) / np.sum(params.alpha_probs))
        # thresholds on the 16-bit random fields (see propagate)
        self._uturn16 = params.p_uturn * 65536.0
        self._alpha16 = alpha_cum[:2] * 65536.0
        beta_max = np.radians(params.beta_max_deg)
        self._beta_span = F32(2.0 * beta_max / 65536.0)
        self._beta_low = F32(-beta_max + beta_max / 65536.0)
        self.use_levels = True
        self._has_vertical = bool(arrays.segments.vertical.any())
        self._aim = None
        self._arange = np.arange(0)
        self.n_edges = int(arrays.segments.edge_row.max()) + 1
        self.edge_ids = np.zeros(self.n_edges, dtype=np.int64)
        self.edge_ids[arrays.segments.edge_row] = arrays.segments.edge_id
        self._level_mids = ((arrays.levels[1:] + arrays.levels[:-1]) / 2.0).astype(np.float32)
        with np.errstate(divide="ignore"):  # a weight of 0 forbids the way: log 0 = −∞
            self._log_wrong_weight = F32(np.log(params.vertical_wrong_weight))
        # shifted log weight below which a weight divided by the sum (≤ Np) would be denormal (see _normalise)
        self._log_flush = F32(np.log(TINY32) + np.log(self.n) + 1.0)
        self.conn = arrays.connectors  # cached on the graph arrays: built once per graph, not per run
        self._log_vanish = np.log(params.vanish_likelihood) if params.vanish_likelihood > 0 else -np.inf
        self._prior_logw = None  # the log weights before the last update (see recover)

    # ----------------------------------------------------------- init / reset
    def nearest_distance(self, x, y, level=np.nan):
        dist, _ = self.g.project(x, y)
        if np.isfinite(level):
            on = self.g.segments_on_level(level)
            if on.any():
                dist = dist[on]
        return float(np.min(dist))

    def _draw_places(self, x, y, sigma, radius, level, m):
        """(segments, abscissae) of ``m`` positions drawn from N((x, y), σ² + σp²) (σ = ∞: uniform; σp: the graph's
        own position uncertainty, how far from an edge people walk) restricted to the walkable graph within
        ``radius`` (on ``level`` if finite), each place counted once however many segments pass there
        (:attr:`GraphArrays.places`), then spread over the segments passing there; None when no place is in
        reach."""
        pl = self.g.places
        cells = pl.near(x, y, radius, level)
        if cells.size == 0:
            return None
        with np.errstate(divide="ignore"):  # a cell of zero length (a lift shaft) gets log 0 = −∞
            logw = np.log(pl.length[cells])
        if np.isfinite(sigma):  # a cell's walker is within σp of its edges: N(cell; start, σ² + σp²)
            var = sigma * sigma + pl.sigma_pos[cells] ** 2
            logw -= ((pl.xy[cells, 0] - x) ** 2 + (pl.xy[cells, 1] - y) ** 2) / (2.0 * var) + np.log(var)
        if not np.isfinite(logw.max()):
            return None
        cum = np.cumsum(np.exp(logw - logw.max()))
        # systematic draw of m cells (one uniform; the draws come out in cell order, any order will do)
        pick = np.searchsorted(cum, (self.rng.random() + np.arange(m)) * (cum[-1] / m), side="right")
        cell = cells[np.minimum(pick, cells.size - 1)]
        first = pl.entry_ptr[cell]
        entry = first + (self.rng.random(m) * (pl.entry_ptr[cell + 1] - first)).astype(np.int64)
        lo = pl.entry_lo[entry]
        return pl.entry_seg[entry], lo + self.rng.random(m) * (pl.entry_hi[entry] - lo)

    def _place(self, x, y, radius, level, idx, sigma=np.inf):
        """Put the particles ``idx`` on the graph, drawn from the start density (see :meth:`_draw_places`);
        False when no edge is in reach."""
        m = len(idx)
        drawn = self._draw_places(x, y, sigma, radius, level, m)
        if drawn is None:
            return False
        seg, dp = drawn
        self.seg[idx] = seg
        self.dp[idx] = dp
        self.delta[idx] = np.where(self.rng.random(m) < 0.5, -1.0, 1.0)  # E. 117
        self.target[idx] = level if np.isfinite(level) else self._snap_level(self.g.level_at(seg, dp))
        return True

    def _no_edge_error(self, x, y, radius, level):
        """InputError for a start with no edge within ``radius`` (naming the level of the nearest when the
        start's level has none in reach)."""
        where = f" on level {level:g}" if np.isfinite(level) else ""
        dist, dp = self.g.project(x, y)
        nearest = int(np.argmin(dist))
        if np.isfinite(level) and dist[nearest] <= radius:
            other = float(self._snap_level(self.g.level_at(np.array([nearest]), dp[nearest:nearest + 1]))[0])
            return InputError(f"no graph edge within {radius:g} m of the start ({x:.1f}, {y:.1f}) on level "
                              f"{level:g}: the nearest edge is on level {other:g}, the start is on level {level:g}: "
                              "set START_LEVEL or check the trace's levels", field="START_LEVEL")
        return InputError(f"no graph edge within {radius:g} m of the start ({x:.1f}, {y:.1f}){where}: "
                          f"the nearest is {self.nearest_distance(x, y, level):.1f} m away "
                          "(check the start point, the graph and their CRS, or raise init_radius)")

    def initialise(self, x, y, level=np.nan, start_sigma=None):
        """Initialisation around (x, y) (§V.3.1): positions from N((x, y), σ² + σp²) on the walkable graph within
        max(init_radius, 3σ), each place counted once (σ = ``start_sigma``, default ``init_sigma``; see
        :meth:`_draw_places`); InputError when no edge is near."""
        n, p = self.n, self.p
        sigma = p.init_sigma if start_sigma is None else float(start_sigma)
        if not sigma > 0:
            raise InputError(f"the start's σ must be > 0 m (got {start_sigma!r})", field="start_sigma")
        self.seg = np.zeros(n, dtype=np.int64)
        self.dp = np.zeros(n, dtype=F32)
        self.delta = np.ones(n, dtype=F32)
        self.target = np.zeros(n, dtype=F32)
        radius = max(p.init_radius, 3.0 * sigma)
        if not self._place(x, y, radius, level, np.arange(n), sigma):
            raise self._no_edge_error(x, y, radius, level)
        self.k = np.clip(1.0 + p.sigma_k_init * self.rng.standard_normal(n), p.k_min, p.k_max).astype(F32)  # E. 120
        self.alpha = np.ones(n, dtype=F32)
        self.beta = np.zeros(n, dtype=F32)
        self.gamma = (np.radians(p.heading_offset_deg) * (2.0 * self.rng.random(n) - 1.0)).astype(F32)
        self._gamma_bound = np.radians(p.heading_offset_deg)  # ≥ max |γ| (see propagate)
        self.logw = np.full(n, -np.log(n), dtype=F32)

    def _resample_to_uniform(self, w=None, names=STATE):
        """Systematic resampling of the ``names`` state arrays (weights ``w``, default: the current ones); returns
        the indices of the particles kept."""
        if w is None:
            w, _ = normalise_log(self.logw)
        keep = systematic_resample(w, self.rng)
        for name in names:
            setattr(self, name, getattr(self, name).take(keep))
        self.logw = np.full(self.n, -np.log(self.n), dtype=F32)
        return keep

    def reset_at(self, x, y, radius, level=np.nan, keep_consistent=False):
        """Re-initialise every particle around (x, y), keeping the k and γ statistics (POI reset, recovery).

        The new positions are uniform over the walkable graph within ``radius`` (:meth:`_draw_places`: each place
        once, however many segments pass there).  With ``keep_consistent`` (POI resets): the particles already
        within ``radius`` of (x, y) on ``level`` hold a weight share m; the new cloud is a share m resampled from
        them (the observation's indicator likelihood: they keep their direction and abscissa) and 1 − m drawn
        afresh around (x, y)."""
        if keep_consistent:
            px, py, lv, _ = self._positions()
            inside = np.hypot(px - (x - self.g.origin[0]), py - (y - self.g.origin[1])) <= radius
            if np.isfinite(level):
                inside &= np.abs(lv - level) < 0.5
            w, _ = normalise_log(self.logw)
            mass = float(w[inside].sum())
            if mass > 0:
                self._resample_to_uniform(np.where(inside, w, 0.0) / mass)
                fresh = np.flatnonzero(self.rng.random(self.n) >= mass)
                if fresh.size:
                    self._place(x, y, radius, level, fresh)
                return True
        self._resample_to_uniform()
        saved = (self.seg.copy(), self.dp.copy(), self.delta.copy(), self.target.copy())
        if not self._place(x, y, radius, level, np.arange(self.n)):
            self.seg, self.dp, self.delta, self.target = saved
            return False
        return True

    # ------------------------------------------------------------ propagation
    def _snap_level(self, level):
        """Nearest graph level of each value."""
        if self.g.levels.size == 0:
            return np.asarray(level, dtype=float)
        return self.g.levels[self.g.level_index(level)]

    def apply_level_change(self, change, ride=False):
        """Move every particle's barometric target level by ``change`` levels, snapped onto the graph's
        levels in that direction (floor numbering of the graph need not match the barometer's count).  At a lift
        ``ride`` the heading offset re-opens: γ ← γ + U(−x, x), x = ``heading_offset_lift_deg`` (a steel cabin and
        another floor's field change the compass offset: on HCU Zero2four the PDR heading is 14° off on 4OG, 20° on
        1OG, where γ, a 0.5° per step random walk, stayed within ±3°).  Not at stairs: the cloud is then spread over
        a landing's fan of edges, where a wide γ lets it follow edges up to x off (the reason γ starts at 0;
        docs/filter.md, "Error budget")."""
        if change == 0:
            return
        self.target = snap_level_change(self.target, change, self.g.levels).astype(F32)
        spread = np.radians(self.p.heading_offset_lift_deg)
        if ride and spread > 0:
            self.gamma = (self.gamma + spread * (2.0 * self.rng.random(self.n) - 1.0)).astype(F32)
            self._gamma_bound += spread  # see propagate

    def _ramp(self, size):
        """0, 1, …, size − 1 (a view of a cached arange)."""
        if self._arange.size < size:
            self._arange = np.arange(max(size, 2 * self._arange.size))
        return self._arange[:size]

    def _choose(self, node, end, idx, guided):
        """Next segment at ``node`` for particles ``idx`` arriving through segment end ``end`` (2·segment +
        at_b; None: no arrival segment); −1 for a dead end (the caller bounces back).

        With ``branch_proposal="uniform"`` (Figure 80): uniform among the other incident segments.
        With ``"heading"`` (default, addition, ``guided``): in proportion to the heading likelihood of
        leaving along each (the walker follows its heading at junctions), drawn in the log domain (see
        :meth:`_choose_weighted`), so that a heading fitting no way on still picks the least bad ones
        exactly.  Under the uniform model every node crossing costs the particle the mean branch likelihood
        (1/3 at a crossroads), which favours particles that cross fewer nodes: k drifts low on dense graphs
        (the divergence of k on meshes the thesis reports, §VI.2.2.2.3).  Either way stairs/lift segments
        leading away from the barometric target level are ``vertical_wrong_weight`` times as likely."""
        g = self.g
        if not guided:
            weighted = np.zeros(len(node), dtype=bool)
        elif end is None:
            weighted = g.nodes.degree[node] > 1
        else:
            weighted = g.ends.branching[end]  # more than one way on past the arrival segment
        if g.has_oneway:  # a one-way segment's wrong end: the weighted draw refuses that way on
            weighted = weighted | g.nodes.oneway[node]
        vertical = False  # whether the barometric weighting applies to any of the nodes
        if self.use_levels and self._has_vertical:
            at_vertical = g.nodes.vertical[node]
            vertical = bool(at_vertical.any())
            weighted = weighted | at_vertical
        if weighted.all():  # the usual case at the ends of chains
            return self._choose_weighted(node, end, idx, guided, vertical)
        cur_slot = np.full(len(node), -1) if end is None else g.ends.slot[end]
        others = g.nodes.degree[node] - (cur_slot >= 0)
        heavy = weighted.nonzero()[0]
        out = np.empty(len(node), dtype=np.int64)
        if heavy.size:
            out[heavy] = self._choose_weighted(node[heavy], None if end is None else end[heavy], idx[heavy], guided,
                                               vertical)
        if heavy.size < len(node):  # uniform among the other segments: draw a slot, skip the arrival slot
            plain = (~weighted).nonzero()[0]
            nd, cs, k = node[plain], cur_slot[plain], others[plain]
            j = np.zeros(plain.size, dtype=np.int64)
            if (k > 1).any():  # (under the heading model a plain node has at most one way on)
                j = np.floor(self.rng.random(plain.size) * k).astype(np.int64)
            j += (cs >= 0) & (j >= cs)
            adj = g.adjacency
            out[plain] = np.where(k > 0, adj.indices[np.minimum(adj.indptr[nd] + j, len(adj.indices) - 1)], -1)
        return out

    def _choose_weighted(self, node, end, idx, guided, vertical):
        """:meth:`_choose` with per-candidate weights, over the ragged list of the nodes' *bundles* of alike
        leaving segments (:class:`~.graph_arrays.Bundles`; flat arrays: cost ∝ the bundles, not particles × max
        degree).  A bundle is drawn ∝ its weight × its members (less the arrival segment) by the Gumbel-max
        trick (:meth:`_gumbel_pick`: exact, in the log domain, so a heading fitting no way on still draws among
        the least bad ones), then a member uniformly.  ``vertical``: whether the barometric weighting applies to
        any of the nodes."""
        g = self.g
        owner, offs, ends, pos, logw, arrival_entry = self._bundle_entries(node, end)
        if guided:
            logw += self._heading_log_weights(idx, owner, pos)
        if vertical:  # stairs/lift bundles leading away from the particle's barometric target level
            toward = self.target[idx].take(owner)
            toward *= g.bundles.level_dir.take(pos)
            np.add(logw, self._log_wrong_weight, out=logw, where=toward <= g.bundles.away_below.take(pos))
        pick, top = self._gumbel_pick(logw, owner, offs, ends)
        bundle = pos.take(pick)
        count = g.bundles.count.take(bundle)
        if end is not None:
            at_arrival = pick == arrival_entry
            count -= at_arrival
        j = (self.rng.random(len(node)) * count).astype(np.int64)  # uniform in [0, members): the member's rank
        if end is not None:  # skip the arrival segment's rank in its bundle
            own = at_arrival.nonzero()[0]
            j[own] += j[own] >= g.ends.rank[end[own]]
        return np.where(top > -np.inf, g.bundles.members[np.minimum(g.bundles.start.take(bundle) + j,
                                                                   len(g.bundles.members) - 1)], -1)

    def _bundle_entries(self, node, end):
        """The flat (particle, bundle) entries of the nodes' bundles: (owner: the particle's rank, offs and ends:
        each particle's first and past-the-last entry, pos: the bundle ids, logw: log of the members that are a
        way on, arrival_entry: each particle's entry of its arrival bundle, None without ``end``)."""
        g = self.g
        deg = g.bundles.degree[node]  # ≥ 1: a node is reached through one of its segments
        ends = np.cumsum(deg)
        offs = ends - deg
        total = int(ends[-1])
        owner = np.zeros(total, dtype=np.int64)  # a cumulated sum of start flags (cheaper than np.repeat)
        owner[offs[1:]] = 1
        np.cumsum(owner, out=owner)
        pos = (g.bundles.ptr[node] - offs).take(owner)
        pos += self._ramp(total)  # bundle ids
        logw = g.bundles.log_count.take(pos)
        arrival_entry = None
        if end is not None:  # the arrival segment is not a way on: one member less in its bundle
            arrival = g.ends.bundle[end]  # (−1 for a self-loop's end B: the loop stays a way on)
            arrival_entry = offs + arrival  # (for −1, an entry of the previous particle: never picked for this one)
            slot = arrival_entry[arrival >= 0]
            logw[slot] = g.bundles.log_count_less1.take(pos.take(slot))
        if g.has_oneway:  # nobody enters an escalator / moving walkway against its motion (a dead end: turn back)
            logw[g.bundles.against.take(pos)] = -np.inf
        return owner, offs, ends, pos, logw, arrival_entry

    def _heading_log_weights(self, idx, owner, pos):
        """Log heading likelihood −r²/(2(σθ² + σ²)) of leaving along each bundle entry, r the bundle's leaving
        azimuth minus the particle's aim θ_PDR − β − γ (E. 126 at the node)."""
        g = self.g
        heading, sigma2 = self._aim
        aim = F32(heading) - self.beta[idx]
        aim -= self.gamma[idx]
        np.mod(aim, F32(TWO_PI), out=aim)
        leave_var = g.bundles.leave_var.take(pos, axis=0)  # [0, 2π), −2σθ²
        w = aim.take(owner)
        w -= leave_var[:, 0]  # in (−2π, 2π)
        np.abs(w, out=w)
        np.minimum(w, F32(TWO_PI) - w, out=w)  # |residual| wrapped to [0, π]
        w *= w
        w /= leave_var[:, 1] - F32(2.0 * sigma2)
        return w

    def _gumbel_pick(self, logw, owner, offs, ends):
        """(entry drawn per particle ∝ exp(logw) among its entries, its key's maximum: −∞ for a dead end) by the
        Gumbel-max trick: argmax of log weight + Gumbel noise (no cumulated sum, no search)."""
        total = len(logw)
        # Gumbel noise −log(−log U), U in [0, 1 − 2⁻²⁴] (never 1: no NaN key beside a −∞ log weight), raised to
        # float32's tiniest normal (U = 0 would give the key −∞: a particle's only way on would look a dead end)
        gumbel = self.rng.random(total, dtype=F32)
        np.maximum(gumbel, TINY32, out=gumbel)
        np.log(gumbel, out=gumbel)
        np.negative(gumbel, out=gumbel)
        np.log(gumbel, out=gumbel)
        key = logw - gumbel
        top = np.maximum.reduceat(key, offs)
        pick = np.flatnonzero(key == top.take(owner))
        if pick.size != len(offs):  # a dead end (every key −∞) or a tie: the first maximum of each particle
            first = np.full(len(offs), total)
            np.minimum.at(first, owner.take(pick), pick)
            pick = np.minimum(first, ends - 1)
        return pick, top

    def _transitions(self, du):
        """Carry every particle whose DU left its segment along its chain of through nodes and over the
        branching nodes at the chain ends (remainder carried, repeated; see :class:`~.graph_arrays.Chains`)."""
        g = self.g
        idx = ((du < 0.0) | (du > g.segments.length32.take(self.seg))).nonzero()[0]
        if idx.size == 0:
            self.dp = du
            return
        guided = self._aim is not None
        s = self.seg[idx]
        u = du[idx].astype(np.float64)
        fwd = g.chains.forward[s]
        ls = g.segments.length[s]
        along = np.where(fwd, u, ls - u)  # abscissa along the chain's direction, beyond [0, ls]
        up = along > ls  # travelling towards the chain's hi end
        pos = g.chains.position[s]  # position in chain order, sought from here at the end
        where = g.chains.start[pos] + along  # global abscissa on the chain
        chain = g.chains.of_segment[s]
        past_hi = where > g.chains.hi[chain]
        active = (past_hi | (where < g.chains.lo[chain])).nonzero()[0]  # particles leaving their chain
        c, past_hi = chain[active], past_hi[active]
        rest = np.where(past_hi, where[active] - g.chains.hi[c], g.chains.lo[c] - where[active])  # past its end
        end = 2 * c + past_hi
        for _ in range(MAX_PASSES):
            if active.size == 0:
                break
            node, arrival = g.chains.node[end], g.chains.arrival[end]
            new = self._choose(node, arrival, idx[active], guided)
            new = np.where(new < 0, arrival // 2, new)  # dead end: turn back on the same segment
            entering_up = (g.segments.a[new] == node) == g.chains.forward[new]  # entered at its chain's lo end
            c = g.chains.of_segment[new]
            chain[active] = c
            up[active] = entering_up
            pos[active] = g.chains.position[new]
            where[active] = np.where(entering_up, g.chains.lo[c] + rest, g.chains.hi[c] - rest)
            span = g.chains.length[c]
            again = (rest > span).nonzero()[0]  # past the far end of the chain entered too
            active, c, entering_up = active[again], c[again], entering_up[again]
            rest = rest[again] - span[again]
            end = 2 * c + entering_up
        else:  # a step crossing more than MAX_PASSES branching nodes: stop at the last one
            c = chain[active]
            where[active] = np.minimum(np.maximum(where[active], g.chains.lo[c]), g.chains.hi[c])
        # locate every moved particle on its chain, walking from the segment it entered it by (a step crosses
        # a few through nodes: cheaper than a binary search over all chains)
        todo = np.arange(idx.size)
        while todo.size:
            p, at = pos[todo], where[todo]
            below, above = at < g.chains.start[p], at > g.chains.top[p]
            moving = (below | above).nonzero()[0]
            todo = todo[moving]
            pos[todo] += above[moving].view(np.int8) - below[moving].view(np.int8)
        new = g.chains.segments[pos]
        off = where - g.chains.start[pos]
        f = g.chains.forward[new]
        ln = g.segments.length[new]
        self.seg[idx] = new
        du[idx] = np.minimum(np.maximum(np.where(f, off, ln - off), 0.0), ln)
        self.delta[idx] = np.where(f == up, F32(1.0), F32(-1.0))
        self.dp = du

    def propagate(self, step_length, heading=None, sigma_pdr=0.0):
        """One detected step (§V.3.2): U-turn, β, k, α, DU (E. 124), node transitions, γ walk.

        ``heading`` (θ_PDR of the step) guides the branch choices (see :meth:`_choose`).  Random numbers:
        one call for the step (:func:`.common.random_fields`)."""
        p, n = self.p, self.n
        self._aim = (heading, sigma_pdr ** 2) if heading is not None and p.branch_proposal == "heading" else None
        f = random_fields(self.rng, n)
        np.negative(self.delta, out=self.delta, where=f[0] < self._uturn16)
        if self.g.has_oneway:  # on an escalator / moving walkway one moves its way (placed, turned back or reset)
            way = self.g.segments.oneway.take(self.seg)
            np.copyto(self.delta, way, where=way != 0)
        beta = np.multiply(f[1], self._beta_span, dtype=F32)  # E. 118: U(−βmax, βmax)
        beta += self._beta_low
        self.beta = beta
        alpha = (f[2] >= self._alpha16[0]).astype(F32)  # E. 123
        alpha += f[2] >= self._alpha16[1]
        self.alpha = alpha
        gauss = GAUSS16.take(f[3:])  # k, n_G and γ noise (one 256 KB table: it stays in cache)
        k = gauss[0]  # E. 121–122
        k *= F32(p.sigma_k_walk)
        k += self.k
        np.maximum(k, F32(p.k_min), out=k)
        np.minimum(k, F32(p.k_max), out=k)
        self.k = k
        du = gauss[1]  # E. 124: DU = k·s·δ·α + n_G + Dp
        du *= F32(p.graph_noise)
        du += self.dp
        move = k * F32(step_length)
        move *= self.delta
        move *= self.alpha
        du += move
        self._transitions(du)
        if p.heading_offset_walk_deg > 0:
            gamma = gauss[2]
            gamma *= F32(np.radians(p.heading_offset_walk_deg))
            gamma += self.gamma
            # keep γ in [−π, π): |γ| is bounded by its initial bound plus the largest increment of each step,
            # so the arrays need looking at only once that bound passes π (after thousands of steps)
            self._gamma_bound += float(GAUSS16[-1]) * np.radians(p.heading_offset_walk_deg)
            if self._gamma_bound > np.pi:
                gamma = (np.mod(gamma + np.pi, TWO_PI) - np.pi).astype(F32)
                self._gamma_bound = float(np.abs(gamma).max())
            self.gamma = gamma

    def transfer_vertically(self, x, y, level):
        """Particles on another level than their barometric target, near a stairs/lift node of their
        level that leads to the target, go through it (the walker stood in a lift: no step moved them).
        ``x``, ``y``: positions relative to the graph's ``origin``."""
        g = self.g
        conn = self.conn
        if conn.node.size == 0 or g.levels.size == 0:
            return 0
        wrong = (np.abs(level - self.target) > self.p.level_deadzone).nonzero()[0]
        if wrong.size == 0:
            return 0
        # (connector, particle) pairs within the radius (k-d trees: the dense particles × connectors matrix
        # costs tens of ms when the whole cloud is off-level after a lift ride)
        radius = self.p.vertical_transfer_radius
        pxy = np.column_stack([x[wrong], y[wrong]]).astype(float)
        pairs = conn.tree.sparse_distance_matrix(cKDTree(pxy), radius * (1 + 1e-9) + 1e-9,
                                                       output_type="ndarray")
        ci, pi = pairs["i"].astype(np.int64), pairs["j"].astype(np.int64)
        tli = np.searchsorted(g.levels, self.target[wrong]).clip(0, len(g.levels) - 1)
        dest = conn.reach[ci, tli[pi]]  # node reached on the target level
        d = np.hypot(pxy[pi, 0] - conn.xy[ci, 0], pxy[pi, 1] - conn.xy[ci, 1])
        keep = (np.abs(conn.level[ci] - level[wrong][pi]) < 0.5) & (dest >= 0) & (d <= radius)
        if not keep.any():
            return 0
        ci, pi, d, dest = ci[keep], pi[keep], d[keep], dest[keep]
        order = np.lexsort((ci, d, pi))  # per particle the nearest connector (ties: the first one)
        first = order[np.r_[True, pi[order][1:] != pi[order][:-1]]]
        moved = wrong[pi[first]]
        node = dest[first]
        new = self._choose(node, None, moved, guided=False)
        valid = new >= 0
        moved, node, new = moved[valid], node[valid], new[valid]
        from_a = g.segments.a[new] == node
        self.seg[moved] = new
        self.delta[moved] = np.where(from_a, 1.0, -1.0)
        self.dp[moved] = np.where(from_a, 0.0, g.segments.length32[new])
        return int(moved.size)

    # ----------------------------------------------------------------- update
    def log_likelihood(self, heading, sigma_pdr, x, y, level, rows, fix=None):
        """Heading (E. 126), GNSS (E. 129–130) and barometric-level log-likelihood of every particle
        (float32; ``x``, ``y``, ``level``, ``rows`` from :meth:`GraphArrays.local_positions`)."""
        # r = θ_PDR − θ_Id − β − γ with θ_Id = azimuth + (1 − δ)·π/2, the edge taken in direction δ
        r = self.delta * F32(np.pi / 2)
        r += F32(heading - np.pi / 2)
        r -= rows[:, 6]
        r -= self.beta
        r -= self.gamma
        turns = r * F32(1.0 / TWO_PI)
        np.rint(turns, out=turns)
        turns *= F32(TWO_PI)
        r -= turns  # wrapped to [−π, π]
        r *= r
        den = rows[:, 7] + F32(sigma_pdr ** 2)  # infinite variance in a lift shaft: no heading
        den *= F32(-2.0)
        r /= den
        if fix is not None:
            fx, fy, fs = fix
            dx = x - F32(fx - self.g.origin[0])
            dy = y - F32(fy - self.g.origin[1])
            dx *= dx
            dy *= dy
            dx += dy
            dx *= F32(-0.5 / (fs * fs))
            r += dx
        if self.use_levels:
            excess = level - self.target
            np.abs(excess, out=excess)
            excess -= F32(self.p.level_deadzone)
            np.maximum(excess, F32(0.0), out=excess)
            excess *= excess
            excess *= F32(-0.5 / self.p.level_sigma ** 2)
            r += excess
        return r

    def _normalise(self, ll):
        """Add ``ll`` to the log weights and normalise: (weights summing to 1, log Σ ω·L).  float32 is
        enough: the log weights are renormalised at every step (the largest is then about −ln Np).

        The weights below float32's normal range once divided by the sum (under e^−87 / Np of the largest) are
        set to 0, as a CPU's flush-to-zero mode does: arithmetic on denormal floats is 10–50× slower, and a
        few hundred of them made each dot product of the step's estimates 8× slower."""
        logw = self.logw + ll
        top = float(logw.max())
        logw -= F32(top)
        w = np.exp(logw)
        w *= logw >= self._log_flush  # flush to zero the weights that would end up denormal
        total = float(w.sum(dtype=np.float64))
        w /= F32(total)
        logw -= F32(np.log(total))
        self.logw = logw
        return w, top + np.log(total)

    # -------------------------------------------------------------- estimates
    def estimate(self, w, x, y, level):
        """Weighted estimates of one step (see :class:`~pednav.core.filter.common.StepRecords`); ``x``, ``y``
        relative to the origin."""
        g = self.g
        ox, oy = g.origin
        xy = x.base[:2] if x.base is not None and x.base is y.base else np.stack([x, y])  # (2, n)
        mean = xy @ w
        mx, my = float(mean[0]), float(mean[1])
        d = xy - mean.astype(F32)[:, None]
        d *= d
        spread = float(np.sqrt(max(float((d @ w).sum()), 0.0)))
        rows = g.segments.edge_row.take(self.seg)
        mass = np.bincount(rows, weights=w, minlength=self.n_edges)
        best = int(np.argmax(mass))
        on_best = xy @ np.multiply(w, rows == best, dtype=F32)
        bx, by = on_best / max(float(mass[best]), 1e-30)
        if len(g.levels) > 1:  # mass above each boundary between levels → mass per level
            above = np.concatenate([[1.0], (level > self._level_mids[:, None]) @ w, [0.0]])
            lvl = float(g.levels[int(np.argmax(above[:-1] - above[1:]))])
        else:
            lvl = float(g.levels[0]) if g.levels.size else 0.0
        # mass of α = 0, 1, 2 from its first two moments (two dot products; a bincount costs 6×)
        m1 = float(w @ self.alpha)
        m2 = float(w @ np.square(self.alpha))
        alpha_mass = (1.0 - 1.5 * m1 + 0.5 * m2, 2.0 * m1 - m2, 0.5 * (m2 - m1))
        return {"x": mx + ox, "y": my + oy, "spread": spread, "best_x": float(bx) + ox, "best_y": float(by) + oy,
                "edge": int(self.edge_ids[best]), "level": lvl, "k": float(w @ self.k),
                "beta": float(w @ self.beta),
                "heading_offset": float(w @ self.gamma),  # γ is kept in [−π, π) and stays far from ±π
                "alpha": alpha_mass.index(max(alpha_mass))}

    # -------------------------------------------------------------------- run
    def _positions(self):
        return self.g.local_positions(self.seg, self.dp)

    def _inject(self, share, w, resampled, estimate):
        """Augmented MCL (Thrun et al., Probabilistic Robotics §8.3.5): replace a Binomial(Np, ``share``) number of
        particles by positions drawn uniformly on the graph within ``recovery_radius`` of the ``estimate`` (each
        place once; after a resampling, so that every particle weighs 1/Np; k and γ stay the replaced particle's).
        Returns (particles injected, resampled)."""
        count = int(self.rng.binomial(self.n, min(share, 1.0))) if share > 0 else 0
        if count == 0:
            return 0, resampled
        if not resampled:
            self._resample_to_uniform(w, CARRIED)
        idx = self.rng.choice(self.n, count, replace=False)
        if not self._place(estimate["x"], estimate["y"], self.p.recovery_radius, estimate["level"], idx):
            return 0, True
        return count, True

    def _respread(self, estimate):
        """Re-draw a Binomial(Np, ``respread_share``) number of particles uniformly on the graph within
        ``recovery_radius`` of the ``estimate``, holding ``respread_mass`` of the weight together (the others keep
        their relative weights): alternatives the resampler killed come back at a small cost to the estimate, and
        grow when the walk separates them from the cloud (a corridor end, a turn).  Returns their number."""
        p = self.p
        count = int(self.rng.binomial(self.n, p.respread_share)) if p.respread_mass > 0 else 0
        if count == 0:
            return 0
        idx = self.rng.choice(self.n, count, replace=False)
        w, _ = normalise_log(self.logw.astype(float))
        rest = 1.0 - float(w[idx].sum())
        if rest <= 0 or not self._place(estimate["x"], estimate["y"], p.recovery_radius, estimate["level"], idx):
            return 0
        w *= (1.0 - p.respread_mass) / rest
        w[idx] = p.respread_mass / count
        with np.errstate(divide="ignore"):  # a flushed weight stays 0 (log −∞ is never drawn)
            self.logw = np.log(w).astype(F32)
        return count

    def run(self, steps, start_xy, start_level=np.nan, gnss=None, observer=None, cloud_size=200,
            progress=None, use_levels=None, start_sigma=None):
        """Filter every step of ``steps`` from ``start_xy`` (σ ``start_sigma``, default ``init_sigma``);
        returns :class:`~pednav.core.filter.common.StepRecords` fields.

        ``gnss`` is a :class:`~pednav.core.filter.common.GnssObservations` in the graph CRS;
        ``observer`` follows :class:`~pednav.core.filter.observations.Observer`.

        Per step: :meth:`predict`, :meth:`apply_observations` (POI resets), :meth:`update`, :meth:`recover`
        when the :class:`EvidenceMonitor` says the cloud is lost, :meth:`estimate`, :meth:`resample`,
        :meth:`augment` (augmented MCL injection and the periodic light re-spread: a cloud that is confidently
        wrong, good likelihood in a parallel corridor, holds the alternative as a small hypothesis, which takes
        the mass when the walk separates the two), and the :class:`StepRecorder`."""
        progress = progress or no_progress
        inputs = self._step_inputs(steps, use_levels)
        n_steps = len(inputs.t)
        fix_at = gnss.at_steps(inputs.t) if gnss is not None else np.full(n_steps, -1)
        self.initialise(float(start_xy[0]), float(start_xy[1]), start_level, start_sigma)
        recorder = StepRecorder(n_steps, self.n, cloud_size, self.g.origin)
        monitor = EvidenceMonitor(self.p)
        last = {"x": float(start_xy[0]), "y": float(start_xy[1]), "level": start_level}
        for i in range(n_steps):
            sig = sigma_heading_pdr(inputs.t[i], inputs.t[0], inputs.sigma1, inputs.sigma_max)
            pos = self.predict(inputs.length[i], inputs.heading[i], sig, inputs.level_change[i], inputs.ride[i])
            n_obs, pos = self.apply_observations(observer, i, inputs.t[i], pos)
            fi = int(fix_at[i])
            fix = (gnss.x[fi], gnss.y[fi], gnss.sigma[fi]) if fi >= 0 else None
            w, log_evidence, best = self.update(inputs.heading[i], sig, pos, fix)
            recovered = monitor.lost(log_evidence, best)
            if recovered:
                w, pos = self.recover(last, inputs.level_change[i], inputs.heading[i], sig, fix)
            neff = float(1.0 / (w @ w))
            est = self.estimate(w, *pos[:3])
            recorder.record_cloud(i, pos[0], pos[1], w)
            hypotheses = count_hypotheses(pos[0], pos[1], self.g.level_index(pos[2]) if self.use_levels else 0, w)
            resampled = self.resample(w, neff)
            injected, resampled = self.augment(monitor.injection_share(recovered), w, resampled, est, i)
            recorder.record(i, likelihood=float(np.exp(log_evidence)), neff=neff, resampled=resampled,
                            recovered=recovered, observations=n_obs, gnss_fix=fi, hypotheses=hypotheses,
                            injected=injected, **est)
            last = est
            progress((i + 1) / n_steps)
        return recorder.fields()

    def _step_inputs(self, steps, use_levels):
        """The checked per-step inputs of a run (:class:`StepInputs`); sets :attr:`use_levels` (default: whether
        the steps carry a barometer)."""
        if len(steps) == 0:
            raise InputError("the trace has no detected step: nothing to filter")
        heading = np.asarray(steps.heading, dtype=float)
        if not np.isfinite(heading).all():
            raise InputError(f"{int((~np.isfinite(heading)).sum())} step heading(s) are not finite",
                             field="heading")
        level_change = np.nan_to_num(np.asarray(steps.level_change, dtype=float), nan=0.0)
        has_baro = np.isfinite(np.asarray(steps.height, dtype=float)).any() or np.any(level_change != 0)
        self.use_levels = has_baro if use_levels is None else bool(use_levels)
        p = self.p
        sigma1 = steps.sigma_heading if p.sigma_heading_drift_deg < 0 else np.radians(p.sigma_heading_drift_deg)
        t = np.asarray(steps.t, dtype=float)
        ride = np.zeros(len(t), dtype=bool)  # a segment's change goes to the first step at or after its half-way
        for seg in steps.meta.get("vertical_segments", ()):  # (core.pdr.vertical.level_changes_at_steps)
            if seg.get("mode") == "elevator" and "t_change" in seg:
                ride[min(int(np.searchsorted(t, seg["t_change"])), len(t) - 1)] = True
        return StepInputs(t, np.nan_to_num(np.asarray(steps.length, dtype=float), nan=0.0), heading, level_change,
                          sigma1, np.radians(p.sigma_heading_max_deg), ride & (level_change != 0))

    # ------------------------------------------------------------ the steps of run
    def predict(self, step_length, heading, sigma_pdr, level_change, ride=False):
        """Propagation of one step (§V.3.2, E. 117–124; :meth:`propagate`), then the barometric level change
        (each particle's target level moves by ``level_change`` levels; a lift ``ride``: see
        :meth:`follow_level_change`) and the transfer through stairs/lifts of the particles off their target level
        (:meth:`transfer_vertically`).  Returns the positions (x, y, level, rows) of
        :meth:`GraphArrays.local_positions`."""
        self.propagate(step_length, heading, sigma_pdr)
        pos = self._positions()
        if self.use_levels:
            w, _ = normalise_log(self.logw) if ride else (None, None)
            self.apply_level_change(level_change, ride)
            if ride and self.follow_level_change(w, pos):
                pos = self._positions()
            if self.transfer_vertically(*pos[:3]):
                pos = self._positions()
        return pos

    def follow_level_change(self, w, pos):
        """A lift ride (a level change the PDR classed "elevator") as an observation (its indicator likelihood, as
        a ``keep_consistent`` POI reset): the walker stood in a lift that reaches the new level.  The cloud is
        resampled by ``w`` (its k and γ statistics kept); the particles then within ``level_deadzone`` +
        ``level_sigma`` of their new target level stay, the others (a share 1 − m of the weight) go to the
        target-level ends of the stairs/lifts that reach it, each end drawn in proportion to N(end; μ, s² + 1 m²),
        μ and s the cloud's mean and spread (positions ``pos`` before the ride): the walker rode the lift next to
        where the cloud was, not one that a tail of the cloud could reach (``transfer_vertically`` takes a
        particle through any stairs/lift within ``vertical_transfer_radius``).  Returns whether it moved any
        particle."""
        ends = self._level_change_ends(w, pos)
        if ends is None:
            return False
        level = pos[2].take(self._resample_to_uniform(w))
        fresh = np.flatnonzero(np.abs(level - self.target) > self.p.level_deadzone + self.p.level_sigma)
        if fresh.size == 0:
            return True
        node, p = ends
        at = node[np.minimum(np.searchsorted(np.cumsum(p), self.rng.random(fresh.size) * p.sum(), side="right"),
                             len(node) - 1)]
        new = self._choose(at, None, fresh, guided=False)
        ok = new >= 0
        fresh, at, new = fresh[ok], at[ok], new[ok]
        from_a = self.g.segments.a[new] == at
        self.seg[fresh] = new
        self.delta[fresh] = np.where(from_a, 1.0, -1.0)
        self.dp[fresh] = np.where(from_a, 0.0, self.g.segments.length32[new])
        return True

    def _level_change_ends(self, w, pos):
        """(nodes, weights) of the stairs/lift ends on the cloud's new target level (the nodes some stairs/lift
        reaches there), each weighted by N(node; μ, s² + 1 m²), μ and s the cloud's mean and spread (of ``pos``);
        None when none is within 3 s + ``recovery_radius`` of μ."""
        conn, g = self.conn, self.g
        if conn.node.size == 0 or g.levels.size == 0:
            return None
        x, y, _, _ = pos
        mx, my = float(w @ x), float(w @ y)
        var = float(w @ ((x - mx) ** 2 + (y - my) ** 2)) + 1.0
        node = np.unique(conn.reach[:, g.level_index(np.array([float(w @ self.target)]))[0]])
        node = node[node >= 0]
        d2 = ((g.nodes.xy[node] - g.origin - (mx, my)) ** 2).sum(axis=1)
        near = d2 <= (3.0 * np.sqrt(var) + self.p.recovery_radius) ** 2
        if not near.any():
            return None
        return node[near], np.exp(-0.5 * (d2[near] - d2[near].min()) / var)

    def apply_observations(self, observer, step, t, pos):
        """Position observations of ``observer`` at this step (POI resets, §V.3.5): each one re-initialises the
        particles around it (:meth:`reset_at`, with the observer's ``keep_consistent``).  Returns (observations
        applied, positions)."""
        if observer is None:
            return 0, pos
        x, y, lv, _ = pos
        w, _ = normalise_log(self.logw)
        level = float(self._snap_level(np.array([w @ lv]))[0])
        xy = (float(w @ x) + self.g.origin[0], float(w @ y) + self.g.origin[1])
        keep = bool(observer.keep_consistent)
        applied = 0
        for ob in observer.observe(step, float(t), xy, level) or ():
            measure = getattr(ob, "apply_to", None)  # a measurement (a turn's corners: core/motion/detection.py)
            if measure is not None:
                applied += bool(measure(self))
            elif self.reset_at(ob.x, ob.y, ob.radius, ob.level, keep):
                applied += 1
            else:
                LOG.info("step %d: observation %s has no graph edge within %.1f m; ignored", step, ob.source, ob.radius)
        return applied, (self._positions() if applied else pos)

    def update(self, heading, sigma_pdr, pos, fix=None):
        """Weight update by the step's observations (§V.3.3): ω ← ω·L with L the product of the heading
        likelihood (E. 126), the GNSS likelihood of ``fix`` (E. 129–130) and the barometric level likelihood
        (:meth:`log_likelihood`), normalised.  Returns (weights, log Σ ω·L, the largest log L)."""
        ll = self.log_likelihood(heading, sigma_pdr, *pos, fix)
        self._prior_logw = self.logw  # the weights before the update, for recover
        w, log_evidence = self._normalise(ll)
        return w, log_evidence, float(ll.max())

    def recover(self, last, level_change, heading, sigma_pdr, fix=None):
        """Recovery of a lost cloud (§V.3.4; the weights vanished or the evidence stayed low, see
        :class:`EvidenceMonitor`): the update is undone, every particle re-spread on the graph within
        ``recovery_radius`` of the ``last`` estimate (on its level moved by this step's ``level_change``, so that
        a lift ride is not lost; the nearest edge's distance when none is in reach) and updated again (with
        uniform weights if the likelihood vanishes there too).  Returns (weights, positions)."""
        self.logw = self._prior_logw
        radius = self.p.recovery_radius
        level = last["level"]
        if self.use_levels and np.isfinite(level) and level_change != 0:
            level = float(snap_level_change(np.array([level]), level_change, self.g.levels)[0])
        if not self.reset_at(last["x"], last["y"], radius, level):
            radius = self.nearest_distance(last["x"], last["y"], level) + PLACE_CELL
            self.reset_at(last["x"], last["y"], radius, level)
        pos = self._positions()
        ll = self.log_likelihood(heading, sigma_pdr, *pos, fix)
        if ll.max() < self._log_vanish:
            ll = np.zeros(self.n, dtype=F32)
        w, _ = self._normalise(ll)
        return w, pos

    def resample(self, w, neff):
        """Systematic resampling when N_eff = 1 / Σ ω² < ``resample_threshold``·Np (§V.3.4, E. 131); returns
        whether it resampled."""
        resampled = neff < self.p.resample_threshold * self.n
        if resampled:
            self._resample_to_uniform(w, CARRIED)
        return resampled

    def augment(self, share, w, resampled, estimate, step):
        """Augmented MCL (Probabilistic Robotics §8.3.5): a Binomial(Np, ``share``) number of particles injected
        around the ``estimate`` (:meth:`_inject`), and every ``respread_every`` steps the light re-spread
        (:meth:`_respread`).  Returns (particles injected or re-spread, resampled)."""
        injected, resampled = self._inject(share, w, resampled, estimate)
        if (step + 1) % max(int(self.p.respread_every), 1) == 0:
            injected += self._respread(estimate)
        return injected, resampled


class StepInputs(NamedTuple):
    """The per-step inputs of :meth:`GraphParticleFilter.run`: times (s), step lengths (m; NaN → 0), PDR headings
    (rad), level changes (NaN → 0), σθ_PDR(t1) (rad/√s) and its cap (rad), and which level changes are lift
    rides."""

    t: np.ndarray
    length: np.ndarray
    heading: np.ndarray
    level_change: np.ndarray
    sigma1: float
    sigma_max: float
    ride: np.ndarray  # bool: the step's level change is a lift ride (the PDR's "elevator" vertical segments)


class EvidenceMonitor:
    """The step evidence Σω·L of a run, watched for recovery (§V.3.4, and augmented MCL, Probabilistic Robotics
    §8.3.5): the cloud is lost when no particle's likelihood exceeds ``vanish_likelihood`` or when the geometric
    mean of the evidence over ``lost_window`` steps falls below ``lost_likelihood``; w_fast and w_slow are its
    short- and long-term averages (``recovery_fast``, ``recovery_slow``), and 1 − w_fast/w_slow the share of
    particles to inject."""

    def __init__(self, params):
        self.window = max(int(params.lost_window), 1)
        self.lost_log = np.log(params.lost_likelihood) if params.lost_likelihood > 0 else -np.inf
        self.vanish = np.log(params.vanish_likelihood) if params.vanish_likelihood > 0 else -np.inf
        self.fast, self.slow = params.recovery_fast, params.recovery_slow
        self.clear()

    def clear(self):
        self.history = []
        self.w_slow = self.w_fast = None

    def lost(self, log_evidence, best_log_likelihood):
        """Add a step (log Σ ω·L, the largest log L); whether the cloud is lost (the averages then restart)."""
        self.history.append(log_evidence)
        window = self.window
        lost = len(self.history) >= window and sum(self.history[-window:]) < window * self.lost_log
        evidence = float(np.exp(log_evidence))
        if self.w_slow is None:
            self.w_slow = self.w_fast = evidence
        self.w_slow += self.slow * (evidence - self.w_slow)
        self.w_fast += self.fast * (evidence - self.w_fast)
        if best_log_likelihood < self.vanish or lost:
            self.clear()
            return True
        return False

    def injection_share(self, recovered):
        """max(0, 1 − w_fast/w_slow), 0 on a step that recovered."""
        return 0.0 if recovered or self.w_slow <= 0 else 1.0 - self.w_fast / self.w_slow
