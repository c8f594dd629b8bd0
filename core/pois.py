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
- ``Co``: where the graph's walkable ways turn by more than ``corner_angle`` along corridors, halls,
  footways and sidewalks, i.e. where a walker following the graph turns: inside an edge, the sharpest point
  of each bend measured by chords ``CORNER_ARM`` m long (a skeleton's centreline bends smoothly across a
  hall, a portal graph's edges bend at obstacle corners); at a node, where a walker arriving along one of
  its ways must turn (every other way but the way back turns by that much: a bend, a T junction reached
  from its stem, a door onto a corridor; a crossing or a node of an open hall's mesh lets the walker go
  straight on: no corner).  On each level the two closest corners are merged until no two are closer than
  ``merge`` (a cluster is one POI: its member nearest the cluster centroid), so that a corner detection is
  not ambiguous.  A corner carries its turn ``angle`` (0–180°) and the azimuths ``arm_a`` / ``arm_b``
  (degrees clockwise from grid north) of the two ways leaving it, so that a turn of the walker can be
  matched by its size and side (core/motion/detection.py); a node where the walker may turn several ways
  has none of them (any turn matches there).
"""

import numpy as np
import shapely
from shapely.geometry import Point

from .angles import azimuth_deg
from .errors import InputError
from .feature_sets import Feature, FeatureSet
from .graphs.common import scene_centre, vertical_links

POI_FIELDS = [("poi_id", str), ("type", str), ("level", float), ("source", str), ("x", float), ("y", float),
              ("angle", float), ("arm_a", float), ("arm_b", float)]
CORNER_KINDS = ("corridor", "hall", "footway", "sidewalk", "square", "open_area")
MIN_REVERSAL = 20.0  # degrees: a turn closer than this to 180° is a way back, not a corner
CORNER_ANGLE = 40.0  # degrees: a corner turns by more than the walker's turn detector's threshold (turn_min_deg)
CORNER_MERGE = 4.0  # m: corners of one level all closer than this to each other are one POI
CORNER_ARM = 3.0  # m: a way's direction at a corner is the chord to its point this far along it
CORNER_STEP = 0.5  # m: edges are scanned for bends every this far
MIN_CHORD = 1.0  # m: a chord shorter than this (an edge's end) gives no direction
ELEVATOR_MERGE = 1.5  # m: elevator centres of one level closer than this are one shaft (split polygons)


def _turns(d_in, d_out):
    """Turn angles (degrees, 0–180) between incoming and outgoing directions ((2,) or (n, 2) arrays)."""
    d_in, d_out = np.asarray(d_in, float), np.asarray(d_out, float)
    return np.abs((azimuth_deg(d_out[..., 0], d_out[..., 1]) - azimuth_deg(d_in[..., 0], d_in[..., 1]) + 180.0)
                  % 360.0 - 180.0)


def extract_pois(scene_set, graph, corner_angle=CORNER_ANGLE, merge=CORNER_MERGE):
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
        out.update(angle=float(_turns(-np.asarray(arms[0], float), arms[1])), arm_a=float(azimuth_deg(*arms[0])),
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
    """Co where the graph's walkable ways turn (:func:`_edge_turns`, :func:`_junction_turns`), merged per level."""
    horizontal = (graph.edge_level_from == graph.edge_level_to) & np.isin(graph.edge_kind, CORNER_KINDS)
    found = _edge_turns(graph, np.flatnonzero(horizontal), corner_angle) + \
        _junction_turns(graph, np.flatnonzero(horizontal), corner_angle)
    out = []
    for level in sorted({float(lv) for _, lv, _, _ in found}):
        on = [(xy, src, arms) for xy, lv, src, arms in found if float(lv) == level]
        # several ways turn at one point (a junction, stacked bends): one point per position (1 cm) before merging
        _, first = np.unique(np.round([xy for xy, _, _ in on], 2), axis=0, return_index=True)
        on = [on[i] for i in np.sort(first)]
        for members in _merge_close(np.array([xy for xy, _, _ in on], dtype=float), merge):
            xy, src, arms = on[members[0]]
            src += f" (+{len(members) - 1} merged)" if len(members) > 1 else ""
            out.append(_poi("Co", xy, level, src, arms))
    return out


def _edge_turns(graph, rows, corner_angle, arm=CORNER_ARM, step=CORNER_STEP):
    """Turns inside edge polylines: at every vertex and every ``step`` m along an edge, the turn between the
    chords to the points ``arm`` m before and after (clipped at the edge's ends; points within ``MIN_CHORD``
    of an end are left to :func:`_junction_turns`); the sharpest point of each run turning by more than
    ``corner_angle`` (less than a way back) is a corner, its arms the chords before the bend's first point and
    after its last.  Chords, not the polyline's own segments: a skeleton's centreline zigzags every few
    decimetres and a smooth bend of a hall turns over metres."""
    found = []
    for j in rows:
        line = graph.edge_geometry[j]
        length = float(line.length)
        if length < 2 * MIN_CHORD:
            continue
        vertices = shapely.line_locate_point(line, shapely.points(np.asarray(line.coords)[1:-1]))
        s = np.unique(np.concatenate([np.arange(MIN_CHORD, length - MIN_CHORD + 1e-9, step), vertices]))
        s = s[(s >= MIN_CHORD) & (s <= length - MIN_CHORD)]
        p, a, b = (shapely.get_coordinates(shapely.line_interpolate_point(line, v))
                   for v in (s, np.maximum(s - arm, 0.0), np.minimum(s + arm, length)))
        turn = _turns(p - a, b - p)
        sharp = (turn > corner_angle) & (turn < 180.0 - MIN_REVERSAL)
        edges = np.diff(np.concatenate([[0], sharp.astype(np.int8), [0]]))
        for lo, hi in zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)):
            k = lo + int(np.argmax(turn[lo:hi]))
            # the ways before and after the whole bend (as the walker's turn compares the headings before and
            # after its fast part): a smooth bend keeps its full angle
            arms = (a[lo] - p[lo], b[hi - 1] - p[hi - 1])
            found.append((p[k], graph.edge_level_from[j], f"bend of edge {int(graph.edge_id[j])}", arms))
    return found


