"""Online POI detection (§IV.4.6, §V.3.5, Figure 56).

The signal is segmented with several window lengths (the fixed training lengths,
1.5 s by default, plus the mean duration of each variable-length class: corners,
doors), every window is classified, and each output weighed by
ρ = t_segmentation / t_mean(class) (E. 76): outside the band [1 − b, 1 + b] the
class is rejected.  A class names a POI directly (Co→Co, EU/ED→E, Do_*→Do) or
a sequence of two regimes does (NW→US bottom of stairs, US→NW top, NW→DS top,
DS→NW bottom).  Each window ends at its decision time, so the decisions are
causal (the zero-phase filters look ahead by their own support, < 0.5 s).

Corners come by default from the turns of the PDR heading (:mod:`.turns`, ``DetectionParams.corners``):
the classifier's Co class found no corner on the real walks (docs/motion.md, "Corners").  A turn is
matched only to a map corner (``Co`` POI) whose angle is within ``angle_tolerance_deg`` of the turn's,
turning to the same side when the walker's incoming direction tells which way the corner is passed.

:class:`POIObserver` implements the particle filter's observer protocol: at a
detection it searches the POI of that type nearest the propagated position
within R and returns a position observation there; every candidate is recorded
in ``detections`` (accepted or not, with the reason)."""

from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError
from ..filter.common import normalise_log
from ..filter.observations import PositionObservation
from ..levels import parse_levels
from ..parameters import POSITIVE, OneOf, Range, settings
from . import CLASS_TO_POI, MERGED, POI_TYPES, SEQUENCE_TO_POI
from .descriptors import compute_channels, sliding_windows, window_features
from .turns import detect_turns

STEADY = ("NW", "US", "DS")  # regimes whose changes name stairs POIs
CORNER_SOURCES = ("turns", "classifier", "both")  # where Co events come from (DetectionParams.corners)
SAME_LEVEL_POIS = {"Co": "corner", "Do": "door"}  # passed on one level: searched where the walker was at the event

#: Fields of a detections layer (one row per candidate, accepted or not).
DETECTION_FIELDS = [("step", int), ("time", float), ("class", str), ("type", str), ("rho", float),
                    ("window_s", float), ("kind", str), ("search_x", float), ("search_y", float), ("found", bool),
                    ("poi_id", str), ("poi_x", float), ("poi_y", float), ("distance", float), ("accepted", bool),
                    ("jump", float), ("reason", str), ("angle", float), ("confidence", float), ("poi_angle", float),
                    ("matches", int), ("consistency", float)]


@settings("detection parameter")
class DetectionParams:
    """Detection settings (docs/motion.md lists them with the thesis references)."""

    hop_s: float = 0.5  # a decision every hop on each window length
    rho_band: float = 0.25  # accept ρ in [1 − band, 1 + band]
    confirm: int = 3  # consecutive windows of one class before it counts
    min_probability: float = 0.6  # a window's class counts only with this classifier probability (precision first)
    radius_m: float = 10.0  # R: POI search radius around the propagated position
    reset_radius_m: float = 1.5  # spread of the re-initialised particles around the map-matched POI
    corner_reset_radius_m: float = 6.0  # the same for a turn (SIMULATED walks): corner POIs are 2–6 m off the turn
    corner_max_jump_m: float = 8.0  # a turn's corner reset point farther than this from the estimate disagrees
    # with the cloud (corners are ambiguous and placed 2–6 m off the turn): rejected (SIMULATED campus walks 0–3)
    corner_measure: bool = True  # a corner event is a measurement (POIMeasurement) of every matching corner
    poi_measure: bool = False  # the other POIs (lifts, stairs ends, doors) too, with the same settings
    corner_sigma_m: float = 3.0  # its likelihood: N(distance to the nearest matching corner; 0, σ²) + a floor
    corner_share: float = 0.4  # at most this share of the particles is re-drawn at the corners (1 − consistency)
    corner_min_consistency: float = 0.05  # a turn whose corners the cloud holds less of than this is not applied
    corner_floor: float = 0.05  # the likelihood's floor far from every corner (a false turn, a corner not on the map)
    max_match_m: float = 3.0  # a POI farther than this from every graph edge of its level is not used
    lift_speed_mps: float = 0.35  # an E event needs this barometric vertical speed (stairs climb slower)
    flight_rise_m: float = 1.5  # a top/bottom of stairs needs this height change over flight_span_s (30 % at
    flight_span_s: float = 15.0  # the foot of a flight, where the climb has just begun)
    settle_s: float = 4.0  # a top/bottom is decided once the barometer stayed flat this long after it (landings)
    refractory_s: float = 6.0  # one event per class (or sequence) within this time
    keep_consistent: bool = True  # a reset keeps the particles already within its radius, in proportion to their weight
    corners: str = "turns"  # Co events from: "turns" (PDR heading, core/motion/turns.py), "classifier", "both"
    turn_min_deg: float = 40.0  # |heading change| of a turn (map corners turn by > 60°; walkers cut them)
    turn_rate_deg_s: float = 25.0  # a turn is a run of heading rate above this
    turn_join_s: float = 1.0  # runs closer than this are one turn
    turn_side_s: float = 2.5  # heading before / after a turn: steps within this span of it
    turn_min_steps: int = 2  # steps in each side span: walking before and after
    turn_smooth_s: float = 1.5  # Savitzky–Golay window of the heading (and its rate)
    turn_grid_s: float = 0.1  # clock of the resampled heading
    turn_min_confidence: float = 0.5  # a turn counts only with this confidence (detect_turns)
    angle_tolerance_deg: float = 35.0  # |turn − corner angle| allowed when matching a map corner

    def extra_checks(self):
        """The ranges checked when the settings are made (see :func:`~pednav.core.parameters.settings`)."""
        ranges = {"hop_s": POSITIVE, "radius_m": POSITIVE, "reset_radius_m": POSITIVE,
                  "corner_reset_radius_m": POSITIVE, "corner_max_jump_m": POSITIVE, "max_match_m": POSITIVE,
                  "corner_sigma_m": POSITIVE, "corner_share": Range(0, 1), "corner_min_consistency": Range(0, 1),
                  "corner_floor": Range(0, 1, lo_open=True),
                  "rho_band": Range(0, 1, hi_open=True), "confirm": Range(1), "corners": OneOf(CORNER_SOURCES),
                  "turn_min_deg": POSITIVE, "turn_rate_deg_s": POSITIVE, "turn_side_s": POSITIVE,
                  "turn_smooth_s": POSITIVE, "turn_grid_s": POSITIVE, "angle_tolerance_deg": POSITIVE,
                  "turn_min_confidence": Range(0, 1, hi_open=True)}
        return {name: (check(getattr(self, name)), check) for name, check in ranges.items()}


