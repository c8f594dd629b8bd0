"""POIs from the map (SPEC §4; thesis §IV.4.2.1, Table 5): ``Co`` corners, ``US``/``DS`` top and bottom
of stairs, ``E`` elevators, ``Do`` building access doors.

- ``E``: centre of each elevator shaft on every level the graph's elevator edges reach (both ends of
  every vertical elevator link, stacked shafts included: a lift serves every floor it stops at) or
  where a portal opens into the shaft; shaft centres on one level closer than ``ELEVATOR_MERGE`` are one;
- ``US``/``DS``: the upper / lower end of every vertical stairs edge, with the level of that end, and the
  ``top``/``bottom`` ends of oriented flights (``stairs_end`` portals set from ``incline``): a bottom
  only on the lowest level of its flight, a top only on the highest, and an edge end whose portal is an
  oriented end of the other kind is not used (a multi-level stairwell joins every lower portal to every
  upper one);
- ``Do``: every building entrance portal (centre of the threshold);
- ``Co``: where the walkable direction turns by more than ``corner_angle`` along corridors, halls,
  footways and sidewalks: bends of the graph's edge polylines (they bend at the obstacle corners) and
  nodes joining exactly two such edges; on each level the two closest corners are merged until no two
  are closer than ``merge`` (a cluster is one POI: its member nearest the cluster centroid), so that a
  corner detection is not ambiguous.  A corner carries its turn ``angle`` (0–180°) and the azimuths
  ``arm_a`` / ``arm_b`` (degrees clockwise from grid north) of the two ways leaving it, so that a turn of
  the walker can be matched by its size and side (core/motion/detection.py).
"""

import numpy as np
from shapely.geometry import Point

from .angles import azimuth_deg
from .errors import InputError
from .feature_sets import Feature, FeatureSet
from .graphs.common import scene_centre, vertical_links

POI_FIELDS = [("poi_id", str), ("type", str), ("level", float), ("source", str), ("x", float), ("y", float),
              ("angle", float), ("arm_a", float), ("arm_b", float)]
CORNER_KINDS = ("corridor", "hall", "footway", "sidewalk", "square", "open_area")
PASS_THROUGH = ("corridor_end", "junction", "crossing")
MIN_REVERSAL = 20.0  # degrees: a turn closer than this to 180° is a way back, not a corner
CORNER_MERGE = 4.0  # m: corners of one level all closer than this to each other are one POI
ELEVATOR_MERGE = 1.5  # m: elevator centres of one level closer than this are one shaft (split polygons)


def _turn(d_in, d_out):
    """Turn angle (degrees, 0–180) between an incoming and an outgoing direction."""
    return abs((azimuth_deg(*d_out) - azimuth_deg(*d_in) + 180.0) % 360.0 - 180.0)


def extract_pois(scene_set, graph, corner_angle=60.0, merge=CORNER_MERGE):
    """POI records (metric CRS): list of dicts with ``type``, ``level``, ``source``, ``x``, ``y``."""
    if not (0.0 < corner_angle < 180.0):
        raise InputError(f"CORNER_ANGLE must be between 0 and 180 degrees, got {corner_angle}", field="CORNER_ANGLE")
    if not merge >= 0.0:
        raise InputError(f"CORNER_MERGE must be a distance ≥ 0 m, got {merge}", field="CORNER_MERGE")
    pois = _elevators(scene_set, graph) + _stairs_ends(scene_set, graph)
    for p in scene_set.portals:
        if p.kind == "building_entrance":
            pois.append(_poi("Do", p.point.coords[0], p.level, f"portal {p.portal_id}"))
    return pois + _corners(graph, corner_angle, merge)


def _poi(kind, xy, level, source, arms=None):
    """A POI record; ``arms`` (corners): the two directions (dx, dy) leaving it."""
    out = {"type": kind, "level": float(level), "source": source, "x": float(xy[0]), "y": float(xy[1]),
           "angle": None, "arm_a": None, "arm_b": None}
    if arms is not None:
        out.update(angle=float(_turn(-np.asarray(arms[0], float), arms[1])), arm_a=float(azimuth_deg(*arms[0])),
                   arm_b=float(azimuth_deg(*arms[1])))
    return out


def _elevators(scene_set, graph):
    """E at the shaft centre on each level reached by a vertical elevator edge or a portal of the shaft."""
    vertical = (graph.edge_kind == "elevator") & (graph.edge_level_from != graph.edge_level_to)
    ridden = {(str(s), min(a, b), max(a, b)) for s, a, b in
              zip(graph.edge_scene[vertical], graph.edge_level_from[vertical], graph.edge_level_to[vertical])}
    stops = []  # (scene, level): the scene is the shaft's footprint on that level
    for link in vertical_links(scene_set):
        if link.kind == "elevator" and (link.lower.scene_id, link.level_lower, link.level_upper) in ridden:
            stops += [(link.lower, link.level_lower), (link.upper, link.level_upper)]
    scenes = scene_set.scene_index()
    for p in scene_set.portals:
        stops += [(scenes[sid], p.level) for sid in p.scenes if sid in scenes and scenes[sid].kind == "elevator"]
    out = []
    for scene, level in stops:
        c = scene_centre(scene.geometry).coords[0]
        if not any(e["level"] == level and np.hypot(e["x"] - c[0], e["y"] - c[1]) < ELEVATOR_MERGE for e in out):
            out.append(_poi("E", c, level, f"scene {scene.scene_id}"))
    return out


