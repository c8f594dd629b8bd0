"""CAD (DXF) floor plans → scenes and portals (SPEC §1 CAD, §2; thesis §III.1.2.3.3).

Entities are read by GDAL's DXF driver (layer ``entities``, field ``Layer``,
blocks exploded; text is read as UTF-8), ``$INSUNITS`` by ezdxf (OGR does not
expose the header).  CAD layer names map to roles with glob patterns
(:data:`DEFAULT_LAYER_ROLES`, first match wins): ``walls``, ``doors``,
``stairs``, ``elevators``, ``outline``, ``rooms``, ``labels``, ``ignore``.

- With ``rooms`` polylines, each closed room outline is a scene.
- Else the walkable space is the floor outline (``outline`` polylines, or
  the footprint of the walls: the obstacles closed over gaps narrower than
  :data:`FACADE_GAP`, so the outside does not leak in) minus the obstacles:
  wall and door-layer linework (windows, frames) grown by ``wall_margin``,
  thin closed wall faces and door leaves.  It is split into scenes at the
  openings narrower than ``door_width`` (then ``2 × min_width``) by opening
  (erode, dilate back); the necks left between two scenes are the doors, a
  portal each, and every scene takes its side of the neck.  Without an
  outline, gaps in the facade open onto one scene: ``building_entrance``
  portals.
- Scenes crossed by stairs / elevator geometry get those kinds; elongated
  ones are corridors, large ones halls, the rest rooms; text labels inside
  name them.
- Georeferencing: drawing coordinates → ``gcp_crs`` by the affine (≥ 3
  control points) or similarity (2 points) transform fitted by least squares
  on ``gcps``; without control points the drawing is taken to be in ``crs``
  after scaling to metres.
"""

import fnmatch
import os
from contextlib import contextmanager

import numpy as np
import shapely
import shapely.ops
from shapely.geometry import Point

from ..crs import LocalFrame, parse_crs
from ..errors import InputError
from ..feature_sets import read_ogr
from ..progress import no_progress
from .scenes import MapIssue, Portal, Scene, SceneSet, as_polygon, connect_open_scenes, glue_portals

ROLES = ("walls", "doors", "stairs", "elevators", "outline", "rooms", "labels", "ignore")
#: (pattern, role), matched case-insensitively against the whole layer name, first match wins
DEFAULT_LAYER_ROLES = (
    ("*STRS*", "stairs"), ("*STAIR*", "stairs"), ("*楼梯*", "stairs"), ("*escalier*", "stairs"),
    ("*EVTR*", "elevators"), ("*ELEV*", "elevators"), ("*LIFT*", "elevators"), ("*电梯*", "elevators"),
    ("*DOOR*", "doors"), ("*门*", "doors"), ("*porte*", "doors"),
    ("*WALL*", "walls"), ("*GLAZ*", "walls"), ("*墙*", "walls"), ("*mur*", "walls"), ("*COLS*", "walls"),
    ("*OUTLINE*", "outline"), ("*Contour*", "outline"), ("*FACADE*", "outline"),
    ("*ZONE*", "rooms"), ("*ROOM*", "rooms"), ("*SPACE*", "rooms"), ("*AREA*", "rooms"),
    ("*Text*", "labels"), ("*ANNO*", "labels"),
)
#: $INSUNITS code → metres per drawing unit
INSUNITS = {1: 0.0254, 2: 0.3048, 4: 0.001, 5: 0.01, 6: 1.0, 14: 0.1}
UNIT_NAMES = {"mm": 0.001, "cm": 0.01, "m": 1.0, "in": 0.0254, "ft": 0.3048}


def parse_layer_roles(text):
    """``'pattern=role;...'`` → list of (pattern, role), prepended to the defaults."""
    out = []
    for part in (text or "").split(";"):
        if not part.strip():
            continue
        pattern, _, role = part.rpartition("=")
        if not pattern.strip() or role.strip() not in ROLES:
            raise InputError(f"LAYER_ROLES entry '{part.strip()}' must look like pattern=role with role in "
                             f"{', '.join(ROLES)}", field="LAYER_ROLES")
        out.append((pattern.strip(), role.strip()))
    return out + list(DEFAULT_LAYER_ROLES)


