"""The error budget of the graph filter on HCU Zero2four (issue 14): what its mean error from every start is made of.

    .venv/bin/python bench/hcu_budget.py [--graph portal] [--seeds 3] [--every 20] [--set NAME=VALUE ...]

Prints, against the dense per-step ground truth (GroundTruthZero2Four.csv interpolated at the PDR step times):

1. the PDR against the truth per stretch of the walk (true step scale = truth path / PDR path, heading bias =
   circular mean of θ_PDR − θ_truth over the steps that moved);
2. the map-truth floor: distance of the truth to the nearest graph segment of its level;
3. the graph filter from every ``--every``-th step (start = truth there + N(0, 2²) m per axis, as
   bench/replay_anywhere.py), from a *perfect* start (truth, σ 0.3 m, γ = 0) and from a perfect start with the
   step lengths scaled by the true scale (k = 1 is then right): mean error, and the error split into along-track
   (along the truth's direction of motion) and cross-track parts, per stretch; the filter's k̂ and γ̂ per stretch.
"""

import argparse
import tempfile
from pathlib import Path

import _paths  # noqa: F401 - the bench bootstrap: pednav (this checkout) on sys.path
import numpy as np

from pednav.bench import replay_anywhere as rw  # noqa: E402
from pednav.bench.anywhere import slice_steps  # noqa: E402
from pednav.core.filter.graph_arrays import GraphArrays  # noqa: E402
from pednav.core.replay import ReplayConfig, metric_graph, run_replay  # noqa: E402
from pednav.core.traces.model import Steps  # noqa: E402


def stretches(steps, heading, window=5, turn_deg=45.0, shortest=10):
    """Stretch label per step: "stairs" within the PDR's stairs segments, else the barometer's floor (EG, 1OG, 4OG:
    the reference keeps the last waypoint's floor until the 1OG waypoint) and a running number, a new stretch where
    the truth's ``heading`` has turned by more than ``turn_deg`` over ``window`` steps (≥ ``shortest`` steps apart)."""
    t = np.asarray(steps.t)
    floor = np.cumsum(np.nan_to_num(np.asarray(steps.level_change, dtype=float)))
    on_stairs = np.zeros(len(t), dtype=bool)
    for seg in steps.meta.get("vertical_segments", ()):
        if seg.get("mode") == "stairs":
            on_stairs |= (t >= seg["t_start"]) & (t <= seg["t_end"])
    names = {0.0: "EG", 1.0: "1OG", 4.0: "4OG"}
    labels, part, last, cut = [], 0, None, -shortest
    for i in range(len(t)):
        name = "stairs" if on_stairs[i] else names.get(float(floor[i]), f"level {floor[i]:g}")
        before = heading[max(i - window, 0)]
        turned = np.isfinite(heading[i]) and np.isfinite(before) and \
            abs(np.angle(np.exp(1j * (heading[i] - before)))) > np.radians(turn_deg)
        if name != last:
            part, cut = 0, i
        elif turned and i - cut >= shortest:
            part, cut = part + 1, i
        labels.append(f"{name}.{part}")
        last = name
    return np.array(labels)


