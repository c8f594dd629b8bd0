"""Baseline: particle filter on the walkable surface (thesis §V.2.4, E. 114–115).

Particles move freely by ``(k·s + n_s)·(sin, cos)(θ_PDR − γ + n_θ)`` (E. 114);
one whose step vector (E. 115) crosses a wall — the boundary of the
walkable polygons of its level — or lands outside them is killed (weight 0,
Figure 76).  Same k random walk, heading offset γ, GNSS update, barometric
level changes, resampling and recovery as the graph filter, for a fair
comparison: a full re-spread when the weights vanish or the cloud is lost
(around the step's GNSS fix when it has one), and augmented MCL, here on the
motion parameters k and γ (:meth:`SurfaceParticleFilter.refresh_motion`).
Wall tests are vectorised: one STRtree query of all step segments against
the wall segments of the level.
"""

from collections import defaultdict

import numpy as np
import shapely
from pyproj import Transformer
from scipy.spatial import cKDTree
from shapely.ops import nearest_points

from ..crs import parse_crs
from ..errors import InputError
from ..feature_sets import FeatureSet
from ..levels import parse_levels
from ..log import get_logger
from ..progress import no_progress
from .common import StepRecords, count_hypotheses, normalise_log, snap_level_change, systematic_resample
from .graph_filter import EvidenceMonitor

LOG = get_logger("filter")


class _Level:
    """Walkable polygons of one level, their wall segments in an STRtree."""

    def __init__(self, geometry):
        self.area = shapely.make_valid(geometry)
        shapely.prepare(self.area)
        walls = []
        for ring in shapely.get_parts(shapely.get_parts(self.area.boundary)):
            xy = shapely.get_coordinates(ring)
            if len(xy) >= 2:
                walls.append(np.stack([xy[:-1], xy[1:]], axis=1))
        segs = np.concatenate(walls) if walls else np.zeros((0, 2, 2))
        self.tree = shapely.STRtree(shapely.linestrings(segs)) if len(segs) else None

    def crossing(self, x0, y0, x1, y1):
        """Mask of the steps (x0, y0) → (x1, y1) that cross a wall or end outside."""
        bad = ~shapely.contains_xy(self.area, x1, y1)
        if self.tree is not None and len(x0):
            lines = shapely.linestrings(np.stack([np.column_stack([x0, y0]), np.column_stack([x1, y1])], axis=1))
            hit, _ = self.tree.query(lines, predicate="intersects")
            bad[np.unique(hit)] = True
        return bad


def _valid_polygons(geometry):
    """``geometry`` itself when valid, else its polygonal parts after ``shapely.make_valid`` (None if none)."""
    if geometry.is_valid:
        return geometry
    parts = [p for p in shapely.get_parts(shapely.make_valid(geometry)) if p.geom_type in ("Polygon", "MultiPolygon")]
    return shapely.union_all(parts) if parts else None


DOOR_RADIUS = 0.75  # m: half the thickest wall a door of the map may cross (a disc at each graph node, see below)


def with_openings(area, points, radius=DOOR_RADIUS):
    """``area`` with a disc of ``radius`` at each of ``points`` ((n, 2) array) that the area does not hold whole.

    The graph's nodes are where its edges pass from one scene to the next (doors, building entrances, stair
    ends); scenes drawn as rooms with the wall between them leave the door closed in their union, and the
    walker's true path then crosses a "wall" at every door (the sample campus: 7 times per walk), killing the
    particles that follow it."""
    if not len(points):
        return area
    discs = shapely.buffer(shapely.points(np.asarray(points, dtype=float)), radius)
    shapely.prepare(area)
    gaps = discs[~shapely.contains(area, discs)]
    return shapely.union_all([area, *gaps]) if len(gaps) else area