def segmentation_lengths(model):
    """Window lengths of the online segmentation: every fixed training length and the
    mean duration of each variable-length class the model knows (§IV.4.6)."""
    fixed = {round(v, 3) for c, v in model.windows.items() if v is not None and c in model.classes}
    variable = {round(model.mean_durations[c], 3) for c, v in model.windows.items()
                if v is None and c in model.mean_durations}
    return sorted(fixed | variable)


@dataclass
class WindowDecisions:
    """Classified windows of one trace: arrays of t_start, t_end, length, label, rho."""

    t_start: np.ndarray
    t_end: np.ndarray
    length: np.ndarray
    label: np.ndarray
    rho: np.ndarray


def classify_windows(trace, model, params=None):
    """Classify every segmentation window of ``trace`` (needs the model's channels)."""
    params = params or DetectionParams()
    ch = compute_channels(trace, model.definition)
    parts = []
    for length in segmentation_lengths(model):
        s, e = sliding_windows(ch.t0, ch.t_end, length, params.hop_s)
        X, ok = window_features(ch, s, e)
        if ok.any():
            label, prob = _predict_merged(model, X[ok])
            label = np.where(prob >= params.min_probability, label, "uncertain")
            parts.append((s[ok], e[ok], np.full(int(ok.sum()), length), label))
    if not parts:
        empty = np.empty(0)
        return WindowDecisions(empty, empty, empty, np.empty(0, dtype=object), empty)
    s, e, L, lab = (np.concatenate([p[k] for p in parts]) for k in range(4))
    mean = np.array([model.mean_durations.get(c, np.nan) for c in lab])  # NaN ρ for "uncertain"
    return WindowDecisions(s, e, L, lab.astype(object), L / mean)


def _predict_merged(model, X):
    """Labels and their probability counted per POI type: Do_Entry and Do_Exit (EU and ED) name the same
    POI, so the floor applies to their summed probability; the label is the likelier of the pair."""
    proba = None
    if hasattr(model.pipeline, "predict_proba"):
        try:
            proba = np.asarray(model.pipeline.predict_proba(X), dtype=float)
        except AttributeError:  # SVC without probability estimates
            proba = None
    if proba is None:
        return model.predict_with_probability(X)
    classes = np.asarray(model.pipeline.classes_, dtype=object)
    label = classes[np.argmax(proba, axis=1)]
    merged = np.array([MERGED.get(c, c) for c in classes], dtype=object)
    prob = np.stack([proba[:, merged == g].sum(axis=1) for g in merged], axis=1)
    return label, prob[np.arange(len(label)), np.argmax(proba, axis=1)] if len(label) else np.empty(0)


@dataclass
class Candidate:
    """A detection candidate: a run of windows naming a POI (directly or as a sequence)."""

    t: float
    cls: str
    poi_type: str
    rho: float
    length: float
    kind: str  # "class", "sequence" or "turn"
    reason: str = ""  # why it is rejected before any POI search ("" = it is an event)
    event_t: float = None  # when the walker was at the POI (≤ t, the decision time); None: t
    angle: float = None  # turns: signed heading change (degrees, + right / clockwise)
    confidence: float = None  # turns: see turns.detect_turns
    turn_start: float = None  # turns: start of the fast part (the incoming direction is taken before it)


def _runs(labels):
    change = np.flatnonzero(labels[1:] != labels[:-1]) + 1
    return np.concatenate([[0], change]), np.concatenate([change, [len(labels)]])


