"""Small constructed graphs and synthetic PDR steps with exact ground truth.

Used by the tests and by ``bench/particle_filter.py`` (no real data needed):
a walk along a known polyline, PDR step lengths off by a known scale,
headings with a known bias and noise.
"""

import numpy as np
from shapely.geometry import LineString

from ..angles import azimuth, azimuth_deg
from ..graphs.navgraph import NavGraph
from ..traces.model import Steps


def graph_from_lines(lines, kinds=None, levels=None, crs="EPSG:32632", sigma_heading=5.0, sigma_pos=1.0,
                     graph_type="portal"):
    """A NavGraph from polylines; end points that coincide (same xy and level) become one node.

    ``levels[i]`` is a level or a (level_from, level_to) pair for line i."""
    kinds = kinds or ["corridor"] * len(lines)
    levels = levels or [0.0] * len(lines)
    node_key, node_xy, node_level = {}, [], []

    def node(xy, level):
        key = (round(float(xy[0]), 6), round(float(xy[1]), 6), float(level))
        if key not in node_key:
            node_key[key] = len(node_xy)
            node_xy.append(xy)
            node_level.append(level)
        return node_key[key]

    a, b, geoms, lf, lt = [], [], [], [], []
    for coords, lv in zip(lines, levels):
        lo, hi = (lv, lv) if np.isscalar(lv) else lv
        c = np.asarray(coords, dtype=float)
        a.append(node(c[0], lo))
        b.append(node(c[-1], hi))
        geoms.append(LineString(c) if len(c) > 1 else LineString([c[0], c[0]]))
        lf.append(lo)
        lt.append(hi)
    n_e = len(lines)
    starts = np.array([g.coords[0] for g in geoms])
    ends = np.array([g.coords[-1] for g in geoms])
    indoor = np.ones(n_e, bool)
    return NavGraph(
        crs=crs, node_id=np.arange(len(node_xy), dtype=np.int64), node_xy=np.array(node_xy, dtype=float),
        node_level=np.array(node_level, dtype=float), node_kind=np.array(["portal"] * len(node_xy), dtype=object),
        node_ref=np.array([""] * len(node_xy), dtype=object), edge_id=np.arange(n_e, dtype=np.int64) + 100,
        edge_a=np.array(a, dtype=np.int64), edge_b=np.array(b, dtype=np.int64), edge_geometry=geoms,
        edge_length=np.array([g.length for g in geoms]),
        edge_azimuth=azimuth_deg(ends[:, 0] - starts[:, 0], ends[:, 1] - starts[:, 1]),
        edge_scene=np.array(["s"] * n_e, dtype=object), edge_kind=np.array(kinds, dtype=object),
        edge_indoor=indoor, edge_level_from=np.array(lf, dtype=float), edge_level_to=np.array(lt, dtype=float),
        edge_sigma_heading=np.full(n_e, float(sigma_heading)), edge_sigma_pos=np.full(n_e, float(sigma_pos)),
        graph_type=graph_type)


def grid_graph(nx_cells, ny_cells, spacing=2.0, origin=(500000.0, 5930000.0)):
    """A square-mesh graph of (nx+1)·(ny+1) nodes (the bench's synthetic building)."""
    x0, y0 = origin
    lines = []
    for j in range(ny_cells + 1):
        for i in range(nx_cells):
            lines.append([(x0 + i * spacing, y0 + j * spacing), (x0 + (i + 1) * spacing, y0 + j * spacing)])
    for i in range(nx_cells + 1):
        for j in range(ny_cells):
            lines.append([(x0 + i * spacing, y0 + j * spacing), (x0 + i * spacing, y0 + (j + 1) * spacing)])
    return graph_from_lines(lines, graph_type="mesh")


def walk(path, step_length=0.7, dt=0.55, scale=1.0, heading_bias=0.0, heading_noise=0.0, length_noise=0.0,
         rng=None, levels=None, t0=100.0):
    """Synthetic PDR steps along polyline ``path`` (list of (x, y)).

    The walker's true step is ``step_length``; PDR reports ``step_length / scale``
    (so the filter's k should converge to ``scale``) and headings
    ``true + heading_bias + N(0, heading_noise)`` (radians).  ``levels``
    (per path vertex) make ``level_change`` at the step where the level
    changes.  Returns (Steps, truth (n, 2), truth_level (n,))."""
    rng = rng or np.random.default_rng(1)
    path = np.asarray(path, dtype=float)
    seg = np.diff(path, axis=0)
    seg_len = np.hypot(seg[:, 0], seg[:, 1])
    cum = np.concatenate([[0.0], np.cumsum(seg_len)])
    n = int(cum[-1] // step_length)
    s = step_length * np.arange(1, n + 1)
    k = np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(seg) - 1)
    f = (s - cum[k]) / np.where(seg_len[k] > 0, seg_len[k], 1.0)
    truth = path[k] + f[:, None] * seg[k]
    true_heading = azimuth(seg[k, 0], seg[k, 1])
    heading = true_heading + heading_bias + heading_noise * rng.standard_normal(n)
    level_path = np.zeros(len(path)) if levels is None else np.asarray(levels, dtype=float)
    truth_level = level_path[k] + f * (level_path[np.minimum(k + 1, len(path) - 1)] - level_path[k])
    step_level = np.round(truth_level)
    change = np.diff(np.concatenate([[step_level[0] if n else 0.0], step_level]))
    height = truth_level * 3.0 if levels is not None else np.full(n, np.nan)
    lengths = step_length / scale * (1.0 + length_noise * rng.standard_normal(n))
    steps = Steps(t=t0 + dt * np.arange(1, n + 1), length=lengths, frequency=np.full(n, 1.0 / dt),
                  heading=np.mod(heading, 2 * np.pi), height=height, level_change=change,
                  sigma_heading=np.radians(1.0))
    return steps, truth, truth_level
