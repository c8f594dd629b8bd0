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
from dataclasses import dataclass
from pathlib import Path
from typing import Optional

import numpy as np
import shapely
from shapely.geometry import LineString, Point, Polygon, box

from ..angles import azimuth_deg
from ..crs import LocalFrame
from ..errors import InputError
from ..feature_sets import Feature, read_ogr
from ..log import get_logger
from ..progress import no_progress
from .scenes import (
    INFER_GAP,
    MIN_OPENING,
    PORTAL_TOLERANCE,
    MapIssue,
    Portal,
    Scene,
    SceneSet,
    as_polygon,
    connect_open_scenes,
    cut_obstacles,
    glue_portals,
    infer_room_openings,
    levels_of,
    parse_width,
    repair_polygon,
    shared_border,
    straight_sides,
)

LOG = get_logger("maps.osm")

#: default width (m) of a pedestrian way per type, used when the way has no ``width`` tag
WAY_WIDTHS = {"footway": 2.0, "sidewalk": 2.0, "crossing": 3.0, "path": 1.5, "pedestrian": 4.0, "steps": 2.0,
              "living_street": 5.0, "cycleway": 2.0, "corridor": 2.0, "track": 3.0, "bridleway": 2.0,
              "platform": 4.0}
PLATFORM_TAGS = (("railway", "platform"), ("public_transport", "platform"), ("highway", "platform"))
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
WALL_THICKNESS = 0.10  # m: an indoor=wall / barrier=* line is an obstacle this thick
DOOR_GAP = 0.90  # m: a door or entrance node opens a gap this wide (or its width) in the walls it lies on
#: barrier values one passes (gates, kerbs): not obstacles
PASSABLE_BARRIERS = ("kerb", "gate", "entrance", "lift_gate", "swing_gate", "sliding_gate", "turnstile",
                     "full-height_turnstile", "height_restrictor", "cycle_barrier", "no")
_PORTAL_RANK = ("building_entrance", "door", "elevator_door", "crossing", "stairs_end", "junction", "footway_end")
_INCLINE = re.compile(r"^\s*(-?\d+(?:[.,]\d+)?)\s*%\s*$")


@dataclass
class Flight:
    """A flight of stairs or an escalator between two levels: its scene, its two ends (Points for a way, the
    short sides of the outline for a polygon), whether the first end is the bottom (None: unknown) and its
    ``conveying`` tag."""

    scene: Scene
    ends: tuple
    first_is_bottom: Optional[bool]
    conveying: Optional[str]

    @property
    def length(self):
        a, b = (e.centroid if e.geom_type != "Point" else e for e in self.ends)
        return a.distance(b)


def read_osm(path):
    """The ``points``, ``lines`` and ``multipolygons`` layers of an .osm/.pbf file (GDAL, PedNav osmconf).
    An OSM XML file cut short (no closing ``</osm>``) is refused: GDAL would read the part before the cut."""
    with open(path, "rb") as fh:
        head = fh.read(64).lstrip(b"\xef\xbb\xbf \t\r\n")
        fh.seek(max(0, Path(path).stat().st_size - 64))
        tail = fh.read().rstrip()
    if head.startswith(b"<") and not tail.endswith(b"</osm>"):
        raise InputError("the OSM XML ends before its closing </osm>: a truncated file (an interrupted download?)",
                         source=path)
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