def find_candidates(dec, params=None):
    """Candidates from classified windows, sorted by time (events have ``reason == ""``)."""
    params = params or DetectionParams()
    in_band = np.abs(dec.rho - 1.0) <= params.rho_band
    out = []
    for length in np.unique(dec.length):
        sel = np.flatnonzero(dec.length == length)
        sel = sel[np.argsort(dec.t_end[sel])]
        lab, t_end, rho, ok = dec.label[sel], dec.t_end[sel], dec.rho[sel], in_band[sel]
        starts, stops = _runs(lab)
        for a, b in zip(starts, stops):
            cls = lab[a]
            if cls not in CLASS_TO_POI:
                continue
            if not ok[a]:
                reason = f"rho {rho[a]:.2f} outside [{1 - params.rho_band:.2f}, {1 + params.rho_band:.2f}]"
                out.append(Candidate(float(t_end[b - 1]), cls, CLASS_TO_POI[cls], float(rho[a]), float(length),
                                     "class", reason))
            elif b - a < params.confirm:
                out.append(Candidate(float(t_end[b - 1]), cls, CLASS_TO_POI[cls], float(rho[a]), float(length),
                                     "class", f"unconfirmed ({b - a} window(s) < {params.confirm})"))
            else:  # the POI is passed at the centre of the confirming windows
                centre = float(np.mean(t_end[a:a + params.confirm]) - length / 2)
                out.append(Candidate(float(t_end[a + params.confirm - 1]), cls, CLASS_TO_POI[cls], float(rho[a]),
                                     float(length), "class", event_t=centre))
        out.extend(_sequence_candidates(lab, t_end, rho, ok, float(length), params))
    out.sort(key=lambda c: c.t)
    last = {}
    for c in out:  # one event per class/sequence within the refractory time (window lengths overlap)
        if c.reason:
            continue
        key = (c.poi_type, c.cls)
        if key in last and c.t - last[key] < params.refractory_s:
            c.reason = f"repeat of a {c.cls} event {c.t - last[key]:.1f} s earlier"
        else:
            last[key] = c.t
    return out


def _sequence_candidates(lab, t_end, rho, ok, length, params):
    """Regime changes NW↔US/DS confirmed on one window length (Static is skipped, a lift ride forgets)."""
    out = []
    regime = None
    starts, stops = _runs(lab)
    for a, b in zip(starts, stops):
        cls = lab[a]
        if b - a < params.confirm or not ok[a]:
            continue
        if cls in ("EU", "ED"):
            regime = None
        elif cls in STEADY:
            if regime is not None and (regime, cls) in SEQUENCE_TO_POI:
                out.append(Candidate(float(t_end[a + params.confirm - 1]), f"{regime}>{cls}",
                                     SEQUENCE_TO_POI[(regime, cls)], float(rho[a]), length, "sequence",
                                     event_t=float(t_end[a] - length)))  # the new regime's first window starts
            regime = cls
    return out


