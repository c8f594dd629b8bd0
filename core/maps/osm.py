"""OpenStreetMap → scenes and portals (SPEC §1 OSM outdoor/indoor, §2).

The file is read by GDAL's OSM driver with PedNav's ``resources/osmconf.ini``
(:func:`read_osm`); :func:`scenes_from_osm` works on the three OGR layers:

- indoor (Simple Indoor Tagging): closed ``indoor=room|corridor|area`` ways
  and multipolygons are scenes (``stairs=yes`` → stairs, ``highway=elevator``
  → elevator; those keep all their levels in one scene, the others get one
  scene per level of ``level`` + ``repeat_on``); ``door=*`` / ``entrance=*``
  nodes are portals joining the scenes whose outline passes within
  ``PORTAL_TOLERANCE``; open scenes that touch are joined by corridor ends;
- outdoor: pedestrian ways (:data:`WAY_WIDTHS`) are buffered by their
  ``width`` (default per type) into footway / sidewalk / crossing / stairs
  scenes, minus building footprints; pedestrian areas are squares; way ends
  and shared nodes are portals (footway ends, junctions, crossings, stairs
  ends, building entrances).
"""

import re

import numpy as np
import shapely
from shapely.geometry import Point, box

from ..crs import LocalFrame
from ..errors import InputError
from ..features import read_ogr
from ..log import get_logger
from ..progress import no_progress
from .scenes import (
    PORTAL_TOLERANCE,
    MapIssue,
    Portal,
    Scene,
    SceneSet,
    as_polygon,
    connect_open_scenes,
    glue_portals,
    levels_of,
    parse_width,
    repair_polygon,
)

LOG = get_logger("maps.osm")

#: default width (m) of a pedestrian way per type, used when the way has no ``width`` tag
WAY_WIDTHS = {"footway": 2.0, "sidewalk": 2.0, "crossing": 3.0, "path": 1.5, "pedestrian": 4.0, "steps": 2.0,
              "living_street": 5.0, "cycleway": 2.0, "corridor": 2.0, "track": 3.0, "bridleway": 2.0}
PEDESTRIAN_HIGHWAYS = ("footway", "path", "pedestrian", "steps", "crossing", "living_street", "cycleway",
                       "corridor", "track", "bridleway")
MIN_PART = 0.5  # m²: smaller pieces of a way left outside buildings are slivers, dropped
ELEVATOR_SIZE = 1.5  # m: side of the shaft drawn around an elevator mapped as a node
SLOPE_LIMIT = 5.0  # %: steeper inclines are "slope" obstacles (French accessibility norm, 5 %)
#: OSM surface values → obstacle kinds of the profile table
SURFACE_OBSTACLES = {"ice": "slippery", "snow": "slippery", "mud": "slippery", "sand": "slippery",
                     "grass": "holes", "dirt": "holes", "ground": "holes", "earth": "holes", "unpaved": "holes",
                     "gravel": "holes", "fine_gravel": "gaps", "pebblestone": "holes", "grass_paver": "gaps",
                     "sett": "gaps", "cobblestone": "gaps", "unhewn_cobblestone": "gaps", "woodchips": "holes",
                     "metal_grid": "gaps"}
KERB_OBSTACLES = {"raised": "kerb", "yes": "kerb", "regular": "kerb", "rolled": "step", "lowered": "step"}
_PORTAL_RANK = ("building_entrance", "door", "elevator_door", "crossing", "stairs_end", "junction", "footway_end")
_INCLINE = re.compile(r"^\s*(-?\d+(?:[.,]\d+)?)\s*%\s*$")


def read_osm(path):
    """The ``points``, ``lines`` and ``multipolygons`` layers of an .osm/.pbf file (GDAL, PedNav osmconf)."""
    return {name: read_ogr(path, name) for name in ("points", "lines", "multipolygons")}


def _tag(attrs, key):
    v = attrs.get(key)
    if v is None:
        v = attrs.get(key.replace(":", "_"))
    if v is None:
        return None
    v = str(v).strip()
    return v or None


