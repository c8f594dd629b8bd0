"""Throughput of the graph particle filter: vectorised (numpy) vs a per-particle Python loop.

    .venv/bin/python bench/particle_filter.py [--steps 60] [--repeat 5] [--graph hcu|synthetic] [--counts 100 10000]

Prints particle-steps per second (and ms per step) for 1 000, 10 000 and 100 000 particles (``--counts``),
for ``GraphParticleFilter`` (propagation with node transitions, heading
likelihood, estimates, resampling) and for a straightforward loop over
particles of the same model with the same per-step outputs (weighted mean
and spread, position on the edge of most weight, k̂, β̂, γ̂, α̂: the
thesis's pseudo-algorithm), side by side:
best of ``--repeat`` runs (the particle counts timed in turns) in wall-clock time and in CPU time of this process
(the machine is shared: other jobs inflate wall-clock time; the load average
is printed before and after), their ratio, and the peak memory (tracemalloc,
in a separate run: tracing slows every allocation down) of the vectorised run.
The loop runs in a forked child process, so that its garbage does not slow the next runs down; so is the
graph built (its builder leaves this process's heap fragmented, which slowed the filter runs by ~8 %).
The graph is the HCU portal graph built from its floor plans
(../shared/data/ipin21data-hcu-hamburg); without that data the HCU bench is
skipped (it says so); ``--graph synthetic`` runs on a square mesh instead.  On the HCU graph it also times the
real Zero2four walk, and at 2 000 particles the three models of ``pednav:replay``: the graph filter (EDGES
alone), the surface filter (the baseline) and the map model (EDGES + WALKABLE, the walkable polygons of
bench/replay_realdata.py), with the CPU cost per step and for a 10-minute walk.
"""

import argparse
import math
import multiprocessing
import os
import sys
import time
import tracemalloc
from types import SimpleNamespace

import numpy as np
from _paths import HERE  # the bench bootstrap: pednav (this checkout) and bench/ on sys.path

from pednav.core.filter.common import systematic_resample  # noqa: E402
from pednav.core.filter.graph_arrays import GraphArrays  # noqa: E402
from pednav.core.filter.graph_filter import GraphParticleFilter  # noqa: E402
from pednav.core.filter.params import FilterParams  # noqa: E402
from pednav.core.filter.surface_filter import GraphPrior, SurfaceParticleFilter, walkable_by_level  # noqa: E402
from pednav.core.filter.synthetic import grid_graph, walk  # noqa: E402

DATA = HERE.parent.parent / "shared" / "data" / "ipin21data-hcu-hamburg"


def hcu_graph():
    """The HCU portal graph from its floor plans, or None (with the reason) when the data or builders are missing."""
    if not DATA.is_dir():
        return None, f"no HCU data at {DATA}"
    try:
        sys.path.insert(0, str(HERE))
        from replay_realdata import hcu_portal_graph  # plan importer + portal builder (other engineers' code)

        return hcu_portal_graph(), ""
    except Exception as exc:  # noqa: BLE001 - any failure there: say why and skip
        return None, f"HCU graph unavailable: {exc}"


def hcu_walkable():
    """The HCU walkable polygons (level → geometry, as bench/replay_realdata.py builds them), or None (with why)."""
    try:
        sys.path.insert(0, str(HERE))
        from replay_realdata import hcu_scenes, walkable_of

        return walkable_of(hcu_scenes()), ""
    except Exception as exc:  # noqa: BLE001 - any failure there: say why and skip
        return None, f"HCU walkable polygons unavailable: {exc}"