def layer_role(name, roles):
    low = name.casefold()
    return next((role for pattern, role in roles if fnmatch.fnmatchcase(low, pattern.casefold())), None)


@contextmanager
def _utf8_dxf():
    """DXF files since AutoCAD 2007 are UTF-8 whatever $DWGCODEPAGE says (GDAL config via environment)."""
    old = os.environ.get("DXF_ENCODING")
    os.environ["DXF_ENCODING"] = "UTF-8"
    try:
        yield
    finally:
        if old is None:
            os.environ.pop("DXF_ENCODING", None)
        else:
            os.environ["DXF_ENCODING"] = old


def read_cad(path):
    """(entities FeatureSet, metres per drawing unit or None) of a DXF file."""
    with _utf8_dxf():
        entities = read_ogr(path, "entities")
    try:
        import ezdxf

        doc = ezdxf.readfile(str(path))
        code = int(doc.header.get("$INSUNITS", 0))
    except Exception as exc:  # ezdxf only reads the header here; a damaged one is reported below
        raise InputError(f"cannot read the DXF header with ezdxf: {exc}", source=path) from exc
    return entities, INSUNITS.get(code)


def fit_gcps(gcps):
    """Least-squares transform from drawing to target coordinates: 2 points → similarity, ≥ 3 → affine.

    Returns a function (n, 2) → (n, 2) and the RMS residual."""
    src = np.array([g[0] for g in gcps], dtype=float)
    dst = np.array([g[1] for g in gcps], dtype=float)
    if len(src) < 2:
        raise InputError("georeferencing needs at least 2 ground control points", field="GCPS")
    if len(src) == 2:  # similarity: x' = a x - b y + c, y' = b x + a y + d
        rows = []
        for (x, y) in src:
            rows += [[x, -y, 1, 0], [y, x, 0, 1]]
        a, b, c, d = np.linalg.lstsq(np.array(rows), dst.ravel(), rcond=None)[0]
        m = np.array([[a, -b, c], [b, a, d]])
    else:
        design = np.column_stack([src, np.ones(len(src))])
        m = np.linalg.lstsq(design, dst, rcond=None)[0].T
        if abs(np.linalg.det(m[:, :2])) < 1e-18:
            raise InputError("the ground control points are collinear: no affine transform", field="GCPS")

    def apply(xy):
        return xy @ m[:, :2].T + m[:, 2]

    rms = float(np.sqrt(np.mean(np.sum((apply(src) - dst) ** 2, axis=1))))
    return apply, rms


def parse_gcps(text):
    """``'x,y>X,Y;x,y>X,Y'`` → [((x, y), (X, Y)), ...]."""
    out = []
    for part in (text or "").split(";"):
        if not part.strip():
            continue
        try:
            a, b = part.split(">")
            out.append((tuple(float(v) for v in a.split(",")), tuple(float(v) for v in b.split(","))))
        except ValueError:
            raise InputError(f"GCPS entry '{part.strip()}' must look like x,y>X,Y", field="GCPS") from None
        if len(out[-1][0]) != 2 or len(out[-1][1]) != 2:
            raise InputError(f"GCPS entry '{part.strip()}' must have two coordinates on each side", field="GCPS")
    return out