def scenes_from_osm(layers, levels=None, way_widths=None, progress=None, infer_openings=True):
    """Scenes and portals from the OGR layers of an OSM file (see module doc).

    ``layers``: dict with FeatureSets ``points``, ``lines``, ``multipolygons``;
    ``levels``: optional iterable of levels to keep; ``way_widths``: overrides
    of :data:`WAY_WIDTHS`; ``infer_openings``: give doorless rooms an opening
    onto the corridors/halls they share a border with
    (:func:`~pednav.core.maps.scenes.infer_room_openings`).  Returns a
    :class:`SceneSet` in the local metric frame."""
    progress = progress or no_progress
    widths = dict(WAY_WIDTHS, **(way_widths or {}))
    wanted = None if levels is None else frozenset(float(v) for v in levels)
    points, lines, polys = (layers.get(k) for k in ("points", "lines", "multipolygons"))
    frame = _osm_frame(points, lines, polys)
    out = SceneSet(frame)
    skipped, flights, walls = {}, [], {}

    progress(0.05, "indoor and area polygons")
    buildings = []
    for f in [*(polys or []), *_closed_shafts(lines)]:
        _polygon(out, f, wanted, buildings, skipped, flights, walls)

    progress(0.25, "pedestrian ways")
    building_union = shapely.union_all(buildings) if buildings else None
    way_scenes = _ways(out, lines, frame, widths, wanted, building_union, skipped, flights, walls)

    progress(0.5, "doors, entrances, crossings and kerbs")
    _nodes(out, points, frame, wanted)

    progress(0.75, "openings between touching scenes")
    _join_scenes(out, flights, walls, way_scenes, infer_openings)
    for what, n in sorted(skipped.items()):
        out.issues.append(MapIssue("not_modelled", f"{n} × {what}"))
    if not out.scenes:
        raise InputError("no walkable scene found: expected indoor=room|corridor|area polygons or pedestrian ways "
                         "(highway=footway|path|pedestrian|steps...)"
                         + (f" on level(s) {', '.join(f'{v:g}' for v in sorted(wanted))}" if wanted else ""))
    progress(1.0, f"{len(out.scenes)} scenes, {len(out.portals)} portals")
    return out


def _osm_frame(points, lines, polys):
    """The local metric frame of the OSM layers (an error when no feature has a geometry)."""
    all_geoms = [f.geometry for fs in (points, lines, polys) if fs is not None for f in fs]
    if not any(g is not None and not g.is_empty for g in all_geoms):
        raise InputError("the OSM data has no feature with a geometry (empty file or area outside the data?)")
    crs = next(fs.crs for fs in (points, lines, polys) if fs is not None)
    return LocalFrame.for_geometries(crs, all_geoms, what="OSM data")


def _count(skipped, what):
    skipped[what] = skipped.get(what, 0) + 1


def _polygon(out, f, wanted, buildings, skipped, flights, walls):
    """One polygon feature: a scene (and a flight for stairs between two levels), or a building footprint, a
    wall or barrier area, or a closed way counted as not modelled."""
    a = f.attributes
    ref = _osm_ref(f, "multipolygons")
    indoor, highway = _tag(a, "indoor"), _tag(a, "highway")
    kind = _polygon_kind(a, indoor, highway)
    if kind is None:
        _other_polygon(out, f, wanted, buildings, skipped, walls)
        return
    geom = repair_polygon(out.frame.geometry_to_metric(f.geometry), ref, out.issues)
    if geom is None:
        return
    is_indoor = (indoor is not None and indoor != "no") or kind == "elevator"
    untagged = _tag(a, "level") is None and _tag(a, "repeat_on") is None
    if kind == "elevator" and untagged:  # a shaft takes the levels of the elevator node inside it (_nodes)
        out.scenes.append(Scene(_short(ref), kind, frozenset(), True, geom, _tag(a, "name") or _tag(a, "ref"),
                                ref, parse_width(_tag(a, "width"))))
        return
    if is_indoor and untagged:
        out.issues.append(MapIssue("no_level", f"indoor={indoor} has no level tag; level 0 used", ref))
    lv = _filter_levels(levels_of(_tag(a, "level"), _tag(a, "repeat_on"), ref, out.issues), wanted)
    if not lv:
        return
    obstacles = _surface_obstacles(a) + _flight_obstacles(a, kind)
    n_before = len(out.scenes)
    _add_scene(out, kind, lv, is_indoor, geom, _tag(a, "name") or _tag(a, "ref"), ref,
               parse_width(_tag(a, "width")), obstacles)
    if kind == "stairs" and len(lv) == 2 and indoor != "room":  # a stairwell room opens by its doors
        flights.append(Flight(out.scenes[n_before], _short_sides(geom), None, _tag(a, "conveying")))