def bench_models(ga, graph, steps, start, params, repeat, n=2_000):
    """CPU seconds (best of ``repeat``) of the graph filter, the surface filter and the map model (the default
    replay with WALKABLE) on the real walk ``steps`` with ``n`` particles, printed with the cost per step."""
    walkable, why = isolated(hcu_walkable)
    if walkable is None:
        print(f"(map model skipped: {why})")
        return
    levels = walkable_by_level(walkable, graph.crs)
    prior = GraphPrior(ga, params.graph_prior_sigma, params.graph_prior_floor)
    runs = {"graph filter (EDGES alone: the default)": lambda: GraphParticleFilter(
                ga, params, n, np.random.default_rng(1)).run(steps, start, 0.0),
            "surface filter (the baseline)": lambda: SurfaceParticleFilter(
                levels, params, n, np.random.default_rng(1)).run(steps, start, 0.0),
            "map model (EDGES + WALKABLE: the default)": lambda: SurfaceParticleFilter(
                levels, params, n, np.random.default_rng(1), prior=prior).run(steps, start, 0.0, records=True)}
    print(f"\nmodels on the real HCU Zero2four walk, {n} particles (CPU s, best of {repeat}; a 10-minute walk is "
          "about 1 100 steps)")
    for name, fn in runs.items():
        _, cpu = timed(fn, repeat)
        print(f"{name:>44}: {cpu:6.2f} s, {cpu / len(steps) * 1e3:5.1f} ms/step, 10 min ≈ "
              f"{cpu / len(steps) * 1100:5.1f} s")