def _osm_ref(f, layer):
    a = f.attributes
    if a.get("osm_way_id"):
        return f"osm:way/{a['osm_way_id']}"
    if a.get("osm_id"):
        kind = {"points": "node", "lines": "way", "multipolygons": "relation"}[layer]
        return f"osm:{kind}/{a['osm_id']}"
    return f"osm:{layer}/{f.fid}"


def _short(ref):
    kind, num = ref.split(":", 1)[1].split("/")
    return f"{kind[0]}{num}"


def _incline_obstacle(text):
    if not text:
        return None
    m = _INCLINE.match(text)
    if m and abs(float(m.group(1).replace(",", "."))) > SLOPE_LIMIT:
        return "slope"
    return None


def _surface_obstacles(attrs):
    out = []
    surface = _tag(attrs, "surface")
    if surface in SURFACE_OBSTACLES:
        out.append(SURFACE_OBSTACLES[surface])
    slope = _incline_obstacle(_tag(attrs, "incline"))
    if slope:
        out.append(slope)
    return out


def _level_name(levels, lv):
    return "" if len(levels) == 1 else f"@{lv:g}"


def _filter_levels(levels, wanted):
    return levels if wanted is None else frozenset(lv for lv in levels if any(abs(lv - w) < 1e-6 for w in wanted))


def scenes_from_osm(layers, levels=None, way_widths=None, progress=None):
    """Scenes and portals from the OGR layers of an OSM file (see module doc).

    ``layers``: dict with FeatureSets ``points``, ``lines``, ``multipolygons``;
    ``levels``: optional iterable of levels to keep; ``way_widths``: overrides
    of :data:`WAY_WIDTHS`.  Returns a :class:`SceneSet` in the local metric frame."""
    progress = progress or no_progress
    widths = dict(WAY_WIDTHS, **(way_widths or {}))
    wanted = None if levels is None else frozenset(float(v) for v in levels)
    points, lines, polys = (layers.get(k) for k in ("points", "lines", "multipolygons"))
    all_geoms = [f.geometry for fs in (points, lines, polys) if fs is not None for f in fs]
    if not any(g is not None and not g.is_empty for g in all_geoms):
        raise InputError("the OSM data has no feature with a geometry (empty file or area outside the data?)")
    crs = next(fs.crs for fs in (points, lines, polys) if fs is not None)
    frame = LocalFrame.for_geometries(crs, all_geoms, what="OSM data")
    out = SceneSet(frame)
    buildings = []
    skipped = {}

    progress(0.05, "indoor and area polygons")
    for f in polys or []:
        a = f.attributes
        ref = _osm_ref(f, "multipolygons")
        indoor = _tag(a, "indoor")
        highway = _tag(a, "highway")
        kind = _polygon_kind(a, indoor, highway)
        if kind is None:
            if _tag(a, "building") and not indoor:
                geom = repair_polygon(frame.geometry_to_metric(f.geometry), ref, out.issues)
                if geom is not None:
                    buildings.append(geom)
            elif indoor in ("pathway", "wall", "yes"):
                skipped[f"indoor={indoor} (closed way, not a walkable area)"] = \
                    skipped.get(f"indoor={indoor} (closed way, not a walkable area)", 0) + 1
            continue
        geom = repair_polygon(frame.geometry_to_metric(f.geometry), ref, out.issues)
        if geom is None:
            continue
        is_indoor = indoor is not None and indoor != "no"
        if is_indoor and _tag(a, "level") is None and _tag(a, "repeat_on") is None:
            out.issues.append(MapIssue("no_level", f"indoor={indoor} has no level tag; level 0 used", ref))
        lv = _filter_levels(levels_of(_tag(a, "level"), _tag(a, "repeat_on"), ref, out.issues), wanted)
        if not lv:
            continue
        obstacles = _surface_obstacles(a)
        if kind == "stairs":
            obstacles.append("stairs")
        _add_scene(out, kind, lv, is_indoor, geom, _tag(a, "name") or _tag(a, "ref"), ref,
                   parse_width(_tag(a, "width")), obstacles)

    progress(0.25, "pedestrian ways")
    building_union = shapely.union_all(buildings) if buildings else None
    _ways(out, lines, frame, widths, wanted, building_union, skipped)

    progress(0.5, "doors, entrances, crossings and kerbs")
    _nodes(out, points, frame, wanted)

    progress(0.75, "openings between touching scenes")
    connect_open_scenes(out)
    glue_portals(out)
    out.report_portal_counts()
    for what, n in sorted(skipped.items()):
        out.issues.append(MapIssue("not_modelled", f"{n} × {what}"))
    if not out.scenes:
        raise InputError("no walkable scene found: expected indoor=room|corridor|area polygons or pedestrian ways "
                         "(highway=footway|path|pedestrian|steps...)"
                         + (f" on level(s) {', '.join(f'{v:g}' for v in sorted(wanted))}" if wanted else ""))
    progress(1.0, f"{len(out.scenes)} scenes, {len(out.portals)} portals")
    return out


