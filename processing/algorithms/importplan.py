"""pednav:importplan – scenes and portals from floor-plan polygons that carry a type field."""

from qgis.core import (
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterField,
    QgsProcessingParameterNumber,
    QgsProcessingParameterString,
)

from ...core.errors import InputError
from ...core.maps.plan import parse_role_map, scenes_from_plan
from ..base import PedNavAlgorithm, feature_set, progress_callback
from ._maps_io import add_scene_outputs, write_scene_outputs


class ImportPlan(PedNavAlgorithm):
    INPUT = "INPUT"
    TYPE_FIELD = "TYPE_FIELD"
    ROLE_MAP = "ROLE_MAP"
    LEVEL = "LEVEL"
    LEVEL_FIELD = "LEVEL_FIELD"
    OPENINGS = "OPENINGS"
    LEVEL_TABLE = "LEVEL_TABLE"

    ALG_ID = "importplan"
    DISPLAY_NAME = "Import floor plan (scenes and portals)"
    GROUP = "Maps"
    GROUP_ID = "maps"
    TAGS = ("floor plan", "geojson", "imdf", "indoor", "scene", "portal")
    HELP = (
        "Builds decision scenes and portals from floor-plan polygons that already carry a type (GeoJSON, "
        "GeoPackage, IMDF unit + opening...).\n\n"
        "Each value of the type field maps to a role: room, corridor, hall, open_area, stairs, elevator "
        "(scenes); door, building_entrance (door polygons or lines: a portal at their centre joining the "
        "scenes they touch); obstacle (walls, facades, furniture: cut out of the scenes); ignore. Defaults "
        "cope with messy labels: Room/Rooms/classroom/office... → room, Corridor/walkway → corridor, "
        "Stairs/Staircase/Stairscase → stairs, Lift/Elevator → elevator, Door/D/B_Door/opening → door, "
        "Wall/Wa/Fassade/furniture → obstacle, NaNs → ignore; IMDF sub-categories (restroom.male) use their "
        "main category. Unknown values and null geometries are reported.\n\n"
        "Input: the plan layer. Type field: the field with the type (default Type).\n"
        "Role map: optional overrides, e.g. Gallery=corridor;Balcony=ignore.\n"
        "Level: the level of the whole plan, or Level field: a per-feature level (a number, or an IMDF "
        "level_id looked up in the Level table layer's id → ordinal).\n"
        "Openings: optional door lines/polygons (IMDF opening.geojson).\n"
        "Outputs: scenes and portals (same schema as importosm), in the project CRS."
    )

    def initAlgorithm(self, config=None):
        self.addParameter(QgsProcessingParameterFeatureSource(self.INPUT, self.tr("Floor-plan layer")))
        self.addParameter(QgsProcessingParameterField(self.TYPE_FIELD, self.tr("Type field"), defaultValue="Type",
                                                      parentLayerParameterName=self.INPUT))
        self.addParameter(QgsProcessingParameterString(self.ROLE_MAP, self.tr("Role map (value=role;...)"),
                                                       optional=True))
        self.addParameter(QgsProcessingParameterNumber(self.LEVEL, self.tr("Level of the plan"),
                                                       QgsProcessingParameterNumber.Double, optional=True))
        self.addParameter(QgsProcessingParameterField(self.LEVEL_FIELD, self.tr("Level field"), optional=True,
                                                      parentLayerParameterName=self.INPUT))
        self.addParameter(QgsProcessingParameterFeatureSource(self.OPENINGS, self.tr("Openings (door lines)"),
                                                              optional=True))
        self.addParameter(QgsProcessingParameterFeatureSource(self.LEVEL_TABLE,
                                                              self.tr("Level table (id → ordinal, IMDF level)"),
                                                              optional=True))
        add_scene_outputs(self)

    def process(self, parameters, context, feedback):
        source = self.parameterAsSource(parameters, self.INPUT, context)
        if source is None:
            raise InputError("no floor-plan layer given (parameter INPUT)")
        units = feature_set(source, "INPUT", feedback)
        type_field = self.parameterAsString(parameters, self.TYPE_FIELD, context) or "Type"
        roles = parse_role_map(self.parameterAsString(parameters, self.ROLE_MAP, context))
        level = self.parameterAsDouble(parameters, self.LEVEL, context) \
            if parameters.get(self.LEVEL) not in (None, "") else None
        level_field = self.parameterAsString(parameters, self.LEVEL_FIELD, context) or None
        opening_src = self.parameterAsSource(parameters, self.OPENINGS, context)
        openings = feature_set(opening_src, "OPENINGS", feedback) if opening_src is not None else None
        table_src = self.parameterAsSource(parameters, self.LEVEL_TABLE, context)
        level_map = None
        if table_src is not None:
            table = feature_set(table_src, "LEVEL_TABLE", feedback)
            if not len(table) or not {"id", "ordinal"} <= set(table.features[0].attributes):
                raise InputError("needs fields id and ordinal (an IMDF level layer)", source="LEVEL_TABLE")
            level_map = {f.attributes["id"]: f.attributes["ordinal"] for f in table}
        scene_set = scenes_from_plan(units, type_field, roles, level, level_field, level_map, openings,
                                     progress_callback(feedback, 0, 90))
        feedback.pushInfo(f"{len(scene_set.scenes)} scenes, {len(scene_set.portals)} portals")
        return write_scene_outputs(self, parameters, context, scene_set, feedback)
