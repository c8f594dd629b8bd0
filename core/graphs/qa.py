"""Map QA for cartographers: what a scene set and its navigation graph leave to fix, as located problems.

:func:`map_problems` lists, each with a level, a kind, a reason and a point to zoom to:

- ``part``: a connected part of a level's horizontal graph other than its largest (its size, the largest's);
- ``unreachable_scene``: a scene no edge runs in and no portal opens onto;
- ``portal_onto_nothing``: a portal whose scenes are only stairs / elevators (or none);
- ``unattached_entrance``: a building entrance touching no scene (the importer keeps it for this report);
- ``flight_end``: a two-level flight without exactly one end portal on each of its levels;
- ``lift_level``: a level of an elevator shaft's range with no door (the lift passes a floor it cannot
  serve, or stops where no floor is mapped: the reason says which);
- ``crosses_obstacle``: an edge crossing a wall / pillar of its level (when walls are given);
- ``inferred_opening``: an opening the importer inferred (no door mapped: check it on site).
"""

import html
from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import Point

from .validate import check_graph

PROBLEM_KINDS = ("part", "unreachable_scene", "portal_onto_nothing", "unattached_entrance", "flight_end",
                 "lift_level", "crosses_obstacle", "inferred_opening")


@dataclass
class MapProblem:
    """One thing to look at, at ``point`` (metric CRS of the scene set)."""

    level: float
    kind: str
    reason: str
    point: object
    ref: str = ""


def map_problems(scene_set, graph, walls=None):
    """The :class:`MapProblem` list of ``graph`` (same metric CRS as ``scene_set``), sorted by level and kind;
    ``walls``: optional {level: obstacle polygon} (``SceneSet.walls`` of an import)."""
    out = []
    index = scene_set.scene_index()
    on_scene = {}
    for p in scene_set.portals:
        for sid in p.scenes:
            on_scene.setdefault(sid, []).append(p)
        if not p.scenes and p.kind == "building_entrance":
            out.append(MapProblem(p.level, "unattached_entrance", f"building entrance touches no scene of level "
                                  f"{p.level:g} (map the footway or room it opens onto)", p.point, p.portal_id))
        elif not p.scenes or all(sid in index and index[sid].is_vertical for sid in p.scenes):
            out.append(MapProblem(p.level, "portal_onto_nothing", f"{p.kind} opens onto "
                                  f"{', '.join(p.scenes) or 'no scene'} only: no floor on level {p.level:g}",
                                  p.point, p.portal_id))
        if p.source == "inferred":
            out.append(MapProblem(p.level, "inferred_opening", f"opening between {' and '.join(p.scenes)} inferred "
                                  "(no door mapped)", p.point, p.portal_id))
    tree = shapely.STRtree([s.geometry for s in scene_set.scenes])

    def floors(geometry):
        return [scene_set.scenes[i] for i in tree.query(geometry, predicate="dwithin", distance=0.1).tolist()]

    with_edges = set(graph.edge_scene.tolist())
    for s in scene_set.scenes:
        where = s.geometry.representative_point()
        portals = on_scene.get(s.scene_id, [])
        if s.scene_id not in with_edges and not portals:
            out.append(MapProblem(min(s.levels), "unreachable_scene", f"{s.kind} has no portal and no edge",
                                  where, s.scene_id))
        if s.kind == "stairs" and len(s.levels) == 2:
            levels = sorted(p.level for p in portals)
            if levels != sorted(s.levels):
                out.append(MapProblem(min(s.levels), "flight_end", f"flight between levels "
                                      f"{' and '.join(f'{lv:g}' for lv in sorted(s.levels))} has end portals on "
                                      f"levels {', '.join(f'{lv:g}' for lv in levels) or 'none'}", where, s.scene_id))
        if s.kind == "elevator" and len(s.levels) > 1:
            served = {p.level for p in portals}
            for lv in sorted(s.levels - served):
                floor = any(t.on_level(lv) and not t.is_vertical for t in floors(s.geometry))
                out.append(MapProblem(lv, "lift_level", f"shaft reaches level {lv:g} with no door there" +
                                      ("" if floor else f": no floor is mapped on level {lv:g} at the shaft"),
                                      where, s.scene_id))
    out.extend(_parts(graph))
    if walls:
        for j in check_graph(graph, scene_set, walls=walls).edges_crossing_walls:
            k = int(np.flatnonzero(graph.edge_id == j)[0])
            out.append(MapProblem(float(graph.edge_level_from[k]), "crosses_obstacle",
                                  f"edge {j} ({graph.edge_scene[k]}) crosses a wall or pillar",
                                  graph.edge_geometry[k].interpolate(0.5, normalized=True), str(j)))
    return sorted(out, key=lambda p: (p.level, PROBLEM_KINDS.index(p.kind), p.ref))


def _parts(graph):
    """One ``part`` problem per connected part of a level's horizontal graph but its largest."""
    import networkx as nx

    out = []
    horizontal = graph.edge_level_from == graph.edge_level_to
    row = graph.node_index()
    for level in np.unique(graph.node_level):
        sub = nx.Graph()
        sub.add_nodes_from(int(n) for n, lv in zip(graph.node_id, graph.node_level) if lv == level)
        on = horizontal & (graph.edge_level_from == level)
        sub.add_edges_from(zip(graph.edge_a[on].tolist(), graph.edge_b[on].tolist()))
        parts = sorted(nx.connected_components(sub), key=lambda c: (-len(c), min(c)))
        for part in parts[1:]:
            first = row[min(part)]
            out.append(MapProblem(float(level), "part", f"{len(part)} node(s) not joined on level {level:g} to "
                                  f"its largest part ({len(parts[0])} nodes)", Point(graph.node_xy[first]),
                                  str(graph.node_ref[first])))
    return out


def render_problems_html(problems, title="PedNav – map QA"):
    """A self-contained HTML summary: counts per level and kind, then every problem."""
    esc = html.escape
    levels = sorted({p.level for p in problems})
    counts = {(p.level, p.kind): 0 for p in problems}
    for p in problems:
        counts[(p.level, p.kind)] += 1
    head = "".join(f"<th>{k}</th>" for k in PROBLEM_KINDS)
    rows = "".join(f"<tr><td>{lv:g}</td>" + "".join(f"<td>{counts.get((lv, k), '')}</td>" for k in PROBLEM_KINDS)
                   + "</tr>" for lv in levels)
    items = "".join(f"<tr><td>{i}</td><td>{p.level:g}</td><td>{p.kind}</td><td>{esc(p.ref)}</td>"
                    f"<td>{esc(p.reason)}</td></tr>" for i, p in enumerate(problems))
    css = ("body{font-family:sans-serif;margin:1.5em}table{border-collapse:collapse;margin-bottom:1em}"
           "td,th{border:1px solid #bbb;padding:3px 8px;text-align:left;vertical-align:top}th{background:#eef}")
    return (f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{esc(title)}</title><style>{css}</style>"
            f"</head><body><h1>{esc(title)}</h1><p>{len(problems)} problem(s).</p>"
            f"<table><tr><th>level</th>{head}</tr>{rows}</table>"
            f"<table><tr><th>fid</th><th>level</th><th>kind</th><th>ref</th><th>reason</th></tr>{items}</table>"
            "</body></html>")