def scenes_from_cad(entities, layer_roles=None, scale=None, level=0.0, gcps=None, gcp_crs=None, crs=None,
                    wall_margin=0.05, min_width=0.6, door_width=2.0, entrances=None, progress=None):
    """Scenes and portals of a DXF floor plan (see module doc).

    ``entities``: the OGR ``entities`` FeatureSet; ``scale``: metres per
    drawing unit; ``gcps``: [((x, y), (X, Y))] drawing → ``gcp_crs``; ``crs``:
    the CRS of the scaled drawing when there are no control points;
    ``entrances``: whether gaps in the facade are building entrances (None:
    on the ground level 0 only; on other levels they are windows, balconies
    or the cut of the drawing, counted in a ``facade_gaps`` issue)."""
    progress = progress or no_progress
    roles = layer_roles or list(DEFAULT_LAYER_ROLES)
    by_role, issues = _entities_by_role(entities, roles)
    to_target, target_crs = _drawing_transform(scale, gcps, gcp_crs, crs, issues)
    frame, metric, labels = _metric_linework(by_role, to_target, target_crs)
    progress(0.3, "walkable space")
    out = SceneSet(frame, issues=issues)
    if "rooms" in metric:
        metric.pop("swings", None)
        regions = _closed_outlines(metric["rooms"])
        doors = []
        walls = _union(metric["walls"]).buffer(wall_margin) if "walls" in metric else None
        floor = None
    else:
        leaves = [d for d in (_door_leaf(a) for a in metric.pop("swings", [])) if d is not None]
        regions, doors, walls, floor = _wall_regions(metric, leaves, wall_margin, min_width, door_width, out)
    stairs = _union(metric.get("stairs", [])) if "stairs" in metric else None
    lifts = _union(metric.get("elevators", [])) if "elevators" in metric else None
    for k, region in enumerate(regions):
        kind = _region_kind(region, stairs, lifts)
        name = next((str(t) for g, t in labels if region.covers(g.representative_point())), None)
        out.scenes.append(Scene(f"r{k}@{level:g}", kind, frozenset({float(level)}), True, region, name,
                                "dxf region", None, ("stairs",) if kind == "stairs" else ()))
    progress(0.7, "doors")
    _door_portals(out, doors, level)
    if floor is not None:
        _entrance_portals(out, floor, walls, level, level == 0 if entrances is None else entrances)
    connect_open_scenes(out, prefix=f"c{level:g}_")
    glue_portals(out)
    if walls is not None:
        out.walls[float(level)] = walls
    out.report_portal_counts()
    if not out.scenes:
        raise InputError("no walkable region found between the walls (check LAYER_ROLES and UNITS)")
    progress(1.0, f"{len(out.scenes)} scenes, {len(out.portals)} portals")
    return out


def _entities_by_role(entities, roles):
    """(role → features, issues): the DXF entities by the role of their CAD layer (lines of unmapped layers as
    ``unmapped``); an error when no layer has the walls or rooms role, an issue per LAYER_ROLES pattern given
    that matches no layer."""
    if not len(entities):
        raise InputError("the DXF has no entity", source=entities.name)
    by_role, names = {}, {}
    for f in entities:
        layer = str(f.attributes.get("Layer") or "")
        names[layer] = names.get(layer, 0) + 1
        role = layer_role(layer, roles)
        if f.geometry is None or f.geometry.is_empty:
            continue
        if role and role != "ignore":
            by_role.setdefault(role, []).append(f)
        elif role is None and f.geometry.geom_type in ("LineString", "MultiLineString"):
            by_role.setdefault("unmapped", []).append(f)  # may hold columns and wall pieces (_wall_fragments)
    if not any(r in by_role for r in ("walls", "rooms")):
        found = ", ".join(f"{n} ({c})" for n, c in sorted(names.items()))
        raise InputError(f"no CAD layer matches the walls or rooms role; layers found: {found}. "
                         "Map them with LAYER_ROLES, e.g. 'MyWalls*=walls;MyDoors*=doors'", source=entities.name)
    issues = [MapIssue("unused_layer_role", f"LAYER_ROLES pattern '{pattern}={role}' matches no layer of the DXF "
                       f"(layers: {', '.join(sorted(names)[:20])})")
              for pattern, role in roles if (pattern, role) not in DEFAULT_LAYER_ROLES
              if not any(fnmatch.fnmatchcase(n.casefold(), pattern.casefold()) for n in names)]
    return by_role, issues


