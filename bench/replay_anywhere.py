"""Start-anywhere evaluation: every walk with ground truth replayed from many start points, over many
seeds, on every graph; simulated walks on the real floor plans; leave-one-walk-out choice of a parameter.

    .venv/bin/python bench/replay_anywhere.py [--quick] [--particles 2000] [--seeds 10] [--every 20]
        [--start-sigma 2] [--sim-walks 5] [--sim-every 60] [--loo init_radius=3,6,10 ...]

A run starts at step i (every ``--every`` steps, leaving at least ``--min-steps``): its PDR steps are
those of the whole trace from i on (the PDR runs once per trace), its stated start is the reference
position at t_i plus N(0, σ²) per axis (σ = ``--start-sigma``, drawn from (seed, i)), its start level
the reference level there.  Runs per start and seed: PDR only, the surface filter (walkable polygons as
bench/replay_realdata.py builds them), the graph filter on the portal / centerline / mesh graphs (same
builders; ``model="graph"``), and the default replay: ``run_replay`` with ``ReplayConfig(seed=seed)`` and the
map's walkable polygons (what ``pednav:replay`` does with EDGES and WALKABLE and no filter option: the map model)
on the map's first graph of DEFAULT_GRAPHS.  A cell is
"mean / p75 / worst" of the runs' mean planimetric errors (m): the mean over starts × seeds, the 75th
percentile over starts × seeds, and the worst start (largest mean over the seeds).

Walks: HCU Zero2four (per-step ground truth), the two Microsoft site1 traces (waypoints), the IPIN 2023
logs (POSI landmarks; no map: PDR only, floors by the barometer snapped to the venue's levels 0, −1, −2),
and ``--sim-walks`` simulated walks per real map (HCU plans, OSM APB, SIST DXF, the MS mall; core.simulate
along shortest routes on the map's mesh graph between random points 60–150 m apart on one level, walker
height / step scale / hand misalignment drawn per walk; exact reference track).  Graphs are cached in
``--cache`` (keyed by the hash of core/**.py, the profiles, replay_realdata.py).  Needs ../shared/data.
"""

import argparse
import datetime
import hashlib
import pickle
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
if "pednav" not in sys.modules:  # run as a script, not imported: bench/_paths.py puts pednav on sys.path
    import _paths  # noqa: F401

import networkx as nx  # noqa: E402
from shapely.geometry import LineString  # noqa: E402

from pednav.bench import replay_realdata as realdata  # noqa: E402
from pednav.bench.anywhere import (  # noqa: E402
    cell,
    leave_one_out,
    markdown_table,
    slice_steps,
    start_error,
    start_indices,
    summarise,
)
from pednav.core.errors import InputError  # noqa: E402
from pednav.core.filter.common import barometric_levels  # noqa: E402
from pednav.core.filter.params import FilterParams  # noqa: E402
from pednav.core.replay import ReplayConfig, metric_graph, replay_steps, run_replay  # noqa: E402
from pednav.core.traces import load_trace  # noqa: E402
from pednav.core.traces.model import dead_reckon  # noqa: E402
from pednav.core.trajectory_evaluation import MetricReference, error_stats, evaluate  # noqa: E402

DATA = realdata.DATA
IPIN = DATA / "ipin2023-track3-nuremberg"
IPIN_LEVELS = np.array([-2.0, -1.0, 0.0])  # the venue's levels (SOURCE.md): the barometer snaps to them
KINDS = ("portal", "centerline", "mesh")
DEFAULT_GRAPHS = ("portal", "mesh", "centerline")  # the graph the default replay runs on: the first the map has
RUNS = ("pdr", "surface", "graph-portal", "graph-centerline", "graph-mesh", "default")
DEFAULT_PARTICLES = ReplayConfig().particles
FAILED = {"n": 0, "mean": None, "wrong_floor": 0}  # the stats of a run that refused its start


@dataclass
class Site:
    """A map: its graphs (kind → NavGraph or None) and walkable polygons (level → geometry)."""

    name: str
    graphs: dict
    walkable: dict

    @property
    def default_kind(self):
        return next((k for k in DEFAULT_GRAPHS if self.graphs.get(k) is not None), None)