def _other_polygon(out, f, wanted, buildings, skipped, walls):
    """A polygon that is no scene: a building footprint, a wall area (solid), a barrier area (fenced round), or
    an indoor pathway drawn closed (counted as not modelled)."""
    a = f.attributes
    ref = _osm_ref(f, "multipolygons")
    indoor = _tag(a, "indoor")
    if _tag(a, "building") and not indoor:
        geom = repair_polygon(out.frame.geometry_to_metric(f.geometry), ref, out.issues)
        if geom is not None:
            buildings.append(geom)
    elif indoor == "wall" or _barrier(a):
        geom = repair_polygon(out.frame.geometry_to_metric(f.geometry), ref, out.issues)
        if geom is not None:
            _add_obstacle(out, walls, a, ref, wanted,
                          geom if indoor == "wall" else geom.boundary.buffer(WALL_THICKNESS / 2))
    elif indoor in ("pathway", "yes"):
        _count(skipped, f"indoor={indoor} (closed way, not a walkable area)")


def _join_scenes(out, flights, walls, way_scenes, infer_openings):
    """Open touching scenes onto each other (and doorless rooms, with ``infer_openings``), orient the flights,
    cut the walls (less the doors) and the flights' footprints out of the scenes, glue the portals."""
    connect_open_scenes(out)
    if infer_openings:
        n = infer_room_openings(out)
        LOG.info("%d opening(s) inferred between doorless rooms and corridors/halls", n)
    orient_flights(out, flights)
    cut_obstacles(out, _open_doors(out, walls), skip=way_scenes)
    # a flight fills its footprint on its lower level and leaves a void above it on its upper one
    cut_obstacles(out, {lv: [fl.scene.geometry for fl in flights if lv in fl.scene.levels]
                        for lv in {lv for fl in flights for lv in fl.scene.levels}}, skip=way_scenes, walls=False)
    glue_portals(out)
    out.report_portal_counts()


def _is_shaft(a, indoor, highway):
    """A lift shaft polygon: ``highway=elevator``, ``building:part=elevator``, ``room=elevator``, or an indoor
    room / area with ``elevator=yes``."""
    return highway == "elevator" or _tag(a, "building:part") == "elevator" or _tag(a, "room") == "elevator" \
        or (indoor in ("room", "area") and _tag(a, "elevator") in ("yes", "true", "1"))


def _closed_shafts(lines):
    """Closed ``building:part=elevator`` (or other lift shaft) ways, which GDAL's OSM driver leaves on the lines
    layer, as polygon features of the multipolygons layer."""
    return [Feature(f.fid, Polygon(f.geometry.coords), dict(f.attributes, osm_way_id=f.attributes.get("osm_id")),
                    "multipolygons") for f in lines or [] if _closed_shaft(f)]


def _closed_shaft(f):
    a, g = f.attributes, f.geometry
    return g is not None and g.geom_type == "LineString" and g.is_closed and len(g.coords) >= 4 and \
        _is_shaft(a, _tag(a, "indoor"), _tag(a, "highway"))


def _polygon_kind(a, indoor, highway):
    if _is_shaft(a, indoor, highway):
        return "elevator"
    if indoor in ("room", "corridor", "area") or (indoor is None and _tag(a, "room")):
        if _tag(a, "stairs") in ("yes", "true", "1") or highway == "steps":
            return "stairs"
        return {"room": "room", "corridor": "corridor", "area": "hall"}.get(indoor, "room")
    if highway in ("pedestrian", "footway") or _tag(a, "area:highway") in ("pedestrian", "footway") \
            or _tag(a, "place") == "square" or _is_platform(a):
        return "square"
    return None


def _add_scene(out, kind, levels, indoor, geom, name, ref, width, obstacles):
    """One scene for a vertical kind (all levels), else one per level."""
    base = _short(ref)
    groups = [levels] if kind in ("stairs", "elevator") else [frozenset({lv}) for lv in sorted(levels)]
    for group in groups:
        suffix = "" if len(groups) == 1 else f"@{min(group):g}"
        out.scenes.append(Scene(base + suffix, kind, group, indoor, geom, name, ref, width, tuple(obstacles)))


def _is_platform(a):
    return any(_tag(a, k) == v for k, v in PLATFORM_TAGS)


