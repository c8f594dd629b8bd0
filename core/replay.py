"""Replay of a recorded walk on the map: PDR, the graph particle filter, the
baselines (PDR only, surface filter) and the evaluation, in one call.

This is the API of the replay dock and of ``pednav:replay``::

    result = run_replay(trace, graph, ReplayConfig(particles=2000, seed=1), reference=trace.reference)
    result.x[i], result.y[i]          # filtered position at step i (graph CRS)
    result.cloud_xy[i], cloud_w[i]    # ≤ cloud_size particles of step i (x, y float64) for drawing
    result.stats["graph"]["p75"]      # error statistics when a reference is given

Everything is in the graph's metric CRS (a graph in a geographic CRS is
reprojected to its UTM zone; GNSS and the reference are reprojected into it).
"""

from dataclasses import dataclass, field, fields, replace
from typing import Optional

import numpy as np
import shapely
from pyproj import Transformer

from .angles import azimuth_deg
from .crs import LocalFrame, parse_crs
from .errors import InputError
from .filter.common import GnssObservations, barometric_levels
from .filter.graph_arrays import GraphArrays
from .filter.graph_filter import GraphParticleFilter
from .filter.params import FilterParams
from .filter.surface_filter import GraphPrior, SurfaceParticleFilter, walkable_by_level
from .log import get_logger
from .parameters import NON_NEGATIVE, POSITIVE, OneOf, Range, param, settings
from .pdr import PdrParams
from .progress import no_progress, sub_progress
from .sizes import check_particle_size
from .start import Start, check_start_level, choose_start, fix_accuracy, start_level_on_map, start_time_of, steps_from
from .traces.model import dead_reckon
from .trajectory_evaluation import MetricReference, check_overlap, error_stats, errors_at_steps, evaluate

LOG = get_logger("replay")
MODELS = ("auto", "graph", "map")  # ReplayConfig.model

PER_STEP_FIELDS = ("x", "y", "spread", "best_x", "best_y", "edge", "level", "k", "beta", "alpha",
                   "heading_offset", "neff", "likelihood", "resampled", "recovered", "observations", "gnss_fix",
                   "hypotheses", "injected")


@settings("replay setting")
class ReplayConfig:
    """Replay settings: run size, seed and walker, with the PDR and the filter parameters as parts."""

    particles: int = param(2000, "Particles", "Np: particles of the filters.", check=Range(1))
    seed: int = param(0, "Random seed", "Seed of the numpy Generator: same inputs + seed → same output.",
                      check=NON_NEGATIVE)
    height: float = param(1.75, "Walker height", "The walker's height h of the step-length model "
                          "s = h·(a·f + b) + c (E. 15).", unit="m", check=POSITIVE)
    cloud_size: int = param(200, "Cloud size", "Particles kept per step for drawing the cloud (a fixed subsample).",
                            check=NON_NEGATIVE)
    model: str = param("auto", "Filter model", "The filtered run: auto (the default: the map model when walkable "
                       "polygons are given, else the graph filter), graph (particles on the graph edges), map "
                       "(particles free inside the walkable polygons, killed at walls, the graph as a prior); "
                       "docs/filter.md.", check=OneOf(MODELS))
    pdr: PdrParams = field(default_factory=PdrParams)
    filter: FilterParams = field(default_factory=FilterParams)

    #: The name under which a flat settings mapping gives the PDR parameters (a dict of PdrParams fields).
    PDR_SETTING = "pdr_params"

    @classmethod
    def of(cls, **settings):
        """A config from flat settings (a runs file, a form): the own fields, ``pdr_params`` (a dict of
        :class:`~pednav.core.pdr.PdrParams` fields) and any :class:`FilterParams` field."""
        own = {f.name for f in fields(cls)} - {"pdr", "filter"}
        unknown = set(settings) - own - {cls.PDR_SETTING} - {f.name for f in fields(FilterParams)}
        if unknown:
            raise InputError(f"unknown replay setting(s): {', '.join(sorted(unknown))}")
        pdr = settings.get(cls.PDR_SETTING) or {}
        try:
            pdr = pdr if isinstance(pdr, PdrParams) else PdrParams(**pdr)
        except TypeError as exc:
            raise InputError(f"unknown PDR parameter in {sorted(pdr)}: {exc}", field=cls.PDR_SETTING) from exc
        flt = FilterParams(**{k: v for k, v in settings.items() if k not in own and k != cls.PDR_SETTING})
        return cls(**{k: v for k, v in settings.items() if k in own}, pdr=pdr, filter=flt)

    @classmethod
    def setting_names(cls):
        """The flat names :meth:`of` takes, in order: own fields, ``pdr_params``, then the filter's."""
        own = [f.name for f in fields(cls) if f.name not in ("pdr", "filter")]
        return own + [cls.PDR_SETTING] + [f.name for f in fields(FilterParams)]

    def setting(self, name):
        """The value of flat setting ``name`` (``pdr_params``: the PdrParams fields that differ from theirs)."""
        if name == self.PDR_SETTING:
            default = PdrParams()
            return {f.name: getattr(self.pdr, f.name) for f in fields(PdrParams)
                    if getattr(self.pdr, f.name) != getattr(default, f.name)}
        return getattr(self.filter if name in {f.name for f in fields(FilterParams)} else self, name)

    def filter_model(self, has_walkable):
        """The filtered run's model: "graph" or "map" (``model`` "auto": "map" when walkable polygons are given)."""
        if self.model == "map" and not has_walkable:
            raise InputError("the map model needs walkable polygons (WALKABLE)", field="WALKABLE")
        return ("map" if has_walkable else "graph") if self.model == "auto" else self.model


