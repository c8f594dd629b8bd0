"""pednav:importplan – scenes and portals from floor-plan polygons that carry a type field."""

from pathlib import Path

from qgis.core import (
    QgsProcessing,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterMultipleLayers,
    QgsProcessingParameterNumber,
    QgsProcessingParameterString,
)

from ...core.crs import reproject_features
from ...core.errors import InputError
from ...core.feature_sets import Feature, FeatureSet
from ...core.levels import storey_level
from ...core.maps.plan import parse_role_map, scenes_from_plan
from ..base import PedNavAlgorithm, feature_set, progress_callback
from ._maps_io import add_scene_outputs, write_scene_outputs

LEVEL_FROM_NAME = "level_from_name"  # the field holding each layer's storey when the levels come from the names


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
    DOES = ("Turns floor-plan polygons that already carry a type (GeoJSON, GeoPackage, IMDF unit + opening...) "
            "into decision scenes and portals, the map a navigation graph is built from.")
    GIVE = (
        "Floor-plan layer(s): the plan layer, or one layer per floor (e.g. PlanEG, Plan1OG, Plan4OG: imported "
        "together, so that stairs and lifts join the floors).",
        "Type field: the field with the type (default Type).",
        "Role map (optional): overrides of the roles below, e.g. Gallery=corridor;Balcony=ignore; '*=role' gives that "
        "role to every other value and to no value (the Microsoft mall map: ROLE_MAP=floor=hall;*=obstacle).",
        "Level of the plan, or Level field: a per-feature level (a number, or an IMDF level_id looked up in the "
        "Level table layer's id → ordinal); without either, each layer's level is the storey its file or layer "
        "name gives (EG / GF → 0, 1OG / 1.OG → 1, UG → −1, 2UG → −2, F1 → 0, B1 → −1).",
        "Openings (optional): door lines/polygons (IMDF opening.geojson).",
    )
    GET = ("Scenes and Portals (the same schema as Import OSM), in the project CRS.",)
    NOTES = (
        "Each value of the type field maps to a role: room, corridor, hall, open_area, stairs, elevator (scenes); "
        "door, building_entrance (door polygons or lines: a portal at their centre joining the scenes they touch); "
        "obstacle (walls, facades, furniture: cut out of the scenes); ignore.",
        "The default roles cope with messy labels: Room/Rooms/classroom/office... → room, Corridor/walkway → "
        "corridor, Stairs/Staircase/Stairscase → stairs, Lift/Elevator → elevator, Door/D/B_Door/opening → door, "
        "Wall/Wa/Fassade/furniture → obstacle, NaNs → ignore; IMDF sub-categories (restroom.male) use their main "
        "category.",
        "Unknown values and null geometries are reported.",
    )

    def initAlgorithm(self, config=None):
        self.addParameter(QgsProcessingParameterMultipleLayers(
            self.INPUT, self.tr("Floor-plan layer(s), one per floor"), QgsProcessing.TypeVectorAnyGeometry))
        # field names as text: a field widget cannot take its fields from several layers
        self.addParameter(QgsProcessingParameterString(self.TYPE_FIELD, self.tr("Type field"), defaultValue="Type"))
        self.addParameter(QgsProcessingParameterString(self.ROLE_MAP, self.tr("Role map (value=role;...)"),
                                                       optional=True))
        self.addParameter(QgsProcessingParameterNumber(self.LEVEL, self.tr("Level of the plan"),
                                                       QgsProcessingParameterNumber.Double, optional=True))
        self.addParameter(QgsProcessingParameterString(self.LEVEL_FIELD, self.tr("Level field"), optional=True))
        self.addParameter(QgsProcessingParameterFeatureSource(self.OPENINGS, self.tr("Openings (door lines)"),
                                                              optional=True))
        self.addParameter(QgsProcessingParameterFeatureSource(self.LEVEL_TABLE,
                                                              self.tr("Level table (id → ordinal, IMDF level)"),
                                                              optional=True))
        add_scene_outputs(self)

    def process(self, parameters, context, feedback):
        type_field = self.parameterAsString(parameters, self.TYPE_FIELD, context) or "Type"
        roles = parse_role_map(self.parameterAsString(parameters, self.ROLE_MAP, context))
        level = self.parameterAsDouble(parameters, self.LEVEL, context) \
            if parameters.get(self.LEVEL) not in (None, "") else None
        level_field = self.parameterAsString(parameters, self.LEVEL_FIELD, context) or None
        units, level_field = self.plan_layers(parameters, context, feedback, level is None and level_field is None,
                                              level_field)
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

    def plan_layers(self, parameters, context, feedback, levels_from_names, level_field):
        """The INPUT layers as one FeatureSet (in the first one's CRS, features numbered in order), and the level
        field to use: with several layers and no LEVEL / LEVEL_FIELD, each layer's storey from its name
        (``storey_level``) in a field ``LEVEL_FROM_NAME``."""
        layers = self.parameterAsLayerList(parameters, self.INPUT, context)
        if not layers:
            raise InputError("no floor-plan layer given", field=self.INPUT)
        if len(layers) == 1 and not levels_from_names:
            return feature_set(layers[0], self.INPUT, feedback), level_field
        sets, names = [], []
        for layer in layers:
            name = Path(layer.source().split("|")[0]).stem or layer.name()
            fs = feature_set(layer, f"{self.INPUT} ({name})", feedback)
            if levels_from_names:
                storey = next((lv for lv in (storey_level(name), storey_level(layer.name())) if lv is not None),
                              None)
                if storey is None:
                    raise InputError(f"layer '{name}' names no storey (EG, 1OG, UG, F1, B1...): give LEVEL or "
                                     "LEVEL_FIELD", field=self.INPUT)
                for f in fs:
                    f.attributes[LEVEL_FROM_NAME] = storey
                feedback.pushInfo(f"{name}: level {storey:g} (from its name)")
            sets.append(fs if not sets else reproject_features(fs, sets[0].crs, fs.name)[0])
            names.append(name)
        units = FeatureSet(f"{self.INPUT} ({', '.join(names)})", sets[0].crs,
                           [Feature(i, f.geometry, f.attributes, f.layer)
                            for i, f in enumerate(f for fs in sets for f in fs)])
        return units, LEVEL_FROM_NAME if levels_from_names else level_field