def _way_kind(a):
    highway = _tag(a, "highway")
    footway = _tag(a, "footway")
    if _is_platform(a):  # a platform mapped as a way: walkable along its length
        return "footway", "platform"
    if highway == "steps":
        return "stairs", "steps"
    if footway == "crossing" or highway == "crossing":
        return "crossing", "crossing"
    if footway == "sidewalk":
        return "sidewalk", "sidewalk"
    if highway in PEDESTRIAN_HIGHWAYS:
        return "footway", highway
    return None, None


def _barrier(a):
    barrier = _tag(a, "barrier")
    return barrier is not None and barrier not in PASSABLE_BARRIERS


def _add_obstacle(out, walls, a, ref, wanted, geom):
    for lv in _filter_levels(levels_of(_tag(a, "level"), _tag(a, "repeat_on"), ref, out.issues), wanted):
        walls.setdefault(lv, []).append(geom)


def _open_doors(out, walls):
    """The obstacles of each level minus a gap at every door and entrance of that level."""
    opened = {}
    for lv, geoms in walls.items():
        gaps = [p.point.buffer(max(p.width or 0.0, DOOR_GAP) / 2) for p in out.portals
                if p.kind in ("door", "building_entrance") and abs(p.level - lv) < 1e-6]
        wall = shapely.union_all(geoms)
        opened[lv] = [wall.difference(shapely.union_all(gaps)) if gaps else wall]
    return opened


def _flight_obstacles(a, kind):
    """``stairs`` for stairs, plus ``escalator`` for a moving one."""
    if kind != "stairs":
        return []
    return ["stairs", "escalator"] if _tag(a, "conveying") not in (None, "no") else ["stairs"]


def _short_sides(polygon):
    """The two short sides of the minimum rotated rectangle of a flight's outline: where one enters it."""
    c = np.asarray(shapely.minimum_rotated_rectangle(polygon).exterior.coords)[:4, :2]
    if np.hypot(*(c[1] - c[0])) > np.hypot(*(c[2] - c[1])):
        c = np.roll(c, -1, axis=0)
    return LineString([c[0], c[1]]), LineString([c[2], c[3]])


def _way_direction(incline):
    """True when an ``incline`` value says the way goes up (``up``, a positive slope), False when down, else
    None."""
    if not incline:
        return None
    text = incline.strip().lower()
    if text in ("up", "down"):
        return text == "up"
    m = re.match(r"^(-?)\d", text)
    return None if m is None else not m.group(1)


def _ways(out, lines, frame, widths, wanted, buildings, skipped, flights, walls):
    """Buffer pedestrian ways into scenes; their ends and shared nodes become portals; flights between two
    levels go to ``flights``, wall and barrier lines to ``walls``.  Returns the ids of the way scenes."""
    ways = []
    for f in lines or []:
        a = f.attributes
        kind, wtype = _way_kind(a)
        if kind is None:
            _other_line(out, f, frame, wanted, skipped, walls)
            continue
        way = _way(out, f, kind, frame, widths.get(wtype, widths["footway"]), wanted, buildings)
        if way is None:
            continue
        ways.append(way)
        line, made, _, incline = way
        conveying = _tag(a, "conveying")
        if made[0].is_vertical and len(made[0].levels) == 2:
            ends = shapely.get_point(line, 0), shapely.get_point(line, -1)
            flights.append(Flight(made[0], ends, _way_direction(incline), conveying))
        elif conveying in ("forward", "backward"):  # a moving walkway: motion along (or against) the way
            (x0, y0), (x1, y1) = line.coords[0][:2], line.coords[-1][:2]
            sign = 1.0 if conveying == "forward" else -1.0
            for s in made:
                s.conveying = f"az={azimuth_deg(sign * (x1 - x0), sign * (y1 - y0)):.1f}"
    _way_node_portals(out, ways)
    return {s.scene_id for _, made, _, _ in ways for s in made}


def _other_line(out, f, frame, wanted, skipped, walls):
    """A line that is no pedestrian way: a wall or barrier (to ``walls``), a closed lift shaft (read as a
    polygon, :func:`_closed_shafts`), or an indoor/highway line counted as not modelled."""
    a = f.attributes
    if (_tag(a, "indoor") == "wall" or _barrier(a)) and f.geometry is not None:
        _add_obstacle(out, walls, a, _osm_ref(f, "lines"), wanted, frame.geometry_to_metric(
            shapely.force_2d(f.geometry)).buffer(WALL_THICKNESS / 2, cap_style="flat"))
        return
    if _closed_shaft(f):
        return
    key = next((f"{k}={_tag(a, k)}" for k in ("indoor", "highway") if _tag(a, k)), None)
    if key:
        _count(skipped, f"{key} line (not a pedestrian way)")