@dataclass
class ReplayResult:
    """Per-step arrays of a replay (length n = number of steps), all in ``crs``.

    Fields of ``filtered`` (dict of arrays): see ``PER_STEP_FIELDS``: weighted mean ``x, y`` and its 1σ
    ``spread``; ``best_x, best_y`` the mean on the edge holding most weight, ``edge`` its id; ``level``
    (weighted majority), ``k`` (k̂), ``beta`` (β̂, rad), ``alpha`` (α̂ majority), ``heading_offset`` (γ̂,
    rad), ``neff``, ``resampled``, ``recovered``, ``observations`` (position resets applied),
    ``gnss_fix`` (index of the GNSS fix used, −1 none).  Errors are NaN where not evaluated."""

    crs: object
    t: np.ndarray
    steps: object
    filtered: Optional[dict]  # None without a map
    cloud_xy: Optional[np.ndarray]  # (n, m, 2) float64 map coordinates (None without a map)
    cloud_w: Optional[np.ndarray]  # (n, m) float32, weights × Np (1 = average)
    pdr_xy: np.ndarray  # (n, 2): PDR-only position after each step
    pdr_level: np.ndarray  # (n,): PDR-only level: start level + barometric changes
    start_xy: tuple
    start_level: float
    start_source: str  # "start", "reference" or "gnss" (see core.start)
    gnss: GnssObservations
    config: ReplayConfig
    start: Optional[Start] = None  # the chosen start: σ, time, source
    level_source: str = ""  # where start_level came from: START_LEVEL, the reference, the map, the filter
    surface: Optional[dict] = None  # surface-filter baseline: x, y, spread, level, neff, resampled, recovered
    reference: Optional[MetricReference] = None
    reference_xy: Optional[np.ndarray] = None  # (n, 2) reference at the step times (NaN outside its span)
    reference_level: Optional[np.ndarray] = None
    error: dict = field(default_factory=dict)  # run name → per-step planimetric error (n,)
    stats: dict = field(default_factory=dict)  # run name → statistics (see core.trajectory_evaluation.error_stats)

    def __len__(self):
        return len(self.t)

    def __getattr__(self, name):
        filtered = self.__dict__.get("filtered") or {}
        if name in filtered:
            return filtered[name]
        raise AttributeError(name)

    @property
    def has_graph(self):
        """False for a replay without a map (the PDR baseline, and the surface filter when given)."""
        return self.filtered is not None

    def runs(self):
        """Run name → (t, x, y, level) of every trajectory of the replay ("graph" only with a map)."""
        f = self.filtered
        out = {"graph": (self.t, f["x"], f["y"], f["level"])} if f is not None else {}
        out["pdr"] = (self.t, self.pdr_xy[:, 0], self.pdr_xy[:, 1], self.pdr_level)
        if self.surface is not None:
            s = self.surface
            out["surface"] = (self.t, s["x"], s["y"], s["level"])
        return out

    def gnss_indicators(self):
        """Per step: the quality indicators of the GNSS fix used ('' when none, or without a map)."""
        if self.filtered is None:
            return np.full(len(self.t), "", dtype=object)
        fi = self.filtered["gnss_fix"]
        return np.array([self.gnss.indicators[i] if i >= 0 else "" for i in fi], dtype=object)