@dataclass
class POIDatabase:
    """POIs in a metric CRS: ids, types (Co/US/DS/E/Do), level sets, x, y."""

    ids: list
    types: np.ndarray
    levels: list
    x: np.ndarray
    y: np.ndarray
    angles: np.ndarray = None  # corners: turn angle (0–180°), NaN unknown
    arms: np.ndarray = None  # corners: (n, 2) azimuths (° clockwise from grid north) of the two ways leaving it

    def __post_init__(self):
        n = len(self.ids)
        self.angles = np.full(n, np.nan) if self.angles is None else np.asarray(self.angles, float)
        self.arms = np.full((n, 2), np.nan) if self.arms is None else np.asarray(self.arms, float).reshape(n, 2)

    @classmethod
    def from_records(cls, records, where="POI layer"):
        """From dicts/Features with poi_id, type, level, x, y (geometry point used when present)."""
        ids, types, levels, xs, ys, corner = [], [], [], [], [], []
        for i, rec in enumerate(records):
            attrs = rec.attributes if hasattr(rec, "attributes") else rec
            geom = getattr(rec, "geometry", None)
            ptype = attrs.get("type")
            if ptype not in POI_TYPES:
                raise InputError(f"{where}: feature {attrs.get('poi_id', i)}: field 'type' is {ptype!r}, "
                                 f"expected one of {', '.join(POI_TYPES)}")
            if geom is not None and not geom.is_empty:
                px, py = geom.centroid.x, geom.centroid.y
            else:
                px, py = attrs.get("x"), attrs.get("y")
            try:
                px, py = float(px), float(py)
            except (TypeError, ValueError) as exc:
                raise InputError(f"{where}: feature {attrs.get('poi_id', i)}: no point geometry and no numeric "
                                 "x / y fields") from exc
            ids.append(attrs.get("poi_id", i))
            types.append(ptype)
            levels.append(parse_levels(attrs.get("level")))
            xs.append(px)
            ys.append(py)
            corner.append([_optional_number(attrs, name, where, ids[-1]) for name in ("angle", "arm_a", "arm_b")])
        corner = np.array(corner, float).reshape(-1, 3)
        return cls(ids, np.array(types, dtype=object), levels, np.array(xs, float), np.array(ys, float),
                   corner[:, 0], corner[:, 1:])

    @classmethod
    def from_feature_set(cls, features, crs):
        """The POIs of a layer (``FeatureSet``: point geometries, or x / y fields) reprojected into
        ``crs`` (the metric CRS of the graph); an empty layer or one without a CRS is an error."""
        from pyproj import Transformer

        from ..crs import parse_crs

        where = f"POI layer '{features.name}'"
        to_crs = Transformer.from_crs(parse_crs(features.crs, where), parse_crs(crs), always_xy=True)
        records = []
        for f in features.features:
            attrs = dict(f.attributes)
            attrs.setdefault("poi_id", f.fid)
            if attrs["poi_id"] is None:
                attrs["poi_id"] = f.fid
            if f.geometry is not None and not f.geometry.is_empty:
                attrs["x"], attrs["y"] = to_crs.transform(f.geometry.centroid.x, f.geometry.centroid.y)
            elif attrs.get("x") is not None and attrs.get("y") is not None:
                attrs["x"], attrs["y"] = to_crs.transform(float(attrs["x"]), float(attrs["y"]))
            records.append(attrs)
        db = cls.from_records(records, where=where)
        if not len(db):
            raise InputError(f"{where} holds no POI")
        return db

    def __len__(self):
        return len(self.ids)

    def map_matched(self, graph, max_distance=3.0):
        """(database, unmatched ids): every POI projected onto the nearest graph edge of its level(s)
        (§V.3.5 "Map-match(Graph, POI_position)"), so that a reset puts the particles where the POI
        really is on the graph; POIs farther than ``max_distance`` from every such edge are left out."""
        from ..filter.graph_arrays import GraphArrays

        g = GraphArrays.from_navgraph(graph)
        keep, xs, ys, dropped = [], [], [], []
        for i in range(len(self)):
            dist, dp = g.project(self.x[i], self.y[i])
            if self.levels[i]:
                on = np.zeros(len(dist), dtype=bool)
                for lv in self.levels[i]:
                    on |= g.segments_on_level(lv)
                dist = np.where(on, dist, np.inf)
            j = int(np.argmin(dist))
            if not dist[j] <= max_distance:
                dropped.append(self.ids[i])
                continue
            x, y, _, _ = g.positions(np.array([j]), np.array([dp[j]]))
            keep.append(i)
            xs.append(float(x[0]))
            ys.append(float(y[0]))
        db = POIDatabase([self.ids[i] for i in keep], self.types[keep], [self.levels[i] for i in keep],
                         np.array(xs, float), np.array(ys, float), self.angles[keep], self.arms[keep])
        return db, dropped

    def corner_mismatch(self, index, turn_deg, heading_in_deg=np.nan):
        """|turn − corner| (degrees) of the corners ``index`` for a walker's turn of ``turn_deg`` (signed, +
        right): the expected turn is signed when ``heading_in_deg`` (the walker's direction of travel
        before it, map grid) comes along one of the corner's arms within 45°, else only sizes compare.
        A corner of unknown angle matches any turn (0)."""
        index = np.asarray(index, int)
        size = np.abs(abs(turn_deg) - self.angles[index])
        if not np.isfinite(heading_in_deg):
            return np.nan_to_num(size, nan=0.0)
        arms = self.arms[index]
        arrive = np.abs(_wrap_deg(heading_in_deg - (arms + 180.0)))  # arriving along arm a or b
        along = np.argmin(np.nan_to_num(arrive, nan=np.inf), axis=1)
        rows = np.arange(len(index))
        expected = _wrap_deg(arms[rows, 1 - along] - arms[rows, along] - 180.0)
        signed = np.abs(_wrap_deg(turn_deg - expected))
        out = np.where(arrive[rows, along] <= 45.0, signed, size)
        return np.nan_to_num(out, nan=0.0)

    def matching(self, poi_type, x, y, level=np.nan, turn=None):
        """(indices, distances from (x, y)) of the POIs of ``poi_type`` on ``level`` (NaN: any), nearest first.  A
        POI on another level is never one: the barometer says which level the walker is on, and a reset there
        would contradict it.  ``turn``: (signed angle, incoming direction, tolerance) in degrees: only corners
        turning like it (:meth:`corner_mismatch`)."""
        cand = np.flatnonzero(self.types == poi_type)
        if turn is not None and poi_type == "Co" and len(cand):
            cand = cand[self.corner_mismatch(cand, turn[0], turn[1]) <= turn[2]]
        if np.isfinite(level):
            cand = np.array([i for i in cand if not self.levels[i] or any(_same_level(lv, level)
                                                                        for lv in self.levels[i])], dtype=int)
        d = np.hypot(self.x[cand] - x, self.y[cand] - y)
        order = np.argsort(d, kind="stable")
        return cand[order], d[order]

    def nearest(self, poi_type, x, y, radius, level=np.nan, turn=None):
        """(index, distance) of the nearest POI of :meth:`matching` within ``radius``, or (None, distance to the
        nearest of them or None)."""
        cand, d = self.matching(poi_type, x, y, level, turn)
        if not len(cand):
            return None, None
        return (int(cand[0]), float(d[0])) if d[0] <= radius else (None, float(d[0]))


def _same_level(a, b):
    """Two levels are one (NaN, unknown, agrees with any)."""
    return not (np.isfinite(a) and np.isfinite(b)) or abs(float(a) - float(b)) < 0.5


def _wrap_deg(a):
    return (np.asarray(a, float) + 180.0) % 360.0 - 180.0


def _optional_number(attrs, name, where, poi_id):
    """A numeric attribute that may be absent or null (NaN then); anything else is an error."""
    value = attrs.get(name)
    if value is None or (isinstance(value, str) and not value.strip()):
        return np.nan
    try:
        return float(value)
    except (TypeError, ValueError) as exc:
        raise InputError(f"{where}: feature {poi_id}: field '{name}' is {value!r}, expected a number of degrees "
                         "or empty", field=name, feature=poi_id) from exc


