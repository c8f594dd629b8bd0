#!/usr/bin/env python3
"""Simulate the sample walks of ``resources/sample/walks/`` on the sample campus (seeded, reproducible).

Each walk goes outdoor → building A (main entrance, hall, corridor) → up the
stairs → first-floor corridor → elevator down → side door → passage →
building B (L-shaped corridor) → sidewalk; the second walk is the same route
walked back (elevator up, stairs down) by a taller walker with a longer
stride.  The route is drawn here in the frame of ``make_sample_site.py``
(so it follows the footways, corridors, stairs and elevator of campus.osm);
``pednav.core.simulate`` synthesises 50 Hz IMU, 10 Hz barometer and 1 Hz
GNSS outdoors, with the exact ground truth (reference track, true steps,
labelled events).  Written in PedNav's CSV folder schema.
"""

import argparse
import shutil
from pathlib import Path

import numpy as np
from _bootstrap import import_pednav
from make_sample_site import UTM, to_utm

REPO = import_pednav()
OUT = REPO / "resources" / "sample" / "walks"

# (points in the drawing's metres, level(s), indoor, kind) — one entry per route part
CAMPUS_TOUR = [
    ([(50, 2), (50, 17), (50, 23), (20, 23), (20, 27), (20, 37), (20, 40)], 0, False, "walk"),
    ([(20, 40), (20, 48), (20, 50), (33, 50), (33, 52)], 0, True, "walk"),
    ([(33, 52), (33, 57.5), (37, 57.5), (37, 52)], (0, 1), True, "stairs"),
    ([(37, 52), (37, 50), (28, 50), (28, 54)], 1, True, "walk"),
    ([(28, 54)], (1, 0), True, "elevator"),
    ([(28, 54), (28, 50), (40, 50)], 0, True, "walk"),
    ([(40, 50), (60, 50)], 0, False, "walk"),
    ([(60, 50), (72, 50), (72, 40)], 0, True, "walk"),
    ([(72, 40), (72, 23), (92, 23)], 0, False, "walk"),
]
WALKS = {
    "campus_tour": {"route": CAMPUS_TOUR, "seed": 11, "step_scale": 1.0, "user_height": 1.75,
                    "misalignment_deg": 6.0},
    "campus_tour_back": {"route": "reverse", "seed": 23, "step_scale": 1.08, "user_height": 1.86,
                         "misalignment_deg": -9.0},
}


def reverse(route):
    """The same route walked the other way (levels of stairs and elevator swapped)."""
    out = []
    for pts, levels, indoor, kind in reversed(route):
        lv = tuple(reversed(levels)) if isinstance(levels, tuple) else levels
        out.append((list(reversed(pts)), lv, indoor, kind))
    return out


def route_parts(route):
    """RouteParts in UTM 30N (stairs levels interpolated along their length)."""
    from shapely.geometry import LineString, Point

    from pednav.core.simulate import RoutePart

    parts = []
    for pts, levels, indoor, kind in route:
        xy = [to_utm(x, y) for x, y in pts]
        if kind == "elevator":
            parts.append(RoutePart(Point(xy[0]), levels, indoor, kind))
            continue
        line = LineString(xy)
        if isinstance(levels, tuple):
            cum = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(np.asarray(xy), axis=0).T))])
            levels = list(levels[0] + (levels[1] - levels[0]) * cum / cum[-1])
        parts.append(RoutePart(line, levels, indoor, kind))
    return parts


def simulate(name, spec):
    from pednav.core.simulate import SimParams, simulate_walk

    route = reverse(CAMPUS_TOUR) if spec["route"] == "reverse" else spec["route"]
    params = SimParams(rate=50.0, baro_rate=10.0, gnss_rate=1.0, user_height=spec["user_height"],
                       step_scale=spec["step_scale"], misalignment_deg=spec["misalignment_deg"])
    trace = simulate_walk(route_parts(route), params, seed=spec["seed"], crs=UTM)
    trace.name = f"sample {name} (simulated, seed {spec['seed']})"
    trace.meta["user_height"] = spec["user_height"]
    return trace


def training_specs(count):
    """``count`` walks of the sample route, both ways, by walkers drawn from seeds other than the sample
    walks' (the motion model of ``make demo`` learns from them; the sample walks stay unseen)."""
    rng = np.random.default_rng(100)
    return {f"training_{i}": {"route": CAMPUS_TOUR if i % 2 == 0 else "reverse", "seed": 100 + i,
                              "step_scale": float(rng.uniform(0.92, 1.08)),
                              "user_height": float(rng.uniform(1.6, 1.9)),
                              "misalignment_deg": float(rng.uniform(-10.0, 10.0))} for i in range(count)}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", type=Path, default=OUT)
    parser.add_argument("--training", type=int, metavar="COUNT",
                        help="write COUNT training walks (other walkers and seeds) instead of the sample walks")
    args = parser.parse_args()
    from pednav.core.traces import write_pednav_csv

    for name, spec in (training_specs(args.training) if args.training else WALKS).items():
        folder = args.output / name
        if folder.exists():
            shutil.rmtree(folder)
        trace = simulate(name, spec)
        write_pednav_csv(trace, folder)
        size = sum(p.stat().st_size for p in folder.iterdir()) / 1e6
        span = trace.time_span()
        print(f"wrote {folder}: {span[1] - span[0]:.0f} s, {len(trace.gnss) if trace.gnss else 0} GNSS fixes, "
              f"{size:.2f} MB")


if __name__ == "__main__":
    main()
