"""Floor-plan polygons with a type field → scenes and portals (GeoJSON, GeoPackage, IMDF ``unit`` +
``opening``).

Each feature's type value is mapped to a role with :func:`role_of`: a scene
kind (room, corridor, hall, stairs, elevator, open_area), ``door`` /
``building_entrance`` (polygons or lines → a portal at their centre joining
the scenes they touch), ``obstacle`` (walls, facades, furniture: cut out of
the scenes and kept to check that no edge crosses them) or ``ignore``.  The
defaults (:data:`DEFAULT_ROLES`) cope with hand-typed labels (``Stairscase``,
``Wa``, ``Furnitures``, IMDF ``restroom.male``...); unknown values and
features without geometry are reported, never silently dropped.

A layer where a few polygons with no role (floor outlines) hold all the others, which carry no role either, is a
floor outline and its shops (the Microsoft indoor competition's ``geojson_map.json``): :func:`floor_outline`
recognises it by content, the outlines become walkable halls and the held polygons obstacles, on the storey the
outline's own ``name`` / ``floor_num`` gives (the trace reader's rule, :func:`~pednav.core.traces.msilc.floor_level`).
"""

import re
from dataclasses import dataclass, field

import numpy as np
import shapely

from ..crs import LocalFrame
from ..errors import InputError
from ..levels import storey_level
from ..progress import no_progress
from ..traces.msilc import floor_level
from .scenes import (
    OPEN_KINDS,
    MapIssue,
    Portal,
    Scene,
    SceneSet,
    connect_open_scenes,
    cut_obstacles,
    glue_portals,
    repair_polygon,
)

#: normalised type value → role; values are lower-cased, and an IMDF sub-category (``restroom.male``)
#: falls back to its main category
DEFAULT_ROLES = {
    "room": "room", "rooms": "room", "office": "room", "classroom": "room", "auditorium": "room",
    "laboratory": "room", "lab": "room", "restroom": "room", "toilet": "room", "toilets": "room", "kitchen": "room",
    "storage": "room", "meeting": "room", "administration": "room", "library": "room", "shop": "room",
    "wardrobe": "room", "security": "room", "foodservice": "room", "unit": "room", "retail": "room",
    "corridor": "corridor", "corridors": "corridor", "hallway": "corridor", "walkway": "corridor",
    "hall": "hall", "lobby": "hall", "foyer": "hall", "gallery": "hall", "atrium": "hall",
    "balcony": "open_area", "terrace": "open_area", "opensky": "open_area", "open_area": "open_area",
    "stairs": "stairs", "stair": "stairs", "staircase": "stairs", "stairscase": "stairs", "stairway": "stairs",
    "stairwell": "stairs", "steps": "stairs", "escalator": "stairs", "ramp": "corridor",
    "lift": "elevator", "elevator": "elevator", "elevators": "elevator",
    "door": "door", "doors": "door", "d": "door", "opening": "door", "pedestrian": "door", "automobile": "door",
    "b_door": "door", "entrance": "building_entrance", "building_door": "building_entrance",
    "wall": "obstacle", "walls": "obstacle", "wa": "obstacle", "fassade": "obstacle", "facade": "obstacle",
    "column": "obstacle", "pillar": "obstacle", "furniture": "obstacle", "furnitures": "obstacle",
    "structure": "obstacle", "nonpublic": "ignore", "nans": "ignore", "nan": "ignore", "none": "ignore",
}
ROLES = ("room", "corridor", "hall", "open_area", "stairs", "elevator", "door", "building_entrance", "obstacle",
         "ignore")
DOOR_REACH = 0.10  # m: a door polygon/line opens onto the scenes this close to it


def parse_role_map(text):
    """``'Value=role;Other=role'`` → {normalised value: role}; bad pairs raise ``InputError``."""
    out = {}
    for part in (text or "").split(";"):
        if not part.strip():
            continue
        if "=" not in part:
            raise InputError(f"role mapping '{part.strip()}' must look like value=role", field="ROLE_MAP")
        value, role = (x.strip() for x in part.split("=", 1))
        if role not in ROLES:
            raise InputError(f"role '{role}' for '{value}' is not one of {', '.join(ROLES)}", field="ROLE_MAP")
        out[_normalise(value)] = role
    return out