def scaled(steps, scale):
    return Steps(t=steps.t, length=steps.length * scale, frequency=steps.frequency, heading=steps.heading,
                 height=steps.height, level_change=steps.level_change, sigma_heading=steps.sigma_heading,
                 meta=steps.meta)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--graph", choices=rw.KINDS, default="portal")
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--every", type=int, default=20)
    ap.add_argument("--set", nargs="*", default=[], metavar="NAME=VALUE", help="a FilterParams field (a,b,c: a tuple)")
    ap.add_argument("--runs", nargs="*", default=["anywhere", "perfect", "ktrue", "oracle"],
                    help="the runs of part 3")
    ap.add_argument("--cache", type=Path, default=Path(tempfile.gettempdir()) / "pednav-bench-cache")
    args = ap.parse_args()
    overrides = {k: tuple(map(float, v.split(","))) if "," in v else float(v)
                 for k, v in (s.split("=", 1) for s in args.set)}
    site = rw.load_site("HCU", args.cache)
    hcu = rw.realdata.HCU
    trace = rw.load_trace(hcu / "SensorLog" / "Zero2fourExperiment", reference=hcu / "GroundTruthZero2Four.csv")
    steps = rw.replay_steps(trace, ReplayConfig())
    ref = rw.MetricReference.from_reference(trace.reference, rw.site_crs(site))
    walk = rw.Walk("HCU Zero2four", "", trace, steps, ref, site)
    graph = site.graphs[args.graph]
    tx, ty, tl, _ = ref.at(np.asarray(steps.t))
    n = len(steps)
    # truth motion per step (from the previous step's truth; the first step from itself)
    dx, dy = np.diff(tx, prepend=tx[0]), np.diff(ty, prepend=ty[0])
    moved = np.hypot(dx, dy)
    t_head = np.where(moved > 0.05, np.arctan2(dx, dy), np.nan)
    label = stretches(steps, t_head)
    order = list(dict.fromkeys(label))
    pdr_len = np.nan_to_num(np.asarray(steps.length, dtype=float))
    ok = np.isfinite(tx)
    print(f"{n} PDR steps, {int(ok.sum())} with truth; truth path {np.nansum(moved):.1f} m, PDR {pdr_len.sum():.1f} m, "
          f"true scale {np.nansum(moved) / pdr_len[ok].sum():.3f}")
    print("\n1. PDR against the truth per stretch")
    print("stretch  steps  truth m/step  PDR m/step  true scale  heading bias °  (IQR)")
    for name in order:
        s = label == name
        bias = np.degrees(np.angle(np.exp(1j * (steps.heading[s] - t_head[s]))))
        bias = bias[np.isfinite(bias)]
        q = np.percentile(bias, [25, 50, 75]) if bias.size else [np.nan] * 3
        print(f"{name:8s} {int(s.sum()):5d}  {np.nanmean(moved[s]):11.2f}  {pdr_len[s].mean():10.2f}  "
              f"{np.nansum(moved[s]) / max(pdr_len[s].sum(), 1e-9):10.3f}  {q[1]:13.1f}  ({q[0]:.1f} … {q[2]:.1f})")
    scale = np.nansum(moved) / pdr_len[ok].sum()

    print("\n2. Map-truth floor: distance of the truth to the nearest segment of its level")
    arrays = GraphArrays.of(metric_graph(graph))
    dist = np.full(n, np.nan)
    for i in np.flatnonzero(ok):
        d, _ = arrays.project(tx[i], ty[i])
        on = arrays.segments_on_level(tl[i])
        dist[i] = float(d[on].min()) if on.any() else np.nan
    for name in order:
        s = label == name
        print(f"{name:8s} mean {np.nanmean(dist[s]):.2f} m, max {np.nanmax(dist[s]):.2f} m")
    print(f"all      mean {np.nanmean(dist):.2f} m, p75 {np.nanpercentile(dist, 75):.2f} m")

    oracle = Steps(t=steps.t, length=np.where(moved > 0.05, moved, pdr_len), frequency=steps.frequency,
                   heading=np.where(np.isfinite(t_head), t_head, steps.heading), height=steps.height,
                   level_change=steps.level_change, sigma_heading=steps.sigma_heading, meta=steps.meta)
    # name → (title, start σ (None: init_sigma), start error σ per axis, steps, FilterParams overrides)
    runs = {"anywhere": ("truth + N(0, 2²) m", None, 2.0, steps, {}),
            "perfect": ("perfect start: truth, σ 0.3 m, γ 0", 0.3, 0.0, steps, {}),
            "ktrue": ("perfect start, lengths × the true scale", 0.3, 0.0, scaled(steps, scale),
                      {"sigma_k_init": 0.01}),
            "oracle": ("perfect start, the truth's own step lengths and headings as PDR", 0.3, 0.0, oracle, {})}
    print(f"\n3. The graph filter ({args.graph}), starts every {args.every} steps × seeds 1–{args.seeds}, "
          f"{overrides or 'defaults'}")
    for key in args.runs:
        run_name, sigma, error, run_steps, params = runs[key]
        err = np.full((0, n), np.nan)
        along, cross, k_hat, g_hat = (np.full((0, n), np.nan) for _ in range(4))
        for i in range(0, n - 30, args.every):
            sub = slice_steps(run_steps, i)
            for seed in range(1, args.seeds + 1):
                start = rw.stated_start(walk, i, seed, error) if error else (tx[i], ty[i], tl[i])
                cfg = ReplayConfig.of(seed=seed, model="graph", **{**overrides, **params})
                res = run_replay(trace, graph, cfg, steps=sub, start=start, start_sigma=sigma)
                rows = [np.full(n, np.nan) for _ in range(5)]
                ex, ey = res.x - tx[i:], res.y - ty[i:]
                u = np.column_stack([np.sin(t_head[i:]), np.cos(t_head[i:])])
                rows[0][i:] = np.hypot(ex, ey)
                rows[1][i:] = np.abs(ex * u[:, 0] + ey * u[:, 1])
                rows[2][i:] = np.abs(ex * u[:, 1] - ey * u[:, 0])
                rows[3][i:] = res.k
                rows[4][i:] = np.degrees(res.heading_offset)
                err, along, cross, k_hat, g_hat = (np.vstack([a, r]) for a, r in
                                                   zip((err, along, cross, k_hat, g_hat), rows))
        per_run = np.nanmean(err, axis=1)
        print(f"\n{run_name}: mean {per_run.mean():.2f} m over {len(per_run)} runs "
              f"(along-track |e| {np.nanmean(along):.2f}, cross-track |e| {np.nanmean(cross):.2f} m)")
        print("stretch  steps  mean e  along  cross   k̂     γ̂ °   share of the error sum")
        total = np.nansum(err)
        for name in order:
            s = label == name
            print(f"{name:8s} {int(s.sum()):5d}  {np.nanmean(err[:, s]):6.2f}  {np.nanmean(along[:, s]):5.2f}  "
                  f"{np.nanmean(cross[:, s]):5.2f}  {np.nanmean(k_hat[:, s]):5.2f}  {np.nanmean(g_hat[:, s]):5.1f}  "
                  f"{np.nansum(err[:, s]) / total:5.0%}")


if __name__ == "__main__":
    main()
