"""pednav:importosm – scenes and portals from an OpenStreetMap file (indoor + outdoor)."""

import math

from qgis.core import QgsProcessingParameterBoolean, QgsProcessingParameterFile, QgsProcessingParameterString

from ...core.errors import InputError
from ...core.maps.osm import WAY_WIDTHS, read_osm, scenes_from_osm
from ..base import PedNavAlgorithm, progress_callback
from ._maps_io import add_scene_outputs, write_scene_outputs


def parse_levels_param(text):
    """'0;1;2' → [0.0, 1.0, 2.0] (None when empty)."""
    parts = [p.strip() for p in (text or "").replace(",", ";").split(";") if p.strip()]
    try:
        levels = [float(p) for p in parts]
    except ValueError:
        levels = [math.nan]
    if not all(math.isfinite(v) for v in levels):
        raise InputError(f"LEVELS '{text}' must be finite numbers separated by ';' (e.g. 0;1)", field="LEVELS")
    return levels or None


def parse_widths_param(text):
    """'footway=2.5;steps=3' → {'footway': 2.5, 'steps': 3.0}."""
    out = {}
    for part in (text or "").split(";"):
        if not part.strip():
            continue
        key, _, value = part.partition("=")
        try:
            out[key.strip()] = float(value)
        except ValueError:
            raise InputError(f"WIDTHS entry '{part.strip()}' must look like type=metres", field="WIDTHS") from None
        if key.strip() not in WAY_WIDTHS or not out[key.strip()] > 0:
            raise InputError(f"WIDTHS entry '{part.strip()}': type must be one of {', '.join(WAY_WIDTHS)} and the "
                             "width > 0", field="WIDTHS")
    return out


class ImportOsm(PedNavAlgorithm):
    INPUT = "INPUT"
    LEVELS = "LEVELS"
    WIDTHS = "WIDTHS"
    INFER_OPENINGS = "INFER_OPENINGS"

    ALG_ID = "importosm"
    DISPLAY_NAME = "Import OSM (scenes and portals)"
    GROUP = "Maps"
    GROUP_ID = "maps"
    TAGS = ("osm", "openstreetmap", "indoor", "simple indoor tagging", "footway", "scene", "portal")
    DOES = ("Turns an OpenStreetMap file (indoor and outdoor) into decision scenes (walkable polygons) and portals "
            "(doors, openings, way ends), the map a navigation graph is built from.")
    GIVE = (
        "OSM file: .osm or .pbf, read by GDAL's OSM driver with PedNav's own osmconf.ini (indoor keys as fields, "
        "indoor areas as polygons).",
        "Levels to keep (optional): e.g. 0;1.",
        "Default way widths (optional): overrides of the default widths, e.g. footway=2.5;steps=3.",
        "Infer openings (on by default): a room with no door at all gets an inferred door (source=inferred) at "
        "the middle of the longest side (at least 0.8 m) it shares with each corridor or area of its level; their "
        "count is reported. Off keeps doorless rooms unreachable (reported as few_portals).",
    )
    GET = (
        "Scenes: scene_id, kind, level, indoor, name, source, width, obstacles, portal_count, conveying (up/down "
        "for escalators, az=<azimuth> for moving walkways).",
        "Portals: portal_id, kind, level, scenes, width, source, obstacles, stairs_end.",
        "Both in the project CRS. Repaired polygons, scenes with at most one portal and anything not modelled are "
        "reported.",
    )
    NOTES = (
        "Indoor maps use Simple Indoor Tagging: indoor=room|corridor|area polygons, door=* and entrance=* nodes, "
        "level and repeat_on (e.g. 0;1 or -1--2), stairs=yes, highway=elevator, indoor=wall and barrier=*.",
        "Outdoor: highway=footway|path|pedestrian|steps|crossing|living_street ways, pedestrian areas "
        "(highway=pedestrian + area=yes, place=square); default widths footway 2 m, sidewalk 2 m, crossing 3 m, "
        "path 1.5 m, pedestrian 4 m, steps 2 m, living_street 5 m (or the way's width tag).",
        "Escalators and moving walkways (conveying=forward|backward) give one-way edges: routes never ride them "
        "against their motion.",
    )
    METHOD = (
        "Indoor: indoor=room|corridor|area polygons are scenes (stairs=yes → stairs, highway=elevator → elevator; "
        "those keep all their levels, the others get one scene per level of level + repeat_on); door=* and "
        "entrance=* nodes are portals joining the scenes whose outline passes within 0.3 m; touching "
        "corridors/areas/stairs are joined by corridor ends. A flight between two levels (highway=steps, or "
        "stairs=yes area; escalators: + conveying) opens at its bottom end on the lower level and its top end on "
        "the upper one only: the way's direction with incline=up|down says which end is the bottom, else the end "
        "touching scenes of the lower level. indoor=wall and barrier=* lines (0.1 m thick) and wall areas "
        "(pillars) are cut out of the room/corridor/area scenes of their level, with a gap at each door. "
        "Outdoor: ways (footway=sidewalk → sidewalk, footway=crossing → crossing) are buffered by their width, "
        "minus building footprints; pedestrian areas are squares; way ends and shared nodes are portals (footway "
        "ends, junctions, crossings, stairs ends with top/bottom from incline, building entrances). Kerbs, "
        "surfaces and inclines become obstacles the mobility profiles use."
    )

    def initAlgorithm(self, config=None):
        self.addParameter(QgsProcessingParameterFile(self.INPUT, self.tr("OSM file (.osm / .pbf)")))
        self.addParameter(QgsProcessingParameterString(self.LEVELS, self.tr("Levels to keep (e.g. 0;1; empty = all)"),
                                                       optional=True))
        self.addParameter(QgsProcessingParameterString(
            self.WIDTHS, self.tr("Default way widths (e.g. footway=2.5;steps=3; empty = PedNav defaults)"),
            optional=True))
        self.addParameter(QgsProcessingParameterBoolean(
            self.INFER_OPENINGS, self.tr("Infer openings of rooms mapped with no door"), defaultValue=True))
        add_scene_outputs(self)

    def process(self, parameters, context, feedback):
        path = self.parameterAsFile(parameters, self.INPUT, context)
        if not path:
            raise InputError("no OSM file given (parameter INPUT)")
        if not path.lower().endswith((".osm", ".pbf", ".osm.xml")):
            raise InputError("expected an .osm or .pbf file", source=path)
        levels = parse_levels_param(self.parameterAsString(parameters, self.LEVELS, context))
        widths = parse_widths_param(self.parameterAsString(parameters, self.WIDTHS, context))
        feedback.pushInfo(f"reading {path} with GDAL (PedNav osmconf.ini)")
        infer = self.parameterAsBoolean(parameters, self.INFER_OPENINGS, context)
        scene_set = scenes_from_osm(read_osm(path), levels, widths, progress_callback(feedback, 0, 90), infer)
        inferred = sum(p.source == "inferred" for p in scene_set.portals)
        feedback.pushInfo(f"{len(scene_set.scenes)} scenes, {len(scene_set.portals)} portals "
                          f"({inferred} inferred room opening(s){'' if infer else ': inference off'})")
        return write_scene_outputs(self, parameters, context, scene_set, feedback)