class LoopFilter:
    """The same model as GraphParticleFilter, one particle at a time (no numpy over particles)."""

    def __init__(self, ga, params, n, seed):
        self.uniform = params.branch_proposal == "uniform"
        # Python lists: element access is cheaper than on numpy arrays, which is fair to the loop
        s, adj = ga.segments, ga.adjacency
        self.g = SimpleNamespace(length=s.length.tolist(), seg_a=s.a.tolist(), seg_b=s.b.tolist(),
                                 azimuth=s.azimuth.tolist(), sigma_heading=s.sigma_heading.tolist(),
                                 indptr=adj.indptr.tolist(), indices=adj.indices.tolist(), ax=s.ax.tolist(),
                                 ay=s.ay.tolist(), edge_row=s.edge_row.tolist(),
                                 ux=((s.bx - s.ax) / np.maximum(s.length, 1e-12)).tolist(),
                                 uy=((s.by - s.ay) / np.maximum(s.length, 1e-12)).tolist())
        self.p, self.n = params, n
        self.rng = np.random.default_rng(seed)
        self.r = __import__("random").Random(seed)

    def init(self, seg, dp):
        n = self.n
        self.seg = [int(seg[i % len(seg)]) for i in range(n)]
        self.dp = [float(dp[i % len(dp)]) for i in range(n)]
        self.delta = [1.0 if self.r.random() < 0.5 else -1.0 for _ in range(n)]
        self.k = [1.0 + self.p.sigma_k_init * self.r.gauss(0, 1) for _ in range(n)]
        self.w = [1.0 / n] * n
        off = math.radians(self.p.heading_offset_deg)
        self.gamma = [off * (2 * self.r.random() - 1) for _ in range(n)]

    def pick(self, cands, node, aim, sigma_pdr):
        """The branch at ``node``: uniform (the thesis, Figure 80) or the heading branch model
        (branch_proposal="heading"): ∝ heading likelihood of leaving along it."""
        if self.uniform:
            return cands[int(self.r.random() * len(cands))]
        g = self.g
        weights = []
        for c in cands:
            leave = g.azimuth[c] + (0.0 if g.seg_a[c] == node else math.pi)
            res = (aim - leave + math.pi) % (2 * math.pi) - math.pi
            var = (g.sigma_heading[c] ** 2 if g.length[c] > 0 else math.inf) + sigma_pdr ** 2
            weights.append(math.exp(-0.5 * res * res / var))
        total = sum(weights)
        if total <= 1e-300:
            return cands[int(self.r.random() * len(cands))]
        u, acc = self.r.random() * total, 0.0
        for c, w in zip(cands, weights):
            acc += w
            if u < acc:
                return c
        return cands[-1]

    def step(self, s, heading, sigma_pdr):
        g, p, r = self.g, self.p, self.r
        bmax = math.radians(p.beta_max_deg)
        c0, c1 = p.alpha_probs[0], p.alpha_probs[0] + p.alpha_probs[1]
        betas, alphas = [0.0] * self.n, [0] * self.n
        for i in range(self.n):
            if r.random() < p.p_uturn:
                self.delta[i] = -self.delta[i]
            beta = bmax * (2 * r.random() - 1)
            u = r.random()
            alpha = 0 if u < c0 else (1 if u < c1 else 2)
            betas[i], alphas[i] = beta, alpha
            self.k[i] = min(max(self.k[i] + p.sigma_k_walk * r.gauss(0, 1), p.k_min), p.k_max)
            seg = self.seg[i]
            du = self.k[i] * s * self.delta[i] * alpha + p.graph_noise * r.gauss(0, 1) + self.dp[i]
            delta = self.delta[i]
            for _ in range(64):
                length = g.length[seg]
                if 0.0 <= du <= length:
                    break
                node = g.seg_b[seg] if du > length else g.seg_a[seg]
                rem = du - length if du > length else -du
                cands = [c for c in g.indices[g.indptr[node]:g.indptr[node + 1]] if c != seg]
                new = self.pick(cands, node, heading - beta - self.gamma[i], sigma_pdr) if cands else seg
                if g.seg_a[new] == node:
                    delta, du = 1.0, rem
                else:
                    delta, du = -1.0, g.length[new] - rem
                seg = new
            self.seg[i], self.dp[i], self.delta[i] = seg, min(max(du, 0.0), g.length[seg]), delta
            theta = g.azimuth[seg] + (math.pi if delta < 0 else 0.0)
            self.gamma[i] += math.radians(p.heading_offset_walk_deg) * r.gauss(0, 1)
            res = (heading - theta - beta - self.gamma[i] + math.pi) % (2 * math.pi) - math.pi
            self.w[i] *= math.exp(-0.5 * res * res / (g.sigma_heading[seg] ** 2 + sigma_pdr ** 2))
        total = sum(self.w) or 1.0
        self.w = [w / total for w in self.w]
        neff = 1.0 / sum(w * w for w in self.w)
        self.estimate(betas, alphas)
        if neff < p.resample_threshold * self.n:
            keep = systematic_resample(np.array(self.w), self.rng)
            self.seg = [self.seg[j] for j in keep]
            self.dp = [self.dp[j] for j in keep]
            self.delta = [self.delta[j] for j in keep]
            self.k = [self.k[j] for j in keep]
            self.gamma = [self.gamma[j] for j in keep]
            self.w = [1.0 / self.n] * self.n


    def estimate(self, betas, alphas):
        """The per-step outputs the vectorised filter gives: weighted mean position and spread, position on the
        edge holding the most weight, k̂, β̂, γ̂ and the majority α."""
        g = self.g
        xs, ys = [], []
        mx = my = k = beta = gamma = 0.0
        mass, alpha_mass = {}, [0.0, 0.0, 0.0]
        for i, w in enumerate(self.w):
            s, dp = self.seg[i], self.dp[i]
            x, y = g.ax[s] + dp * g.ux[s], g.ay[s] + dp * g.uy[s]
            xs.append(x)
            ys.append(y)
            mx += w * x
            my += w * y
            k += w * self.k[i]
            beta += w * betas[i]
            gamma += w * self.gamma[i]
            alpha_mass[alphas[i]] += w
            mass[g.edge_row[s]] = mass.get(g.edge_row[s], 0.0) + w
        best = max(mass, key=mass.get)
        spread = bx = by = 0.0
        for i, w in enumerate(self.w):
            spread += w * ((xs[i] - mx) ** 2 + (ys[i] - my) ** 2)
            if g.edge_row[self.seg[i]] == best:
                bx += w * xs[i]
                by += w * ys[i]
        return {"x": mx, "y": my, "spread": math.sqrt(spread), "best_x": bx / mass[best], "best_y": by / mass[best],
                "k": k, "beta": beta, "heading_offset": gamma, "alpha": alpha_mass.index(max(alpha_mass))}


