"""Decision scenes and portals (SPEC §2, thesis §III.3.2): the model every map importer writes.

A *scene* is a walkable polygon one can enter and leave (room, corridor,
hall, footway buffer, square, stairs, elevator shaft...).  A *portal* is a
point at an opening of scenes (door, corridor end, footway end...), with the
ids of the scenes it joins.  Geometries are in the metric frame of the
:class:`SceneSet`; :meth:`SceneSet.to_feature_sets` / :func:`scene_set_from_features`
convert to and from the public layers (fields :data:`SCENE_FIELDS`,
:data:`PORTAL_FIELDS`, in the source CRS).
"""

import math
from dataclasses import dataclass, field
from typing import Optional

import numpy as np
import shapely
import shapely.ops
from shapely.geometry import LineString, MultiPolygon, Point
from shapely.validation import explain_validity

from ..crs import LocalFrame, parse_crs, reproject_features
from ..errors import InputError
from ..feature_sets import Feature, FeatureSet
from ..levels import format_levels, parse_levels
from ..vocabulary import VERTICAL_KINDS

SCENE_KINDS = ("room", "corridor", "hall", "footway", "sidewalk", "crossing", "square", "stairs", "elevator",
               "open_area")
PORTAL_KINDS = ("door", "building_entrance", "corridor_end", "footway_end", "junction", "crossing", "stairs_end",
                "elevator_door")
OPEN_KINDS = ("corridor", "hall", "footway", "sidewalk", "crossing", "square", "stairs", "open_area")

SCENE_FIELDS = [("scene_id", str), ("kind", str), ("level", str), ("indoor", bool), ("name", str),
                ("source", str), ("width", float), ("obstacles", str), ("portal_count", int), ("conveying", str)]
PORTAL_FIELDS = [("portal_id", str), ("kind", str), ("level", float), ("scenes", str), ("width", float),
                 ("source", str), ("obstacles", str), ("stairs_end", str)]

PORTAL_TOLERANCE = 0.30  # m: a portal this close to a scene's outline opens onto it
MIN_OPENING = 0.50  # m: shorter shared borders between open scenes are not openings
MIN_INFERRED_OPENING = 0.80  # m: a doorless room opens onto a corridor/hall sharing at least this much border
INFER_GAP = 0.10  # m: a room and a corridor this close share the border (a wider gap is a wall)
MIN_OVERLAP = 0.50  # m²: smaller overlaps between scenes are drawing noise, not connections
INSIDE_GAP = 0.004  # m: a portal this close to a scene is on it
CORNER_DEG = 30.0  # degrees: a shared border turning by more than this is one opening per side


@dataclass
class Scene:
    """One walkable polygon (metric CRS)."""

    scene_id: str
    kind: str
    levels: frozenset
    indoor: bool
    geometry: object
    name: Optional[str] = None
    source: str = ""
    width: Optional[float] = None
    obstacles: tuple = ()
    conveying: Optional[str] = None  # escalator / moving walkway: "up", "down" or "az=<grid azimuth of motion>"

    @property
    def is_vertical(self):
        return self.kind in VERTICAL_KINDS

    def on_level(self, level):
        """Whether a portal at ``level`` can open onto this scene (vertical scenes span their range)."""
        if not self.levels:
            return True
        if self.is_vertical:
            return min(self.levels) - 1e-6 <= level <= max(self.levels) + 1e-6
        return any(abs(level - lv) < 1e-6 for lv in self.levels)


@dataclass
class Portal:
    """An opening between scenes: its centre point (metric CRS) and the scenes it joins."""

    portal_id: str
    kind: str
    level: float
    point: Point
    scenes: list = field(default_factory=list)
    width: Optional[float] = None
    source: str = ""
    obstacles: tuple = ()
    stairs_end: Optional[str] = None  # "bottom" / "top" for the ends of a flight of steps


@dataclass
class MapIssue:
    """Something the importer or graph builder had to repair, skip or flag (shown to the user)."""

    kind: str
    message: str
    ref: str = ""

    def __str__(self):
        return f"{self.kind}: {self.ref + ': ' if self.ref else ''}{self.message}"