def _polygon_kind(a, indoor, highway):
    if indoor in ("room", "corridor", "area") or (indoor is None and _tag(a, "room")):
        if highway == "elevator":
            return "elevator"
        if _tag(a, "stairs") in ("yes", "true", "1") or highway == "steps":
            return "stairs"
        return {"room": "room", "corridor": "corridor", "area": "hall"}.get(indoor, "room")
    if highway == "elevator":
        return "elevator"
    if highway in ("pedestrian", "footway") or _tag(a, "area:highway") in ("pedestrian", "footway") \
            or _tag(a, "place") == "square":
        return "square"
    return None


def _add_scene(out, kind, levels, indoor, geom, name, ref, width, obstacles):
    """One scene for a vertical kind (all levels), else one per level."""
    base = _short(ref)
    groups = [levels] if kind in ("stairs", "elevator") else [frozenset({lv}) for lv in sorted(levels)]
    for group in groups:
        suffix = "" if len(groups) == 1 else f"@{min(group):g}"
        out.scenes.append(Scene(base + suffix, kind, group, indoor, geom, name, ref, width, tuple(obstacles)))


def _way_kind(a):
    highway = _tag(a, "highway")
    footway = _tag(a, "footway")
    if highway == "steps":
        return "stairs", "steps"
    if footway == "crossing" or highway == "crossing":
        return "crossing", "crossing"
    if footway == "sidewalk":
        return "sidewalk", "sidewalk"
    if highway in PEDESTRIAN_HIGHWAYS:
        return "footway", highway
    return None, None