def walkable_by_level(walkable, crs, openings=None):
    """{level: _Level} from a dict level → geometry, (geometry, level) pairs, or a FeatureSet with ``level``.
    Invalid (e.g. self-intersecting) polygons are repaired and features without a polygon skipped, both
    logged with their ids.  ``openings`` ((n, 2) xy, (n,) levels: the graph's nodes) open the doors the
    polygons leave closed (:func:`with_openings`)."""
    parts = defaultdict(list)
    repaired, skipped = [], []

    def add(geometry, levels, ref):
        valid = _valid_polygons(geometry)
        if valid is None:
            skipped.append(ref)
            return
        if valid is not geometry:
            repaired.append(ref)
        for lv in levels:
            parts[float(lv)].append(valid)

    if isinstance(walkable, FeatureSet):
        transform = None
        if walkable.crs is not None and parse_crs(walkable.crs, "walkable layer") != parse_crs(crs, "graph"):
            transform = Transformer.from_crs(parse_crs(walkable.crs), parse_crs(crs), always_xy=True)
        for f in walkable:
            g = f.geometry
            if g is None or g.is_empty or g.geom_type not in ("Polygon", "MultiPolygon"):
                skipped.append(f.fid)
                continue
            if transform is not None:
                g = shapely.transform(g, lambda xy: np.column_stack(transform.transform(xy[:, 0], xy[:, 1])))
            add(g, parse_levels(f.attributes.get("level")) or {0.0}, f.fid)
    elif isinstance(walkable, dict):
        for lv, g in walkable.items():
            add(g, (lv,), f"level {lv:g}")
    else:
        for k, (g, lv) in enumerate(walkable):
            add(g, (lv,), k)
    if repaired:
        LOG.warning("walkable polygons: %d invalid one(s) repaired (make_valid): %s", len(repaired),
                    ", ".join(map(str, repaired[:10])))
    if skipped:
        LOG.warning("walkable layer: %d feature(s) without a polygon skipped: %s", len(skipped),
                    ", ".join(map(str, skipped[:10])))
    if not parts:
        raise InputError("the walkable layer has no polygon")
    areas = {lv: shapely.make_valid(shapely.union_all(gs)) for lv, gs in parts.items()}
    if openings is not None:
        xy, node_level = np.asarray(openings[0], dtype=float), np.asarray(openings[1], dtype=float)
        areas = {lv: with_openings(area, xy[np.abs(node_level - lv) < 0.25]) for lv, area in areas.items()}
    return {lv: _Level(area) for lv, area in areas.items()}


class GraphPrior:
    """The navigation graph as a prior of where people walk inside the walkable polygons: the step likelihood of a
    particle at distance d from the graph's nearest place (:attr:`GraphArrays.places`, 1 m cells) on its level is
    ``floor + (1 − floor)·exp(−½ (d/σ)²)``: a mixture, so that a hall walked metres off its edges costs a particle
    at most the factor ``floor`` per step against one on the graph, and the walls keep deciding."""

    def __init__(self, arrays, sigma, floor):
        places = arrays.places
        self.sigma, self.floor = float(sigma), float(floor)
        self.levels = np.unique(places.level)
        self.xy = [places.xy[places.level == lv] for lv in self.levels]
        self.cell = [np.flatnonzero(places.level == lv) for lv in self.levels]
        self.trees = [cKDTree(xy) for xy in self.xy]
        first = places.entry_seg[places.entry_ptr[:-1]]  # a segment passing through each cell
        self.cell_edge = np.asarray(arrays.segments.edge_id)[first]

    def _tree(self, level):
        j = int(np.argmin(np.abs(self.levels - level))) if self.levels.size else -1
        return j if j >= 0 and abs(self.levels[j] - level) <= 0.5 else None

    def log_likelihood(self, x, y, level):
        """log prior of the particles at (x, y) on ``level`` (0 where the graph has no place on that level)."""
        j = self._tree(level)
        if j is None or self.sigma <= 0:
            return np.zeros(len(x))
        bound = 6.0 * self.sigma
        d, _ = self.trees[j].query(np.column_stack([x, y]), distance_upper_bound=bound)
        d = np.minimum(d, bound)  # inf beyond the bound
        return np.log(self.floor + (1.0 - self.floor) * np.exp(-0.5 * (d / self.sigma) ** 2))

    def nearest(self, x, y, level):
        """(x, y, edge id) of the graph's place nearest to (x, y) on ``level`` ((x, y, −1) when it has none)."""
        j = self._tree(level)
        if j is None:
            return x, y, -1
        _, k = self.trees[j].query((x, y))
        return float(self.xy[j][k, 0]), float(self.xy[j][k, 1]), int(self.cell_edge[self.cell[j][k]])


