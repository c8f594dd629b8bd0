"""Online POI detection (§IV.4.6, §V.3.5, Figure 56).

The signal is segmented with several window lengths (the fixed training lengths,
1.5 s by default, plus the mean duration of each variable-length class: corners,
doors), every window is classified, and each output weighed by
ρ = t_segmentation / t_mean(class) (E. 76): outside the band [1 − b, 1 + b] the
class is rejected.  A class names a POI directly (Co→Co, EU/ED→E, Do_*→Do) or
a sequence of two regimes does (NW→US bottom of stairs, US→NW top, NW→DS top,
DS→NW bottom).  Each window ends at its decision time, so the decisions are
causal (the zero-phase filters look ahead by their own support, < 0.5 s).

:class:`POIObserver` implements the particle filter's observer protocol: at a
detection it searches the POI of that type nearest the propagated position
within R and returns a position observation there; every candidate is recorded
in ``detections`` (accepted or not, with the reason)."""

from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError
from ..levels import parse_levels
from . import CLASS_TO_POI, POI_TYPES, SEQUENCE_TO_POI
from .features import compute_channels, sliding_windows, window_features

STEADY = ("NW", "US", "DS")  # regimes whose changes name stairs POIs

#: Fields of a detections layer (one row per candidate, accepted or not).
DETECTION_FIELDS = [("step", int), ("time", float), ("class", str), ("type", str), ("rho", float),
                    ("window_s", float), ("kind", str), ("search_x", float), ("search_y", float), ("found", bool),
                    ("poi_id", str), ("poi_x", float), ("poi_y", float), ("distance", float), ("accepted", bool),
                    ("jump", float), ("reason", str)]


@dataclass
class DetectionParams:
    """Detection settings (docs/motion.md lists them with the thesis references)."""

    hop_s: float = 0.5  # a decision every hop on each window length
    rho_band: float = 0.25  # accept ρ in [1 − band, 1 + band]
    confirm: int = 3  # consecutive windows of one class before it counts
    min_probability: float = 0.6  # a window's class counts only with this classifier probability (precision first)
    radius_m: float = 10.0  # R: POI search radius around the propagated position
    reset_radius_m: float = 1.5  # spread of the re-initialised particles around the POI
    refractory_s: float = 6.0  # one event per class (or sequence) within this time
    level_tolerance: float = 1.0  # |level − POI level| allowed for stairs POIs (E: any level)

    def validate(self):
        for name in ("hop_s", "radius_m", "reset_radius_m"):
            if not getattr(self, name) > 0:
                raise InputError(f"detection parameter {name} must be > 0 (got {getattr(self, name)})")
        if not 0 <= self.rho_band < 1:
            raise InputError(f"detection parameter rho_band must be in [0, 1) (got {self.rho_band})")
        if int(self.confirm) < 1:
            raise InputError(f"detection parameter confirm must be ≥ 1 (got {self.confirm})")
        return self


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
    params = (params or DetectionParams()).validate()
    ch = compute_channels(trace, model.definition)
    parts = []
    for length in segmentation_lengths(model):
        s, e = sliding_windows(ch.t0, ch.t_end, length, params.hop_s)
        X, ok = window_features(ch, s, e)
        if ok.any():
            label, prob = model.predict_with_probability(X[ok])
            label = np.where(prob >= params.min_probability, label, "uncertain")
            parts.append((s[ok], e[ok], np.full(int(ok.sum()), length), label))
    if not parts:
        empty = np.empty(0)
        return WindowDecisions(empty, empty, empty, np.empty(0, dtype=object), empty)
    s, e, L, lab = (np.concatenate([p[k] for p in parts]) for k in range(4))
    mean = np.array([model.mean_durations.get(c, np.nan) for c in lab])  # NaN ρ for "uncertain"
    return WindowDecisions(s, e, L, lab.astype(object), L / mean)


@dataclass
class Candidate:
    """A detection candidate: a run of windows naming a POI (directly or as a sequence)."""

    t: float
    cls: str
    poi_type: str
    rho: float
    length: float
    kind: str  # "class" or "sequence"
    reason: str = ""  # why it is rejected before any POI search ("" = it is an event)


def _runs(labels):
    change = np.flatnonzero(labels[1:] != labels[:-1]) + 1
    return np.concatenate([[0], change]), np.concatenate([change, [len(labels)]])