@dataclass
class Walk:
    """A walk to replay: its trace, PDR steps, reference (metric, in the site's CRS) and its site."""

    name: str
    group: str  # the table's aggregate ("HCU Zero2four", "sim HCU", ...)
    trace: object
    steps: object
    ref: MetricReference
    site: Site = None  # None: no map (PDR only)
    every: int = 20
    results: dict = field(default_factory=dict)  # run → (starts, seeds) mean errors
    wrong_floor: dict = field(default_factory=dict)  # run → (starts, seeds) share of points on a wrong floor
    failed: dict = field(default_factory=dict)  # run → number of runs that refused their start


# ---------------------------------------------------------------- maps (graphs cached)
# core modules the graphs and walkable polygons are not built by (the filters, the replay): left out of the
# cache key so that a change of the filter does not rebuild the graphs
NOT_MAP_SOURCES = ("filter/", "replay.py", "replay_tables.py", "start.py")


def source_hash():
    """Hash of what the graphs are built by: core/**.py but NOT_MAP_SOURCES, the profile table,
    bench/replay_realdata.py."""
    h = hashlib.sha1()
    root = HERE.parent
    core = [p for p in sorted((root / "core").rglob("*.py"))
            if not p.relative_to(root / "core").as_posix().startswith(NOT_MAP_SOURCES)]
    for p in [*core, root / "resources" / "profiles.csv", HERE / "replay_realdata.py"]:
        h.update(p.read_bytes())
    return h.hexdigest()[:12]


def cached(cache, name, build):
    """``build()``, pickled in ``cache`` under ``name`` and the core source hash."""
    path = cache / f"{name}-{source_hash()}.pkl" if cache else None
    if path is not None and path.is_file():
        with path.open("rb") as fh:
            return pickle.load(fh)
    value = build()
    if path is not None:
        cache.mkdir(parents=True, exist_ok=True)
        with path.open("wb") as fh:
            pickle.dump(value, fh)
    return value


def site_from_scenes(name, scenes, kinds=KINDS):
    t0 = time.perf_counter()
    graphs = {k: realdata.build_graph(k, scenes) if k in kinds else None for k in KINDS}
    log(f"{name}: graphs built in {time.perf_counter() - t0:.0f} s: "
        + ", ".join(f"{k} {'–' if g is None else g.n_edges}" for k, g in graphs.items()))
    return Site(name, graphs, realdata.walkable_of(scenes))


def hcu_site():
    return site_from_scenes("HCU", realdata.hcu_scenes())


def apb_site():
    from pednav.core.maps.osm import read_osm, scenes_from_osm

    return site_from_scenes("APB", scenes_from_osm(read_osm(DATA / "osm-indoor-2.5d-indoor-maps" / "APBorig.osm")))


def sist_site():
    from pednav.core.maps.cad import read_cad, scenes_from_cad

    entities, scale = read_cad(DATA / "dxf-shanghaitech-sist-osmag" / "SIST-F1-filtered_new.dxf")
    return site_from_scenes("SIST", scenes_from_cad(entities, scale=scale, crs="EPSG:32651"))


def mall_site():
    """The MS mall: one hall scene (no doors: no portal graph), walkable = floor minus shops."""
    frame, walk = realdata.ms_walkable()
    site = site_from_scenes("MS mall", realdata.ms_scenes(), kinds=("centerline", "mesh"))
    site.walkable = {0.0: walk}
    return site


def load_site(name, cache):
    """The site ``name`` of SITES, its graphs and walkable polygons pickled in ``cache``."""
    def build():
        site = SITES[name]()
        return site.graphs, site.walkable

    return Site(name, *cached(cache, f"site-{name.replace(' ', '_')}", build))


SITES = {"HCU": hcu_site, "APB": apb_site, "SIST": sist_site, "MS mall": mall_site}


# ---------------------------------------------------------------- walks
def site_crs(site):
    return metric_graph(next(g for g in site.graphs.values() if g is not None)).crs