def isolated(fn, *args):
    """``fn(*args)`` in a forked child process, which leaves this process's heap as it was (the loop's millions
    of Python objects, once freed, slow the next numpy runs down by up to a third)."""
    ctx = multiprocessing.get_context("fork")
    parent, child = ctx.Pipe(duplex=False)
    proc = ctx.Process(target=lambda: child.send(fn(*args)))
    proc.start()
    result = parent.recv()
    proc.join()
    return result


def timed(fn, repeat):
    """(best wall-clock seconds, best CPU seconds of this process) of ``repeat`` calls of ``fn``."""
    wall, cpu = [], []
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        fn()
        wall.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    return min(wall), min(cpu)


def bench_vectorised(ga, steps, start, counts, repeat, params):
    """{n: (best wall p-steps/s, best CPU p-steps/s, peak traced bytes of one more run)} for each particle
    count; the counts are timed in turns, so that a burst of load on the shared machine hits them all alike."""
    def one(n):
        GraphParticleFilter(ga, params, n, np.random.default_rng(1)).run(steps, start, cloud_size=200)

    best = dict.fromkeys(counts, (np.inf, np.inf))
    for _ in range(repeat):
        for n in counts:
            wall, cpu = timed(lambda n=n: one(n), 1)
            best[n] = (min(best[n][0], wall), min(best[n][1], cpu))
    out = {}
    for n in counts:
        tracemalloc.start()
        one(n)
        peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        out[n] = (len(steps) * n / best[n][0], len(steps) * n / best[n][1], peak)
    return out


def bench_loop(ga, steps, start, n, max_seconds, repeat, params):
    """(best wall p-steps/s, best CPU p-steps/s) of the loop, each run stopping after ``max_seconds``."""
    dist, dp = ga.project(*start)
    near = np.flatnonzero(dist <= 10.0)
    best_wall = best_cpu = 0.0
    for _ in range(repeat):
        flt = LoopFilter(ga, params, n, 1)
        flt.init(near, dp[near])
        done, t0, c0 = 0, time.perf_counter(), time.process_time()
        for i in range(len(steps)):
            flt.step(float(steps.length[i]), float(steps.heading[i]), math.radians(5.0))
            done += 1
            if time.perf_counter() - t0 > max_seconds:
                break
        best_wall = max(best_wall, done * n / (time.perf_counter() - t0))
        best_cpu = max(best_cpu, done * n / (time.process_time() - c0))
    return best_wall, best_cpu


def hcu_walk():
    """(steps, start) of the real HCU Zero2four walk: PDR steps of its sensor log, start = the ground truth at
    the first step (None when the trace readers or PDR are missing)."""
    try:
        from pednav.core.pdr import run_pdr
        from pednav.core.traces import load_trace

        trace = load_trace(DATA / "SensorLog" / "Zero2fourExperiment", reference=DATA / "GroundTruthZero2Four.csv")
        steps = run_pdr(trace, 1.75, None)
    except Exception as exc:  # noqa: BLE001 - other engineers' readers: say why and skip this part
        print(f"(HCU walk unavailable: {exc})")
        return None, None
    ref = trace.reference
    return steps, (float(np.interp(steps.t[0], ref.t, ref.x)), float(np.interp(steps.t[0], ref.t, ref.y)))


