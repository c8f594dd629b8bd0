"""PDR throughput: a simulated 1-hour, 200 Hz handheld walk goes from file to steps.

The walk (outdoor and indoor loops with stairs and an elevator, ~5 km) is
simulated and written in PedNav's CSV schema first (not timed); a child
process then reads the folder and runs the PDR, and reports its wall time
and peak memory (max RSS), so that the figures cover only file → steps.

    .venv/bin/python bench/pdr.py [--minutes 60] [--rate 200]
"""

import argparse
import json
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from _paths import PARENT  # the bench bootstrap: pednav (this checkout) on sys.path

CHILD = """
import json, resource, sys, time
sys.path.insert(0, {parent!r})
t0 = time.perf_counter()
from pednav.core.traces import load_trace
from pednav.core.pdr import run_pdr
trace = load_trace({folder!r})
t1 = time.perf_counter()
steps = run_pdr(trace, 1.75)
t2 = time.perf_counter()
print(json.dumps({{"read_s": t1 - t0, "pdr_s": t2 - t1, "samples": len(trace.acc), "steps": len(steps),
                   "distance_m": float(steps.length.sum()),
                   "max_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0}}))
"""


def long_route(minutes):
    """Loops of 300 m outdoors and 200 m indoors (stairs up, walk, elevator down) until ~``minutes``."""
    import numpy as np
    from shapely.geometry import LineString, Point

    from pednav.core.simulate import RoutePart

    x0, y0 = 566000.0, 5932000.0
    parts, loop_s = [], 0.0
    per_loop_s = 515.0  # measured duration of one loop at the default cadence
    for k in range(max(1, int(np.ceil(minutes * 60 / per_loop_s)))):
        x = x0 + (k % 2) * 0.5
        parts += [
            RoutePart(LineString([(x, y0), (x + 150, y0), (x + 150, y0 + 100), (x + 100, y0 + 100)]), 0, False),
            RoutePart(LineString([(x + 100, y0 + 100), (x + 100, y0 + 140), (x + 60, y0 + 140)]), 0, True),
            RoutePart(LineString([(x + 60, y0 + 140), (x + 60, y0 + 146)]), [0, 1], True, "stairs"),
            RoutePart(LineString([(x + 60, y0 + 146), (x + 10, y0 + 146), (x + 10, y0 + 110)]), 1, True),
            RoutePart(Point(x + 10, y0 + 110), (1, 0), True, "elevator"),
            RoutePart(LineString([(x + 10, y0 + 110), (x + 10, y0 + 100), (x, y0 + 100)]), 0, True),
            RoutePart(LineString([(x, y0 + 100), (x, y0 + 0.25)]), 0, False),
        ]
        loop_s += per_loop_s
    return parts


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--minutes", type=float, default=60.0)
    ap.add_argument("--rate", type=float, default=200.0)
    args = ap.parse_args()
    from pednav.core.simulate import SimParams, simulate_walk
    from pednav.core.traces import write_pednav_csv

    t0 = time.perf_counter()
    trace = simulate_walk(long_route(args.minutes), SimParams(rate=args.rate), seed=7, crs="EPSG:32632")
    t1 = time.perf_counter()
    folder = Path(tempfile.mkdtemp(prefix="pednav-bench-trace-")) / "walk"
    write_pednav_csv(trace, folder)
    t2 = time.perf_counter()
    size = sum(p.stat().st_size for p in folder.iterdir()) / 1e6
    true_steps = len(trace.meta["true_steps"]["t"])
    duration = trace.time_span()[1]
    sim_rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    del trace
    out = subprocess.run([sys.executable, "-c", CHILD.format(parent=str(PARENT), folder=str(folder))],
                         capture_output=True, text=True, check=True)
    res = json.loads(out.stdout.strip().splitlines()[-1])
    print(f"simulated {duration / 60:.1f} min at {args.rate:.0f} Hz ({res['samples']} IMU samples, "
          f"{true_steps} true steps) in {t1 - t0:.1f} s (simulator peak RSS {sim_rss:.0f} MB); "
          f"written {size:.0f} MB in {t2 - t1:.1f} s")
    print(f"file -> steps: read {res['read_s']:.1f} s + PDR {res['pdr_s']:.1f} s = "
          f"{res['read_s'] + res['pdr_s']:.1f} s, peak memory {res['max_rss_mb']:.0f} MB; "
          f"{res['steps']} steps detected ({100 * (res['steps'] - true_steps) / true_steps:+.2f} %), "
          f"{res['distance_m'] / 1000:.2f} km")


if __name__ == "__main__":
    main()