def real_walks(sites, every):
    """HCU Zero2four, the MS site1 traces and the IPIN 2023 logs."""
    walks = []
    hcu = realdata.HCU
    trace = load_trace(hcu / "SensorLog" / "Zero2fourExperiment", reference=hcu / "GroundTruthZero2Four.csv")
    walks.append(Walk("HCU Zero2four", "HCU Zero2four", trace, replay_steps(trace, ReplayConfig()),
                      MetricReference.from_reference(trace.reference, site_crs(sites["HCU"])), sites["HCU"], every))
    for path in sorted((realdata.MS / "path_data_files").glob("*.txt")):
        trace = load_trace(path)
        name = f"MS site1 …{path.stem[-6:]}"
        ref = MetricReference.from_reference(trace.reference, site_crs(sites["MS mall"]))
        walks.append(Walk(name, name, trace, replay_steps(trace, ReplayConfig()), ref, sites["MS mall"], every))
    from pednav.core.crs import LocalFrame

    for path in sorted((IPIN / "logfiles").glob("*.txt")):
        trace = load_trace(path)
        r = trace.reference
        frame = LocalFrame.for_data(r.crs, r.x, r.y, what=path.name)
        name = f"IPIN23 {path.stem.replace('IPIN2023_T3_', '')}"
        walks.append(Walk(name, name, trace, replay_steps(trace, ReplayConfig()),
                          MetricReference.from_reference(r, frame.metric.to_wkt()), None, every))
    return walks


def walk_graph(site):
    """Level → networkx graph of the site's mesh (flat walk edges of that level, weighted by length)."""
    g = metric_graph(site.graphs["mesh"])
    out = {}
    for j in range(g.n_edges):
        lv = float(g.edge_level_from[j])
        if lv != float(g.edge_level_to[j]) or str(g.edge_kind[j]) in ("stairs", "elevator", "ramp"):
            continue
        out.setdefault(lv, nx.Graph()).add_edge(int(g.edge_a[j]), int(g.edge_b[j]), weight=float(g.edge_length[j]))
    xy = dict(zip(g.node_id.astype(int).tolist(), map(tuple, g.node_xy)))
    return out, xy


def random_route(site, graphs, xy, rng, length=(60.0, 150.0), tries=50):
    """(level, LineString): the shortest mesh route between a random node and one 60–150 m from it, on a
    level drawn in proportion to its walkable area; simplified (0.5 m) when that stays walkable."""
    levels = sorted(graphs)
    area = np.array([site.walkable[lv].area if lv in site.walkable else 0.0 for lv in levels])
    for _ in range(tries):
        lv = levels[rng.choice(len(levels), p=area / area.sum())]
        g = graphs[lv]
        nodes = list(g.nodes)
        a = nodes[rng.integers(len(nodes))]
        dist, paths = nx.single_source_dijkstra(g, a, cutoff=length[1])
        far = [n for n, d in dist.items() if d >= length[0]]
        if not far:
            continue
        b = far[rng.integers(len(far))]
        line = LineString([xy[n] for n in paths[b]])
        simple = line.simplify(0.5)
        if site.walkable.get(lv) is not None and site.walkable[lv].buffer(0.05).covers(simple):
            line = simple
        return lv, line
    raise RuntimeError(f"{site.name}: no route of {length[0]:g}–{length[1]:g} m found in {tries} tries")


def simulated_walks(site, count, seed, every):
    """``count`` simulated walks on ``site`` (seeded by ``seed``)."""
    from pednav.core.simulate import RoutePart, SimParams, simulate_walk

    rng = np.random.default_rng(seed)
    graphs, xy = walk_graph(site)
    crs = site_crs(site)
    walks = []
    for k in range(count):
        level, line = random_route(site, graphs, xy, rng)
        params = SimParams(rate=50.0, baro_rate=10.0, user_height=float(rng.uniform(1.6, 1.9)),
                           step_scale=float(rng.uniform(0.92, 1.08)),
                           misalignment_deg=float(rng.uniform(-10.0, 10.0)))
        walk_seed = int(rng.integers(1 << 31))
        trace = simulate_walk([RoutePart(line, level)], params, seed=walk_seed, crs=crs)
        trace.name = f"sim {site.name} {k} (level {level:g}, {line.length:.0f} m, seed {walk_seed})"
        walks.append(Walk(trace.name, f"sim {site.name}", trace, replay_steps(trace, ReplayConfig()),
                          MetricReference.from_reference(trace.reference, crs), site, every))
    return walks