def load():
    return "/".join(f"{v:.1f}" for v in os.getloadavg())


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=60)
    ap.add_argument("--repeat", type=int, default=5, help="runs per figure (the best is printed)")
    ap.add_argument("--graph", choices=("hcu", "synthetic"), default="hcu")
    ap.add_argument("--loop-seconds", type=float, default=3.0, help="time budget of each loop run")
    ap.add_argument("--counts", type=int, nargs="+", default=[1_000, 10_000, 100_000],
                    help="particle counts (e.g. 100 shows the fixed cost of a step)")
    ap.add_argument("--branch", choices=("heading", "uniform"), default="heading",
                    help="branch choice at nodes: PedNav's heading model (default) or the thesis's uniform one")
    args = ap.parse_args()
    params = FilterParams(branch_proposal=args.branch)
    if args.graph == "hcu":
        graph, why = isolated(hcu_graph)  # built in a child: the builder's garbage would slow the runs here down
        if graph is None:
            print(f"HCU bench skipped: {why} (use --graph synthetic for a square mesh)")
            return
        label = "HCU portal graph from its floor plans"
    else:
        graph = grid_graph(40, 25, spacing=2.0)
        label = "synthetic square mesh 40×25 cells of 2 m"
    ga = GraphArrays.from_navgraph(graph)
    x0, y0 = ga.nodes.xy[0]
    xmax, ymax = ga.nodes.xy.max(axis=0)
    path = [(x0, y0), (x0 + 0.8 * (xmax - x0), y0), (x0 + 0.8 * (xmax - x0), y0 + 0.8 * (ymax - y0)), (x0, y0)]
    steps, _, _ = walk(path, heading_noise=np.radians(4), rng=np.random.default_rng(3))
    steps = type(steps)(*(getattr(steps, f)[:args.steps] for f in ("t", "length", "frequency", "heading",
                                                                    "height", "level_change")))
    print(f"graph: {label}: {graph.n_nodes} nodes, {graph.n_edges} edges, {ga.n_segments} segments, "
          f"max degree {ga.max_degree}; {len(steps)} steps; best of {args.repeat} runs; {args.branch} branch choice")
    print(f"shared machine: {os.cpu_count()} cores, load average (1/5/15 min) {load()} before the runs")
    print(f"{'particles':>10} {'vectorised p-steps/s':>22} {'loop p-steps/s':>16} {'ratio':>7} "
          f"{'vec CPU p-steps/s':>18} {'loop CPU':>9} {'CPU ratio':>9} {'peak MiB':>9} {'ms/step':>8}")
    vectorised = bench_vectorised(ga, steps, path[0], args.counts, args.repeat, params)
    for n in args.counts:
        vec, vec_cpu, peak = vectorised[n]
        loop, loop_cpu = isolated(bench_loop, ga, steps, path[0], n, args.loop_seconds, 3, params)
        print(f"{n:>10} {vec:>22.3g} {loop:>16.3g} {vec / loop:>7.0f} {vec_cpu:>18.3g} {loop_cpu:>9.3g} "
              f"{vec_cpu / loop_cpu:>9.0f} {peak / 2**20:>9.1f} {n / vec * 1e3:>8.3f}")
        if n == 10_000:
            print(f"targets at 10 000 particles: >= 1e7 particle-steps/s: {'met' if vec >= 1e7 else 'NOT met'} "
                  f"({vec:.3g}); >= 100x the loop: {'met' if vec / loop >= 100 else 'NOT met'} ({vec / loop:.0f}x; "
                  f"100x needs {n / (100 * loop) * 1e3:.3f} ms/step)")
    if args.graph == "hcu":
        real, start = hcu_walk()
        if real is not None:
            print(f"\nvectorised filter on the real HCU Zero2four walk ({len(real)} PDR steps, barometer: level "
                  "likelihood and stairs/lift transfers; the loop has no barometer model, so no ratio here)")
            for n in (1_000, 10_000, 100_000):
                def one(n=n):
                    GraphParticleFilter(ga, params, n, np.random.default_rng(1)).run(real, start, 0.0)

                wall, cpu = timed(one, args.repeat if n < 100_000 else 2)
                print(f"{n:>10} {len(real) * n / wall:>22.3g} p-steps/s wall, {len(real) * n / cpu:.3g} CPU")
            bench_models(ga, graph, real, start, params, args.repeat)
    print(f"load average after the runs: {load()}")


if __name__ == "__main__":
    main()