def _way(out, f, kind, frame, default_width, wanted, buildings):
    """The scenes of one pedestrian way, as (line, scenes, kind, incline), or None when it has no length, no
    wanted level, or lies inside a building footprint without a covered/indoor tag."""
    a = f.attributes
    ref = _osm_ref(f, "lines")
    line = frame.geometry_to_metric(shapely.force_2d(f.geometry)) if f.geometry is not None else None
    if line is None or line.is_empty or line.length <= 0:
        out.issues.append(MapIssue("no_geometry", "way has no length; skipped", ref))
        return None
    indoor = _tag(a, "indoor") not in (None, "no")
    lv = _filter_levels(levels_of(_tag(a, "level"), _tag(a, "repeat_on"), ref, out.issues), wanted)
    if not lv:
        return None
    width = parse_width(_tag(a, "width")) or parse_width(_tag(a, "est_width"))
    if width is None:
        width = default_width
    geom = line.buffer(width / 2.0, cap_style="flat", join_style="round")
    on_a_floor = _tag(a, "level") is not None or _tag(a, "repeat_on") is not None  # mapped inside, on a level
    if buildings is not None and not (indoor or on_a_floor) and _tag(a, "covered") is None \
            and _tag(a, "tunnel") is None:
        cut = as_polygon(geom.difference(buildings), min_area=MIN_PART)
        if cut is None:
            out.issues.append(MapIssue("inside_building", "pedestrian way lies inside a building footprint "
                                       "(no covered/indoor tag); skipped", ref))
            return None
        geom = cut
    obstacles = _surface_obstacles(a) + _flight_obstacles(a, kind)
    n_before = len(out.scenes)
    _add_scene(out, kind, lv, indoor, geom, _tag(a, "name"), ref, width, obstacles)
    return line, out.scenes[n_before:], kind, _tag(a, "incline")


def _way_node_portals(out, ways):
    """A portal per level at every way end and every vertex shared by two ways (vertex topology by position,
    to 1 cm: OGR gives no node ids on the lines layer)."""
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
        elif kerb and not (door or entrance or crossing):
            kerbs.append((pt, levels, KERB_OBSTACLES.get(kerb)))
        else:
            _door_node(out, by_pos, "building_entrance" if entrance else "door" if door else "crossing", ref, pt,
                       levels, a)
    _elevator_nodes(out, elevators, wanted)
    _open_portals_onto_scenes(out)
    open_lift_doors(out)
    _place_kerbs(out, kerbs)


def _door_node(out, by_pos, kind, ref, pt, levels, a):
    """A door, entrance or crossing node: a portal per level, or an upgrade of the way node already there."""
    kerb = _tag(a, "kerb")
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


def _elevator_nodes(out, elevators, wanted):
    """An elevator node inside a mapped shaft gives it its stops; one elsewhere makes a shaft of
    ``ELEVATOR_SIZE`` around it with a door per level.  Shafts left with no level are put on level 0; scenes
    with no wanted level are dropped."""
    shafts = [s for s in out.scenes if s.kind == "elevator"]
    tree = shapely.STRtree([s.geometry for s in shafts]) if shafts else None
    for ref, pt, levels, a in elevators:
        inside = [] if tree is None else np.sort(tree.query(pt, predicate="dwithin", distance=PORTAL_TOLERANCE))
        if len(inside):  # the node of a mapped shaft: its stops are levels of the shaft, its doors on the outline
            shaft = shafts[int(inside[0])]
            shaft.levels = shaft.levels | levels
            continue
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
    for shaft in [s for s in shafts if not s.levels]:
        out.issues.append(MapIssue("no_level", "lift shaft with no level tag and no highway=elevator node inside; "
                                   "level 0 used", shaft.source))
        shaft.levels = _filter_levels(frozenset({0.0}), wanted)
    out.scenes = [s for s in out.scenes if s.levels]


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
            kept = "; kept for the map QA (unattached_entrance)" if p.kind == "building_entrance" else ""
            out.issues.append(MapIssue("portal_without_scene", f"{p.kind} at level {p.level:g} touches no scene"
                                       + kept, p.source or p.portal_id))
    unattached = sum(not p.scenes and p.kind == "building_entrance" for p in out.portals)
    if unattached:
        LOG.info("%d building entrance(s) touch no scene (kept in the portal layer, left out of the graph)",
                 unattached)
    out.portals = [p for p in out.portals if p.scenes or p.kind == "building_entrance"]