def _normalise(value):
    return re.sub(r"\s+", "_", str(value).strip().lower())


#: The ROLE_MAP key of every value not mapped otherwise, and of no value (e.g. ``floor=hall;*=obstacle``).
OTHER_VALUES = "*"


def role_of(value, roles):
    """The role of a type value (None when unknown; the ``*`` entry's role when given)."""
    if value is None:
        return roles.get(OTHER_VALUES)
    key = _normalise(value)
    if key in roles:
        return roles[key]
    return roles.get(key.split(".")[0], roles.get(OTHER_VALUES))


def scenes_from_plan(units, type_field, roles=None, level=None, level_field=None, level_map=None,
                     openings=None, progress=None):
    """Scenes and portals of a floor plan.

    ``units``: FeatureSet of typed polygons (and door polygons/lines);
    ``type_field``: the field holding the type; ``roles``: overrides of
    :data:`DEFAULT_ROLES`; ``level`` (number) or ``level_field`` (per feature,
    numeric or an id looked up in ``level_map``); ``openings``: optional
    FeatureSet of door lines/polygons (IMDF ``opening``), same level rules."""
    progress = progress or no_progress
    table = dict(DEFAULT_ROLES, **(roles or {}))
    layers = [fs for fs in (units, openings) if fs is not None]
    for fs in layers:
        if not len(fs):
            raise InputError("layer has no feature", source=fs.name)
    frame = LocalFrame.for_geometries(units.crs, [f.geometry for fs in layers for f in fs],
                                      what=f"layer '{units.name}'")
    outline = None if roles else floor_outline(units, type_field, frame, (level, level_field, level_map))
    if outline is not None and level is None and level_field is None:
        level = outline.level
    _check_plan_layers(units, type_field, level, level_field, outline)
    out = SceneSet(frame)
    if outline is not None:
        out.notes.append(outline.message(units.name, level))
    tally = _PlanTally()
    doors, obstacles = [], {}
    for fs, forced in ((units, None), (openings, "door")):
        for f in fs or []:
            recognised = outline.roles.get(f.fid) if outline is not None and fs is units else None
            _plan_feature(out, f, fs.name, forced, type_field, table, (level, level_field, level_map), tally,
                          doors, obstacles, recognised)
    progress(0.4, "obstacles and doors")
    values_seen = {_normalise(f.attributes.get(type_field)) for f in units if f.attributes.get(type_field) is not None}
    _report_plan_tally(out, tally, roles, values_seen, type_field)
    if not out.scenes:
        raise InputError(f"no walkable polygon: no value of '{type_field}' maps to a scene role "
                         f"(values seen: {', '.join(sorted(tally.unknown)) or 'none'})", source=units.name)
    cut_obstacles(out, obstacles)
    _add_doors(out, doors)
    progress(0.7, "openings between touching scenes")
    # walls drawn as polygons: scenes touching with no wall between them are open to each other
    open_kinds = OPEN_KINDS + ("room",) if obstacles else OPEN_KINDS
    connect_open_scenes(out, prefix=f"c{min(min(s.levels) for s in out.scenes):g}_", open_kinds=open_kinds)
    glue_portals(out)
    out.report_portal_counts()
    progress(1.0, f"{len(out.scenes)} scenes, {len(out.portals)} portals")
    return out


def _check_plan_layers(units, type_field, level, level_field, outline):
    """Errors for a missing type field (unless the layer is a floor outline and its shops), or neither LEVEL nor
    LEVEL_FIELD (nor a floor outline naming its storey)."""
    if outline is None and not any(type_field in f.attributes for f in units):
        raise InputError(f"no field '{type_field}'; fields: {', '.join(units.features[0].attributes)}",
                         source=units.name, field=type_field)
    if level is None and level_field is None:
        hint = " (its floor outline names no storey: no floor_num, no name like F1 / B1)" if outline else ""
        raise InputError(f"give LEVEL (one level for the whole plan) or LEVEL_FIELD{hint}", source=units.name)