@dataclass
class SceneSet:
    """Scenes, portals and the issues met while building them, in a metric frame."""

    frame: LocalFrame
    scenes: list = field(default_factory=list)
    portals: list = field(default_factory=list)
    issues: list = field(default_factory=list)
    walls: dict = field(default_factory=dict)  # level -> obstacle polygons (for wall-crossing checks)
    notes: list = field(default_factory=list)  # what the importer recognised (log lines, not problems)

    def scene_index(self):
        return {s.scene_id: s for s in self.scenes}

    def portal_counts(self):
        counts = {s.scene_id: 0 for s in self.scenes}
        for p in self.portals:
            for sid in p.scenes:
                if sid in counts:
                    counts[sid] += 1
        return counts

    def report_portal_counts(self):
        """Add an issue for every scene with at most one portal (nothing to join inside it)."""
        counts = self.portal_counts()
        for s in self.scenes:
            if counts[s.scene_id] <= 1:
                self.issues.append(MapIssue("few_portals", f"{s.kind} scene has {counts[s.scene_id]} portal(s)",
                                            s.scene_id))

    def summary(self):
        """One line per kind of issue with its count."""
        kinds = {}
        for issue in self.issues:
            kinds[issue.kind] = kinds.get(issue.kind, 0) + 1
        return [f"{n} × {k}" for k, n in sorted(kinds.items())]

    def to_feature_sets(self, metric=False):
        """The scene and portal layers in the source CRS of the frame (or its metric CRS)."""
        counts = self.portal_counts()
        out_crs = self.frame.metric.to_wkt() if metric else self.frame.source.to_wkt()
        to_source = (lambda g: g) if metric else self.frame.geometry_to_source
        scenes = FeatureSet("scenes", out_crs, [
            Feature(i, to_source(s.geometry), {
                "scene_id": s.scene_id, "kind": s.kind, "level": format_levels(s.levels), "indoor": s.indoor,
                "name": s.name, "source": s.source, "width": s.width,
                "obstacles": ";".join(s.obstacles) or None, "portal_count": counts[s.scene_id],
                "conveying": s.conveying})
            for i, s in enumerate(self.scenes)])
        portals = FeatureSet("portals", out_crs, [
            Feature(i, to_source(p.point), {
                "portal_id": p.portal_id, "kind": p.kind, "level": p.level, "scenes": ";".join(p.scenes),
                "width": p.width, "source": p.source, "obstacles": ";".join(p.obstacles) or None,
                "stairs_end": p.stairs_end})
            for i, p in enumerate(self.portals)])
        return scenes, portals


def polygon_parts(geometry):
    """The polygonal part of a geometry as a Polygon / MultiPolygon (None when it has no area)."""
    if geometry is None or geometry.is_empty:
        return None
    polys = [g for g in shapely.get_parts(geometry) if g.geom_type in ("Polygon", "MultiPolygon")]
    polys = [p for g in polys for p in shapely.get_parts(g) if not p.is_empty and p.area > 0]
    if not polys:
        return None
    return polys[0] if len(polys) == 1 else MultiPolygon(polys)


def repair_polygon(geometry, ref, issues):
    """A valid polygon from ``geometry``: ``make_valid`` when needed, with an issue saying so.

    Returns None (and reports it) when nothing with an area is left."""
    if geometry is None or geometry.is_empty:
        issues.append(MapIssue("no_geometry", "feature has no geometry; skipped", ref))
        return None
    if geometry.geom_type not in ("Polygon", "MultiPolygon"):
        issues.append(MapIssue("not_polygon", f"{geometry.geom_type} where a polygon was expected; skipped", ref))
        return None
    geometry = shapely.force_2d(geometry)
    if not geometry.is_valid:
        reason = explain_validity(geometry)
        fixed = polygon_parts(shapely.make_valid(geometry))
        if fixed is None:
            issues.append(MapIssue("invalid_polygon", f"invalid ({reason}) and no area left after repair; skipped",
                                   ref))
            return None
        issues.append(MapIssue("repaired_polygon", f"invalid ({reason}); repaired with make_valid", ref))
        geometry = fixed
    if geometry.area <= 0:
        issues.append(MapIssue("invalid_polygon", "polygon has no area; skipped", ref))
        return None
    return geometry


def _same_level_candidates(tree, scenes, geom, level, distance):
    idx = tree.query(geom, predicate="dwithin", distance=distance)
    return [int(i) for i in np.sort(idx) if scenes[int(i)].on_level(level)]


