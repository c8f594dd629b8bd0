"""Bit-identity check of the graph particle filter: every array of ``core.replay.run_replay`` (the filter's
per-step records, the cloud) for 3 seeds on a constructed L walk with a side branch and, when
../shared/data is there, on HCU Zero2four (portal graph, starts at steps 0, 60, 120), saved to or compared
with an ``.npz``.

    .venv/bin/python bench/graph_filter_identity.py save before.npz      # on the old code
    .venv/bin/python bench/graph_filter_identity.py compare before.npz   # on the new: exit 1 on any difference
"""

import sys
import tempfile
from pathlib import Path

import _paths  # noqa: F401, E402 - the bench bootstrap: pednav (this checkout) on sys.path
import numpy as np

from pednav.core.filter.synthetic import graph_from_lines, walk  # noqa: E402
from pednav.core.replay import ReplayConfig, run_replay  # noqa: E402
from pednav.core.traces.model import Reference  # noqa: E402

SEEDS = (1, 2, 3)
X0, Y0 = 500000.0, 5930000.0


def synthetic_runs():
    path = [(X0, Y0), (X0 + 60, Y0), (X0 + 60, Y0 + 40)]
    g = graph_from_lines([path[:2], path[1:], [(X0 + 60, Y0), (X0 + 90, Y0)]], crs="EPSG:32632")
    steps, truth, _ = walk(path, scale=1.1, heading_bias=np.radians(10), heading_noise=np.radians(3),
                           rng=np.random.default_rng(5))
    ref = Reference(t=steps.t, x=truth[:, 0], y=truth[:, 1], level=np.zeros(len(truth)), crs="EPSG:32632")
    for seed in SEEDS:
        yield f"synthetic/{seed}", run_replay(None, g, ReplayConfig.of(particles=1000, seed=seed), reference=ref,
                                              start=path[0], steps=steps)


def hcu_runs():
    from pednav.bench import replay_anywhere as rw
    from pednav.bench.anywhere import slice_steps

    if not rw.realdata.HCU.is_dir():
        print("no ../shared/data: HCU runs skipped", file=sys.stderr)
        return
    site = rw.load_site("HCU", Path(tempfile.gettempdir()) / "pednav-bench-cache")
    trace = rw.load_trace(rw.realdata.HCU / "SensorLog" / "Zero2fourExperiment",
                          reference=rw.realdata.HCU / "GroundTruthZero2Four.csv")
    walk_ = rw.Walk("HCU Zero2four", "", trace, rw.replay_steps(trace, ReplayConfig()),
                    rw.MetricReference.from_reference(trace.reference, rw.site_crs(site)), site)
    for i in (0, 60, 120):
        steps = slice_steps(walk_.steps, i)
        for seed in SEEDS:
            start = rw.stated_start(walk_, i, seed, 2.0)
            yield f"hcu/{i}/{seed}", run_replay(walk_.trace, site.graphs["portal"],
                                                ReplayConfig.of(seed=seed, model="graph"), steps=steps, start=start)


def arrays():
    out = {}
    for name, r in [*synthetic_runs(), *hcu_runs()]:
        for key, value in r.filtered.items():
            out[f"{name}/{key}"] = np.asarray(value)
        out[f"{name}/cloud_xy"], out[f"{name}/cloud_w"] = r.cloud_xy, r.cloud_w
        print(f"{name}: mean error {r.stats['graph']['mean']:.3f} m", file=sys.stderr)
    return out


def main():
    mode, path = sys.argv[1], sys.argv[2]
    new = arrays()
    if mode == "save":
        np.savez(path, **new)
        print(f"{len(new)} arrays saved to {path}")
        return 0
    old = np.load(path)
    differ = sorted(k for k in set(old.files) | set(new) if k not in new or k not in old.files
                    or not np.array_equal(old[k], new[k]))
    print(f"{len(new)} arrays compared, {len(differ)} differ" + (": " + ", ".join(differ[:20]) if differ else ""))
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