def metric_graph(graph):
    """``graph`` in a metric CRS: unchanged when projected, else reprojected to its UTM zone."""
    frame = LocalFrame.for_geometries(graph.crs, graph.edge_geometry, what="graph")
    if frame.is_identity:
        return graph
    geoms = [frame.geometry_to_metric(g) for g in graph.edge_geometry]
    x, y = frame.to_metric(graph.node_xy[:, 0], graph.node_xy[:, 1])
    lengths = shapely.length(np.asarray(geoms, dtype=object))
    starts = np.array([g.coords[0] for g in geoms])
    ends = np.array([g.coords[-1] for g in geoms])
    return replace(graph, crs=frame.metric.to_wkt(), node_xy=np.column_stack([x, y]), edge_geometry=geoms,
                   edge_length=lengths,
                   edge_azimuth=azimuth_deg(ends[:, 0] - starts[:, 0], ends[:, 1] - starts[:, 1]))


def replay_steps(trace, config, progress=None):
    """The PDR steps a replay with ``config`` runs on (``run_pdr`` with its height and parameters)."""
    from .pdr import run_pdr

    return run_pdr(trace, config.height, config.pdr, progress=progress)


def replay_crs(trace, reference=None):
    """The metric CRS of a replay without a map: the UTM zone of the trace's GNSS fixes or reference."""
    from .pdr import trace_frame

    frame = trace_frame(trace) if trace is not None else None
    if frame is None and reference is not None and len(reference) and reference.crs is not None:
        frame = LocalFrame.for_data(reference.crs, reference.x, reference.y, what="reference")
    if frame is None:
        raise InputError("a replay without a graph needs positions to work in: the trace has no GNSS fix and "
                         "no reference with a CRS (give EDGES or a REFERENCE)", field="EDGES")
    return frame.metric.to_wkt()


def levels_on_map(steps, graph, start_level):
    """``steps`` with their barometric level changes counted against the map's floor elevations
    (``graph.level_elevation``) from ``start_level``; unchanged when the map has none or the level is unknown."""
    from .pdr.vertical import map_level_changes

    elevations = getattr(graph, "level_elevation", None) or {}
    segments = [seg for seg in steps.meta.get("vertical_segments", ()) if seg["t_change"] >= steps.t[0]]
    if not elevations or not np.isfinite(start_level) or not segments:
        return steps
    change, segments = map_level_changes(steps.t, segments, start_level, elevations)
    return replace(steps, level_change=change, meta=dict(steps.meta, vertical_segments=segments,
                                                         levels_from="map floor elevations"))


