"""pednav:extractpois – the POI layer (Co, US, DS, E, Do) from scenes, portals and a graph."""

from qgis.core import QgsProcessingParameterFeatureSink, QgsProcessingParameterNumber, QgsWkbTypes

from ...core.pois import CORNER_ANGLE as DEFAULT_CORNER_ANGLE
from ...core.pois import CORNER_MERGE as DEFAULT_CORNER_MERGE
from ...core.pois import POI_FIELDS, extract_pois, poi_features
from ..base import PedNavAlgorithm, write_features
from ._maps_io import (
    add_graph_inputs,
    add_scene_inputs,
    output_crs,
    read_graph,
    read_scene_set,
    report_issues,
    reproject,
)

MAX_CORNER_MERGE = 50.0  # m: corners farther apart than a long corridor are not one place (1e12 merged them all)


class ExtractPois(PedNavAlgorithm):
    CORNER_ANGLE = "CORNER_ANGLE"
    CORNER_MERGE = "CORNER_MERGE"
    OUTPUT_POIS = "OUTPUT_POIS"

    ALG_ID = "extractpois"
    DISPLAY_NAME = "Extract POIs from the map"
    GROUP = "Maps"
    GROUP_ID = "maps"
    TAGS = ("poi", "corner", "stairs", "elevator", "door", "landmark")
    DOES = ("Builds the database of points of interest (elevators, stairs ends, entrances, corners) that the "
            "motion model can recognise, for POI detection and the POI resets of a replay.")
    GIVE = (
        "Scenes / Portals: layers from Import OSM, Import CAD plan or Import floor plan.",
        "Graph edges / Graph nodes: the graph built from them.",
        f"Corner angle (degrees, default {DEFAULT_CORNER_ANGLE:g}, the turn detector's threshold): the smallest turn "
        "of the walkable ways that makes a corner.",
        f"Corner merge distance (m, default {DEFAULT_CORNER_MERGE:g}, at most {MAX_CORNER_MERGE:g}; 0 keeps them "
        "all): on each level corners closer than this are merged into one POI, so that a corner detection is not "
        "ambiguous.",
    )
    GET = (
        "POIs: points with poi_id, type, level, source (what it came from), x, y, in the project CRS. It is a "
        "database: edit it by hand afterwards.",
        "E: the centre of each elevator shaft, one per level it serves.",
        "US / DS: the top / bottom of stairs, with the level of that end.",
        "Do: each building entrance (the centre of the threshold).",
        "Co: corners along corridors, halls, footways and sidewalks, where a walker following the graph turns, with "
        "their angle and the azimuths of their two ways (arm_a, arm_b; empty where the walker may turn several "
        "ways).",
    )
    METHOD = (
        "Thesis §IV.4.2.1, Table 5. E: every level the graph's elevator edges reach (a shaft drawn on each floor "
        "plan, even labelled as a room on some, is one lift) or where a portal opens into it; centres closer than "
        "1.5 m on one level are one shaft. US / DS: the upper / lower end of every vertical stairs edge, and the "
        "top / bottom ends of flights oriented by incline (a bottom only on the lowest level of its flight, a top "
        "only on the highest; an edge end that is an oriented end of the other kind is not used). Co: where the "
        "graph's ways turn by more than CORNER_ANGLE: the sharpest point of each bend of an edge, measured by 3 m "
        "chords (a skeleton's centreline bends smoothly across a hall), and the nodes where a walker arriving "
        "along one way must turn (every other way but the way back turns by that much: a bend, a T junction from "
        "its stem, a door onto a corridor; not a crossing or an open hall's mesh, where straight on is possible); "
        "on each level the two closest corners are merged until none "
        "is closer than CORNER_MERGE, each cluster giving one POI (its member nearest the cluster centroid)."
    )

    def initAlgorithm(self, config=None):
        add_scene_inputs(self)
        add_graph_inputs(self)
        self.addParameter(QgsProcessingParameterNumber(self.CORNER_ANGLE, self.tr("Corner angle (degrees)"),
                                                       QgsProcessingParameterNumber.Double, DEFAULT_CORNER_ANGLE,
                                                       minValue=1.0,
                                                       maxValue=179.0))
        self.addParameter(QgsProcessingParameterNumber(self.CORNER_MERGE, self.tr("Corner merge distance (m)"),
                                                       QgsProcessingParameterNumber.Double, DEFAULT_CORNER_MERGE,
                                                       minValue=0.0, maxValue=MAX_CORNER_MERGE))
        self.addParameter(QgsProcessingParameterFeatureSink(self.OUTPUT_POIS, self.tr("POIs")))

    def process(self, parameters, context, feedback):
        scene_set = read_scene_set(self, parameters, context, feedback)
        report_issues(feedback, scene_set.issues)  # e.g. repaired_polygon: a scene used as repaired
        graph, frame, _ = read_graph(self, parameters, context, feedback, frame=scene_set.frame)
        pois = extract_pois(scene_set, graph, self.parameterAsDouble(parameters, self.CORNER_ANGLE, context),
                            self.parameterAsDouble(parameters, self.CORNER_MERGE, context))
        target = output_crs(context, frame.source.to_wkt())
        fs = poi_features(pois, frame)
        reproject(fs, frame.source.to_wkt(), target)
        for f in fs.features:
            f.attributes["x"], f.attributes["y"] = f.geometry.x, f.geometry.y
        counts = {}
        for p in pois:
            counts[p["type"]] = counts.get(p["type"], 0) + 1
        feedback.pushInfo("POIs: " + (", ".join(f"{n} {t}" for t, n in sorted(counts.items())) or "none"))
        return {self.OUTPUT_POIS: write_features(self, parameters, self.OUTPUT_POIS, context, fs.features,
                                                 POI_FIELDS, QgsWkbTypes.Point, target)}