def _junction_turns(graph, rows, corner_angle, arm=CORNER_ARM):
    """Turns at nodes: each way's direction is the chord to its point ``arm`` m from the node; a node is a
    corner when a walker arriving along one of its ways must turn, every other way (but a way back, within
    ``MIN_REVERSAL`` of 180°) turning by more than ``corner_angle``: a bend, a T junction reached from its
    stem, a door opening onto a corridor.  It carries the arms of that turn when there is one, no angle and
    arms (any turn matches) when the walker may turn several ways.  A crossing, or a node inside an open
    hall's mesh, always lets the walker go straight on: a turn there locates nothing, it is no corner."""
    leaving = {}
    for j in rows:
        line = graph.edge_geometry[j]
        d = min(arm, float(line.length))
        for node, at in ((int(graph.edge_a[j]), d), (int(graph.edge_b[j]), float(line.length) - d)):
            leaving.setdefault(node, []).append(np.asarray(line.interpolate(at).coords[0]))
    index = graph.node_index()
    found = []
    for node, ends in leaving.items():
        i = index[node]
        dirs = np.asarray(ends) - np.asarray(graph.node_xy[i], float)
        turn = _turns(-dirs[:, None], dirs[None, :])  # arriving along way a (rows), leaving along way b
        onward = turn < 180.0 - MIN_REVERSAL
        np.fill_diagonal(onward, False)
        forced = onward.any(axis=1) & np.all(~onward | (turn > corner_angle), axis=1)
        pairs = {tuple(sorted((a, b))) for a in np.flatnonzero(forced) for b in np.flatnonzero(onward[a])}
        if pairs:
            (a, b), = pairs if len(pairs) == 1 else ((None, None),)
            found.append((graph.node_xy[i], graph.node_level[i], f"node {node}",
                          None if a is None else (dirs[a], dirs[b])))
    return found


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