@dataclass(frozen=True)
class POIMeasurement(PositionObservation):
    """A detection applied as a measurement of the map POIs it matches (a turn: the corners turning like it;
    ``points``: their reset points, metric), not a reset to one of them (:meth:`apply_to`, which the graph
    filter calls instead of ``reset_at``; a filter without it takes the nearest, (x, y), as a reset).  ``row``:
    the detection row, told the outcome."""

    points: tuple  # then DetectionParams.corner_sigma_m, corner_floor, corner_share, corner_min_consistency
    sigma: float
    floor: float
    share: float
    min_consistency: float
    row: dict = None

    def apply_to(self, flt):
        """Weigh the particles of ``flt`` (a GraphParticleFilter) by floor + N(d; 0, σ²), d the distance to the
        nearest of ``points`` (0 off the level), when the cloud is consistent with them: the prior mass of that
        Gaussian term (the consistency) ≥ ``min_consistency`` (else nothing changes: the detection or its POIs
        disagree with the cloud); then re-draw a share ``share`` × (1 − consistency) of the resampled particles
        around the points, each in proportion to the weight near it.  A wrong corner far from a right cloud
        moves nothing; a right one near a lost cloud gains it a foothold.  Returns whether it was applied."""
        x, y, lv, _ = flt._positions()
        pts = np.asarray(self.points, float).reshape(-1, 2) - flt.g.origin
        near = np.exp(-0.5 * ((x[:, None] - pts[:, 0]) ** 2 + (y[:, None] - pts[:, 1]) ** 2) / self.sigma ** 2)
        if np.isfinite(self.level):
            near[np.abs(lv - self.level) >= 0.5] = 0.0
        nearest = near.max(axis=1)  # the Gaussian term of the nearest point
        w, _ = normalise_log(flt.logw.astype(float))
        consistency = float(w @ nearest)
        if self.row is not None:
            self.row["consistency"] = consistency
        if consistency < self.min_consistency:
            if self.row is not None:
                self.row.update(accepted=False, reason=f"consistency {consistency:.3f} < {self.min_consistency:g} near "
                                                       "its POIs: it disagrees with the cloud")
            return False
        w = w * (self.floor + nearest)
        w /= w.sum()
        count = int(flt.rng.binomial(flt.n, self.share * (1.0 - consistency)))
        if count == 0:
            with np.errstate(divide="ignore"):
                flt.logw = np.log(w).astype(flt.logw.dtype)
            return True
        mass = w @ near
        flt._resample_to_uniform(w)
        fresh = flt.rng.choice(flt.n, count, replace=False)
        corner = flt.rng.choice(len(pts), count, p=mass / mass.sum() if mass.sum() > 0 else None)
        for c in np.unique(corner):
            flt._place(*self.points[c], self.radius, self.level, fresh[corner == c])
        return True