def open_lift_doors(out, tolerance=INFER_GAP, min_opening=MIN_OPENING):
    """Check the doors of every lift shaft, level by level: a mapped door opening onto nothing but the shaft is
    reported (``lift_door_onto_nothing``); a level with no door gets one (``elevator_door``, ``source`` =
    ``inferred``) at the middle of the longest straight side (≥ ``min_opening``) the shaft shares with a floor
    scene of that level (within ``tolerance``; at the shaft's centre when the floor covers it), and a level with
    no such floor gets none and is reported (``lift_level_without_floor``): the lift stops where no floor is
    mapped, and an isolated door there would be a piece of graph of its own."""
    shafts = [s for s in out.scenes if s.kind == "elevator"]
    flat = [s for s in out.scenes if not s.is_vertical]
    if not shafts:
        return
    tree = shapely.STRtree([s.geometry for s in flat]) if flat else None
    index = out.scene_index()
    doors = {}
    for p in out.portals:
        for sid in p.scenes:
            doors.setdefault(sid, []).append(p)
    for shaft in shafts:
        near = [] if tree is None else [flat[i] for i in np.sort(tree.query(
            shaft.geometry, predicate="dwithin", distance=tolerance)).tolist()]
        for level in sorted(shaft.levels):
            here = [p for p in doors.get(shaft.scene_id, []) if abs(p.level - level) < 1e-6]
            for p in here:
                if all(index[sid].is_vertical for sid in p.scenes):
                    out.issues.append(MapIssue("lift_door_onto_nothing", f"{p.kind} of the lift at level {level:g} "
                                               "opens onto no floor scene", p.source or p.portal_id))
            if here:
                continue
            door = _lift_door(shaft, [s for s in near if s.on_level(level)], tolerance, min_opening)
            if door is None:
                out.issues.append(MapIssue("lift_level_without_floor", f"the lift stops at level {level:g} where "
                                           "no floor scene touches its shaft: no door there", shaft.source))
                continue
            point, floor = door
            out.portals.append(Portal(f"{shaft.scene_id}@{level:g}", "elevator_door", float(level), point,
                                      [shaft.scene_id, floor.scene_id], None, "inferred"))


def _lift_door(shaft, floors, tolerance, min_opening):
    """(point, floor scene) of a lift door inferred on one level, or None."""
    best = None
    for floor in floors:
        if floor.geometry.intersection(shaft.geometry).area > 0.5 * shaft.geometry.area:
            return shaft.geometry.representative_point(), floor  # a shaft drawn over the hall: it opens where it stands
        shared = shared_border(shaft.geometry, floor.geometry, tolerance, min_opening)
        for side in straight_sides(shared):
            if side.length >= min_opening and (best is None or side.length > best[0]):
                best = side.length, side.interpolate(0.5, normalized=True), floor
    return None if best is None else best[1:]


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