#: a polygon holds another when this share of the other's area lies inside it: shops are drawn up to the floor's
#: outline or a little over it (on the Microsoft site1 F1 map 38 of the 172 shops cross it, by 3.3 % of their
#: area at most)
HOLD_SHARE = 0.9
#: the roles a floor outline may carry already (else it has none and becomes a hall)
OUTLINE_ROLES = ("hall", "corridor", "open_area")
#: the fields of an outline that name its storey (:func:`~pednav.core.traces.msilc.floor_level`: F1 → 0, B1 → -1)
#: and that number it (floor_num 1 → F1 → 0, -1 → B1 → -1), matched in any case
FLOOR_NAME_FIELDS = ("name", "floor_name", "floorname", "floor")
FLOOR_NUMBER_FIELDS = ("floor_num", "floor_number", "floornum")


@dataclass
class FloorOutline:
    """A plan layer recognised as floor outline(s) holding polygons that carry no role (shops): ``roles`` maps
    the feature ids to "hall" (the outlines) or "obstacle" (the held polygons: not walkable, no door known) or
    "ignore" (role-less polygons in no outline); ``level``: the storey the outlines name (None when they name
    none), ``level_from`` says how."""

    roles: dict
    outlines: tuple
    held: int
    outside: int
    level: float = None
    level_from: str = ""

    def message(self, layer, level):
        """The log line saying what was recognised, how many of each, and how to override it."""
        where = f"level {level:g} ({self.level_from})" if self.level is not None and level == self.level else \
            ("its level from LEVEL / LEVEL_FIELD" if level is not None else "per-feature levels")
        outside = f"; {self.outside} polygon(s) outside every outline and without a role skipped" \
            if self.outside else ""
        return (f"{layer}: recognised a floor outline and its shops: {len(self.outlines)} outline polygon(s) "
                f"(feature {', '.join(map(str, self.outlines[:5]))}) holding {self.held} polygon(s) with no role: "
                f"the outline is a walkable hall, the {self.held} held polygons obstacles (not walkable, no doors "
                f"known){outside}; {where}. Override with ROLE_MAP (e.g. floor=hall;*=obstacle) and LEVEL")


def outline_storey(attributes):
    """(level, how) that a floor outline's own fields give: a floor name (``name`` F1 / B1 / 1F / L2...) by
    the Microsoft trace reader's rule, else a floor number (``floor_num`` 1 → F1, -1 → B1); (None, "")."""
    fields = {str(k).lower(): v for k, v in attributes.items() if v not in (None, "")}
    for key in FLOOR_NAME_FIELDS:
        if key in fields and np.isfinite(floor_level(fields[key])):
            return floor_level(fields[key]), f"its {key} '{fields[key]}'"
    for key in FLOOR_NUMBER_FIELDS:
        try:
            n = float(fields.get(key))
        except (TypeError, ValueError):
            continue
        if n == int(n) and n != 0 and abs(n) < 1000:
            return floor_level(f"F{n:.0f}" if n > 0 else f"B{-n:.0f}"), f"its {key} {n:g}"
    return None, ""