def _ways(out, lines, frame, widths, wanted, buildings, skipped):
    """Buffer pedestrian ways into scenes; their ends and shared nodes become portals."""
    ways = []
    for f in lines or []:
        a = f.attributes
        kind, wtype = _way_kind(a)
        if kind is None:
            key = next((f"{k}={_tag(a, k)}" for k in ("indoor", "highway") if _tag(a, k)), None)
            if key:
                skipped[f"{key} line (not a pedestrian way)"] = skipped.get(f"{key} line (not a pedestrian way)",
                                                                              0) + 1
            continue
        ref = _osm_ref(f, "lines")
        line = frame.geometry_to_metric(shapely.force_2d(f.geometry)) if f.geometry is not None else None
        if line is None or line.is_empty or line.length <= 0:
            out.issues.append(MapIssue("no_geometry", "way has no length; skipped", ref))
            continue
        indoor = _tag(a, "indoor") not in (None, "no")
        lv = _filter_levels(levels_of(_tag(a, "level"), _tag(a, "repeat_on"), ref, out.issues), wanted)
        if not lv:
            continue
        width = parse_width(_tag(a, "width")) or parse_width(_tag(a, "est_width"))
        if width is None:
            width = widths.get(wtype, widths["footway"])
        geom = line.buffer(width / 2.0, cap_style="flat", join_style="round")
        if buildings is not None and not indoor and _tag(a, "covered") is None and _tag(a, "tunnel") is None:
            cut = as_polygon(geom.difference(buildings), min_area=MIN_PART)
            if cut is None:
                out.issues.append(MapIssue("inside_building", "pedestrian way lies inside a building footprint "
                                           "(no covered/indoor tag); skipped", ref))
                continue
            geom = cut
        obstacles = _surface_obstacles(a)
        if kind == "stairs":
            obstacles.append("stairs")
        n_before = len(out.scenes)
        _add_scene(out, kind, lv, indoor, geom, _tag(a, "name"), ref, width, obstacles)
        ways.append((line, out.scenes[n_before:], kind, _tag(a, "incline")))
    if not ways:
        return
    # vertex topology by position (1 cm): OGR gives no node ids on the lines layer
    owners = {}
    for w, (line, _, _, _) in enumerate(ways):
        coords = np.round(np.asarray(line.coords)[:, :2], 2)
        for i, key in enumerate(map(tuple, coords)):
            end = i in (0, len(coords) - 1)
            owners.setdefault(key, []).append((w, end, 0 if i == 0 else 1 if end else None))
    count = 0
    for key, own in owners.items():
        ways_here = {w for w, _, _ in own}
        if len(ways_here) < 2 and not any(end for _, end, _ in own):
            continue
        kinds = {ways[w][2] for w in ways_here}
        if len(ways_here) >= 2:
            kind = "junction"
        elif "stairs" in kinds:
            kind = "stairs_end"
        elif "crossing" in kinds:
            kind = "crossing"
        else:
            kind = "footway_end"
        stairs_end = None
        for w, end, which in own:
            if ways[w][2] == "stairs" and end and ways[w][3] in ("up", "down"):
                bottom_first = ways[w][3] == "up"
                stairs_end = "bottom" if (which == 0) == bottom_first else "top"
        scenes = [s for w in sorted(ways_here) for s in ways[w][1]]
        for level in sorted({lv for s in scenes for lv in s.levels}):
            count += 1
            out.portals.append(Portal(f"v{count}", kind, float(level), Point(key),
                                      [s.scene_id for s in scenes if s.on_level(level)],
                                      min((s.width for s in scenes if s.width), default=None),
                                      source="way node", stairs_end=stairs_end))