# ---------------------------------------------------------------- runs
def stated_start(walk, i, seed, sigma):
    """(x, y, level) stated at step i: the reference there plus the seeded start error."""
    x, y, lv, _ = walk.ref.at(np.array([walk.steps.t[i]]))
    dx, dy = start_error(seed, i, sigma)
    return float(x[0]) + dx, float(y[0]) + dy, float(lv[0])


def pdr_only(walk, steps, start):
    """Error statistics of the PDR-only run of a walk without a map (the IPIN logs: floors by the barometer
    snapped to the venue's levels)."""
    xy = dead_reckon(steps, start[:2])[1:]
    levels = barometric_levels(steps.level_change, start[2], IPIN_LEVELS)
    return error_stats(evaluate(steps.t, xy[:, 0], xy[:, 1], levels, walk.ref))


def replay_from(walk, i, seed, args, overrides=None, only_default=False):
    """run → stats of every run (``only_default``: of the default replay) of ``walk`` started at step i with
    ``seed``; a run that refuses the start (InputError, e.g. no graph edge within init_radius of the stated
    start) gives ``FAILED``."""
    steps = slice_steps(walk.steps, i)
    start = stated_start(walk, i, seed, args.start_sigma)
    if walk.site is None:
        return {"pdr": pdr_only(walk, steps, start)}
    site, out = walk.site, {}
    config = ReplayConfig.of(particles=args.particles, seed=seed, model="graph", **(overrides or {}))
    kinds = [] if only_default else [k for k in KINDS if site.graphs.get(k) is not None]
    for kind in kinds:
        try:
            r = run_replay(walk.trace, site.graphs[kind], config, steps=steps, start=start,
                           walkable=site.walkable if "surface" not in out else None)
        except InputError as exc:
            log(f"{walk.name}, start {i}, seed {seed}, {kind}: {exc}")
            out[f"graph-{kind}"] = FAILED
            continue
        out.update({run: r.stats[run] for run in ("pdr", "surface") if run not in out and run in r.stats})
        out[f"graph-{kind}"] = r.stats["graph"]
    if site.default_kind is not None:
        default = ReplayConfig.of(seed=seed, **(overrides or {}))
        try:  # what pednav:replay does with the map's EDGES and WALKABLE and no filter option
            out["default"] = run_replay(walk.trace, site.graphs[site.default_kind], default, steps=steps,
                                        start=start, walkable=site.walkable).stats["graph"]
        except InputError as exc:
            log(f"{walk.name}, start {i}, seed {seed}, default: {exc}")
            out["default"] = FAILED
    return out


def walk_starts(walk, args):
    ref_t = walk.ref.t if walk.ref.kind == "landmarks" else None
    return start_indices(walk.steps.t, walk.every, args.min_steps, walk.ref.t[0], ref_t, args.min_landmarks)


def run_walk(walk, args):
    """Fill ``walk.results`` / ``walk.wrong_floor`` (run → (starts, seeds) arrays) and ``walk.failed``."""
    starts = walk_starts(walk, args)
    t0 = time.perf_counter()
    for a, i in enumerate(starts):
        for b, seed in enumerate(args.seeds):
            for run, st in replay_from(walk, i, seed, args).items():
                if st is FAILED:
                    walk.failed[run] = walk.failed.get(run, 0) + 1
                for table, value in ((walk.results, st["mean"]),
                                     (walk.wrong_floor, st["wrong_floor"] / st["n"] if st["n"] else None)):
                    table.setdefault(run, np.full((len(starts), len(args.seeds)), np.nan))[a, b] = \
                        np.nan if value is None else value
    log(f"{walk.name}: {len(walk.steps)} steps, starts {starts}, {time.perf_counter() - t0:.0f} s: "
        + ", ".join(f"{run} {cell(summarise(e))}" for run, e in walk.results.items()))


def pooled(walks, table="results"):
    """run → (starts of every walk, seeds) rows of the walks stacked."""
    runs = {r for w in walks for r in getattr(w, table)}
    return {r: np.vstack([getattr(w, table)[r] for w in walks if r in getattr(w, table)]) for r in runs}