class SurfaceParticleFilter:
    """Free particles in the walkable polygons, killed when they cross a wall; with a ``prior``
    (:class:`GraphPrior`) weighted by their distance to the graph too (the replay's "map" model)."""

    def __init__(self, levels, params, n_particles, rng, prior=None):
        self.prior = prior
        self.levels = levels
        self.level_values = np.array(sorted(levels), dtype=float)
        self.p = params
        self.n = int(n_particles)
        self.rng = rng

    def _level_of(self, x, y, level):
        if np.isfinite(level):
            return float(self.level_values[np.argmin(np.abs(self.level_values - level))])
        inside = [lv for lv in self.level_values if shapely.contains_xy(self.levels[lv].area, x, y)]
        if inside:
            return float(inside[0])
        d = [shapely.distance(self.levels[lv].area, shapely.Point(x, y)) for lv in self.level_values]
        return float(self.level_values[int(np.argmin(d))])

    def _scatter(self, x, y, sigma, level, m):
        """m points around (x, y) inside the walkable area of ``level`` (rejection sampling)."""
        area = self.levels[level].area
        got = np.zeros((0, 2))
        for _ in range(20):
            c = np.column_stack([x, y]) + sigma * self.rng.standard_normal((4 * m, 2))
            got = np.vstack([got, c[shapely.contains_xy(area, c[:, 0], c[:, 1])]])
            if len(got) >= m:
                return got[:m]
            sigma *= 1.5
        near = got[0] if len(got) else shapely.get_coordinates(nearest_points(area, shapely.Point(x, y))[0])[0]
        return np.vstack([got, np.tile(near, (m - len(got), 1))])[:m]

    def _spread(self, x, y, sigma, level, idx):
        xy = self._scatter(x, y, sigma, level, len(idx))
        self.x[idx], self.y[idx] = xy[:, 0], xy[:, 1]
        self.level[idx] = level

    def _step_log_likelihood(self, killed, x1, y1, fix):
        """Walls (−∞ for a particle that crossed one), the graph prior and the GNSS fix ``fix`` (x, y, σ)."""
        ll = np.where(killed, -np.inf, 0.0)
        if self.prior is not None:
            for lv in np.unique(self.level):
                on = self.level == lv
                ll[on] += self.prior.log_likelihood(x1[on], y1[on], lv)
        if fix is not None:
            ll -= 0.5 * ((x1 - fix[0]) ** 2 + (y1 - fix[1]) ** 2) / fix[2] ** 2
        return ll

    def initialise(self, start_xy, start_level, sigma, heading_sigma):
        """Particles N(start, σ²) inside the walkable area of the start level, step scale k¹ ~ N(1, σk) (E. 120),
        heading offset γ ~ N(0, σγ²) with σγ = ``heading_sigma`` (``surface_heading_offset_sigma_deg``, 5°: the
        heading uncertainty σθ_PDR(t1) pednav:pdr states), clipped to ±γmax; equal weights; returns the start level.

        γ is drawn from the PDR's heading uncertainty, not from U(−γmax, γmax): a wider prior lets the walls pick
        the γ that steers a cloud started off the walker's line back between them, and a good PDR is then followed
        with a wrong γ̂ (simulated walks with PDR heading errors of 1–9°: γ̂ 10–20°, the map model worse than PDR
        only).
        A larger offset is found by :meth:`refresh_motion` (fresh γ within γ̄ ± γmax when the evidence drops)."""
        p, n = self.p, self.n
        sx, sy = float(start_xy[0]), float(start_xy[1])
        level = self._level_of(sx, sy, start_level)
        self.x, self.y, self.level = np.zeros(n), np.zeros(n), np.zeros(n)
        self._spread(sx, sy, sigma, level, np.arange(n))
        self.k, self.gamma = np.zeros(n), np.zeros(n)
        self._fresh_motion(np.arange(n), 0.0, heading_sigma)
        self.logw = np.full(n, -np.log(n))
        self.monitor = EvidenceMonitor(p)  # the lost-window test and the w_fast / w_slow averages, as the graph filter
        return level

    def _fresh_motion(self, idx, gamma_centre, gamma_sigma=None):
        """k ~ N(1, σk) (E. 120) and γ ~ U(centre − γmax, centre + γmax) for the particles ``idx``; with
        ``gamma_sigma``, γ ~ N(centre, gamma_sigma²) clipped to that range."""
        p, m = self.p, len(idx)
        bound = np.radians(p.surface_heading_offset_deg)
        self.k[idx] = np.clip(1.0 + p.sigma_k_init * self.rng.standard_normal(m), p.k_min, p.k_max)
        offset = bound * (2.0 * self.rng.random(m) - 1.0) if gamma_sigma is None else \
            np.clip(float(gamma_sigma) * self.rng.standard_normal(m), -bound, bound)
        self.gamma[idx] = gamma_centre + offset

    def predict(self, length, heading, level_change):
        """One PDR step (E. 114): k and γ random walks, x ← x + (k·s + n_s)·(sin, cos)(θ_PDR − γ + n_θ), the level
        by the barometric change; returns the mask of the particles whose step crossed a wall or ended outside the
        walkable area (E. 115)."""
        p, n = self.p, self.n
        z = self.rng.standard_normal((4, n))
        self.k = np.clip(self.k + p.sigma_k_walk * z[0], p.k_min, p.k_max)
        self.gamma = self.gamma + np.radians(p.heading_offset_walk_deg) * z[3]
        d = self.k * length + p.surface_sigma_step * z[1]
        th = heading - self.gamma + np.radians(p.surface_sigma_heading_deg) * z[2]
        x1, y1 = self.x + d * np.sin(th), self.y + d * np.cos(th)
        self.level = snap_level_change(self.level, level_change, self.level_values)
        killed = np.zeros(n, bool)
        for lv in np.unique(self.level):  # a few levels: loop over levels, vectorised within
            on = self.level == lv
            killed[on] = self.levels[lv].crossing(self.x[on], self.y[on], x1[on], y1[on])
        self.x, self.y = x1, y1
        return killed

    def reset_to(self, observations):
        """Position resets (POIs, §V.3.5): the cloud re-spread within half of each observation's radius, equal
        weights."""
        for ob in observations:
            self._spread(ob.x, ob.y, ob.radius / 2.0, self._level_of(ob.x, ob.y, ob.level), np.arange(self.n))
            self.logw = np.full(self.n, -np.log(self.n))

    def update(self, killed, fix):
        """ω ← ω·L with L the walls, the graph prior and the GNSS fix (see :meth:`_step_log_likelihood`); returns
        the cloud's step evidence Σω·L (weights before the update)."""
        ll = self._step_log_likelihood(killed, self.x, self.y, fix)
        w_before, _ = normalise_log(self.logw)
        self.logw = self.logw + ll
        return float(w_before @ np.exp(ll))

    def recover(self, last, level_change, evidence, fix):
        """A full re-spread when the :class:`~pednav.core.filter.graph_filter.EvidenceMonitor` (the graph filter's)
        says the cloud is lost: no particle is left with a weight (those alive hit a wall, and the ones killed
        earlier, weight 0 until the next resampling, cannot count, even where they now walk without crossing one),
        or the geometric mean of its step evidence over ``lost_window`` steps is below ``lost_likelihood``.  Around
        the GNSS fix ``fix`` (x, y, σ) when this step has one, else around the last estimate ``last`` (x, y, level)
        within ``recovery_radius``, on the level this step's barometric change leads to; fresh k and γ (those of
        the lost cloud failed).  Returns whether it did."""
        p = self.p
        alive = 0.0 if np.isfinite(self.logw).any() else -np.inf  # the best particle's log likelihood, as to vanish
        if not self.monitor.lost(np.log(evidence) if evidence > 0 else -np.inf, alive):
            return False
        level = float(snap_level_change(np.array([last[2]]), level_change, self.level_values)[0])
        x, y, sigma = (fix[0], fix[1], fix[2]) if fix is not None else (last[0], last[1], p.recovery_radius / 2.0)
        self._spread(x, y, sigma, level, np.arange(self.n))
        self._fresh_motion(np.arange(self.n), float(np.mean(self.gamma)))
        self.logw = np.full(self.n, -np.log(self.n))
        return True

    def refresh_motion(self, recovered):
        """Augmented MCL on the motion parameters (Thrun et al., Probabilistic Robotics §8.3.5): the monitor's
        w_fast and w_slow, the short- and long-term averages of the step evidence Σω·L (``recovery_fast``,
        ``recovery_slow``); when w_fast falls below w_slow, a Binomial(Np, 1 − w_fast/w_slow) number of particles
        draw a fresh step scale k ~ N(1, σk) and heading offset γ ~ γ̄ ± γmax (γ̄ the cloud's mean), where they are.
        Walls kill the particles whose step vector is wrong; when the PDR heading's error changes (a magnetic
        disturbance, gyro drift) the whole cloud's γ is wrong, and the walls then select short steps (a particle's
        drift into the wall per step is k·s·sin ε), so k collapses and the cloud lags along every corridor: fresh
        (k, γ) lets the particles whose motion fits take over.  Returns their number (0 on a step that recovered)."""
        share = self.monitor.injection_share(recovered)
        count = int(self.rng.binomial(self.n, min(share, 1.0))) if share > 0 else 0
        if count:
            self._fresh_motion(self.rng.choice(self.n, count, replace=False), float(np.mean(self.gamma)))
        return count

    def estimate(self):
        """(normalised weights, Neff, weighted mean x, y, the level holding most weight, spread) of the cloud."""
        w, self.logw = normalise_log(self.logw)
        mx, my = float(w @ self.x), float(w @ self.y)
        lvl = float(self.level_values[np.argmax([w[self.level == lv].sum() for lv in self.level_values])])
        spread = float(np.sqrt(max(w @ ((self.x - mx) ** 2 + (self.y - my) ** 2), 0.0)))
        return w, float(1.0 / np.sum(w * w)), mx, my, lvl, spread

    def resample(self, w, neff):
        """Systematic resampling when Neff < threshold·Np (§V.3.4, E. 131); returns whether it resampled."""
        if neff >= self.p.resample_threshold * self.n:
            return False
        keep = systematic_resample(w, self.rng)
        self.x, self.y, self.level = self.x[keep], self.y[keep], self.level[keep]
        self.k, self.gamma = self.k[keep], self.gamma[keep]
        self.logw = np.full(self.n, -np.log(self.n))
        return True

    def _record_details(self, rec, i, w, estimate, cloud):
        """The :class:`StepRecords` fields beyond the estimate at step ``i``: the graph's place nearest to the
        estimate, γ, the hypotheses, the cloud sample ``cloud``."""
        _, _, mx, my, lvl, _ = estimate
        bx, by, edge = self.prior.nearest(mx, my, lvl) if self.prior is not None else (mx, my, -1)
        rec.set(i, best_x=bx, best_y=by, edge=edge, beta=0.0, alpha=1, heading_offset=float(w @ self.gamma),
                hypotheses=count_hypotheses(self.x, self.y, np.searchsorted(self.level_values, self.level), w))
        rec.fields["cloud_xy"][i] = np.column_stack([self.x[cloud], self.y[cloud]])
        rec.fields["cloud_w"][i] = w[cloud] * self.n

    def run(self, steps, start_xy, start_level=np.nan, gnss=None, progress=None, observer=None, records=False,
            cloud_size=200, start_sigma=None):
        """Filter every step (:meth:`predict`, POI resets, :meth:`update`, :meth:`recover`, :meth:`estimate`,
        :meth:`resample`); returns per-step arrays x, y, spread, level, k, neff, resampled, recovered, or with
        ``records`` every :class:`~pednav.core.filter.common.StepRecords` field (as the graph filter's run:
        ``best_x, best_y, edge`` the graph's place nearest to the estimate when a prior is given, ``beta`` 0,
        ``alpha`` 1, the cloud).  ``observer``: position resets (POIs), re-spread within their radius.
        ``start_sigma``: the start's stated uncertainty (m; None: ``surface_init_sigma``)."""
        progress = progress or no_progress
        n_steps = len(steps)
        t = np.asarray(steps.t, dtype=float)
        length = np.nan_to_num(np.asarray(steps.length, dtype=float), nan=0.0)
        heading = np.asarray(steps.heading, dtype=float)
        change = np.nan_to_num(np.asarray(steps.level_change, dtype=float), nan=0.0)
        fix_at = gnss.at_steps(t) if gnss is not None else np.full(n_steps, -1)
        level = self.initialise(start_xy, start_level,
                                self.p.surface_init_sigma if start_sigma is None else float(start_sigma),
                                np.radians(self.p.surface_heading_offset_sigma_deg))
        cloud_size = min(cloud_size, self.n)
        rec = StepRecords(n_steps, cloud_size if records else 0)
        cloud = np.random.default_rng(0).choice(self.n, cloud_size, replace=False)
        last = (float(start_xy[0]), float(start_xy[1]), level)
        for i in range(n_steps):
            killed = self.predict(length[i], heading[i], change[i])
            observations = list(observer.observe(i, float(t[i]), last[:2], last[2]) or ()) \
                if observer is not None else []
            if observations:
                self.reset_to(observations)
                killed[:] = False
            fi = int(fix_at[i])
            fix = (gnss.x[fi], gnss.y[fi], gnss.sigma[fi]) if fi >= 0 else None
            evidence = self.update(killed, fix)
            recovered = self.recover(last, change[i], evidence, fix)
            estimate = w, neff, mx, my, lvl, spread = self.estimate()
            rec.set(i, x=mx, y=my, level=lvl, k=float(w @ self.k), neff=neff, spread=spread, recovered=recovered)
            if records:
                rec.set(i, likelihood=0.0 if recovered else evidence, observations=len(observations), gnss_fix=fi)
                self._record_details(rec, i, w, estimate, cloud)
            rec.set(i, resampled=self.resample(w, neff))
            refreshed = self.refresh_motion(recovered)
            if records:
                rec.set(i, injected=self.n if recovered else refreshed)
            last = (mx, my, lvl)
            progress((i + 1) / n_steps)
        if not records:
            return {name: rec.fields[name] for name in ("x", "y", "spread", "level", "k", "neff", "resampled",
                                                         "recovered")}
        return rec.fields