def _stairs_ends(scene_set, graph):
    """US/DS at the ends of the vertical stairs edges and at the oriented ends of flights."""
    scenes = scene_set.scene_index()
    oriented, flight_ends = {}, []  # (portal id, level) → "top"/"bottom"; the portals that are POIs
    for p in scene_set.portals:
        if p.stairs_end not in ("top", "bottom"):
            continue
        oriented[(p.portal_id, p.level)] = p.stairs_end
        flight = {lv for sid in p.scenes if sid in scenes and scenes[sid].kind == "stairs"
                  for lv in scenes[sid].levels} or {p.level}
        if p.level == (min(flight) if p.stairs_end == "bottom" else max(flight)):
            flight_ends.append(p)
    out, seen = [], set()

    def add(kind, xy, level, source):
        key = (kind, float(level), round(float(xy[0]), 3), round(float(xy[1]), 3))
        if key not in seen:
            seen.add(key)
            out.append(_poi(kind, xy, level, source))

    row = graph.node_index()
    for j in np.flatnonzero((graph.edge_kind == "stairs") & (graph.edge_level_from != graph.edge_level_to)):
        ends = sorted(((graph.edge_level_from[j], int(graph.edge_a[j])),
                       (graph.edge_level_to[j], int(graph.edge_b[j]))))
        for (level, node), kind, wrong in zip(ends, ("DS", "US"), ("top", "bottom")):
            i = row[node]
            if oriented.get((str(graph.node_ref[i]), float(graph.node_level[i]))) != wrong:
                add(kind, graph.node_xy[i], level, f"node {node} (stairs edge {int(graph.edge_id[j])})")
    for p in flight_ends:
        add("US" if p.stairs_end == "top" else "DS", p.point.coords[0], p.level, f"portal {p.portal_id}")
    return out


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
                    found.append((c[k], graph.edge_level_from[j], f"bend of edge {int(graph.edge_id[j])}",
                                  (-d[k - 1], d[k])))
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
            found.append((graph.node_xy[i], graph.node_level[i], f"node {node}", (dirs[0], dirs[1])))
    out = []
    for level in sorted({float(lv) for _, lv, _, _ in found}):
        on = [(xy, src, arms) for xy, lv, src, arms in found if float(lv) == level]
        # many edges bend at the same obstacle vertex: one point per position (1 cm) before merging
        _, first = np.unique(np.round([xy for xy, _, _ in on], 2), axis=0, return_index=True)
        on = [on[i] for i in np.sort(first)]
        for members in _merge_close(np.array([xy for xy, _, _ in on], dtype=float), merge):
            xy, src, arms = on[members[0]]
            src += f" (+{len(members) - 1} merged)" if len(members) > 1 else ""
            out.append(_poi("Co", xy, level, src, arms))
    return out


def _merge_close(xy, merge):
    """Clusters (index arrays, representative first) of points such that the representatives are all at
    least ``merge`` apart: the two closest representatives are merged until none is closer; a cluster's
    representative is its member nearest its centroid (own loop: scipy's linkages have no such medoid rule)."""
    clusters = [np.array([i]) for i in range(len(xy))]
    reps = xy.copy()
    while len(clusters) > 1:
        d = np.hypot(*(reps[:, None] - reps[None]).transpose(2, 0, 1))
        np.fill_diagonal(d, np.inf)
        a, b = np.unravel_index(np.argmin(d), d.shape)
        if d[a, b] >= merge:
            break
        members = np.concatenate([clusters[a], clusters[b]])
        members = members[np.argsort(np.hypot(*(xy[members] - xy[members].mean(axis=0)).T), kind="stable")]
        clusters[a], reps[a] = members, xy[members[0]]
        del clusters[b]
        reps = np.delete(reps, b, axis=0)
    return clusters


def poi_features(pois, frame):
    """POI records as a FeatureSet in the frame's source CRS (``x``, ``y`` in that CRS too)."""
    feats = []
    for i, p in enumerate(pois):
        g = frame.geometry_to_source(Point(p["x"], p["y"]))
        feats.append(Feature(i, g, {"poi_id": f"{p['type']}{i + 1}", "type": p["type"], "level": p["level"],
                                    "source": p["source"], "x": g.x, "y": g.y, "angle": p.get("angle"),
                                    "arm_a": p.get("arm_a"), "arm_b": p.get("arm_b")}))
    return FeatureSet("pois", frame.source.to_wkt(), feats)