# ---------------------------------------------------------------- leave one walk out
def tune_scores(walks, name, values, args):
    """(scores, failures): walk → {value: mean error of the default replay with ``name`` = value over its
    starts × the first ``--loo-seeds`` seeds (inf when some run refused its start)}, and walk → {value:
    number of such runs}."""
    seeds = args.seeds[:args.loo_seeds]
    scores, failures = {}, {}
    for w in walks:
        starts = walk_starts(w, args)
        scores[w.name], failures[w.name] = {}, {}
        for v in values:
            if v == getattr(FilterParams(), name) and "default" in w.results:
                errs = w.results["default"][:, :len(seeds)].ravel()
            else:
                errs = np.array([np.nan if (m := replay_from(w, i, s, args, {name: v}, True)["default"]["mean"]) is None
                                 else m for i in starts for s in seeds])
            failures[w.name][v] = int(np.count_nonzero(~np.isfinite(errs)))
            scores[w.name][v] = float(errs.mean()) if failures[w.name][v] == 0 else np.inf
        log(f"leave-one-out {name} on {w.name}: " + ", ".join(f"{v:g}: {e:.2f}" for v, e in scores[w.name].items()))
    return scores, failures


# ---------------------------------------------------------------- output
def log(msg):
    print(f"[{datetime.datetime.now(datetime.timezone.utc):%H:%M:%S}] {msg}", file=sys.stderr, flush=True)


def git_commit():
    """The short commit of the code measured, flagged when tracked files differ from it."""
    def git(*a):
        return subprocess.run(["git", "-C", str(HERE.parent), *a], capture_output=True, text=True).stdout.strip()

    dirty = git("status", "--porcelain", "--untracked-files=no")
    return git("rev-parse", "--short=12", "HEAD") + (" (with uncommitted changes)" if dirty else "")


def main_table(walks):
    groups = {}
    for w in walks:
        groups.setdefault(w.group, []).append(w)
    rows = []
    for group, members in groups.items():
        rows.append(_row(f"{group} ({len(members)} walks)" if len(members) > 1 else group, members))
    return markdown_table(["walk", "starts × seeds", *RUNS, "wrong floor % (PDR / default)"], rows)


def _row(label, members):
    res, wf = pooled(members), pooled(members, "wrong_floor")
    n = next(iter(res.values())).shape if res else (0, 0)
    floors = " / ".join("–" if r not in wf or not np.isfinite(wf[r]).any() else f"{100 * np.nanmean(wf[r]):.0f}"
                        for r in ("pdr", "default"))
    failed = {r: sum(w.failed.get(r, 0) for w in members) for r in RUNS}
    cells = [(cell(summarise(res[r])) if r in res else "–") + (f" ({failed[r]} failed)" if failed[r] else "")
             for r in RUNS]
    return [label, f"{n[0]} × {n[1]}", *cells, floors]


def loo_table(number, walks, name, values, args):
    """Caption and table of the leave-one-walk-out choice of ``name`` among ``values``."""
    scores, failures = tune_scores(walks, name, values, args)
    loo = leave_one_out(scores)
    default = getattr(FilterParams(), name)
    n_seeds = min(args.loo_seeds, len(args.seeds))
    runs = {w.name: len(walk_starts(w, args)) * n_seeds for w in walks}

    def score(w, v):
        return f"{scores[w][v]:.2f}" if np.isfinite(scores[w][v]) else f"fails {failures[w][v]}/{runs[w]}"

    rows = [[w, f"{r['chosen']:g}", score(w, r["chosen"]), score(w, default) if default in scores[w] else "–",
             f"{r['best']:g}", score(w, r["best"])] for w, r in loo.items()]
    caption = (f"**Table {number} — leave one walk out: `{name}`** (default {default:g}; grid "
               f"{', '.join(f'{v:g}' for v in values)}; seeds 1–{n_seeds}).  Score of a walk = mean error (m) of "
               "the default replay over its starts × seeds ('fails k/N': k of its N runs refused their start, the "
               "value then counts as infinitely bad on that walk); the value is chosen as the smallest mean score "
               "over all the other walks and reported on the held-out walk; 'own best' is what tuning on the "
               "walk itself would pick.\n")
    overall = "; ".join(
        f"{v:g}: {np.mean([scores[w][v] for w in scores if np.isfinite(scores[w][v])]):.2f} m over "
        f"{sum(np.isfinite(scores[w][v]) for w in scores)} walks, {sum(failures[w][v] for w in scores)} refused starts"
        for v in values)
    return (caption + "\n" + markdown_table(["held-out walk", "chosen on the others", "held-out error",
                                             f"error at {default:g}", "own best", "own best error"], rows)
            + f"\n\nPer value, mean score over the walks where it never fails, and its refused starts: {overall}.")