def attach_portals(scene_set, tolerance=PORTAL_TOLERANCE, boundary_only=False):
    """Fill ``scenes`` of every portal that has none: the scenes of its level within ``tolerance``.

    With ``boundary_only`` a portal joins the scenes whose *outline* is that
    close (doors sit on walls), else any scene that close.  Portals left with
    no scene are reported."""
    scenes = scene_set.scenes
    if not scenes:
        return
    tree = shapely.STRtree([s.geometry for s in scenes])
    for p in scene_set.portals:
        if p.scenes:
            continue
        cand = _same_level_candidates(tree, scenes, p.point, p.level, tolerance)
        if boundary_only:
            cand = [i for i in cand if scenes[i].geometry.boundary.distance(p.point) <= tolerance]
        p.scenes = [scenes[i].scene_id for i in cand]
        if not p.scenes:
            scene_set.issues.append(MapIssue("portal_without_scene",
                                             f"{p.kind} at level {p.level:g} is within {tolerance} m of no scene",
                                             p.portal_id))


def connect_open_scenes(scene_set, tolerance=0.05, min_opening=MIN_OPENING, min_overlap=MIN_OVERLAP,
                        prefix="c", open_kinds=OPEN_KINDS):
    """Add portals where two open scenes of a level meet with no portal between them.

    Open scenes (corridors, halls, footways, stairs...) that share a border of
    at least ``min_opening`` get a portal at the middle of each straight side
    of the shared border (``corridor_end``, or ``stairs_end`` next to stairs); scenes that overlap
    by more than ``min_overlap`` get one ``junction`` inside the overlap.
    Rooms and elevators only open through their doors (a wall shared with a
    room is not an opening) unless ``open_kinds`` says otherwise (plans that
    draw walls as polygons: a room touching a corridor with no wall between
    is open to it)."""
    scenes = scene_set.scenes
    if len(scenes) < 2:
        return
    joined = set()
    for p in scene_set.portals:
        for a in p.scenes:
            for b in p.scenes:
                if a < b:
                    joined.add((a, b))
    tree = shapely.STRtree([s.geometry for s in scenes])
    left, right = tree.query([s.geometry for s in scenes], predicate="dwithin", distance=tolerance)
    count = 0
    for i, j in zip(left.tolist(), right.tolist()):
        a, b = scenes[i], scenes[j]
        if j <= i or not (a.kind in open_kinds and b.kind in open_kinds):
            continue
        key = tuple(sorted((a.scene_id, b.scene_id)))
        if key in joined:
            continue
        common = sorted(a.levels & b.levels) if not (a.is_vertical or b.is_vertical) else \
            sorted(lv for lv in (a.levels | b.levels) if a.on_level(lv) and b.on_level(lv))
        if not common:
            continue
        overlap = a.geometry.intersection(b.geometry)
        if overlap.area > min_overlap:
            points = [(overlap.representative_point(), None, "junction")]
        else:
            shared = shared_border(a.geometry, b.geometry, tolerance, min_opening)
            kind = "stairs_end" if "stairs" in (a.kind, b.kind) else "corridor_end"
            points = [(piece.interpolate(0.5, normalized=True), piece.length, kind)
                      for piece in straight_sides(shared) if piece.length >= min_opening]
        for level in common:
            for point, width, kind in points:
                count += 1
                scene_set.portals.append(Portal(f"{prefix}{count}", kind, float(level), point, list(key), width,
                                                source="shared border" if width else "overlap"))
        if points:
            joined.add(key)


def _lines(geometry):
    parts = [g for g in shapely.get_parts(geometry) if g.geom_type in ("LineString", "MultiLineString")]
    return shapely.line_merge(shapely.union_all(parts)) if parts else LineString()


def straight_sides(lines, corner_deg=CORNER_DEG, noise=0.05):
    """The straight sides of shared-border lines, split where the border turns by more than ``corner_deg``
    (vertices closer than ``noise`` to the simplified line ignored): a border wrapping around a corner of a
    scene (a flight of stairs open on three sides) is one opening per side, not one at the middle of the
    whole border."""
    out = []
    for piece in shapely.get_parts(lines):
        c = np.asarray(piece.simplify(noise).coords)[:, :2]
        if len(c) < 3:
            out.append(piece)
            continue
        d = np.diff(c, axis=0)
        heading = np.arctan2(d[:, 1], d[:, 0])
        turn = np.abs((np.diff(heading) + np.pi) % (2 * np.pi) - np.pi)
        cuts = [0, *(np.flatnonzero(turn > np.radians(corner_deg)) + 1).tolist(), len(c) - 1]
        out.extend(LineString(c[a:b + 1]) for a, b in zip(cuts[:-1], cuts[1:]))
    return out


