"""Pieces shared by the graph and surface filters: GNSS selection (rejection
test §V.3.3.2.1), systematic resampling, weights, per-step output arrays."""

from dataclasses import dataclass, field

import numpy as np
from pyproj import Transformer
from scipy.ndimage import label
from scipy.special import ndtri

from ..crs import WGS84, parse_crs


@dataclass
class GnssObservations:
    """GNSS fixes in the metric CRS with the outcome of the rejection test.

    ``indicators`` says, per fix, which quality indicators the test used:
    ``"snr+hdop"``, ``"snr"``, ``"hdop"``, ``"accuracy+satellites"``,
    ``"accuracy"``, ``"satellites"`` or ``"none"`` (then the fix is rejected)."""

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    sigma: np.ndarray  # m, σ of Σ_GNSS (E. 128)
    accepted: np.ndarray  # bool
    indicators: np.ndarray  # object array of str
    reason: np.ndarray  # object array of str: why a fix was rejected ("" when accepted)

    def __len__(self):
        return len(self.t)

    @classmethod
    def empty(cls):
        e = np.zeros(0)
        return cls(e, e, e, e, np.zeros(0, bool), np.zeros(0, object), np.zeros(0, object))

    @classmethod
    def from_fixes(cls, fixes, metric_crs, params):
        """Project ``fixes`` (a :class:`~pednav.core.traces.model.GnssFixes`, WGS 84) and run the rejection test."""
        if fixes is None or len(fixes) == 0:
            return cls.empty()
        lat = np.asarray(fixes.lat, dtype=float)
        lon = np.asarray(fixes.lon, dtype=float)
        to_metric = Transformer.from_crs(WGS84, parse_crs(metric_crs, "graph"), always_xy=True)
        x, y = to_metric.transform(lon, lat)
        x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
        n = len(lat)

        def col(name):
            v = getattr(fixes, name, None)
            return np.full(n, np.nan) if v is None else np.asarray(v, dtype=float)

        snr, hdop, acc, sats = col("snr"), col("hdop"), col("accuracy"), col("satellites")
        accepted = np.zeros(n, bool)
        indicators = np.full(n, "none", dtype=object)
        reason = np.full(n, "", dtype=object)
        for i in range(n):  # a handful of fixes per trace: clarity over vectorisation
            tests = {}
            if np.isfinite(snr[i]) or np.isfinite(hdop[i]):
                if np.isfinite(snr[i]):
                    tests["snr"] = (snr[i] >= params.gnss_snr_min, f"SNR {snr[i]:.1f} < {params.gnss_snr_min:g}")
                if np.isfinite(hdop[i]):
                    tests["hdop"] = (hdop[i] <= params.gnss_hdop_max, f"HDOP {hdop[i]:.1f} > {params.gnss_hdop_max:g}")
            else:
                if np.isfinite(acc[i]):
                    tests["accuracy"] = (acc[i] <= params.gnss_accuracy_max,
                                         f"accuracy {acc[i]:.1f} m > {params.gnss_accuracy_max:g} m")
                if np.isfinite(sats[i]):
                    tests["satellites"] = (sats[i] >= params.gnss_satellites_min,
                                           f"{sats[i]:.0f} satellites < {params.gnss_satellites_min}")
            if not (np.isfinite(x[i]) and np.isfinite(y[i])):
                reason[i] = "no position"
                continue
            if not tests:
                reason[i] = "no quality indicator"
                continue
            indicators[i] = "+".join(tests)
            failed = [msg for ok, msg in tests.values() if not ok]
            accepted[i] = not failed
            reason[i] = "; ".join(failed)
        sigma = np.where(np.isfinite(acc) & (acc > 0), acc, params.gnss_sigma)
        return cls(np.asarray(fixes.t, dtype=float), x, y, sigma, accepted, indicators, reason)

    def at_steps(self, step_t):
        """Index of the last accepted fix in (t[i-1], t[i]] for every step (−1 when none)."""
        out = np.full(len(step_t), -1, dtype=np.int64)
        ok = np.flatnonzero(self.accepted)
        if ok.size == 0 or len(step_t) == 0:
            return out
        ft = self.t[ok]
        hi = np.searchsorted(ft, step_t, side="right") - 1
        lo_t = np.concatenate([[-np.inf], step_t[:-1]])
        has = (hi >= 0) & (ft[np.maximum(hi, 0)] > lo_t)
        out[has] = ok[hi[has]]
        return out