@dataclass
class POIObserver:
    """The filter's observer (``observe(step_index, t, estimate_xy, level)``): turns events
    into :class:`~pednav.core.filter.observations.PositionObservation` at the nearest POI."""

    candidates: list
    pois: POIDatabase
    params: DetectionParams = field(default_factory=DetectionParams)
    detections: list = field(default_factory=list)
    steps: object = None  # PDR Steps: with them the POI is searched where the walker was at the event and
    _next: int = 0  # the reset carries the POI forward by the PDR displacement walked since (decision lag)
    _history: list = field(default_factory=list)

    @property
    def keep_consistent(self):
        """Read by the graph filter: see ``GraphParticleFilter.reset_at``."""
        return self.params.keep_consistent

    def observe(self, step_index, t, estimate_xy, level):
        out = []
        self._history.append((float(t), estimate_xy, level))
        while self._next < len(self.candidates) and self.candidates[self._next].t <= t:
            cand = self.candidates[self._next]
            self._next += 1
            if (cand.t if cand.event_t is None else cand.event_t) < self._history[0][0]:
                continue  # passed before the replay's first step (a later START_TIME or start): not its event
            then_t = t if self.steps is None or cand.event_t is None else min(float(cand.event_t), t)
            seen_t, then_xy, then_level = self._at(then_t)
            heading_in = np.nan
            if cand.turn_start is not None:  # the estimate's direction of travel before the turn (its mean
                t_in = min(float(cand.turn_start), t) - 0.5 * self.params.turn_side_s  # lags near a corner)
                heading_in = _heading_between(self._at(t_in - 2 * self.params.turn_side_s)[1], self._at(t_in)[1])
            # the POI on the level the filter is on now (the barometer's count): a reset never changes the level
            row, idx = self.search(cand, step_index, then_xy, level, heading_in)
            if idx is None:
                continue
            if cand.poi_type in SAME_LEVEL_POIS:  # searched where the estimate was at its last step before the event
                moved = self._vertical_between(min(seen_t, then_t), t)
                if moved is not None or not _same_level(then_level, level):
                    what = f"a vertical move ({moved})" if moved is not None else \
                        f"a level change ({then_level:g} → {level:g})"
                    row.update(accepted=False, reason=f"{what} since the {SAME_LEVEL_POIS[cand.poi_type]}")
                    continue
            dx, dy = self._displacement(then_t, t)
            rx, ry = row["poi_x"] + dx, row["poi_y"] + dy
            jump = float(np.hypot(rx - estimate_xy[0], ry - estimate_xy[1]))
            row["jump"] = jump
            if not jump <= self.params.radius_m:
                row.update(accepted=False, reason=f"reset point {jump:.1f} m from the estimate > R")
                continue
            if self.params.corner_measure if cand.poi_type == "Co" else self.params.poi_measure:
                out.append(self._measurement(cand, step_index, row, then_xy, level, heading_in, (dx, dy)))
                continue
            if cand.kind == "turn" and jump > self.params.corner_max_jump_m:
                row.update(accepted=False, reason=f"corner reset point {jump:.1f} m from the estimate > "
                                                  f"{self.params.corner_max_jump_m:g} m: it disagrees with the cloud")
                continue
            # the POI is map-matched (POIDatabase.map_matched); the filter re-initialises on the graph near it
            spread = self.params.corner_reset_radius_m if cand.kind == "turn" else self.params.reset_radius_m
            radius = spread + 0.1 * float(np.hypot(dx, dy))
            out.append(PositionObservation(step_index, rx, ry, radius, float(level),
                                           f"poi:{cand.poi_type}:{row['poi_id']}"))
        return out

    def _measurement(self, cand, step_index, row, search_xy, level, heading_in, displacement):
        """``cand`` as a :class:`POIMeasurement` of every POI of its type within R of ``search_xy`` (a turn:
        every corner turning like it), each carried forward by the PDR ``displacement`` walked since the event."""
        p = self.params
        turn = None if cand.angle is None else (cand.angle, heading_in, p.angle_tolerance_deg)
        idx, dist = self.pois.matching(cand.poi_type, search_xy[0], search_xy[1], level, turn)
        idx = idx[dist <= p.radius_m]
        points = tuple((float(self.pois.x[i] + displacement[0]), float(self.pois.y[i] + displacement[1]))
                       for i in idx)
        row["matches"] = len(points)
        spread = p.corner_reset_radius_m if cand.kind == "turn" else p.reset_radius_m
        radius = spread + 0.1 * float(np.hypot(*displacement))
        return POIMeasurement(step_index, *points[0], radius, float(level), f"poi:{cand.poi_type}:{row['poi_id']}",
                                 points=points, sigma=p.corner_sigma_m, floor=p.corner_floor, share=p.corner_share,
                                 min_consistency=p.corner_min_consistency, row=row)

    def _at(self, t):
        """The (t, estimate, level) recorded at the last step at or before ``t`` (the first one if none)."""
        k = np.searchsorted([h[0] for h in self._history], t, side="right") - 1
        return self._history[max(int(k), 0)]

    def _vertical_between(self, t0, t1):
        """The mode of a barometric vertical move of the PDR steps overlapping (t0, t1], or None."""
        meta = getattr(self.steps, "meta", None) or {}
        return next((seg.get("mode", "level change") for seg in meta.get("vertical_segments", ())
                     if seg["t_start"] <= t1 and seg["t_end"] > t0), None)

    def _displacement(self, t0, t1):
        """PDR displacement (x east, y north) of the steps in (t0, t1]."""
        if self.steps is None or t1 <= t0:
            return 0.0, 0.0
        st = np.asarray(self.steps.t, float)
        sel = (st > t0) & (st <= t1)
        length = np.nan_to_num(np.asarray(self.steps.length, float)[sel])
        heading = np.asarray(self.steps.heading, float)[sel]
        return float(np.sum(length * np.sin(heading))), float(np.sum(length * np.cos(heading)))

    def search(self, cand, step_index, estimate_xy, level, heading_in=np.nan):
        """Record ``cand`` searched around ``estimate_xy``; returns (row, POI index or None).  A turn
        (``cand.angle``) matches only corners turning like it, to its side when ``heading_in`` (degrees, the
        walker's direction of travel before it) is known."""
        row = {"step": step_index, "t": cand.t, "event_t": cand.t if cand.event_t is None else cand.event_t,
               "cls": cand.cls, "poi_type": cand.poi_type, "rho": cand.rho,
               "window_s": cand.length, "kind": cand.kind, "search_x": None, "search_y": None, "found": False,
               "poi_id": None, "poi_x": None, "poi_y": None, "distance": None, "accepted": False, "jump": None,
               "reason": cand.reason, "angle": cand.angle, "confidence": cand.confidence, "poi_angle": None,
               "matches": None, "consistency": None}
        self.detections.append(row)
        if estimate_xy is not None and all(v is not None and np.isfinite(v) for v in estimate_xy):
            row["search_x"], row["search_y"] = float(estimate_xy[0]), float(estimate_xy[1])
        if cand.reason:
            return row, None
        if row["search_x"] is None:
            row["reason"] = "no propagated position to search around"
            return row, None
        level = np.nan if level is None else float(level)
        turn = None if cand.angle is None else (cand.angle, heading_in, self.params.angle_tolerance_deg)
        idx, dist = self.pois.nearest(cand.poi_type, row["search_x"], row["search_y"], self.params.radius_m,
                                      level, turn)
        row["distance"] = dist
        if idx is None:
            like = "" if turn is None else f" turning {cand.angle:+.0f}° ± {turn[2]:g}°"
            row["reason"] = (f"no {cand.poi_type} POI{like} within R={self.params.radius_m:g} m" +
                             (f" (nearest {dist:.1f} m)" if dist is not None else " (none of that type)"))
            return row, None
        angle = self.pois.angles[idx]
        row.update(found=True, poi_id=self.pois.ids[idx], poi_x=float(self.pois.x[idx]),
                   poi_y=float(self.pois.y[idx]), accepted=True, jump=dist, reason="accepted",
                   poi_angle=float(angle) if np.isfinite(angle) else None)
        return row, idx


def _heading_between(xy0, xy1, min_m=1.0):
    """Azimuth (degrees) from ``xy0`` to ``xy1``, NaN when either is unknown or they are closer than ``min_m``."""
    if xy0 is None or xy1 is None:
        return np.nan
    dx, dy = float(xy1[0]) - float(xy0[0]), float(xy1[1]) - float(xy0[1])
    return float(np.degrees(np.arctan2(dx, dy))) if np.hypot(dx, dy) >= min_m else np.nan


