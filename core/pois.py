"""POIs from the map (SPEC §4; thesis §IV.4.2.1, Table 5): ``Co`` corners, ``US``/``DS`` top and bottom
of stairs, ``E`` elevators, ``Do`` building access doors.

- ``E``: centre of each elevator shaft, one per level it serves;
- ``US``/``DS``: the upper / lower end of every vertical stairs edge (the
  landing where the flight leaves the level), and the ``top``/``bottom``
  ends of single-level flights (``stairs_end`` portals set from ``incline``);
- ``Do``: every building entrance portal (centre of the threshold);
- ``Co``: where the walkable direction turns by more than ``corner_angle``
  along corridors, halls, footways and sidewalks: bends of the graph's edge
  polylines (they bend at the obstacle corners) and nodes joining exactly two
  such edges; corners closer than ``merge`` are merged.
"""

import numpy as np
from shapely.geometry import Point

from .angles import azimuth_deg
from .errors import InputError
from .features import Feature, FeatureSet
from .graphs.common import scene_centre

POI_TYPES = ("Co", "US", "DS", "E", "Do")
POI_FIELDS = [("poi_id", str), ("type", str), ("level", float), ("source", str), ("x", float), ("y", float)]
CORNER_KINDS = ("corridor", "hall", "footway", "sidewalk", "square", "open_area")
PASS_THROUGH = ("corridor_end", "junction", "crossing")
MIN_REVERSAL = 20.0  # degrees: a turn closer than this to 180° is a way back, not a corner


def _turn(d_in, d_out):
    """Turn angle (degrees, 0–180) between an incoming and an outgoing direction."""
    return abs((azimuth_deg(*d_out) - azimuth_deg(*d_in) + 180.0) % 360.0 - 180.0)


def extract_pois(scene_set, graph, corner_angle=60.0, merge=1.0):
    """POI records (metric CRS): list of dicts with ``type``, ``level``, ``source``, ``x``, ``y``."""
    if not (0.0 < corner_angle < 180.0):
        raise InputError(f"CORNER_ANGLE must be between 0 and 180 degrees, got {corner_angle}", field="CORNER_ANGLE")
    pois = []

    def add(kind, xy, level, source):
        pois.append({"type": kind, "level": float(level), "source": source, "x": float(xy[0]), "y": float(xy[1])})

    served = {}
    for p in scene_set.portals:
        for sid in p.scenes:
            served.setdefault(sid, set()).add(p.level)
    for s in scene_set.scenes:
        if s.kind == "elevator":
            c = scene_centre(s.geometry).coords[0]
            for lv in sorted(served.get(s.scene_id, s.levels)):
                add("E", c, lv, f"scene {s.scene_id}")
    pos = {int(n): graph.node_xy[i] for i, n in enumerate(graph.node_id)}
    seen = set()
    for j in np.flatnonzero((graph.edge_kind == "stairs") & (graph.edge_level_from != graph.edge_level_to)):
        a, b = int(graph.edge_a[j]), int(graph.edge_b[j])
        low, high = (a, b) if graph.edge_level_from[j] < graph.edge_level_to[j] else (b, a)
        for node, kind, lv in ((low, "DS", min(graph.edge_level_from[j], graph.edge_level_to[j])),
                               (high, "US", max(graph.edge_level_from[j], graph.edge_level_to[j]))):
            if (node, kind) not in seen:
                seen.add((node, kind))
                add(kind, pos[node], lv, f"node {node} (stairs edge {int(graph.edge_id[j])})")
    for p in scene_set.portals:
        if p.kind == "building_entrance":
            add("Do", p.point.coords[0], p.level, f"portal {p.portal_id}")
        elif p.kind == "stairs_end" and p.stairs_end in ("top", "bottom"):
            add("US" if p.stairs_end == "top" else "DS", p.point.coords[0], p.level, f"portal {p.portal_id}")
    pois.extend(_corners(graph, corner_angle, merge))
    return pois


def _corners(graph, corner_angle, merge):
    found = []
    horizontal = (graph.edge_level_from == graph.edge_level_to) & np.isin(graph.edge_kind, CORNER_KINDS)
    ends = {}
    for j in np.flatnonzero(horizontal):
        c = np.asarray(graph.edge_geometry[j].coords)
        if len(c) >= 3:
            d = np.diff(c, axis=0)
            for k in range(1, len(c) - 1):
                if _turn(d[k - 1], d[k]) > corner_angle:
                    found.append((c[k], graph.edge_level_from[j], f"bend of edge {int(graph.edge_id[j])}"))
        a, b = int(graph.edge_a[j]), int(graph.edge_b[j])
        ends.setdefault(a, []).append(c[1] - c[0])  # leaving a
        ends.setdefault(b, []).append(c[-2] - c[-1])  # leaving b
    index = graph.node_index()
    for node, dirs in ends.items():
        # a pass-through node (not a door or a dead end) where the way turns, without turning back
        if len(dirs) != 2 or graph.node_kind[index[node]] not in PASS_THROUGH:
            continue
        if corner_angle < _turn(-dirs[0], dirs[1]) < 180.0 - MIN_REVERSAL:
            i = index[node]
            found.append((graph.node_xy[i], graph.node_level[i], f"node {node}"))
    out, kept = [], []
    for xy, lv, src in found:
        if any(lv == klv and np.hypot(*(xy - kxy)) < merge for kxy, klv in kept):
            continue
        kept.append((np.asarray(xy), lv))
        out.append({"type": "Co", "level": float(lv), "source": src, "x": float(xy[0]), "y": float(xy[1])})
    return out


def poi_features(pois, frame):
    """POI records as a FeatureSet in the frame's source CRS (``x``, ``y`` in that CRS too)."""
    feats = []
    for i, p in enumerate(pois):
        g = frame.geometry_to_source(Point(p["x"], p["y"]))
        feats.append(Feature(i, g, {"poi_id": f"{p['type']}{i + 1}", "type": p["type"], "level": p["level"],
                                    "source": p["source"], "x": g.x, "y": g.y}))
    return FeatureSet("pois", frame.source.to_wkt(), feats)