# Gaussian by inverse transform of a uniform 16-bit random field (resolution 1/65 536, tails cut at 4.3 σ):
# numpy's Gaussian sampler costs ~20 ns a value on the target machine, more than the rest of a filter step
GAUSS16 = ndtri((np.arange(65536) + 0.5) / 65536.0).astype(np.float32)


def random_fields(rng, n, k=6):
    """(k, n) uint16: ``k`` uniform 16-bit random fields per particle from one call of the seeded ``rng``
    (⌈n·k/4⌉ raw 64-bit draws); a uniform is (field + ½)/65 536, a Gaussian ``GAUSS16[field]``."""
    raw = rng.bit_generator.random_raw(-(-n * k // 4))
    return raw.view(np.uint16)[:n * k].reshape(k, n)  # rows: contiguous fields


def snap_level_change(current, change, levels):
    """Levels reached from ``current`` (array) after a barometric change of ``change`` levels: the graph
    level in that direction nearest to current + change (the barometer's floor count need not match
    the map's numbering, e.g. HCU 1OG → 4OG); unchanged when no level lies that way; without a map (no
    ``levels``) current + change."""
    current = np.asarray(current, dtype=float)
    if change == 0:
        return current
    if len(levels) == 0:
        return current + change
    ahead = (levels[None, :] - current[:, None]) * np.sign(change) > 0.25
    cost = np.where(ahead, np.abs(levels[None, :] - (current + change)[:, None]), np.inf)
    best = np.argmin(cost, axis=1)
    return np.where(np.isfinite(cost[np.arange(len(current)), best]), levels[best], current)


def barometric_levels(level_change, start_level, levels):
    """Level after each step following the barometer alone (the PDR-only track's level)."""
    out = np.empty(len(level_change))
    cur = np.array([start_level], dtype=float)
    for i, change in enumerate(np.nan_to_num(np.asarray(level_change, dtype=float))):  # few changes: plain loop
        cur = snap_level_change(cur, change, levels)
        out[i] = cur[0]
    return out


def systematic_resample(weights, rng):
    """Indices of a systematic resampling of normalised ``weights`` (one uniform draw r).

    Index j is the number of cumulated weights ≤ (r + j)/n; counted through the first j each cumulated
    weight reaches (a bincount and a cumsum, cheaper than a searchsorted)."""
    n = len(weights)
    cum = np.cumsum(weights, dtype=np.float64)
    cum[-1] = 1.0
    cum *= n
    cum -= rng.random()
    first = np.ceil(cum, out=cum).astype(np.int64)  # in [0, n]
    return np.minimum(np.cumsum(np.bincount(first, minlength=n + 1)[:n]), n - 1)


def normalise_log(logw, with_total=False):
    """(normalised weights, log weights shifted so that they sum to 1[, log of the sum before])."""
    m = np.max(logw)
    w = np.exp(logw - m)
    s = w.sum()
    w /= s
    total = m + np.log(s)
    return (w, logw - total, total) if with_total else (w, logw - total)


def sigma_heading_pdr(t, t1, sigma1, sigma_max):
    """σθ_PDR(t) = σ1·√(t − t1) (E. 125), capped at ``sigma_max``."""
    return min(sigma1 * np.sqrt(max(t - t1, 0.0)), sigma_max)


HYPOTHESIS_CELL = 2.0  # m: grid of count_hypotheses (parallel corridors ≥ 4 m apart are told apart)
HYPOTHESIS_MASS = 0.01  # share of the weight a cell must hold to count


def count_hypotheses(x, y, level_index, w, cell=HYPOTHESIS_CELL, min_mass=HYPOTHESIS_MASS):
    """Distinct hypotheses of a weighted cloud: the weights binned on a grid of ``cell`` metres per level, the
    cells holding ≥ min_mass/10 grouped into 8-connected regions (scipy.ndimage.label); the number of regions
    holding ≥ ``min_mass`` in all (a thin stretch of a cloud along a corridor does not split it in two)."""
    ix = np.floor(np.asarray(x) / cell).astype(np.int64)
    iy = np.floor(np.asarray(y) / cell).astype(np.int64)
    ix -= ix.min()
    iy -= iy.min()
    rows = int(iy.max()) + 2  # one empty row between levels: no region spans two
    row = iy + rows * np.asarray(level_index, dtype=np.int64)
    shape = (int(row.max()) + 1, int(ix.max()) + 1)
    grid = np.bincount((row * shape[1] + ix).ravel(), weights=w, minlength=shape[0] * shape[1]).reshape(shape)
    regions, count = label(grid >= min_mass / 10.0, structure=np.ones((3, 3)))
    return int((np.bincount(regions.ravel(), weights=grid.ravel(), minlength=count + 1)[1:] >= min_mass).sum())


@dataclass
class StepRecords:
    """Per-step outputs of a filter run (one entry per step)."""

    n: int
    cloud_size: int
    fields: dict = field(default_factory=dict)

    FLOAT = ("x", "y", "spread", "best_x", "best_y", "level", "k", "beta", "heading_offset", "neff", "likelihood")
    INT = ("edge", "alpha", "observations", "gnss_fix", "hypotheses", "injected")
    BOOL = ("resampled", "recovered")

    def __post_init__(self):
        for name in self.FLOAT:
            self.fields[name] = np.zeros(self.n)
        for name in self.INT:
            self.fields[name] = np.full(self.n, -1, dtype=np.int64)
        for name in self.BOOL:
            self.fields[name] = np.zeros(self.n, dtype=bool)
        self.fields["cloud_xy"] = np.zeros((self.n, self.cloud_size, 2))  # float64: map coordinates to the mm
        self.fields["cloud_w"] = np.zeros((self.n, self.cloud_size), dtype=np.float32)

    def set(self, i, **values):
        for name, value in values.items():
            self.fields[name][i] = value


class StepRecorder:
    """Per-step records of a filter run (cf. filterpy's ``Saver``): the estimates and diagnostics of every step
    (:class:`StepRecords`) and the positions and weights of a fixed subsample of ``cloud_size`` particles."""

    def __init__(self, n_steps, n_particles, cloud_size, origin):
        cloud_size = min(cloud_size, n_particles)
        self.slots = np.random.default_rng(0).choice(n_particles, cloud_size, replace=False)  # fixed slots
        self.records = StepRecords(n_steps, cloud_size)
        self.n_particles = n_particles
        self.origin = origin

    def record_cloud(self, i, x, y, w):
        """The subsample's positions (relative to ``origin``) and weights at step i."""
        f = self.records.fields
        f["cloud_xy"][i, :, 0] = x.take(self.slots)
        f["cloud_xy"][i, :, 1] = y.take(self.slots)
        f["cloud_w"][i] = w.take(self.slots)

    def record(self, i, **values):
        """The step's estimates and diagnostics (:class:`StepRecords` fields)."""
        self.records.set(i, **values)

    def fields(self):
        """The records: cloud positions in map coordinates, cloud weights × Np (1 = an average particle)."""
        f = self.records.fields
        f["cloud_xy"] += self.origin
        f["cloud_w"] *= self.n_particles
        return f
