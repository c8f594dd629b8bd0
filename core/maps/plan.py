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
"""

import re
from dataclasses import dataclass, field

import numpy as np
import shapely

from ..crs import LocalFrame
from ..errors import InputError
from ..progress import no_progress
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
    _check_plan_layers(layers, units, type_field, level, level_field)
    frame = LocalFrame.for_geometries(units.crs, [f.geometry for fs in layers for f in fs],
                                      what=f"layer '{units.name}'")
    out = SceneSet(frame)
    tally = _PlanTally()
    doors, obstacles = [], {}
    for fs, forced in ((units, None), (openings, "door")):
        for f in fs or []:
            _plan_feature(out, f, fs.name, forced, type_field, table, (level, level_field, level_map), tally,
                          doors, obstacles)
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


def _check_plan_layers(layers, units, type_field, level, level_field):
    """Errors for an empty layer, a missing type field, or neither LEVEL nor LEVEL_FIELD."""
    for fs in layers:
        if not len(fs):
            raise InputError("layer has no feature", source=fs.name)
    if type_field not in units.features[0].attributes:
        raise InputError(f"no field '{type_field}'; fields: {', '.join(units.features[0].attributes)}",
                         source=units.name, field=type_field)
    if level is None and level_field is None:
        raise InputError("give LEVEL (one level for the whole plan) or LEVEL_FIELD", source=units.name)


@dataclass
class _PlanTally:
    """What a plan's features left out: values with no role (value → count), features with no geometry."""

    unknown: dict = field(default_factory=dict)
    no_geometry: int = 0


def _plan_feature(out, f, layer, forced, type_field, table, level_rule, tally, doors, obstacles):
    """One feature of a plan layer (``forced``: "door" on the openings layer): a scene, a door (to ``doors``), an
    obstacle (to ``obstacles`` by level), or counted in ``tally``; ``level_rule``: (level, field, map)."""
    ref = f"{layer} feature {f.fid}"
    value = f.attributes.get(type_field) if forced is None else f.attributes.get(type_field, "door")
    role = forced or role_of(value, table)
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