def shared_border(a, b, tolerance, min_opening):
    """The border two polygons share: exact when they share vertices, else within ``tolerance``."""
    exact = _lines(a.boundary.intersection(b.boundary))
    if exact.length >= min_opening:
        return exact
    return _lines(a.boundary.intersection(b.buffer(tolerance)))


def merge_scene_sets(sets):
    """One SceneSet from several (e.g. one floor-plan file per level), in the frame of the first; scene and
    portal ids must not collide."""
    first = sets[0]
    out = SceneSet(first.frame, issues=list(first.issues))
    seen = set()
    for s in sets:
        same = s.frame.metric == first.frame.metric
        move = (lambda g: g) if same else (lambda g, s=s: first.frame.geometry_to_metric(
            s.frame.geometry_to_source(g)) if first.frame.source == s.frame.source else g)
        for sc in s.scenes:
            if sc.scene_id in seen:
                raise InputError(f"scene id '{sc.scene_id}' appears in two of the merged scene sets")
            seen.add(sc.scene_id)
            sc.geometry = move(sc.geometry)
            out.scenes.append(sc)
        for p in s.portals:
            p.point = move(p.point)
            out.portals.append(p)
        for lv, w in s.walls.items():
            out.walls[lv] = move(w) if lv not in out.walls else shapely.union_all([out.walls[lv], move(w)])
        if s is not first:
            out.issues.extend(s.issues)
    return out


def _split(text):
    return [t.strip() for t in str(text).split(";") if t.strip()] if text else []


def check_portals_near_scenes(frame, scenes_fs, portals_fs, portals_crs):
    """Refuse portals lying, all of them, farther from the scenes than the scenes are wide (and 1 km): one of
    the two layers has a wrong CRS (e.g. UTM coordinates labelled Web Mercator), which reprojection cannot
    mend.  Compared on the layers' extents in ``frame``'s metres."""
    def extent(fs):
        geoms = [f.geometry for f in fs if f.geometry is not None and not f.geometry.is_empty]
        if not geoms:
            return None
        x0, y0, x1, y1 = shapely.total_bounds(geoms)
        x, y = frame.to_metric(np.array([x0, x1]), np.array([y0, y1]))
        return shapely.box(min(x), min(y), max(x), max(y))

    scenes, portals = extent(scenes_fs), extent(portals_fs)
    if scenes is None or portals is None:
        return
    x0, y0, x1, y1 = scenes.bounds
    width, gap = math.hypot(x1 - x0, y1 - y0), scenes.distance(portals)
    if gap > max(1000.0, width):
        names = [parse_crs(crs).name if crs else "no CRS" for crs in (portals_crs, scenes_fs.crs)]
        raise InputError(f"every portal lies at least {gap:,.0f} m from the scenes ({width:,.0f} m across): is the "
                         f"CRS of one of the layers wrong? (portals: {names[0]}, scenes: {names[1]})",
                         source=portals_fs.name)


def scene_set_from_features(scenes_fs, portals_fs):
    """Rebuild a :class:`SceneSet` (metric frame) from scene and portal layers in the public schema.

    Missing fields or CRS raise ``InputError`` (an empty portal layer is a map without doors); invalid polygons
    are repaired and reported."""
    for fs, need in ((scenes_fs, ("scene_id", "kind", "level")), (portals_fs, ("portal_id", "kind", "level"))):
        if not len(fs):
            if fs is portals_fs:
                continue  # a map without doors (one hall: the Microsoft mall): scenes only
            raise InputError("layer has no feature", source=fs.name)
        missing = [k for k in need if k not in fs.features[0].attributes]
        if missing:
            raise InputError(f"lacks field(s) {', '.join(missing)}; expected a PedNav scene/portal layer "
                             "(made by importosm, importcad or importplan)", source=fs.name)
    source_crs = portals_fs.crs
    moved = 0
    if portals_fs.crs is not None and scenes_fs.crs is not None:
        portals_fs, moved = reproject_features(portals_fs, scenes_fs.crs, f"layer '{portals_fs.name}'")
    geoms = [f.geometry for f in scenes_fs] + [f.geometry for f in portals_fs]
    frame = LocalFrame.for_geometries(scenes_fs.crs, geoms, what=f"layer '{scenes_fs.name}'")
    check_portals_near_scenes(frame, scenes_fs, portals_fs, source_crs)
    out = SceneSet(frame)
    if moved:
        out.issues.append(MapIssue("reprojected", f"{moved} portal(s) reprojected from "
                                   f"{parse_crs(source_crs).name} to the scenes' CRS {frame.source.name}",
                                   portals_fs.name))
    seen = _read_scenes(out, scenes_fs)
    for f in portals_fs:
        portal = _read_portal(out, f, portals_fs.name, seen)
        if portal is not None:
            out.portals.append(portal)
    if not out.scenes:
        raise InputError("no usable scene polygon", source=scenes_fs.name)
    attach_portals(out)
    return out