def find_candidates(dec, params=None):
    """Candidates from classified windows, sorted by time (events have ``reason == ""``)."""
    params = (params or DetectionParams()).validate()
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
            else:
                out.append(Candidate(float(t_end[a + params.confirm - 1]), cls, CLASS_TO_POI[cls], float(rho[a]),
                                     float(length), "class"))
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
                                     SEQUENCE_TO_POI[(regime, cls)], float(rho[a]), length, "sequence"))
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

    @classmethod
    def from_records(cls, records, where="POI layer"):
        """From dicts/Features with poi_id, type, level, x, y (geometry point used when present)."""
        ids, types, levels, xs, ys = [], [], [], [], []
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
        return cls(ids, np.array(types, dtype=object), levels, np.array(xs, float), np.array(ys, float))

    def __len__(self):
        return len(self.ids)

    def nearest(self, poi_type, x, y, radius, level=np.nan, level_tolerance=1.0):
        """(index, distance) of the nearest POI of ``poi_type`` within ``radius`` on a compatible
        level, or (None, distance to the nearest of that type or None)."""
        cand = np.flatnonzero(self.types == poi_type)
        if not len(cand):
            return None, None
        if np.isfinite(level) and poi_type != "E":
            tol = 0.5 if poi_type in ("Co", "Do") else level_tolerance + 0.5
            cand = np.array([i for i in cand if not self.levels[i] or
                             min(abs(lv - level) for lv in self.levels[i]) < tol], dtype=int)
            if not len(cand):
                return None, None
        d = np.hypot(self.x[cand] - x, self.y[cand] - y)
        k = int(np.argmin(d))
        return (int(cand[k]), float(d[k])) if d[k] <= radius else (None, float(d[k]))


@dataclass
class POIObserver:
    """The filter's observer (``observe(step_index, t, estimate_xy, level)``): turns events
    into :class:`~pednav.core.filter.observations.PositionObservation` at the nearest POI."""

    candidates: list
    pois: POIDatabase
    params: DetectionParams = field(default_factory=DetectionParams)
    detections: list = field(default_factory=list)
    _next: int = 0

    def observe(self, step_index, t, estimate_xy, level):
        from ..filter.observations import PositionObservation

        out = []
        while self._next < len(self.candidates) and self.candidates[self._next].t <= t:
            cand = self.candidates[self._next]
            self._next += 1
            row, idx = self.search(cand, step_index, estimate_xy, level)
            if idx is not None:
                levels = self.pois.levels[idx]
                lv = min(levels, key=lambda v: abs(v - level)) if levels and np.isfinite(level) else level
                # the filter map-matches: it re-initialises its particles on the graph near the POI
                out.append(PositionObservation(step_index, row["poi_x"], row["poi_y"], self.params.reset_radius_m,
                                               float(lv), f"poi:{cand.poi_type}:{row['poi_id']}"))
        return out

    def search(self, cand, step_index, estimate_xy, level):
        """Record ``cand`` searched around ``estimate_xy``; returns (row, POI index or None)."""
        row = {"step": step_index, "t": cand.t, "cls": cand.cls, "poi_type": cand.poi_type, "rho": cand.rho,
               "window_s": cand.length, "kind": cand.kind, "search_x": None, "search_y": None, "found": False,
               "poi_id": None, "poi_x": None, "poi_y": None, "distance": None, "accepted": False, "jump": None,
               "reason": cand.reason}
        self.detections.append(row)
        if estimate_xy is not None and all(v is not None and np.isfinite(v) for v in estimate_xy):
            row["search_x"], row["search_y"] = float(estimate_xy[0]), float(estimate_xy[1])
        if cand.reason:
            return row, None
        if row["search_x"] is None:
            row["reason"] = "no propagated position to search around"
            return row, None
        level = np.nan if level is None else float(level)
        idx, dist = self.pois.nearest(cand.poi_type, row["search_x"], row["search_y"], self.params.radius_m,
                                      level, self.params.level_tolerance)
        row["distance"] = dist
        if idx is None:
            row["reason"] = (f"no {cand.poi_type} POI within R={self.params.radius_m:g} m" +
                             (f" (nearest {dist:.1f} m)" if dist is not None else " (none of that type)"))
            return row, None
        row.update(found=True, poi_id=self.pois.ids[idx], poi_x=float(self.pois.x[idx]),
                   poi_y=float(self.pois.y[idx]), accepted=True, jump=dist, reason="accepted")
        return row, idx


def candidates_for(trace, model, params=None):
    """Classified windows → candidates for ``trace`` (what :class:`POIObserver` consumes)."""
    params = (params or DetectionParams()).validate()
    return find_candidates(classify_windows(trace, model, params), params)


def detect_pois(trace, model, pois, positions, params=None, progress=None):
    """Offline detection over a whole trace: ``positions(t) -> (x, y, level)`` arrays give the
    searched position at each candidate time (e.g. the reference or a PDR track).
    Returns the detection rows (dicts, see :class:`POIObserver`)."""
    params = (params or DetectionParams()).validate()
    if progress:
        progress(0.0, "classifying windows")
    cands = candidates_for(trace, model, params)
    obs = POIObserver(cands, pois, params)
    if cands:
        x, y, lv = positions(np.array([c.t for c in cands]))
        for i, c in enumerate(cands):
            xy = (x[i], y[i]) if np.isfinite(x[i]) and np.isfinite(y[i]) else None
            obs.search(c, None, xy, lv[i])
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
                 "accepted": r["accepted"], "jump": r["jump"], "reason": r["reason"]}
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
    from ..trace import dead_reckon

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