def _drawing_transform(scale, gcps, gcp_crs, crs, issues):
    """(drawing xy → target xy, target CRS): fitted to the control points (their RMS residual in ``issues``), else
    the drawing scaled to metres in ``crs``, which must be projected."""
    if gcps:
        if gcp_crs is None:
            raise InputError("GCP_CRS is needed with ground control points", field="GCP_CRS")
        to_target, rms = fit_gcps(gcps)
        target_crs = parse_crs(gcp_crs, "GCP_CRS")
        issues.append(MapIssue("georeferenced", f"{len(gcps)} control points, RMS residual {rms:.3g} "
                               f"({target_crs.name})"))
        return to_target, target_crs
    if scale is None:
        raise InputError("drawing units unknown ($INSUNITS unset): give UNITS", field="UNITS")
    if crs is None:
        raise InputError("the drawing has no CRS: give ground control points (GCPS) or the CRS of the "
                         "drawing coordinates", field="CRS")
    target_crs = parse_crs(crs, "CRS")
    if not target_crs.is_projected:
        raise InputError(f"CRS {target_crs.name} is geographic: CAD coordinates need a projected CRS, or "
                         "ground control points", field="CRS")
    return (lambda xy: xy * scale), target_crs


def _metric_linework(by_role, to_target, target_crs):
    """(frame, role → metric linework, [(point, text)] labels): the entities in the local metric frame, the
    door swings (arcs on the walls and doors layers) as role ``swings``."""
    swings = [f for r in ("walls", "doors") for f in by_role.get(r, [])
              if "AcDbArc" in str(f.attributes.get("SubClasses"))]  # door swings are arcs
    geoms = {r: [shapely.transform(shapely.force_2d(f.geometry), to_target) for f in fs] for r, fs in by_role.items()}
    geoms["swings"] = [shapely.transform(shapely.force_2d(f.geometry), to_target) for f in swings]
    frame = LocalFrame.for_geometries(target_crs.to_wkt(), [g for gs in geoms.values() for g in gs], what="DXF")
    metric = {r: [frame.geometry_to_metric(g) for g in gs] for r, gs in geoms.items()}
    for role, gs in metric.items():
        if role != "labels":  # linework only: hatches and solids become their outlines, texts are dropped
            metric[role] = [_linework(g) for g in gs if g.geom_type not in ("Point", "MultiPoint")]
    labels = [(g, f.attributes.get("Text")) for g, f in zip(metric.get("labels", []), by_role.get("labels", []))
              if f.attributes.get("Text")]
    return frame, metric, labels


def _linework(geometry):
    """The lines of a CAD geometry: polygons (hatches, solids) give their outline, points are dropped."""
    lines = []
    for part in shapely.get_parts(geometry):
        if part.geom_type in ("GeometryCollection", "MultiPolygon", "MultiLineString"):
            lines.append(_linework(part))
        elif part.geom_type == "Polygon":
            lines.append(shapely.make_valid(part).boundary)
        elif part.geom_type in ("LineString", "LinearRing"):
            lines.append(part)
    return shapely.union_all(lines) if lines else shapely.LineString()


def _union(geoms):
    """Union snapped to a 1 mm grid (CAD lines often overlap almost, which GEOS cannot node exactly)."""
    return shapely.union_all(geoms, grid_size=0.001)


def _closed_outlines(lines):
    """Polygons of the closed room outlines (polygonized so that touching outlines share borders)."""
    polys = shapely.get_parts(shapely.polygonize(shapely.get_parts(_union(lines))))
    return [p for p in polys if p.area > 0.5]


DOOR_RADIUS = (0.5, 1.6)  # m: a swing arc of this radius is a door leaf