def _read_scenes(out, scenes_fs):
    """Append the scenes of a scene layer to ``out``; returns the scene ids read (also those whose polygon could
    not be repaired)."""
    seen = set()
    for f in scenes_fs:
        a = f.attributes
        sid = str(a.get("scene_id") or f"s{f.fid}")
        ref = f"{scenes_fs.name} feature {f.fid} ({sid})"
        if sid in seen:
            raise InputError(f"scene_id '{sid}' is used twice", source=scenes_fs.name, feature=f.fid,
                             field="scene_id")
        seen.add(sid)
        geom = repair_polygon(out.frame.geometry_to_metric(f.geometry), ref, out.issues)
        if geom is None:
            continue
        kind = str(a.get("kind") or "open_area")
        if kind not in SCENE_KINDS:
            raise InputError(f"kind '{kind}' is not one of {', '.join(SCENE_KINDS)}", source=scenes_fs.name,
                             feature=f.fid, field="kind")
        try:
            levels = parse_levels(a.get("level"))
        except InputError as exc:
            raise InputError(str(exc), source=scenes_fs.name, feature=f.fid, field="level") from exc
        out.scenes.append(Scene(sid, kind, levels or frozenset({0.0}), bool(a.get("indoor")), geom,
                                a.get("name"), str(a.get("source") or ""), _float(a.get("width")),
                                tuple(_split(a.get("obstacles"))), a.get("conveying") or None))
    return seen


def _read_portal(out, f, layer, scene_ids):
    """The :class:`Portal` of one portal feature (joined to the scenes of ``scene_ids`` it names), or None (an
    issue) when it has no geometry."""
    a = f.attributes
    g = f.geometry
    if g is None or g.is_empty:
        out.issues.append(MapIssue("no_geometry", "portal has no geometry; skipped", f"{layer} feature {f.fid}"))
        return None
    if g.geom_type == "MultiPoint":
        g = g.geoms[0]
    if g.geom_type != "Point":
        raise InputError(f"portal geometry is a {g.geom_type}, expected a point", source=layer, feature=f.fid)
    level = _float(a.get("level"))
    if level is None and a.get("level") not in (None, ""):
        raise InputError(f"level {a.get('level')!r} is not a number", source=layer, feature=f.fid, field="level")
    point = Point(out.frame.geometry_to_metric(shapely.force_2d(g)).coords[0])
    return Portal(str(a.get("portal_id") or f"p{f.fid}"), str(a.get("kind") or "door"),
                  0.0 if level is None else level, point, [s for s in _split(a.get("scenes")) if s in scene_ids],
                  _float(a.get("width")), str(a.get("source") or ""), tuple(_split(a.get("obstacles"))),
                  a.get("stairs_end"))


def _float(value):
    if value is None or value == "":
        return None
    try:
        v = float(value)
    except (TypeError, ValueError):
        return None
    return v if np.isfinite(v) else None


def parse_width(text):
    """An OSM-style width ('3', '3.5 m', '2,5', '90 cm') in metres, or None when unreadable."""
    if text is None:
        return None
    s = str(text).strip().lower().replace(",", ".")
    scale = 1.0
    for unit, factor in (("cm", 0.01), ("mm", 0.001), ("m", 1.0)):
        if s.endswith(unit):
            s, scale = s[: -len(unit)].strip(), factor
            break
    try:
        v = float(s) * scale
    except ValueError:
        return None
    return v if np.isfinite(v) and v > 0 else None


def levels_of(value, repeat_on, ref, issues, default=0.0):
    """Parse ``level`` / ``repeat_on``; an unreadable value is reported and the default level used."""
    try:
        levels = parse_levels(value, repeat_on)
    except InputError as exc:
        issues.append(MapIssue("bad_level", f"{exc}; level {default:g} used", ref))
        return frozenset({default})
    return levels or frozenset({default})