def turn_candidates(steps, params=None):
    """Co candidates from the turns of the PDR step headings (:func:`.turns.detect_turns`): decided at the
    end of the after window, the POI passed at the turn's peak; low-confidence turns and turns during a
    barometric vertical move (stairwell landings, lifts: ``steps.meta["vertical_segments"]``) are kept,
    rejected."""
    params = params or DetectionParams()
    vertical = [(seg["t_start"], seg["t_end"], seg.get("mode", "level change"))
                for seg in getattr(steps, "meta", {}).get("vertical_segments", ())]
    out = []
    for turn in detect_turns(steps.t, steps.heading, params):
        reason = "" if turn.confidence >= params.turn_min_confidence else \
            f"turn confidence {turn.confidence:.2f} < {params.turn_min_confidence:g}"
        lo, hi = turn.t_start - params.turn_side_s, turn.t_end + params.turn_side_s
        on = next((mode for a, b, mode in vertical if a <= hi and b >= lo), None)
        if on is not None and not reason:  # the landings of a stairwell, or turning in a lift: not a corridor corner
            reason = f"turn during a vertical move ({on})"
        out.append(Candidate(turn.decided, "turn", "Co", None, turn.t_end - turn.t_start, "turn", reason,
                             event_t=turn.t, angle=turn.angle, confidence=turn.confidence, turn_start=turn.t_start))
    return out


def candidates_for(trace, model, params=None, steps=None):
    """Candidates for ``trace`` (what :class:`POIObserver` consumes): the classified windows (``model``; None:
    corners only) with the barometric check of elevator events (:func:`check_vertical_speed`), and the turns
    of the PDR ``steps`` (default: ``run_pdr(trace)``) as corners when ``params.corners`` says so."""
    params = params or DetectionParams()
    if model is None and params.corners != "turns":
        raise InputError(f"corners={params.corners!r} needs a motion model (MODEL)", field="MODEL")
    cands = []
    if model is not None:
        cands = check_vertical_speed(find_candidates(classify_windows(trace, model, params), params), trace, params)
        if params.corners == "turns":
            cands = [c for c in cands if c.poi_type != "Co"]
    if params.corners in ("turns", "both"):
        if steps is None:
            from ..pdr import run_pdr

            steps = run_pdr(trace)
        turns = turn_candidates(steps, params)
        events = [c.t for c in turns if not c.reason]
        for c in cands:  # "both": a classifier corner near a turn is that turn
            if c.poi_type == "Co" and not c.reason and any(abs(c.t - t) < params.refractory_s for t in events):
                c.reason = "repeat of a turn event"
        cands += turns
    return sorted(cands, key=lambda c: c.t)  # a settled top/bottom of stairs is decided later


def check_vertical_speed(candidates, trace, params, span_s=2.0, metres_per_hpa=8.3):
    """Consistency of an event with the barometer: reject E events whose vertical speed over the last
    ``span_s`` is below ``lift_speed_mps`` (a lift climbs ≈ 1 m/s, a staircase ≈ 0.15–0.3 m/s), and stairs
    sequences without the climb / descent they name over ``flight_span_s``.  Without a barometer nothing
    is checked."""
    p = trace.pressure
    if p is None or len(p) < 2:
        return candidates
    tp, hp = np.asarray(p.t, float), -metres_per_hpa * np.asarray(p.values, float)
    ok = np.isfinite(hp)
    tp, hp = tp[ok], hp[ok]
    for c in candidates:
        if c.reason or len(tp) < 2:
            continue
        if c.poi_type == "E":
            a, b = np.interp([c.t - span_s, c.t], tp, hp)
            speed = abs(b - a) / span_s
            if speed < params.lift_speed_mps:
                c.reason = f"barometric vertical speed {speed:.2f} m/s < {params.lift_speed_mps:g} m/s: not a lift"
        elif c.kind == "sequence":  # a flight climbs (US) or descends (DS) before its top/bottom is named
            up = "US" in c.cls.split(">")
            end_of_flight = c.cls.endswith(">NW")
            need = params.flight_rise_m if end_of_flight else 0.3 * params.flight_rise_m
            a, b = np.interp([c.t - params.flight_span_s, c.t], tp, hp)
            rise = (b - a) if up else (a - b)
            if rise < need:
                c.reason = (f"barometric {'rise' if up else 'descent'} {rise:.1f} m over the last "
                            f"{params.flight_span_s:g} s < {need:.1f} m: no flight of stairs")
            elif end_of_flight and c.event_t is not None and params.settle_s > 0:
                # the end of a flight, not a landing: the height stays flat for settle_s; decided then
                c.t = max(c.t, float(c.event_t) + params.settle_s)
                a, b = np.interp([c.event_t, c.event_t + params.settle_s], tp, hp)
                more = (b - a) if up else (a - b)
                if more >= 0.3 * params.flight_rise_m:
                    c.reason = (f"{'climbs' if up else 'descends'} {more:.1f} m more in the {params.settle_s:g} s "
                                "after: a landing, not the end of the stairs")
            elif not end_of_flight and c.event_t is not None:  # the foot of a flight follows flat walking
                a, b = np.interp([c.event_t - params.flight_span_s, c.event_t], tp, hp)
                before = (b - a) if up else (a - b)
                if before >= 0.5 * params.flight_rise_m:
                    c.reason = (f"already {'climbed' if up else 'descended'} {before:.1f} m in the "
                                f"{params.flight_span_s:g} s before: a landing, not the end of the stairs")
    return candidates


