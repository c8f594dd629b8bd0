"""The particle filter on the navigation graph (thesis §V.3, E. 116–131).

Particle state ``[seg, Dp, δ, k, α, β, γ, ω]``: straight segment of the graph
(see :mod:`.graph_arrays`), abscissa on it from end A, travel direction δ
(+1 = A→B), step-length scale k, step-detection correction α, misalignment β,
heading offset γ of the magnetometer (addition), log weight.  Everything is
vectorised over particles; the only Python loops are over steps and over the
few node-overrun passes of one step.  Each particle also carries the level
the barometer says it should be on (its start level plus the level changes
seen since), so an unknown start level is never a problem.
"""

import networkx as nx
import numpy as np

from ..errors import InputError
from ..log import get_logger
from ..progress import no_progress
from .common import Draws16, StepRecords, normalise_log, sigma_heading_pdr, snap_level_change, systematic_resample

LOG = get_logger("filter")
MAX_PASSES = 64  # node transitions per particle and step (a step never crosses more in a real graph)


class GraphParticleFilter:
    """Particles on a :class:`~pednav.core.filter.graph_arrays.GraphArrays`."""

    def __init__(self, arrays, params, n_particles, rng):
        if n_particles < 1:
            raise InputError(f"the number of particles must be ≥ 1 (got {n_particles})", field="PARTICLES")
        self.g = arrays
        self.p = params.validate()
        self.n = int(n_particles)
        self.rng = rng
        self.draws = Draws16(rng)
        self.beta_max = np.radians(params.beta_max_deg)
        self.alpha_cum = np.cumsum(np.asarray(params.alpha_probs, dtype=float) / np.sum(params.alpha_probs))
        self.use_levels = True
        self._aim = None
        self.n_edges = int(arrays.edge_row.max()) + 1
        self.edge_ids = np.zeros(self.n_edges, dtype=np.int64)
        self.edge_ids[arrays.edge_row] = arrays.edge_id
        self._build_connectors()

    # ----------------------------------------------------------------- set-up
    def _build_connectors(self):
        """Nodes touching stairs/lift segments, and for each the node reached on every level."""
        g = self.g
        vert = np.flatnonzero(g.vertical)
        if vert.size == 0:
            self.conn_node = np.zeros(0, dtype=np.int64)
            self.conn_reach = np.zeros((0, len(g.levels)), dtype=np.int64)
            return
        vg = nx.Graph()
        vg.add_edges_from(zip(g.seg_a[vert].tolist(), g.seg_b[vert].tolist()))
        nodes = np.array(sorted(vg.nodes), dtype=np.int64)
        reach = np.full((len(nodes), len(g.levels)), -1, dtype=np.int64)
        row = {int(n): i for i, n in enumerate(nodes)}
        for comp in nx.connected_components(vg):  # few stairs/lifts: a Python loop at set-up only
            comp = np.array(sorted(comp), dtype=np.int64)
            for li, level in enumerate(g.levels):
                on = comp[np.abs(g.node_level[comp] - level) < 0.25]
                if on.size == 0:
                    continue
                for c in comp:
                    d = np.hypot(*(g.node_xy[on] - g.node_xy[c]).T)
                    reach[row[int(c)], li] = on[np.argmin(d)]
        self.conn_node = nodes
        self.conn_reach = reach

    # ----------------------------------------------------------- init / reset
    def candidates(self, x, y, radius, level=np.nan):
        """Segments within ``radius`` of (x, y) (on ``level`` if finite): (segments, abscissae, distances)."""
        dist, dp = self.g.project(x, y)
        mask = dist <= radius
        if np.isfinite(level):
            mask &= self.g.segments_on_level(level)
        idx = np.flatnonzero(mask)
        return idx, dp[idx], dist[idx]

    def nearest_distance(self, x, y, level=np.nan):
        dist, _ = self.g.project(x, y)
        if np.isfinite(level):
            on = self.g.segments_on_level(level)
            if on.any():
                dist = dist[on]
        return float(np.min(dist))

    def _place(self, x, y, radius, level, idx):
        """Put the particles ``idx`` on the graph around (x, y); False when no edge is in reach."""
        segs, dps, _ = self.candidates(x, y, radius, level)
        if segs.size == 0:
            return False
        m = len(idx)
        pick = np.arange(m) % segs.size  # spread equally over the map-matched positions (Figure 78)
        seg = segs[pick]
        dp = np.clip(dps[pick] + self.p.init_spread * self.rng.standard_normal(m), 0.0, self.g.length[seg])
        self.seg[idx] = seg
        self.dp[idx] = dp
        self.delta[idx] = np.where(self.rng.random(m) < 0.5, -1.0, 1.0)  # E. 117
        _, _, lv, _ = self.g.positions(seg, dp)
        self.target[idx] = level if np.isfinite(level) else self._snap_level(lv)
        return True

    def initialise(self, x, y, level=np.nan):
        """Map-matched initialisation around (x, y) (§V.3.1); InputError when no edge is near."""
        n, p = self.n, self.p
        self.seg = np.zeros(n, dtype=np.int64)
        self.dp = np.zeros(n)
        self.delta = np.ones(n)
        self.target = np.zeros(n)
        if not self._place(x, y, p.init_radius, level, np.arange(n)):
            where = f" on level {level:g}" if np.isfinite(level) else ""
            raise InputError(f"no graph edge within {p.init_radius:g} m of the start ({x:.1f}, {y:.1f}){where}: "
                             f"the nearest is {self.nearest_distance(x, y, level):.1f} m away "
                             "(check the start point, the graph and their CRS, or raise init_radius)")
        self.k = np.clip(1.0 + p.sigma_k_init * self.rng.standard_normal(n), p.k_min, p.k_max)  # E. 120
        self.alpha = np.ones(n, dtype=np.int64)
        self.beta = np.zeros(n)
        self.gamma = np.radians(p.heading_offset_deg) * (2.0 * self.rng.random(n) - 1.0)
        self.logw = np.full(n, -np.log(n))

    def _resample_to_uniform(self):
        w, _ = normalise_log(self.logw)
        keep = systematic_resample(w, self.rng)
        for name in ("seg", "dp", "delta", "k", "alpha", "beta", "gamma", "target"):
            setattr(self, name, getattr(self, name)[keep])
        self.logw = np.full(self.n, -np.log(self.n))

    def reset_at(self, x, y, radius, level=np.nan):
        """Re-initialise every particle around (x, y), keeping the k and γ statistics (POI reset, recovery)."""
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

    def apply_level_change(self, change):
        """Move every particle's barometric target level by ``change`` levels, snapped onto the graph's
        levels in that direction (floor numbering of the graph need not match the barometer's count)."""
        self.target = snap_level_change(self.target, change, self.g.levels)

    def _choose(self, node, cur, target, cur_slot, idx=None):
        """Next segment at ``node`` for particles ``idx`` arriving on ``cur`` (−1: dead end, bounce back).

        With ``branch_proposal="uniform"`` (Figure 80): uniform among the other incident segments.
        With ``"heading"`` (default, addition): in proportion to the heading likelihood of leaving
        along each (the walker follows its heading at junctions).  Under the uniform model every node
        crossing costs the particle the mean branch likelihood (1/3 at a crossroads), which favours
        particles that cross fewer nodes: k drifts low on dense graphs (the divergence of k on
        meshes the thesis reports, §VI.2.2.2.3).  Either way stairs/lift segments leading away from
        the barometric target level are ``vertical_wrong_weight`` times as likely.
        ``cur_slot``: position of ``cur`` in the node's adjacency slice (−1 when none)."""
        g = self.g
        others = g.indptr[node + 1] - g.indptr[node] - (cur_slot >= 0)
        weighted = g.node_vertical[node] if self.use_levels else np.zeros(len(node), dtype=bool)
        guided = self._aim is not None and idx is not None
        if guided:
            weighted = weighted | (others > 1)
        out = np.empty(len(node), dtype=np.int64)
        if weighted.any():
            sub = idx[weighted] if guided else None
            out[weighted] = self._choose_weighted(node[weighted], cur[weighted], target[weighted], sub)
        plain = ~weighted
        if plain.any():  # uniform among the other segments: draw a slot, skip the arrival slot
            nd, cs, k = node[plain], cur_slot[plain], others[plain]
            start = g.indptr[nd]
            j = np.floor(self.rng.random(nd.size) * k).astype(np.int64)
            j += (cs >= 0) & (j >= cs)
            out[plain] = np.where(k > 0, g.indices[np.minimum(start + j, len(g.indices) - 1)], -1)
        return out

    def _choose_weighted(self, node, cur, target, idx=None):
        """:meth:`_choose` with per-candidate weights, over the ragged list of the nodes' incident
        segments (flat arrays: cost ∝ the candidates, not particles × max degree)."""
        g = self.g
        start = g.indptr[node]
        deg = g.indptr[node + 1] - start  # ≥ 1: a node is reached through one of its segments
        m = len(node)
        offs = np.cumsum(deg) - deg
        owner = np.repeat(np.arange(m), deg)
        pos = start[owner] + (np.arange(owner.size) - offs[owner])
        cand = g.indices[pos]
        w = (cand != cur[owner]).astype(float)
        if self.use_levels and g.vertical.any():
            tg = target[owner]
            toward = np.abs(g.csr_far_level[pos] - tg) < np.abs(g.node_level[node][owner] - tg) - 1e-6
            w *= np.where(g.csr_vertical[pos] & ~toward, self.p.vertical_wrong_weight, 1.0)
        if idx is not None:  # heading model: leaving azimuth of each candidate vs the particle's aim
            heading, sigma2 = self._aim
            r = (heading + np.pi - self.beta[idx] - self.gamma[idx])[owner] - g.csr_leave[pos]
            r -= (2 * np.pi) * np.floor(r / (2 * np.pi))
            r -= np.pi
            guided = w * np.exp(-0.5 * r * r / (g.csr_var[pos] + sigma2))
            fits = np.add.reduceat(guided, offs) > 1e-300
            w = np.where(fits[owner], guided, w)  # no branch fits the heading: the uniform choice
        cum = np.cumsum(w)
        base = cum[offs] - w[offs]
        total = cum[offs + deg - 1] - base
        threshold = (base + self.rng.random(m) * (1.0 - 1e-12) * total)[owner]
        pick = np.minimum(offs + np.add.reduceat((cum <= threshold).astype(np.int64), offs), offs + deg - 1)
        return np.where(total > 0, cand[pick], -1)

    def _transitions(self, du):
        """Carry every particle whose DU left its segment over the nodes (remainder carried, repeated)."""
        g = self.g
        seg, delta = self.seg, self.delta
        idx = np.flatnonzero((du < 0.0) | (du > g.length[seg]))
        passes = 0
        while idx.size and passes < MAX_PASSES:
            s, u = seg[idx], du[idx]
            at_b = u > g.length[s]
            node = np.where(at_b, g.seg_b[s], g.seg_a[s])
            rem = np.where(at_b, u - g.length[s], -u)
            new = self._choose(node, s, self.target[idx], np.where(at_b, g.slot_b[s], g.slot_a[s]), idx)
            new = np.where(new < 0, s, new)  # dead end: turn back on the same segment
            from_a = g.seg_a[new] == node
            seg[idx] = new
            delta[idx] = np.where(from_a, 1.0, -1.0)
            du[idx] = np.where(from_a, rem, g.length[new] - rem)
            still = (du[idx] < 0.0) | (du[idx] > g.length[new])
            idx = idx[still]
            passes += 1
        if idx.size:
            du[idx] = np.clip(du[idx], 0.0, g.length[seg[idx]])
        self.dp = du

    def propagate(self, step_length, heading=None, sigma_pdr=0.0):
        """One detected step (§V.3.2): U-turn, β, k, α, DU (E. 124), node transitions, γ walk.

        ``heading`` (θ_PDR of the step) guides the branch choices (see :meth:`_choose`)."""
        p, n, d = self.p, self.n, self.draws
        self._aim = (heading, sigma_pdr ** 2) if heading is not None and p.branch_proposal == "heading" else None
        u, z = d.fields(n), d.fields(n)
        self.delta = np.where(u[0] < p.p_uturn * 65536.0, -self.delta, self.delta)
        self.beta = d.uniform(u[1], -self.beta_max, self.beta_max)  # E. 118
        self.alpha = (u[2] >= self.alpha_cum[0] * 65536.0).astype(np.int64) + (u[2] >= self.alpha_cum[1] * 65536.0)
        k = self.k + p.sigma_k_walk * d.gauss(z[0])  # E. 121–122
        self.k = np.minimum(np.maximum(k, p.k_min), p.k_max)
        du = self.k * step_length * self.delta * self.alpha + p.graph_noise * d.gauss(z[1]) + self.dp  # E. 124
        self._transitions(du)
        if p.heading_offset_walk_deg > 0:
            self.gamma = self.gamma + np.radians(p.heading_offset_walk_deg) * d.gauss(z[2])
            self.gamma = np.mod(self.gamma + np.pi, 2 * np.pi) - np.pi

    def transfer_vertically(self, x, y, level):
        """Particles on another level than their barometric target, near a stairs/lift node of their
        level that leads to the target, go through it (the walker stood in a lift: no step moved them)."""
        g = self.g
        if self.conn_node.size == 0 or g.levels.size == 0:
            return 0
        wrong = np.flatnonzero(np.abs(level - self.target) > self.p.level_deadzone)
        if wrong.size == 0:
            return 0
        tli = np.searchsorted(g.levels, self.target[wrong]).clip(0, len(g.levels) - 1)
        dest = self.conn_reach[:, tli].T  # (wrong, connectors): node reached on the target level
        cxy = g.node_xy[self.conn_node]
        d = np.hypot(x[wrong, None] - cxy[None, :, 0], y[wrong, None] - cxy[None, :, 1])
        same_level = np.abs(g.node_level[self.conn_node][None, :] - level[wrong, None]) < 0.5
        d = np.where(same_level & (dest >= 0), d, np.inf)
        best = np.argmin(d, axis=1)
        ok = d[np.arange(wrong.size), best] <= self.p.vertical_transfer_radius
        if not ok.any():
            return 0
        moved = wrong[ok]
        node = dest[ok, best[ok]]
        none = np.full(moved.size, -1)
        new = self._choose(node, none, self.target[moved], none)
        valid = new >= 0
        moved, node, new = moved[valid], node[valid], new[valid]
        from_a = g.seg_a[new] == node
        self.seg[moved] = new
        self.delta[moved] = np.where(from_a, 1.0, -1.0)
        self.dp[moved] = np.where(from_a, 0.0, g.length[new])
        return int(moved.size)

    # ----------------------------------------------------------------- update
    def log_likelihood(self, heading, sigma_pdr, x, y, level, rows, fix=None):
        """Heading (E. 126), GNSS (E. 129–130) and barometric-level log-likelihood of every particle
        (``rows``: the gathered segment table of :meth:`GraphArrays.positions`)."""
        theta_id = rows[:, 6] + (1.0 - self.delta) * (np.pi / 2)  # azimuth of the edge taken in direction δ
        r = heading + np.pi - theta_id - self.beta - self.gamma
        r -= (2 * np.pi) * np.floor(r / (2 * np.pi))  # wrapped to (−π, π] (shifted by π)
        r -= np.pi
        ll = -0.5 * r * r / (rows[:, 7] + sigma_pdr ** 2)  # infinite variance in a lift shaft: no heading
        if fix is not None:
            fx, fy, fs = fix
            ll -= 0.5 * ((x - fx) ** 2 + (y - fy) ** 2) / (fs * fs)
        if self.use_levels:
            excess = np.maximum(np.abs(level - self.target) - self.p.level_deadzone, 0.0)
            ll -= 0.5 * (excess / self.p.level_sigma) ** 2
        return ll

    # -------------------------------------------------------------- estimates
    def estimate(self, w, x, y, level):
        """Weighted estimates of one step (see :class:`StepRecords`)."""
        g = self.g
        mx, my = float(w @ x), float(w @ y)
        spread = float(np.sqrt(max(w @ ((x - mx) ** 2 + (y - my) ** 2), 0.0)))
        rows = g.edge_row[self.seg]
        mass = np.bincount(rows, weights=w, minlength=self.n_edges)
        best = int(np.argmax(mass))
        wb = w * (rows == best) / max(mass[best], 1e-300)
        bx, by = wb @ x, wb @ y
        if len(g.levels) > 1:
            lvl = float(g.levels[np.argmax(np.bincount(g.level_index(level), weights=w, minlength=len(g.levels)))])
        else:
            lvl = float(g.levels[0]) if g.levels.size else 0.0
        return {"x": mx, "y": my, "spread": spread, "best_x": float(bx), "best_y": float(by),
                "edge": int(self.edge_ids[best]), "level": lvl, "k": float(w @ self.k), "beta": float(w @ self.beta),
                "heading_offset": float(w @ self.gamma),  # γ is kept in (−π, π] and stays far from ±π
                "alpha": int(np.argmax(np.bincount(self.alpha, weights=w, minlength=3)))}

    # -------------------------------------------------------------------- run
    def run(self, steps, start_xy, start_level=np.nan, gnss=None, observer=None, cloud_size=200,
            progress=None, use_levels=None):
        """Filter every step of ``steps`` from ``start_xy``; returns :class:`StepRecords` fields.

        ``gnss`` is a :class:`~pednav.core.filter.common.GnssObservations` in the graph CRS;
        ``observer`` follows :class:`~pednav.core.filter.observations.Observer`."""
        progress = progress or no_progress
        n_steps = len(steps)
        if n_steps == 0:
            raise InputError("the trace has no detected step: nothing to filter")
        t = np.asarray(steps.t, dtype=float)
        length = np.nan_to_num(np.asarray(steps.length, dtype=float), nan=0.0)
        heading = np.asarray(steps.heading, dtype=float)
        if not np.isfinite(heading).all():
            raise InputError(f"{int((~np.isfinite(heading)).sum())} step heading(s) are not finite",
                             field="heading")
        level_change = np.nan_to_num(np.asarray(steps.level_change, dtype=float), nan=0.0)
        has_baro = np.isfinite(np.asarray(steps.height, dtype=float)).any() or np.any(level_change != 0)
        self.use_levels = has_baro if use_levels is None else bool(use_levels)
        sigma1 = steps.sigma_heading if self.p.sigma_heading_drift_deg < 0 else np.radians(
            self.p.sigma_heading_drift_deg)
        sigma_max = np.radians(self.p.sigma_heading_max_deg)
        fix_at = gnss.at_steps(t) if gnss is not None else np.full(n_steps, -1)
        self.initialise(float(start_xy[0]), float(start_xy[1]), start_level)
        cloud_size = min(cloud_size, self.n)
        cloud = np.random.default_rng(0).choice(self.n, cloud_size, replace=False)  # fixed subsample slots
        rec = StepRecords(n_steps, cloud_size)
        vanish = np.log(self.p.vanish_likelihood) if self.p.vanish_likelihood > 0 else -np.inf
        last = {"x": float(start_xy[0]), "y": float(start_xy[1]), "level": start_level}
        history, window = [], max(int(self.p.lost_window), 1)
        lost_log = np.log(self.p.lost_likelihood) if self.p.lost_likelihood > 0 else -np.inf
        for i in range(n_steps):
            sig = sigma_heading_pdr(t[i], t[0], sigma1, sigma_max)
            self.propagate(length[i], heading[i], sig)
            if self.use_levels:
                self.apply_level_change(level_change[i])
                x, y, lv, rows = self.g.positions(self.seg, self.dp)
                if self.transfer_vertically(x, y, lv):
                    x, y, lv, rows = self.g.positions(self.seg, self.dp)
            else:
                x, y, lv, rows = self.g.positions(self.seg, self.dp)
            n_obs = 0
            if observer is not None:
                w, _ = normalise_log(self.logw)
                lvl = float(self._snap_level(np.array([w @ lv]))[0])
                for ob in observer.observe(i, float(t[i]), (float(w @ x), float(w @ y)), lvl) or ():
                    if self.reset_at(ob.x, ob.y, ob.radius, ob.level):
                        n_obs += 1
                    else:
                        LOG.info("step %d: observation %s has no graph edge within %.1f m; ignored",
                                 i, ob.source, ob.radius)
                if n_obs:
                    x, y, lv, rows = self.g.positions(self.seg, self.dp)
            fi = int(fix_at[i])
            fix = (gnss.x[fi], gnss.y[fi], gnss.sigma[fi]) if fi >= 0 else None
            ll = self.log_likelihood(heading[i], sig, x, y, lv, rows, fix)
            w, logw, m = normalise_log(self.logw + ll, with_total=True)  # m = log Σ ω·L (weights sum to 1)
            history.append(m)
            lost = len(history) >= window and np.mean(history[-window:]) < lost_log
            recovered = bool(ll.max() < vanish or lost)
            if recovered:  # the particles contradict the measurements: re-spread around the last estimate
                history.clear()
                radius = self.p.recovery_radius
                if not self.reset_at(last["x"], last["y"], radius, last["level"]):
                    radius = self.nearest_distance(last["x"], last["y"], last["level"]) + self.p.init_spread
                    self.reset_at(last["x"], last["y"], radius, last["level"])
                x, y, lv, rows = self.g.positions(self.seg, self.dp)
                ll = self.log_likelihood(heading[i], sig, x, y, lv, rows, fix)
                if ll.max() < vanish:
                    ll = np.zeros(self.n)
                w, logw = normalise_log(self.logw + ll)
            self.logw = logw
            neff = float(1.0 / np.sum(w * w))
            est = self.estimate(w, x, y, lv)
            rec.fields["cloud_xy"][i, :, 0] = x[cloud]
            rec.fields["cloud_xy"][i, :, 1] = y[cloud]
            rec.fields["cloud_w"][i] = w[cloud] * self.n
            resampled = neff < self.p.resample_threshold * self.n
            if resampled:
                self._resample_to_uniform()
            rec.set(i, likelihood=float(np.exp(m)), neff=neff, resampled=resampled, recovered=recovered,
                    observations=n_obs, gnss_fix=fi, **est)
            last = est
            progress((i + 1) / n_steps)
        return rec.fields