def floor_outline(units, type_field, frame, level_rule=(None, None, None)):
    """The :class:`FloorOutline` of a plan layer, or None when it is not one: some polygons (outlines) that no
    other polygon holds hold (by :data:`HOLD_SHARE` of their area) all the others with a role-less value of
    ``type_field`` (a missing field included), no polygon but the outlines carries a role, and the held ones
    outnumber those outside every outline.  Polygons on different levels (``level_rule``) are apart."""
    polys = [f for f in units if f.geometry is not None and f.geometry.geom_type in ("Polygon", "MultiPolygon")
             and not f.geometry.is_empty]
    if len(polys) < 3:
        return None
    roles = [role_of(f.attributes.get(type_field), DEFAULT_ROLES) if f.attributes.get(type_field) is not None
             else None for f in polys]
    if any(r not in (None,) + OUTLINE_ROLES for r in roles):
        return None
    levels = np.array([_level_of(f, *level_rule, units.name) if level_rule[1] else 0.0 for f in polys])
    geoms = shapely.make_valid(np.array([frame.geometry_to_metric(shapely.force_2d(f.geometry)) for f in polys]))
    area = shapely.area(geoms)
    i, j = shapely.STRtree(geoms).query(geoms, predicate="intersects")
    pair = (i != j) & (levels[i] == levels[j]) & (area[i] > area[j]) & (area[j] > 0)
    i, j = i[pair], j[pair]
    holds = shapely.area(shapely.intersection(geoms[i], geoms[j])) >= HOLD_SHARE * area[j]
    held_by = {}
    for a, b in zip(i[holds], j[holds]):
        held_by.setdefault(int(b), []).append(int(a))
    outlines = sorted({a for b, owners in held_by.items() for a in owners if a not in held_by})
    held = sorted(b for b, owners in held_by.items() if any(a in outlines for a in owners))
    if not outlines or any(roles[k] is not None for k in range(len(polys)) if k not in outlines):
        return None
    outside = [k for k in range(len(polys)) if k not in outlines and k not in held_by]
    if len(held) <= max(len(outlines), len(outside)):
        return None
    storeys = {outline_storey(polys[k].attributes) for k in outlines}
    by_level = {}
    for lv, how in storeys:
        by_level.setdefault(lv, how)
    level, how = next(iter(by_level.items())) if len(by_level) == 1 else (None, "")
    if len(by_level) > 1 and None not in by_level and not level_rule[1]:
        raise InputError(f"its floor outlines name {len(by_level)} storeys ({', '.join(by_level.values())}): "
                         "one floor per layer, or give LEVEL_FIELD", source=units.name)
    out_roles = {polys[k].fid: (roles[k] or "hall") for k in outlines}
    out_roles.update({polys[k].fid: "obstacle" for k in held})
    out_roles.update({polys[k].fid: "ignore" for k in outside})
    return FloorOutline(out_roles, tuple(polys[k].fid for k in outlines), len(held), len(outside), level, how)


def layer_storey(units, names, type_field):
    """(level, how) of a plan layer given without LEVEL / LEVEL_FIELD: the storey its file or layer name (the
    first of ``names`` that names one) gives (:func:`~pednav.core.levels.storey_level`), else that its floor
    outline's fields give (:func:`outline_storey`); InputError when neither names one."""
    names = (names,) if isinstance(names, str) else tuple(names)
    name = names[0]
    level = next((lv for lv in map(storey_level, names) if lv is not None), None)
    if level is not None:
        return level, "from its name"
    if len(units):
        frame = LocalFrame.for_geometries(units.crs, [f.geometry for f in units], what=f"layer '{name}'")
        outline = floor_outline(units, type_field, frame)
        if outline is not None and outline.level is not None:
            return outline.level, f"from its floor outline's {outline.level_from[4:]}"
    raise InputError(f"layer '{name}' names no storey (EG, 1OG, UG, F1, B1...) and holds no floor outline naming "
                     "one (floor_num, name F1 / B1): give LEVEL or LEVEL_FIELD", field="INPUT")


@dataclass
class _PlanTally:
    """What a plan's features left out: values with no role (value → count), features with no geometry."""

    unknown: dict = field(default_factory=dict)
    no_geometry: int = 0