def as_polygon(geometry, min_area=0.0):
    """The parts of ``geometry`` with an area above ``min_area`` as a Polygon / MultiPolygon, or None."""
    parts = polygon_parts(geometry)
    if parts is None:
        return None
    keep = [p for p in shapely.get_parts(parts) if p.area > min_area]
    if not keep:
        return None
    return keep[0] if len(keep) == 1 else MultiPolygon(keep)


def glue_portals(scene_set, tolerance=INSIDE_GAP, half_width=0.25):
    """Make every portal reachable inside each of its scenes: a portal off a scene's polygon (a door in a
    wall gap, an entrance on a facade a few cm from the square) gets a threshold strip, ``2 × half_width``
    wide with round ends, from the portal into the polygon, added to that scene.  Reported as one issue
    with the count."""
    index = scene_set.scene_index()
    portals, strips = set(), 0
    for p in scene_set.portals:
        for sid in p.scenes:
            s = index.get(sid)
            if s is None or s.geometry.distance(p.point) <= tolerance:
                continue
            near = shapely.ops.nearest_points(s.geometry, p.point)[0]
            strip = LineString([p.point, near]).buffer(half_width)  # round caps overlap the scene: one piece
            s.geometry = polygon_parts(shapely.union_all([s.geometry, strip]))
            portals.add(p.portal_id)
            strips += 1
    if strips:
        scene_set.issues.append(MapIssue("threshold_added", f"{len(portals)} of {len(scene_set.portals)} portal(s) "
                                         f"lay off one of their scenes; {strips} threshold strip(s) (one per "
                                         "portal and scene) join them"))


def cut_obstacles(scene_set, obstacles, skip=(), walls=True):
    """Cut obstacle polygons ({level: [polygons]}: walls, pillars, furniture) out of the single-level scenes
    of their level (except the scene ids in ``skip``); with ``walls``, keep their union per level in
    ``scene_set.walls`` for the wall-crossing checks.  A scene left with no area is reported and kept uncut."""
    union = {lv: shapely.union_all(geoms) for lv, geoms in obstacles.items() if geoms}
    if walls:
        scene_set.walls.update(union)
    if not union:
        return
    for s in scene_set.scenes:
        if len(s.levels) != 1 or s.scene_id in skip:
            continue
        wall = union.get(next(iter(s.levels)))
        if wall is None or not s.geometry.intersects(wall):
            continue
        cut = as_polygon(s.geometry.difference(wall), min_area=0.05)
        if cut is None:
            scene_set.issues.append(MapIssue("covered_by_obstacle", f"{s.kind} lies inside walls/furniture",
                                             s.source))
            continue
        s.geometry = cut


def infer_room_openings(scene_set, min_length=MIN_INFERRED_OPENING, tolerance=INFER_GAP,
                        onto=("corridor", "hall")):
    """Openings of rooms mapped with no door: a ``door`` portal (``source="inferred"``) at the middle of the
    longest straight side a doorless room shares (within ``tolerance``) with each corridor or hall of its
    level, when that side is at least ``min_length`` long.  Returns the number of openings inferred."""
    counts = scene_set.portal_counts()
    rooms = [s for s in scene_set.scenes if s.kind == "room" and counts[s.scene_id] == 0 and len(s.levels) == 1]
    targets = [s for s in scene_set.scenes if s.kind in onto and len(s.levels) == 1]
    if not rooms or not targets:
        return 0
    tree = shapely.STRtree([s.geometry for s in targets])
    made = 0
    for room in rooms:
        level = next(iter(room.levels))
        for j in np.sort(tree.query(room.geometry, predicate="dwithin", distance=tolerance)).tolist():
            other = targets[j]
            if level not in other.levels:
                continue
            shared = shared_border(room.geometry, other.geometry, tolerance, min_length)
            sides = [piece for piece in straight_sides(shared) if piece.length >= min_length]
            if not sides:
                continue
            side = max(sides, key=lambda piece: piece.length)
            made += 1
            scene_set.portals.append(Portal(f"i{made}", "door", float(level), side.interpolate(0.5, normalized=True),
                                            [room.scene_id, other.scene_id], None, "inferred"))
    if made:
        scene_set.issues.append(MapIssue("inferred_opening", f"{made} opening(s) inferred between doorless rooms "
                                         f"and the corridors/halls they share ≥ {min_length:g} m of border with"))
    return made
