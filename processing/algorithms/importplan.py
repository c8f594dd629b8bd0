"""pednav:importplan – scenes and portals from floor-plan polygons that carry a type field."""

from pathlib import Path

import shapely
from pyproj import CRS
from qgis.core import (
    QgsProcessing,
    QgsProcessingParameterDefinition,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterMultipleLayers,
    QgsProcessingParameterNumber,
    QgsProcessingParameterString,
)

from ...core.crs import check_coordinates_fit, reproject_features
from ...core.errors import InputError
from ...core.feature_sets import Feature, FeatureSet
from ...core.maps.geojson import has_feature_crs, read_feature_crs_geojson
from ...core.maps.plan import layer_storey, parse_role_map, scenes_from_plan
from ..base import PedNavAlgorithm, feature_set, progress_callback
from ._maps_io import add_scene_outputs, write_scene_outputs

LEVEL_FROM_NAME = "level_from_name"  # the field holding each layer's storey when the levels come from the names


def plain_json_entry(entry):
    """True for an INPUT entry read as plain JSON, not opened as a layer: a GeoJSON file whose features carry
    their own crs link (GDAL would try to fetch each one)."""
    return isinstance(entry, str) and has_feature_crs(entry)


class PlanLayersParameter(QgsProcessingParameterMultipleLayers):
    """The INPUT layers; QGIS's check (qgis_process runs it before the algorithm) opens every entry as a layer,
    except the GeoJSON files read as plain JSON (:func:`plain_json_entry`)."""

    def checkValueIsAcceptable(self, value, context=None):
        entries = list(value) if isinstance(value, (list, tuple)) else [value]
        rest = [e for e in entries if not plain_json_entry(e)]
        if len(rest) == len(entries):
            return super().checkValueIsAcceptable(value, context)
        return not rest or super().checkValueIsAcceptable(rest, context)

    def clone(self):
        copy = PlanLayersParameter(self.name(), self.description(), self.layerType(), self.defaultValue(),
                                   bool(self.flags() & QgsProcessingParameterDefinition.FlagOptional))
        copy.setFlags(self.flags())
        copy.setMinimumNumberInputs(self.minimumNumberInputs())
        copy.setHelp(self.help())
        return copy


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
        "name gives (EG / GF → 0, 1OG / 1.OG → 1, UG → −1, 2UG → −2, F1 → 0, B1 → −1), else the storey its floor "
        "outline names (name F1 / B1, floor_num).",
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
        "A floor outline holding untyped shops (Microsoft's geojson_map.json): outline → hall, shops → obstacles, "
        "logged; a Role map overrides it.",
    )

    def initAlgorithm(self, config=None):
        self.addParameter(PlanLayersParameter(self.INPUT, self.tr("Floor-plan layer(s), one per floor"),
                                              QgsProcessing.TypeVectorAnyGeometry))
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

    def read_as_file(self, name, entry):
        """True for an INPUT entry read as plain JSON, not opened as a layer (a GeoJSON file whose features carry
        their own crs link)."""
        return name == self.INPUT and plain_json_entry(entry)

    def input_entries(self, parameters):
        """The INPUT values as a list (paths, layer ids or layers)."""
        value = parameters.get(self.INPUT)
        if value in (None, ""):
            return []
        return list(value) if isinstance(value, (list, tuple)) else [value]

    def process(self, parameters, context, feedback):
        type_field = self.parameterAsString(parameters, self.TYPE_FIELD, context) or "Type"
        roles = parse_role_map(self.parameterAsString(parameters, self.ROLE_MAP, context))
        level = self.parameterAsDouble(parameters, self.LEVEL, context) \
            if parameters.get(self.LEVEL) not in (None, "") else None
        level_field = self.parameterAsString(parameters, self.LEVEL_FIELD, context) or None
        units, level_field = self.plan_layers(parameters, context, feedback, level is None and level_field is None,
                                              level_field, type_field)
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

    def plan_layers(self, parameters, context, feedback, levels_from_names, level_field, type_field):
        """The INPUT layers as one FeatureSet (in the first one's CRS, features numbered in order), and the level
        field to use: without LEVEL / LEVEL_FIELD, each layer's storey (``layer_storey``: from its name, else
        from its floor outline) in a field ``LEVEL_FROM_NAME``."""
        entries = self.input_entries(parameters)
        if not entries:
            raise InputError("no floor-plan layer given", field=self.INPUT)
        single = len(entries) == 1 and not levels_from_names  # the layer as it is, named INPUT in the messages
        layers = [self.plan_layer(entry, parameters, context, feedback, single) for entry in entries]
        if single:
            return layers[0][0], level_field
        sets = []
        for fs, names in layers:
            if levels_from_names:
                storey, how = layer_storey(fs, names, type_field)
                for f in fs:
                    f.attributes[LEVEL_FROM_NAME] = storey
                feedback.pushInfo(f"{names[0]}: level {storey:g} ({how})")
            sets.append(fs if not sets else reproject_features(fs, sets[0].crs, fs.name)[0])
        units = FeatureSet(f"{self.INPUT} ({', '.join(names[0] for _, names in layers)})", sets[0].crs,
                           [Feature(i, f.geometry, f.attributes, f.layer)
                            for i, f in enumerate(f for fs in sets for f in fs)])
        return units, LEVEL_FROM_NAME if levels_from_names else level_field

    def plan_layer(self, entry, parameters, context, feedback, alone=False):
        """(FeatureSet, names for its storey) of one INPUT entry: a GeoJSON file whose features carry a crs link
        read as plain JSON (``read_feature_crs_geojson``), any other layer through QGIS; named INPUT when
        ``alone``, else INPUT (its name)."""
        fs = read_feature_crs_geojson(entry) if isinstance(entry, str) else None  # None: not such a file
        if fs is not None:
            fs.name = self.INPUT if alone else f"{self.INPUT} ({fs.name})"
            feedback.pushInfo(f"{entry}: read as plain JSON (its features carry their own crs link, which GDAL "
                              "would try to fetch)")
            check_coordinates_fit(CRS.from_user_input(fs.crs), shapely.total_bounds(
                [f.geometry for f in fs if f.geometry is not None and not f.geometry.is_empty]), fs.name)
            return fs, (Path(entry).stem,)
        layers = self.parameterAsLayerList(dict(parameters, **{self.INPUT: [entry]}), self.INPUT, context)
        if not layers:
            raise InputError(f"cannot open '{entry}' as a vector layer", field=self.INPUT)
        layer = layers[0]
        name = Path(layer.source().split("|")[0]).stem or layer.name()
        return feature_set(layer, self.INPUT if alone else f"{self.INPUT} ({name})", feedback), (name, layer.name())