def orient_flights(out, flights, end_zone=2.0):
    """Each flight opens at its bottom end on its lower level and at its top end on its upper level only.

    The bottom is the first end when the way's ``incline`` says it goes up, else the end that touches scenes
    of the lower level (and the other, of the upper one).  Portals of the flight elsewhere (the bottom end
    copied onto the upper level, an opening in the middle of a long side) leave the flight and are dropped
    when nothing else is left to join; an end with no portal gets one (``stairs_end``) joining the scenes of
    its level it touches, else a ``flight_dangling_end`` issue.  Escalators get their ``conveying``
    direction (``up`` / ``down``)."""
    if not flights:
        return
    flat = [s for s in out.scenes if not s.is_vertical]
    tree = shapely.STRtree([s.geometry for s in flat]) if flat else None
    changed = set()
    made = 0
    for fl in flights:
        scene = fl.scene
        lo, hi = min(scene.levels), max(scene.levels)
        touching = [[_touching(tree, flat, end, lv) for lv in (lo, hi)] for end in fl.ends]
        bottom_first = _flight_bottom_first(fl, touching)
        if bottom_first is None:
            out.issues.append(MapIssue("flight_direction_unknown", "no incline and both ends touch scenes of the "
                                       f"same levels: its ends are left on levels {lo:g} and {hi:g}", scene.source))
            continue
        want = {lo: 0 if bottom_first else 1, hi: 1 if bottom_first else 0}
        served = _keep_end_portals(out, fl, want, max(PORTAL_TOLERANCE, min(0.25 * fl.length, end_zone)), changed)
        made = _add_end_portals(out, fl, want, served, touching, made)
        if fl.conveying in ("forward", "backward") and fl.ends[0].geom_type == "Point":
            scene.conveying = "up" if (fl.conveying == "forward") == bottom_first else "down"
        elif fl.conveying not in (None, "no", "reversible"):
            out.issues.append(MapIssue("conveying_direction_unknown", f"conveying={fl.conveying} on a flight "
                                       "drawn as an area (no way direction): taken as running both ways",
                                       scene.source))
    out.portals = [p for p in out.portals if id(p) not in changed or len(p.scenes) >= 2 or
                   (p.scenes and p.kind in ("door", "building_entrance"))]


def _flight_bottom_first(fl, touching):
    """True when the flight's first end is its bottom (its incline, else the ends' touching scenes: ``touching``
    [end][lower, upper level]), False when its last end is, None when neither says."""
    if fl.first_is_bottom is not None:
        return fl.first_is_bottom
    up = bool(touching[0][0]) + bool(touching[1][1])
    down = bool(touching[1][0]) + bool(touching[0][1])
    return True if up > down else False if down > up else None


def _keep_end_portals(out, fl, want, zone, changed):
    """Mark the flight's portals at its wanted end of each level (``want``: level → end, within ``zone``) as its
    bottom / top; take the flight out of its other portals (their ids into ``changed``).  Returns the levels
    served."""
    sid, lo = fl.scene.scene_id, min(fl.scene.levels)
    served = set()
    for p in out.portals:
        if sid not in p.scenes:
            continue
        dist = [p.point.distance(e) for e in fl.ends]
        end = int(np.argmin(dist))
        level = next((lv for lv in want if abs(p.level - lv) < 1e-6), None)
        if level is not None and dist[end] <= zone and end == want[level]:
            p.stairs_end = "bottom" if level == lo else "top"
            served.add(level)
        else:
            p.scenes = [x for x in p.scenes if x != sid]
            changed.add(id(p))
    return served


def _add_end_portals(out, fl, want, served, touching, made):
    """A ``stairs_end`` portal at each end not ``served`` joining the scenes it touches (else an issue); returns
    the count of such portals made so far (their ids ``f<count>``)."""
    scene = fl.scene
    lo = min(scene.levels)
    for level, end in want.items():
        if level in served:
            continue
        others = touching[end][0 if level == lo else 1]
        if not others:
            out.issues.append(MapIssue("flight_dangling_end", f"the {'bottom' if level == lo else 'top'} end "
                                       f"touches no scene of level {level:g}", scene.source))
            continue
        made += 1
        point = fl.ends[end].interpolate(0.5, normalized=True) if fl.ends[end].geom_type != "Point" \
            else fl.ends[end]
        out.portals.append(Portal(f"f{made}", "stairs_end", float(level), point, [scene.scene_id, *others],
                                  scene.width, "flight end", stairs_end="bottom" if level == lo else "top"))
    return made


def _touching(tree, flat, end, level):
    """Ids of the single-level (not vertical) scenes of ``level`` within the portal tolerance of ``end``."""
    if tree is None:
        return []
    idx = np.sort(tree.query(end, predicate="dwithin", distance=PORTAL_TOLERANCE)).tolist()
    return [flat[i].scene_id for i in idx if flat[i].on_level(level)]