def _plan_feature(out, f, layer, forced, type_field, table, level_rule, tally, doors, obstacles, recognised=None):
    """One feature of a plan layer (``forced``: "door" on the openings layer; ``recognised``: its role in a
    :class:`FloorOutline`): a scene, a door (to ``doors``), an obstacle (to ``obstacles`` by level), or counted in
    ``tally``; ``level_rule``: (level, field, map)."""
    ref = f"{layer} feature {f.fid}"
    value = f.attributes.get(type_field) if forced is None else f.attributes.get(type_field, "door")
    role = forced or recognised or role_of(value, table)
    if role == "door" and forced and role_of(value, table) == "building_entrance":
        role = "building_entrance"
    if f.geometry is None or f.geometry.is_empty:
        tally.no_geometry += 1
        return
    if role is None:
        tally.unknown[str(value)] = tally.unknown.get(str(value), 0) + 1
        return
    if role == "ignore":
        return
    lv = _level_of(f, *level_rule, layer)
    geom = out.frame.geometry_to_metric(shapely.force_2d(f.geometry))
    if role in ("door", "building_entrance"):
        doors.append((f"{'d' if forced is None else 'o'}{f.fid}@{lv:g}", ref, role, lv, geom))
        return
    geom = repair_polygon(geom, ref, out.issues)
    if geom is None:
        return
    if role == "obstacle":
        obstacles.setdefault(lv, []).append(geom)
        return
    name = f.attributes.get("name")
    if isinstance(name, dict):
        name = name.get("en") or next(iter(name.values()), None)
    obs = ("stairs",) if role == "stairs" else ()
    out.scenes.append(Scene(f"u{f.fid}@{lv:g}" if forced is None else f"o{f.fid}@{lv:g}", role,
                            frozenset({lv}), True, geom, None if name is None else str(name), ref, None, obs))


def _report_plan_tally(out, tally, roles, values_seen, type_field):
    """Issues for the features without geometry, the ROLE_MAP entries matching no feature and the values with
    no role."""
    if tally.no_geometry:
        out.issues.append(MapIssue("no_geometry", f"{tally.no_geometry} feature(s) without geometry skipped"))
    for value in sorted(set(roles or {}) - values_seen - {v.split(".")[0] for v in values_seen} - {OTHER_VALUES}):
        out.issues.append(MapIssue("unused_role", f"ROLE_MAP entry '{value}' matches no feature's {type_field} "
                                   f"(values: {', '.join(sorted(values_seen)[:20]) or 'none'})"))
    for value, n in sorted(tally.unknown.items()):
        out.issues.append(MapIssue("unknown_type", f"{n} feature(s) with {type_field}='{value}' have no role "
                                   "(skipped; map it with ROLE_MAP)"))


def _level_of(f, level, level_field, level_map, name):
    if level_field is None:
        return float(level)
    value = f.attributes.get(level_field)
    if level_map is not None and value in level_map:
        return float(level_map[value])
    try:
        v = float(value)
    except (TypeError, ValueError):
        if level is not None:
            return float(level)
        raise InputError(f"level value '{value}' is neither a number nor a known level id", source=name,
                         feature=f.fid, field=level_field) from None
    if not np.isfinite(v):
        raise InputError("level is not a finite number", source=name, feature=f.fid, field=level_field)
    return v


def _add_doors(out, doors):
    scenes = out.scenes
    tree = shapely.STRtree([s.geometry for s in scenes])
    for pid, ref, role, lv, geom in doors:
        if geom.geom_type in ("Polygon", "MultiPolygon"):
            centre = geom.centroid if geom.covers(geom.centroid) else geom.representative_point()
            rect = np.asarray(geom.minimum_rotated_rectangle.exterior.coords)
            sides = np.hypot(*np.diff(rect, axis=0).T)
            width = float(sides.max()) if len(sides) else None
        else:
            centre = geom.interpolate(0.5, normalized=True)
            width = float(geom.length) or None
        near = [int(i) for i in np.sort(tree.query(geom, predicate="dwithin", distance=DOOR_REACH))
                if scenes[int(i)].on_level(lv)]
        if not near:
            out.issues.append(MapIssue("portal_without_scene", f"door at level {lv:g} touches no scene", ref))
            continue
        out.portals.append(Portal(pid, "building_entrance" if role == "building_entrance" else "door",
                                  lv, centre, [scenes[i].scene_id for i in near], width, ref))