def run_replay(trace, graph, config=None, reference=None, start=None, observer=None, walkable=None,
               progress=None, steps=None, start_sigma=None, start_time=None, crs=None, start_level=None):
    """Replay ``trace`` on ``graph`` (a :class:`~pednav.core.graphs.navgraph.NavGraph`, or None: the PDR baseline
    alone, with the surface filter when ``walkable`` is given).

    ``reference``: a :class:`~pednav.core.traces.model.Reference` (default: ``trace.reference``);
    ``start``: (x, y[, level]) in the graph's CRS (without a graph: ``crs``, default :func:`replay_crs`);
    ``start_level``: the start level when ``start`` gives none (START_LEVEL without a START point);
    ``start_sigma`` its uncertainty (m), ``start_time`` (s, trace clock) the start time: see
    :mod:`pednav.core.start` for the order of start sources and the steps left out before the start time;
    ``observer``: position observations hook (:class:`~pednav.core.filter.observations.Observer`);
    ``walkable``: level → polygon(s), or (geometry, level) pairs, or a FeatureSet with a ``level`` field, for
    the surface-filter baseline; ``steps``: precomputed :class:`~pednav.core.traces.model.Steps` (default:
    ``run_pdr(trace, height)``). ``progress(fraction)`` may raise CancelledError."""
    config = config or ReplayConfig()
    progress = progress or no_progress
    params = config.filter
    reference = reference if reference is not None else getattr(trace, "reference", None)
    graph = metric_graph(graph) if graph is not None else None
    crs = graph.crs if graph is not None else (crs or replay_crs(trace, reference))
    steps = steps if steps is not None else replay_steps(trace, config)
    ref = _metric_reference(trace, steps, reference, crs)
    fixes = getattr(trace, "gnss", None)
    gnss = GnssObservations.from_fixes(fixes, crs, params)
    t0 = start_time_of(ref, start_time)
    steps = steps_from(steps, t0)
    check_particle_size(config.particles, len(steps), (graph is not None) + (walkable is not None))
    progress(0.0, f"{len(steps)} steps")
    begin, slevel, level_source = _start(steps, graph, start, start_level, start_sigma, ref, gnss, fixes, t0, params)
    if graph is not None:
        steps = levels_on_map(steps, graph, slevel)
    sx, sy = begin.x, begin.y
    stated_sigma = begin.sigma if np.isfinite(begin.sigma) else None  # START_SIGMA or the GNSS fix's accuracy
    has_surface = walkable is not None
    rec, cloud_xy, cloud_w, levels = None, None, None, np.zeros(0)
    openings = (graph.node_xy, graph.node_level) if graph is not None else None  # the doors of the map
    surfaces = walkable_by_level(walkable, crs, openings) if has_surface else None
    if graph is not None:
        arrays = GraphArrays.of(graph)
        levels = arrays.levels
        rec = _filter_run(arrays, surfaces, config, steps, (sx, sy, slevel), stated_sigma, gnss, observer,
                          sub_progress(progress, 0.0, 0.8 if has_surface else 0.95))
        if not np.isfinite(slevel):
            slevel, level_source = float(rec["level"][0]), "the filter's first step"
        cloud_xy, cloud_w = rec.pop("cloud_xy"), rec.pop("cloud_w")
    if ref is not None:  # relative reference levels (from heights) take the start level's numbering
        ref = ref.anchored(slevel, begin.t)
    pdr_xy = dead_reckon(steps, (sx, sy))[1:]
    result = ReplayResult(crs=crs, t=np.asarray(steps.t, dtype=float), steps=steps, filtered=rec,
                          cloud_xy=cloud_xy, cloud_w=cloud_w, pdr_xy=pdr_xy,
                          pdr_level=barometric_levels(steps.level_change, slevel, levels), start_xy=(sx, sy),
                          start_level=slevel, start_source=begin.source, gnss=gnss, config=config,
                          start=begin, level_source=level_source)
    if has_surface:
        surf = SurfaceParticleFilter(surfaces, params, config.particles, np.random.default_rng(config.seed))
        result.surface = surf.run(steps, (sx, sy), slevel, gnss=gnss, start_sigma=stated_sigma,
                                  progress=sub_progress(progress, 0.8, 0.95))
    if ref is not None:
        _evaluate(result, ref)
    progress(1.0, "replay done")
    return result