def replay_observer(trace, graph, pois, model, params=None, steps=None):
    """The POI-reset hook for :func:`pednav.core.replay.run_replay`: ``(observer, dropped)``.

    ``graph`` is the metric graph the replay runs on, ``pois`` a :class:`POIDatabase` in its
    CRS; the POIs are map-matched onto the graph (``dropped``: ids of those too far from it)
    and, with the PDR ``steps`` the replay uses, the decision lag is corrected."""
    params = params or DetectionParams()
    db, dropped = pois.map_matched(graph, params.max_match_m)
    return POIObserver(candidates_for(trace, model, params, steps), db, params, steps=steps), dropped


def detect_pois(trace, model, pois, positions, params=None, progress=None, steps=None):
    """Offline detection over a whole trace: ``positions(t) -> (x, y, level)`` arrays give the
    searched position at each candidate time (e.g. the reference or a PDR track); a turn is searched
    where the walker was at its peak, with the direction of travel before it.  ``model`` None: corners
    only (``params.corners == "turns"``).  Returns the detection rows (dicts, see :class:`POIObserver`)."""
    params = params or DetectionParams()
    if progress:
        progress(0.0, "classifying windows")
    cands = candidates_for(trace, model, params, steps)
    obs = POIObserver(cands, pois, params)
    if cands:
        at = np.array([c.t if c.kind != "turn" else c.event_t for c in cands])
        x, y, lv = positions(at)
        before = np.array([np.nan if c.turn_start is None else c.turn_start for c in cands])
        x0, y0, _ = positions(before - params.turn_side_s)  # the walker's direction of travel before the turn
        x1, y1, _ = positions(before)
        for i, c in enumerate(cands):
            xy = (x[i], y[i]) if np.isfinite(x[i]) and np.isfinite(y[i]) else None
            heading_in = _heading_between((x0[i], y0[i]), (x1[i], y1[i]))
            obs.search(c, None, xy, lv[i], heading_in)
    if progress:
        progress(1.0, f"{len(cands)} candidates, {sum(r['accepted'] for r in obs.detections)} accepted")
    return obs.detections


def detection_records(rows, to_output=None):
    """Detection rows as (attributes, (x, y) or None) in the output CRS: the point is the POI
    when one was found, else the searched position.  ``to_output(x, y)`` reprojects."""
    out = []
    for r in rows:
        attrs = {"step": r["step"], "time": r["t"], "class": r["cls"], "type": r["poi_type"], "rho": r["rho"],
                 "window_s": r["window_s"], "kind": r["kind"], "found": r["found"],
                 "poi_id": None if r["poi_id"] is None else str(r["poi_id"]), "distance": r["distance"],
                 "accepted": r["accepted"], "jump": r["jump"], "reason": r["reason"], "angle": r.get("angle"),
                 "confidence": r.get("confidence"), "poi_angle": r.get("poi_angle"), "matches": r.get("matches"),
                 "consistency": r.get("consistency")}
        for a, b in (("search_x", "search_y"), ("poi_x", "poi_y")):
            x, y = r[a], r[b]
            if x is not None and to_output is not None:
                x, y = (float(v) for v in to_output(x, y))
            attrs[a], attrs[b] = x, y
        xy = (attrs["poi_x"], attrs["poi_y"]) if r["found"] else (
            (attrs["search_x"], attrs["search_y"]) if attrs["search_x"] is not None else None)
        out.append((attrs, xy))
    return out


def trace_positions(trace, source="auto", height=1.75):
    """``(positions, metric_crs, used)``: ``positions(t) -> (x, y, level)`` arrays on the trace's
    reference (``"reference"``) or a point-launched PDR track from the first GNSS fix (``"pdr"``);
    ``"auto"`` takes the reference when there is one.  NaN outside the track's time span."""
    ref = trace.reference
    if source not in ("auto", "reference", "pdr"):
        raise InputError(f"position source '{source}': expected auto, reference or pdr")
    if source in ("auto", "reference") and ref is not None and len(ref) >= 2:
        x, y, frame = ref.to_metric()
        order = np.argsort(ref.t, kind="stable")
        rt, rx, ry, rl = np.asarray(ref.t, float)[order], x[order], y[order], np.asarray(ref.level, float)[order]
        return _interpolator(rt, rx, ry, rl), frame.metric, "reference"
    if source == "reference":
        raise InputError(f"trace '{trace.name}' has no reference to search POIs around (use POSITIONS=pdr)")
    from ..pdr import run_pdr, start_position, trace_frame
    from ..traces.model import dead_reckon

    frame = trace_frame(trace)
    if frame is None:
        raise InputError(f"trace '{trace.name}' has neither GNSS nor a reference: no frame to place a PDR track in")
    steps = run_pdr(trace, height, frame=frame)
    if not len(steps):
        raise InputError(f"trace '{trace.name}': PDR found no step")
    sx, sy, _, _ = start_position(trace, frame)
    xy = dead_reckon(steps, (sx, sy))[1:]
    level = np.cumsum(np.nan_to_num(np.asarray(steps.level_change, float)))
    return _interpolator(np.asarray(steps.t, float), xy[:, 0], xy[:, 1], level), frame.metric, "pdr"


def _interpolator(t, x, y, level):
    def positions(q):
        q = np.asarray(q, dtype=float)
        inside = (q >= t[0]) & (q <= t[-1])
        px = np.where(inside, np.interp(q, t, x), np.nan)
        py = np.where(inside, np.interp(q, t, y), np.nan)
        lv = level[np.clip(np.searchsorted(t, q, side="right") - 1, 0, len(t) - 1)]
        return px, py, np.where(inside, lv, np.nan)

    return positions