def _door_leaf(arc):
    """The quarter disc swept by a door leaf (hinge + swing arc), or None when the arc is no door swing."""
    c = np.asarray(arc.coords)
    if len(c) < 3:
        return None
    a, m, b = c[0], c[len(c) // 2], c[-1]
    # circle through three points of the arc: its centre is the hinge
    d = 2 * (a[0] * (m[1] - b[1]) + m[0] * (b[1] - a[1]) + b[0] * (a[1] - m[1]))
    if abs(d) < 1e-12:
        return None
    ux = ((a @ a) * (m[1] - b[1]) + (m @ m) * (b[1] - a[1]) + (b @ b) * (a[1] - m[1])) / d
    uy = ((a @ a) * (b[0] - m[0]) + (m @ m) * (a[0] - b[0]) + (b @ b) * (m[0] - a[0])) / d
    radius = float(np.hypot(a[0] - ux, a[1] - uy))
    va, vb = a - (ux, uy), b - (ux, uy)
    sweep = np.degrees(np.arccos(np.clip(va @ vb / max(radius ** 2, 1e-12), -1.0, 1.0)))
    if not (DOOR_RADIUS[0] <= radius <= DOOR_RADIUS[1]) or not 60 <= sweep <= 120:
        return None
    return shapely.Polygon([(ux, uy), *c]).buffer(0)


WALL_CORE = 0.4  # m: closed wall outlines thinner than this are solid walls
FACADE_GAP = 5.0  # m: gaps in the walls narrower than this close the floor footprint (doors, windows, entrances)


def _footprint(walls, gap):
    """The floor footprint when the plan has no outline: the walls closed by ``gap`` (dilated by half of it, holes
    filled, eroded back), so the outside does not leak in through doors, windows and entrances narrower than it."""
    grown = walls.buffer(gap / 2, quad_segs=2)
    filled = shapely.union_all([shapely.Polygon(p.exterior) for p in shapely.get_parts(grown)])
    return filled.buffer(-gap / 2, quad_segs=2)


def _box_around(geometry, margin=0.0):
    """The bounding box of ``geometry`` grown by ``margin`` (to clip the floor-wide polygons before an overlay)."""
    x0, y0, x1, y1 = geometry.bounds
    return shapely.box(x0 - margin, y0 - margin, x1 + margin, y1 + margin)


def _grown_seeds(free, radius):
    """The parts of ``free`` eroded by ``radius``, each dilated back by ``radius`` inside ``free``."""
    seeds = [p for p in shapely.get_parts(free.buffer(-radius, quad_segs=4)) if p.area > 0]
    parts = shapely.get_parts(free)
    tree = shapely.STRtree(parts)
    grown = []
    for seed in seeds:
        g = seed.buffer(radius, quad_segs=4)
        near = shapely.union_all(parts[tree.query(g, predicate="intersects")])
        grown.append(g.intersection(near.intersection(_box_around(g))))  # clipped: free is the whole floor
    return grown


FRAGMENT_SIZE = 5.0  # m: connected linework on unmapped layers this small (bounding-box diagonal) touching walls


def _wall_fragments(lines, walls, touch=0.05):
    """The connected pieces of linework on unmapped layers touching the wall lines (within ``touch``), no larger
    than :data:`FRAGMENT_SIZE`: columns and wall pieces drawn on other layers (SIST's ``AUDIT_*``).  Left out, the
    walls stop at a gap there, and a door beside a column opens wider than a door: rooms and corridors merge."""
    if not lines or not walls:
        return []
    pieces = np.asarray([p for g in lines for p in shapely.get_parts(g)])
    blobs = shapely.get_parts(shapely.union_all(shapely.buffer(pieces, touch / 2, quad_segs=1)))
    bounds = shapely.bounds(blobs)
    small = np.hypot(bounds[:, 2] - bounds[:, 0], bounds[:, 3] - bounds[:, 1]) <= FRAGMENT_SIZE
    touching = np.zeros(len(blobs), dtype=bool)
    touching[shapely.STRtree(walls).query(blobs, predicate="dwithin", distance=touch)[0]] = True
    keep = blobs[small & touching]
    if not len(keep):
        return []
    return list(pieces[shapely.STRtree(keep).query(pieces, predicate="intersects")[0]])


def _wall_regions(metric, leaves, wall_margin, min_width, door_width, out):
    """Walkable pieces between the walls, split at the openings narrower than ``door_width`` (then, in what is
    left, at those narrower than ``2 × min_width``: narrow corridors); returns (regions, openings, walls, floor)
    with each opening a polygon joining regions, ``walls`` the obstacle polygons and ``floor`` the floor polygon."""
    # windows and frames on the door layer are obstacles too: a door is the gap they leave in the wall
    fragments = _wall_fragments(metric.get("unmapped", []), metric["walls"])
    if fragments:
        out.issues.append(MapIssue("wall_fragments", f"{len(fragments)} small piece(s) of linework on unmapped layers "
                                   f"(≤ {FRAGMENT_SIZE:g} m, touching the walls: columns, wall ends) taken as walls"))
    lines = _union([*metric["walls"], *metric.get("doors", []), *fragments]).simplify(0.002)
    faces = shapely.get_parts(shapely.polygonize(shapely.get_parts(lines)))
    # the closed faces thinner than WALL_CORE are the solid cores between the two faces of a wall
    cores = faces[shapely.is_empty(shapely.buffer(faces, -WALL_CORE / 2, quad_segs=2))]
    # the union of the buffered segments (GEOS buffers them one by one faster than one noded network of them)
    walls = shapely.union_all([*shapely.buffer(shapely.get_parts(lines), wall_margin, quad_segs=2), *cores])
    barrier = shapely.union_all([walls, *leaves]) if leaves else walls
    outline = None
    if "outline" in metric:
        outline = as_polygon(shapely.polygonize(shapely.get_parts(_union(metric["outline"]))))
        if outline is None:
            out.issues.append(MapIssue("outline_not_closed", "the outline layer has no closed polyline; the "
                                       "footprint of the walls is used"))
    if outline is None:
        outline = _footprint(walls, FACADE_GAP)
    free = outline.difference(barrier).simplify(0.01)
    regions = []
    for radius in sorted({door_width / 2, min_width}, reverse=True):
        rest = free.difference(shapely.union_all(regions)) if regions else free
        grown = _grown_seeds(rest, radius)
        tree = shapely.STRtree(grown)
        for i, g in enumerate(grown):  # what two grown seeds share is the opening between them, not a room
            others = [grown[j] for j in tree.query(g, predicate="intersects").tolist() if j != i]
            piece = g.difference(shapely.union_all(others)) if others else g
            regions.extend(p for p in shapely.get_parts(piece) if p.area >= 2.0)
    if not regions:
        return regions, [], walls, outline
    rest = free.difference(shapely.union_all(regions).buffer(0.01))
    rest = rest.buffer(-0.005).buffer(0.005)  # drop the slivers along the regions
    # each leftover piece grown back over the 1 cm seam: one region around it → part of it (corners, alcoves),
    # more → the neck of an opening between them, none → a wall core or a sliver outside
    pieces = [p.buffer(0.02, quad_segs=2).intersection(free.intersection(_box_around(p, 0.05)))
              for p in shapely.get_parts(rest) if p.area >= 0.05]
    tree = shapely.STRtree(regions)
    extra, necks = {}, []
    for piece in pieces:
        near = tree.query(piece, predicate="intersects").tolist()
        if len(near) == 1:
            extra.setdefault(near[0], []).append(piece)
        elif near:
            necks.append(piece)
    for i, more in extra.items():
        regions[i] = as_polygon(shapely.union_all([regions[i], *more]), min_area=1e-4)
    return regions, necks, walls, outline


CORRIDOR_WIDTH = 4.0  # m: a long scene no wider than this is a corridor


def _region_kind(region, stairs, lifts):
    if lifts is not None and region.intersection(lifts).length > 1.0 and region.area < 20:
        return "elevator"
    if stairs is not None and region.intersection(stairs).length > 2.0:
        return "stairs"
    rect = region.minimum_rotated_rectangle
    sides = np.hypot(*np.diff(np.asarray(rect.exterior.coords)[:3], axis=0).T)
    if len(sides) == 2 and min(sides) > 0 and max(sides) / min(sides) >= 3 and min(sides) < 5:
        return "corridor"
    # bent or branching corridors: narrow (widest inscribed circle) and long for that width
    width = 2 * shapely.maximum_inscribed_circle(region, 0.05).length
    if 0 < width <= CORRIDOR_WIDTH and region.area >= 4 * width ** 2:
        return "corridor"
    return "hall" if region.area > 300 else "room"


def _door_portals(out, openings, level):
    """A portal in each opening (a narrow neck of free space between scenes) that two or more scenes reach; each of
    those scenes is extended over its side of the neck (the piece of the neck nearer to it than the portal, in one
    piece with the portal), so that the portal lies inside them."""
    if not openings or not out.scenes:
        return
    tree = shapely.STRtree([s.geometry for s in out.scenes])
    dropped = 0
    for k, opening in enumerate(openings):
        centre = opening.centroid if opening.covers(opening.centroid) else opening.representative_point()
        shares = {}
        for i in np.sort(tree.query(opening, predicate="intersects")).tolist():
            region = out.scenes[i].geometry
            reach = centre.distance(region) + 0.01
            near = opening.intersection(region.intersection(_box_around(opening, reach + 0.05)).buffer(reach))
            part = next((p for p in shapely.get_parts(near) if p.distance(centre) < 1e-6), None)
            if part is not None and part.intersects(region):  # not a piece reached through a wall
                shares[i] = part
        if len(shares) < 2:
            dropped += 1
            continue
        for i, share in shares.items():
            out.scenes[i].geometry = as_polygon(shapely.union_all([out.scenes[i].geometry, share]), min_area=1e-4)
        rect = np.asarray(opening.minimum_rotated_rectangle.exterior.coords)
        width = float(np.hypot(*np.diff(rect, axis=0).T).max())
        out.portals.append(Portal(f"d{k}@{level:g}", "door", float(level), Point(centre.coords[0]),
                                  [out.scenes[i].scene_id for i in shares], width, "dxf opening"))
    if dropped:
        out.issues.append(MapIssue("opening_one_side", f"{dropped} narrow piece(s) of free space reach fewer than "
                                   "two scenes (wall cores, recesses): not portals"))


MIN_ENTRANCE = 0.6  # m: narrower gaps in the facade are not passable


def _entrance_portals(out, floor, walls, level, wanted=True):
    """A ``building_entrance`` portal on each stretch of the floor's edge that is no wall (a gap in the facade
    between MIN_ENTRANCE and FACADE_GAP wide), at its middle, in the one scene that reaches it; unless
    ``wanted`` is false: then the gaps are only counted (``facade_gaps`` issue)."""
    found = 0
    clearance = 0.03  # m: off the walls, so that the floor's edge along a wall is no gap
    gaps = shapely.line_merge(floor.boundary.difference(walls.buffer(clearance, quad_segs=2)))
    scenes = out.scenes
    tree = shapely.STRtree([s.geometry for s in scenes])
    for k, gap in enumerate(p for p in shapely.get_parts(gaps) if p.length + 2 * clearance >= MIN_ENTRANCE):
        middle = gap.interpolate(0.5, normalized=True)
        near = tree.query(middle, predicate="dwithin", distance=0.05).tolist()
        if len(near) != 1:  # reached by no scene (a recess outside) or by several (no single room behind it)
            continue
        found += 1
        if not wanted:
            continue
        region = scenes[near[0]].geometry
        point = shapely.ops.nearest_points(region, middle)[0]
        out.portals.append(Portal(f"e{k}@{level:g}", "building_entrance", float(level), Point(point.coords[0]),
                                  [scenes[near[0]].scene_id], float(gap.length + 2 * clearance),
                                  "dxf facade gap"))
    if found and not wanted:
        out.issues.append(MapIssue("facade_gaps", f"{found} gap(s) in the facade on level {level:g} are not building "
                                   "entrances (not the ground level 0; ENTRANCES=yes makes them entrances)"))
