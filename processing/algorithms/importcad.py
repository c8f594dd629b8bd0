"""pednav:importcad – scenes and portals from a CAD (DXF) floor plan."""

from qgis.core import (
    QgsProcessingParameterCrs,
    QgsProcessingParameterDefinition,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFile,
    QgsProcessingParameterNumber,
    QgsProcessingParameterString,
)

from ...core.errors import InputError
from ...core.maps.cad import UNIT_NAMES, parse_gcps, parse_layer_roles, read_cad, scenes_from_cad
from ..base import PedNavAlgorithm, crs_to_wkt, progress_callback
from ._maps_io import add_scene_outputs, write_scene_outputs

UNITS = ("auto", *UNIT_NAMES)
#: ENTRANCES choices → the ``entrances`` argument of scenes_from_cad
ENTRANCE_CHOICES = {"on the ground level (0) only": None, "yes": True, "no": False}


class ImportCad(PedNavAlgorithm):
    INPUT = "INPUT"
    LAYER_ROLES = "LAYER_ROLES"
    UNITS = "UNITS"
    LEVEL = "LEVEL"
    GCPS = "GCPS"
    GCP_CRS = "GCP_CRS"
    CRS = "CRS"
    DOOR_WIDTH = "DOOR_WIDTH"
    ENTRANCES = "ENTRANCES"

    ALG_ID = "importcad"
    DISPLAY_NAME = "Import CAD plan (scenes and portals)"
    GROUP = "Maps"
    GROUP_ID = "maps"
    TAGS = ("cad", "dxf", "autocad", "floor plan", "georeference", "scene", "portal")
    DOES = ("Turns a DXF floor plan into decision scenes (walkable polygons) and portals (doors, openings), the "
            "map a navigation graph is built from.")
    GIVE = (
        "DXF file: read by GDAL (entities with their CAD layer; blocks exploded; text as UTF-8), its $INSUNITS "
        "header by ezdxf.",
        "Layer roles: CAD layer name patterns (glob, case-insensitive, first match wins) → walls, doors, stairs, "
        "elevators, outline, rooms, labels, ignore. Yours come first, e.g. 'MUR*=walls;PORTE*=doors'; defaults: "
        "*STRS* / *STAIR* / 楼梯 → stairs, *EVTR* / *ELEV* / *LIFT* / 电梯 → elevators, *DOOR* / 门 → doors, "
        "*WALL* / *GLAZ* / 墙 → walls, *OUTLINE* / *Contour* / *FACADE* → outline, *ZONE* / *ROOM* / *SPACE* / "
        "*AREA* → rooms, *Text* → labels (AIA A-WALL, A-DOOR, A-FLOR-STRS, A-EVTR match). When no layer matches "
        "walls or rooms the error lists the layers found.",
        "Drawing units: auto ($INSUNITS) or mm, cm, m, in, ft. Level: the level of the plan.",
        "Ground control points 'x,y>X,Y;...' (drawing coordinates > coordinates in the control points' CRS; 2 "
        "points: similarity, 3 or more: affine, least squares, RMS reported); without them, CRS of the drawing: "
        "the projected CRS of the drawing coordinates once scaled to metres (default: the project CRS).",
        "Door width (advanced, m, default 2): the widest wall gap that still separates two scenes.",
        "Facade gaps are building entrances: by default on level 0 only; on other levels they are counted and "
        "reported.",
    )
    GET = ("Scenes and Portals (the same schema as Import OSM), in the project CRS.",)
    NOTES = (
        "Closed room outlines become scenes directly; otherwise the walkable space is cut out of the floor "
        "outline or the walls (see Method).",
        "Short linework on unmapped layers touching the walls (columns, wall pieces; ≤ 5 m) is taken as walls.",
    )
    METHOD = (
        "Without rooms the walkable space is the floor outline (or, without one, the footprint of the walls: the "
        "walls closed over gaps narrower than 5 m, so the outside does not leak in through doors, windows and "
        "entrances) minus the walls grown by 5 cm; linework on door/window layers (windows, frames) is an obstacle "
        "too, and so is the quarter disc swept by door leaves drawn as swing arcs. It is split into scenes at the "
        "openings narrower than the door width (then, in what is left, at those narrower than 1.2 m); each opening "
        "becomes a door portal inside the scenes on both sides; without an outline, gaps of 0.6–5 m in the facade "
        "become building entrances. Long scenes up to 4 m wide are corridors, stairs/elevator geometry sets those "
        "kinds; labels name the scenes."
    )

    def initAlgorithm(self, config=None):
        self.addParameter(QgsProcessingParameterFile(self.INPUT, self.tr("DXF file"), extension="dxf"))
        self.addParameter(QgsProcessingParameterString(self.LAYER_ROLES, self.tr("Layer roles (pattern=role;...)"),
                                                       optional=True))
        self.addParameter(QgsProcessingParameterEnum(self.UNITS, self.tr("Drawing units"), list(UNITS),
                                                     defaultValue=0))
        self.addParameter(QgsProcessingParameterNumber(self.LEVEL, self.tr("Level"),
                                                       QgsProcessingParameterNumber.Double, 0.0))
        self.addParameter(QgsProcessingParameterString(self.GCPS, self.tr("Ground control points (x,y>X,Y;...)"),
                                                       optional=True))
        self.addParameter(QgsProcessingParameterCrs(self.GCP_CRS, self.tr("CRS of the control points"),
                                                    "EPSG:4326", optional=True))
        self.addParameter(QgsProcessingParameterCrs(self.CRS, self.tr("CRS of the drawing (without control points)"),
                                                    optional=True))
        door = QgsProcessingParameterNumber(self.DOOR_WIDTH, self.tr("Door width: wider gaps do not split scenes (m)"),
                                            QgsProcessingParameterNumber.Double, 2.0, minValue=0.5, maxValue=10.0)
        door.setFlags(door.flags() | QgsProcessingParameterDefinition.FlagAdvanced)
        self.addParameter(door)
        self.addParameter(QgsProcessingParameterEnum(self.ENTRANCES, self.tr("Facade gaps are building entrances"),
                                                     list(ENTRANCE_CHOICES), defaultValue=0))
        add_scene_outputs(self)

    def process(self, parameters, context, feedback):
        path = self.parameterAsFile(parameters, self.INPUT, context)
        if not path:
            raise InputError("no DXF file given (parameter INPUT)")
        entities, insunits = read_cad(path)
        unit = UNITS[self.parameterAsEnum(parameters, self.UNITS, context)]
        scale = insunits if unit == "auto" else UNIT_NAMES[unit]
        feedback.pushInfo(f"{len(entities)} entities; {scale} m per drawing unit"
                          + (" ($INSUNITS)" if unit == "auto" else ""))
        gcps = parse_gcps(self.parameterAsString(parameters, self.GCPS, context))
        gcp_crs = crs_to_wkt(self.parameterAsCrs(parameters, self.GCP_CRS, context)) if gcps else None
        crs = crs_to_wkt(self.parameterAsCrs(parameters, self.CRS, context)) or \
            (crs_to_wkt(context.project().crs()) if context.project() is not None else None)
        scene_set = scenes_from_cad(entities, parse_layer_roles(self.parameterAsString(parameters, self.LAYER_ROLES,
                                                                                       context)),
                                    scale, self.parameterAsDouble(parameters, self.LEVEL, context), gcps, gcp_crs,
                                    None if gcps else crs,
                                    door_width=self.parameterAsDouble(parameters, self.DOOR_WIDTH, context),
                                    entrances=list(ENTRANCE_CHOICES.values())[
                                        self.parameterAsEnum(parameters, self.ENTRANCES, context)],
                                    progress=progress_callback(feedback, 0, 90))
        feedback.pushInfo(f"{len(scene_set.scenes)} scenes, {len(scene_set.portals)} portals")
        return write_scene_outputs(self, parameters, context, scene_set, feedback)