def model_table(number, walks):
    """Caption and table of the leave-one-walk-out choice of the filter model with walkable polygons: ``graph`` (the
    graph filter on the default replay's graph: its graph-<kind> column) or ``map`` (the default replay, the map
    model), scored on the runs of Table 1 (every start and seed)."""
    scores = {w.name: {"graph": float(np.nanmean(w.results[f"graph-{w.site.default_kind}"])),
                       "map": float(np.nanmean(w.results["default"]))}
              for w in walks if "default" in w.results and f"graph-{w.site.default_kind}" in w.results}
    rows = [[w, r["chosen"], f"{r['held_out']:.2f}", f"{scores[w]['graph']:.2f}", f"{scores[w]['map']:.2f}", r["best"]]
            for w, r in leave_one_out(scores).items()]
    caption = (f"**Table {number} — leave one walk out: the filter model with walkable polygons** (graph: the graph "
               "filter on the default replay's graph; map: the map model, the default replay; the runs of Table 1).  "
               "For each held-out walk the model with the smaller mean error over the other walks (each counting "
               "once), its error on the held-out walk, both errors there, and the one it would pick itself.\n")
    return caption + "\n" + markdown_table(["held-out walk", "chosen on the others", "held-out error", "graph",
                                            "map", "own best"], rows)


def item6_check(walks):
    """The rows (walks and map groups of Table 1) where the default replay is less accurate than the best of PDR
    only and the surface filter (issue 14 item 6), as a sentence."""
    groups = {}
    for w in walks:
        if w.site is not None:
            groups.setdefault(w.group, []).append(w)
    rows = list(groups.items()) + [(w.name, [w]) for w in walks if w.site is not None and len(
        groups[w.group]) > 1]
    misses = []
    for label, members in rows:
        res = pooled(members)
        if "default" not in res:
            continue
        best = min(float(np.nanmean(res[r])) for r in ("pdr", "surface") if r in res)
        if float(np.nanmean(res["default"])) > best:
            misses.append(f"{label} ({np.nanmean(res['default']):.2f} vs {best:.2f} m)")
    return ("Issue 14 item 6 (default at least as accurate as the best of PDR only and the surface filter, mean over "
            f"starts × seeds): {len(rows) - len(misses)} of {len(rows)} rows (map groups and walks) meet it"
            + (f"; not met on {', '.join(misses)}." if misses else "."))


def parse_loo(text):
    name, _, values = text.partition("=")
    if not hasattr(FilterParams(), name) or not values:
        raise argparse.ArgumentTypeError(f"expected NAME=v1,v2,... with NAME a FilterParams field, got {text!r}")
    return name, [float(v) for v in values.split(",")]