def _nodes(out, points, frame, wanted):
    """Doors, entrances, elevator nodes and kerbs; then every portal opens onto the scenes it touches."""
    by_pos = {}
    for p in out.portals:
        by_pos.setdefault((round(p.point.x, 2), round(p.point.y, 2), p.level), p)
    elevators = []
    kerbs = []
    for f in points or []:
        a = f.attributes
        if f.geometry is None or f.geometry.is_empty:
            continue
        door, entrance, highway = _tag(a, "door"), _tag(a, "entrance"), _tag(a, "highway")
        kerb = _tag(a, "kerb")
        crossing = highway == "crossing" or _tag(a, "crossing") is not None
        if not (door or entrance or highway == "elevator" or kerb or crossing):
            continue
        ref = _osm_ref(f, "points")
        pt = Point(frame.geometry_to_metric(shapely.force_2d(f.geometry)).coords[0])
        levels = _filter_levels(levels_of(_tag(a, "level"), _tag(a, "repeat_on"), ref, out.issues), wanted)
        if highway == "elevator" and not (door or entrance):
            elevators.append((ref, pt, levels, a))
            continue
        if kerb and not (door or entrance or crossing):
            kerbs.append((pt, levels, KERB_OBSTACLES.get(kerb)))
            continue
        kind = "building_entrance" if entrance else "door" if door else "crossing"
        obstacles = (KERB_OBSTACLES[kerb],) if kerb in KERB_OBSTACLES else ()
        for lv in sorted(levels):
            key = (round(pt.x, 2), round(pt.y, 2), lv)
            known = by_pos.get(key)
            if known is not None:  # a way node: upgrade it
                if _PORTAL_RANK.index(kind) < _PORTAL_RANK.index(known.kind):
                    known.kind = kind
                known.portal_id = _short(ref) + _level_name(levels, lv)
                known.source = ref
                known.width = parse_width(_tag(a, "width")) or known.width
                known.obstacles = tuple(sorted(set(known.obstacles) | set(obstacles)))
                continue
            portal = Portal(_short(ref) + _level_name(levels, lv), kind, float(lv), pt, [],
                            parse_width(_tag(a, "width")), ref, obstacles)
            out.portals.append(portal)
            by_pos[key] = portal
    for ref, pt, levels, a in elevators:
        if not levels:
            continue
        half = ELEVATOR_SIZE / 2.0
        shaft = Scene(_short(ref), "elevator", levels, True, box(pt.x - half, pt.y - half, pt.x + half, pt.y + half),
                      _tag(a, "name") or _tag(a, "ref"), ref, ELEVATOR_SIZE)
        out.issues.append(MapIssue("elevator_node", f"elevator mapped as a node: a {ELEVATOR_SIZE} m shaft is "
                                   "assumed around it", ref))
        for lv in sorted(levels):
            out.portals.append(Portal(shaft.scene_id + _level_name(levels, lv), "elevator_door", float(lv), pt,
                                      [shaft.scene_id], None, ref))
        out.scenes.append(shaft)
    _open_portals_onto_scenes(out)
    _place_kerbs(out, kerbs)


def _open_portals_onto_scenes(out):
    """Join each portal to the scenes of its level it touches: doors and entrances to indoor scenes whose
    outline is within tolerance, any portal to outdoor scenes it lies in (or on)."""
    scenes = out.scenes
    if not scenes:
        return
    tree = shapely.STRtree([s.geometry for s in scenes])
    for p in out.portals:
        idx = tree.query(p.point, predicate="dwithin", distance=PORTAL_TOLERANCE)
        found = list(p.scenes)
        for i in np.sort(idx).tolist():
            s = scenes[i]
            if s.scene_id in found or not s.on_level(p.level):
                continue
            if s.indoor and not s.is_vertical and p.kind not in ("door", "building_entrance", "elevator_door") \
                    and s.geometry.distance(p.point) > 0.05:  # way nodes only join indoor scenes they lie on
                continue
            if s.indoor and p.kind in ("door", "building_entrance") and \
                    s.geometry.boundary.distance(p.point) > PORTAL_TOLERANCE:
                continue  # a door inside a room, not on its outline, is not one of its doors
            found.append(s.scene_id)
        p.scenes = found
        if not p.scenes:
            out.issues.append(MapIssue("portal_without_scene", f"{p.kind} at level {p.level:g} touches no scene",
                                       p.source or p.portal_id))
    out.portals = [p for p in out.portals if p.scenes]


def _place_kerbs(out, kerbs):
    """A kerb node marks the nearest portal within 1 m, else the scenes it lies in."""
    if not kerbs:
        return
    pts = [p.point for p in out.portals]
    tree = shapely.STRtree(pts) if pts else None
    sindex = shapely.STRtree([s.geometry for s in out.scenes])
    for pt, levels, obstacle in kerbs:
        if obstacle is None:
            continue
        near = tree.query_nearest(pt, max_distance=1.0) if tree is not None else []
        hits = [out.portals[i] for i in near if any(abs(out.portals[i].level - lv) < 1e-6 for lv in levels)]
        if hits:
            hits[0].obstacles = tuple(sorted(set(hits[0].obstacles) | {obstacle}))
            continue
        for i in sindex.query(pt, predicate="intersects"):
            s = out.scenes[int(i)]
            if not s.indoor and any(s.on_level(lv) for lv in levels):
                s.obstacles = tuple(sorted(set(s.obstacles) | {obstacle}))