def _metric_reference(trace, steps, reference, crs):
    """``reference`` in ``crs`` (None without one), checked against the steps' time span; InputError when the
    trace has no step."""
    name = getattr(trace, "name", "trace") if trace is not None else "trace"
    if steps is None or len(steps) == 0:
        raise InputError(f"trace '{name}' has no detected step: nothing to replay "
                         "(is it a walk? check the accelerometer and the PDR parameters)")
    ref = MetricReference.from_reference(reference, crs) if reference is not None and len(reference) else None
    if ref is not None:
        check_overlap(ref, steps.t, f"trace '{name}' ({len(steps)} steps)")
    return ref


def _start(steps, graph, start, start_level, start_sigma, ref, gnss, fixes, t0, params):
    """(:class:`~pednav.core.start.Start`, start level, where the level comes from) of a replay: the start
    sources in their order (core.start), then the level from the map where none is given or absolute."""
    start = tuple(start) if start is not None else None
    given_level = float(start[2]) if start is not None and len(start) > 2 and start[2] is not None else \
        (float(start_level) if start_level is not None else np.nan)
    begin = choose_start(steps.t, start[:2] if start is not None else None, given_level, start_sigma, ref, gnss,
                         fix_accuracy(fixes), t0, params.gnss_init_window)
    slevel, level_source = begin.level, ("START_LEVEL" if np.isfinite(given_level) else "the reference")
    if graph is not None and not np.isfinite(slevel):
        relative = ref.at(np.array([begin.t if np.isfinite(begin.t) else ref.t[0]]))[2][0] \
            if ref is not None and ref.levels_relative else np.nan
        slevel, level_source = start_level_on_map(graph, begin.x, begin.y, params.init_radius, relative)
    if graph is not None:
        check_start_level(graph, begin.x, begin.y, slevel, params.init_radius, level_source)
    return begin, slevel, level_source


def _filter_run(arrays, surfaces, config, steps, start, start_sigma, gnss, observer, progress):
    """The per-step records of the filter ``config`` chooses (the map model with walkable polygons by default,
    else the graph filter) on the graph's ``arrays``, started at ``start`` = (x, y, level)."""
    params = config.filter
    rng = np.random.default_rng(config.seed)
    if config.filter_model(surfaces is not None) == "map":
        flt = SurfaceParticleFilter(surfaces, params, config.particles, rng,
                                    prior=GraphPrior(arrays, params.graph_prior_sigma, params.graph_prior_floor))
        return flt.run(steps, start[:2], start[2], gnss=gnss, observer=observer, records=True,
                       cloud_size=config.cloud_size, progress=progress, start_sigma=start_sigma)
    flt = GraphParticleFilter(arrays, params, config.particles, rng)
    return flt.run(steps, start[:2], start[2], gnss=gnss, observer=observer, cloud_size=config.cloud_size,
                   progress=progress, start_sigma=start_sigma)


def _evaluate(result, ref):
    """``result``'s reference positions, per-step errors and statistics of every run against ``ref``."""
    result.reference = ref
    rx, ry, rl, inside = ref.at(result.t)
    result.reference_xy = np.where(inside[:, None], np.column_stack([rx, ry]), np.nan)
    result.reference_level = np.where(inside, rl, np.nan)
    for run, (t, x, y, lv) in result.runs().items():
        result.error[run] = errors_at_steps(t, x, y, lv, ref).error
        result.stats[run] = error_stats(evaluate(t, x, y, lv, ref))


def transform_point(x, y, src_crs, dst_crs):
    """(x, y) from ``src_crs`` to ``dst_crs`` (a START point given in another CRS)."""
    src, dst = parse_crs(src_crs, "start point"), parse_crs(dst_crs, "graph")
    if src == dst:
        return float(x), float(y)
    tx, ty = Transformer.from_crs(src, dst, always_xy=True).transform(x, y)
    return float(tx), float(ty)