def _arguments():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true",
                    help="small run: 2 seeds, every 60 steps, 1 simulated walk per map, init_radius=3,10")
    ap.add_argument("--particles", type=int, default=DEFAULT_PARTICLES)
    ap.add_argument("--seeds", type=int, default=10, help="seeds 1..N of the filters and the start errors")
    ap.add_argument("--every", type=int, default=20, help="a start every N steps on the real walks")
    ap.add_argument("--sim-every", type=int, default=60, help="a start every N steps on the simulated walks")
    ap.add_argument("--min-steps", type=int, default=30, help="steps a start leaves at least")
    ap.add_argument("--min-landmarks", type=int, default=3, help="landmarks a start leaves at least")
    ap.add_argument("--start-sigma", type=float, default=2.0, help="σ (m, per axis) of the stated start error")
    ap.add_argument("--sim-walks", type=int, default=5, help="simulated walks per map")
    ap.add_argument("--sim-seed", type=int, default=2026, help="seed of the simulated routes and walkers")
    ap.add_argument("--loo", type=parse_loo, nargs="*", default=None, metavar="NAME=V1,V2,...",
                    help="leave-one-walk-out choice of these parameters (default init_radius=3,6,10)")
    ap.add_argument("--loo-seeds", type=int, default=5, help="seeds (the first N) of the leave-one-out runs")
    ap.add_argument("--loo-only", action="store_true", help="only the leave-one-out tables (no Tables 1–2)")
    ap.add_argument("--cache", type=Path, default=Path(tempfile.gettempdir()) / "pednav-bench-cache",
                    help="where built graphs are kept (keyed by the hash of their sources); '' for none")
    args = ap.parse_args()
    if args.quick:
        args.seeds, args.every, args.sim_every, args.sim_walks = 2, 60, 80, 1
        args.loo = args.loo if args.loo is not None else [("init_radius", [3.0, 10.0])]
    args.loo = args.loo if args.loo is not None else [("init_radius", [3.0, 6.0, 10.0])]
    args.seeds = list(range(1, args.seeds + 1))
    return args


def _print_start_tables(walks):
    """Tables 1 and 2 (the runs of ``walks`` must have been made)."""
    print("**Table 1 — start anywhere.** Cell: mean / p75 / worst start of the runs' mean planimetric error (m) "
          "over starts × seeds (worst start: the largest mean over the seeds).  Reference: HCU per-step ground "
          "truth, MS and IPIN landmarks, simulated walks their exact track.  IPIN: no map, PDR only with floors "
          "from the barometer.  'default' = `run_replay` with `ReplayConfig(seed=…)` and the walkable polygons "
          f"(the map model) on the map's {' / '.join(DEFAULT_GRAPHS)} graph (the first it has).  Wrong floor: "
          "share of evaluated points on a wrong floor.  '(k failed)': k runs refused their stated start "
          "(InputError), left out of the figures.\n")
    print(main_table(walks))
    print()
    sims = [w for w in walks if w.group.startswith("sim")]
    if sims:
        print("**Table 2 — the simulated walks one by one** (same cells; name: map, index, level, route length, "
              "simulation seed).\n")
        print(markdown_table(["walk", "starts × seeds", *RUNS, "wrong floor % (PDR / default)"],
                             [_row(w.name, [w]) for w in sims]))
        print()


def main():
    args = _arguments()
    cache = args.cache if str(args.cache) else None
    if not DATA.is_dir():
        sys.exit(f"no real data at {DATA}")
    t_start = time.perf_counter()
    sites = {name: load_site(name, cache) for name in SITES}
    walks = real_walks(sites, args.every)
    for k, site in enumerate(sites.values()):
        walks += simulated_walks(site, args.sim_walks, args.sim_seed + k, args.sim_every)
    print(f"# PedNav start-anywhere evaluation — {datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M} UTC, "
          f"commit {git_commit()}\n")
    print(f"Command: `bench/replay_anywhere.py {' '.join(sys.argv[1:])}`; particles {args.particles} (default "
          f"replay: {DEFAULT_PARTICLES}), seeds {args.seeds[0]}–{args.seeds[-1]}, a start every {args.every} steps "
          f"(simulated: {args.sim_every}) leaving ≥ {args.min_steps} steps (≥ {args.min_landmarks} landmarks), "
          f"start error N(0, {args.start_sigma:g}² m²) per axis, {args.sim_walks} simulated walks per map "
          f"(seed {args.sim_seed}).\n")
    if not args.loo_only:
        for w in walks:
            run_walk(w, args)
        _print_start_tables(walks)
    mapped = [w for w in walks if w.site is not None]
    first = 3
    if not args.loo_only:
        print(item6_check(walks) + "\n")
        print(model_table(first, mapped) + "\n")
        first += 1
    for n, (name, values) in enumerate(args.loo, start=first):
        print(loo_table(n, mapped, name, values, args))
        print()
    print(f"Total run time {time.perf_counter() - t_start:.0f} s.")

if __name__ == "__main__":
    main()
