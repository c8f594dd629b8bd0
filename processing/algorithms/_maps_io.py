"""Helpers shared by PedNav's map and graph algorithms (no algorithm here): output CRS, writing the
scene/portal and node/edge layers, reading them back, profile parameters."""

import numpy as np
from pyproj import CRS, Transformer
from qgis.core import (
    QgsProcessing,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterFile,
    QgsProject,
    QgsWkbTypes,
)
from shapely import transform

from ...core.crs import LocalFrame
from ...core.errors import InputError
from ...core.graphs.common import graph_layers
from ...core.graphs.navgraph import EDGE_FIELDS, NODE_FIELDS, NavGraph
from ...core.maps.scenes import PORTAL_FIELDS, SCENE_FIELDS, scene_set_from_features
from ...core.profiles import load_profiles, select_profiles
from ..base import crs_to_wkt, feature_set, write_features

_TYPES = {"id": int, "node_a": int, "node_b": int, "length": float, "azimuth": float, "scene_id": str,
          "kind": str, "indoor": bool, "level_from": float, "level_to": float, "sigma_heading": float,
          "sigma_pos": float, "graph_type": str, "oneway": int, "node_id": int, "level": float, "ref": str}


def output_crs(context, fallback):
    """The project CRS when set (the context's project, else the current one), else ``fallback`` (the
    input CRS)."""
    project = context.project() if context is not None else None
    project = project or QgsProject.instance()
    wkt = crs_to_wkt(project.crs()) if project is not None else None
    return wkt or fallback


def reproject(fs, source, target):
    """A copy-in-place reprojection of a FeatureSet's geometries from ``source`` to ``target`` CRS."""
    src, dst = CRS.from_user_input(source), CRS.from_user_input(target)
    fs.crs = target
    if src == dst:
        return fs
    t = Transformer.from_crs(src, dst, always_xy=True)
    for f in fs.features:
        if f.geometry is not None:
            f.geometry = transform(f.geometry, lambda xy: np.column_stack(t.transform(xy[:, 0], xy[:, 1])))
    return fs


def add_scene_outputs(alg):
    alg.addParameter(QgsProcessingParameterFeatureSink("OUTPUT_SCENES", alg.tr("Scenes")))
    alg.addParameter(QgsProcessingParameterFeatureSink("OUTPUT_PORTALS", alg.tr("Portals")))


def write_scene_outputs(alg, parameters, context, scene_set, feedback):
    """Write OUTPUT_SCENES / OUTPUT_PORTALS in the project CRS and report the import issues."""
    target = output_crs(context, scene_set.frame.source.to_wkt())
    scenes, portals = scene_set.to_feature_sets(metric=True)
    for fs in (scenes, portals):
        reproject(fs, scene_set.frame.metric.to_wkt(), target)
    for note in scene_set.notes:
        feedback.pushInfo(note)
    report_issues(feedback, scene_set.issues)
    return {
        "OUTPUT_SCENES": write_features(alg, parameters, "OUTPUT_SCENES", context, scenes.features, SCENE_FIELDS,
                                        QgsWkbTypes.MultiPolygon, target),
        "OUTPUT_PORTALS": write_features(alg, parameters, "OUTPUT_PORTALS", context, portals.features,
                                         PORTAL_FIELDS, QgsWkbTypes.Point, target),
    }


def report_issues(feedback, issues, limit=30):
    """Push a summary of the issues (count per kind) and the first ``limit`` of them."""
    if feedback is None or not issues:
        return
    kinds = {}
    for issue in issues:
        kinds[issue.kind] = kinds.get(issue.kind, 0) + 1
    feedback.pushWarning("Issues: " + ", ".join(f"{n} × {k}" for k, n in sorted(kinds.items())))
    for issue in issues[:limit]:
        feedback.pushInfo(str(issue))
    if len(issues) > limit:
        feedback.pushInfo(f"... and {len(issues) - limit} more")


def add_scene_inputs(alg):
    alg.addParameter(QgsProcessingParameterFeatureSource("SCENES", alg.tr("Scenes (from an import algorithm)"),
                                                         [QgsProcessing.TypeVectorPolygon]))
    alg.addParameter(QgsProcessingParameterFeatureSource("PORTALS", alg.tr("Portals (from an import algorithm)"),
                                                         [QgsProcessing.TypeVectorPoint]))


def read_scene_set(alg, parameters, context, feedback):
    scenes = alg.parameterAsSource(parameters, "SCENES", context)
    portals = alg.parameterAsSource(parameters, "PORTALS", context)
    if scenes is None or portals is None:
        raise InputError("SCENES and PORTALS layers are required")
    return scene_set_from_features(feature_set(scenes, "SCENES", feedback), feature_set(portals, "PORTALS", feedback))


def profile_parameter(alg, name, label, multiple, default):
    """An enum of the profiles of resources/profiles.csv, by name (static strings: qgis_process keeps taking
    ``PROFILE=wheelchair`` or ``PROFILE=pedestrian,wheelchair`` as before)."""
    alg.addParameter(QgsProcessingParameterEnum(name, alg.tr(label), list(load_profiles()), allowMultiple=multiple,
                                                defaultValue=default, optional=multiple, usesStaticStrings=True))


def add_profile_params(alg):
    profile_parameter(alg, "PROFILE", "Mobility profiles (none: every profile of the table)", True, None)
    alg.addParameter(QgsProcessingParameterFile(
        "PROFILE_TABLE", alg.tr("Profile table (CSV; empty = PedNav's resources/profiles.csv)"),
        extension="csv", optional=True))


def profiles_from(alg, parameters, context):
    names = [n for n in alg.parameterAsEnumStrings(parameters, "PROFILE", context) if n]
    table = alg.parameterAsFile(parameters, "PROFILE_TABLE", context) or None
    return select_profiles(load_profiles(table), names)


def add_graph_outputs(alg):
    alg.addParameter(QgsProcessingParameterFeatureSink("OUTPUT_NODES", alg.tr("Graph nodes")))
    alg.addParameter(QgsProcessingParameterFeatureSink("OUTPUT_EDGES", alg.tr("Graph edges")))


def edge_field_spec(profiles):
    return [(n, _TYPES[n]) for n in EDGE_FIELDS] + [(f"cost_{p}", float) for p in profiles] + \
        [("width", float), ("obstacles", str)]


def write_graph_outputs(alg, parameters, context, graph, extras, frame, profiles, issues, feedback):
    """Write OUTPUT_NODES / OUTPUT_EDGES (project CRS) and report the build issues."""
    target = output_crs(context, frame.source.to_wkt())
    nodes, edges = graph_layers(graph, extras)
    for fs in (nodes, edges):
        reproject(fs, frame.metric.to_wkt(), target)
    report_issues(feedback, issues)
    feedback.pushInfo(f"{graph.n_nodes} nodes, {graph.n_edges} edges ({graph.graph_type} graph)")
    return {
        "OUTPUT_NODES": write_features(alg, parameters, "OUTPUT_NODES", context, nodes.features,
                                       [(n, _TYPES[n]) for n in NODE_FIELDS], QgsWkbTypes.Point, target),
        "OUTPUT_EDGES": write_features(alg, parameters, "OUTPUT_EDGES", context, edges.features,
                                       edge_field_spec(profiles), QgsWkbTypes.LineString, target),
    }


def add_graph_inputs(alg):
    alg.addParameter(QgsProcessingParameterFeatureSource("EDGES", alg.tr("Graph edges"),
                                                         [QgsProcessing.TypeVectorLine]))
    alg.addParameter(QgsProcessingParameterFeatureSource("NODES", alg.tr("Graph nodes"),
                                                         [QgsProcessing.TypeVectorPoint], optional=True))


def read_graph(alg, parameters, context, feedback, frame=None):
    """(NavGraph in a local metric frame, frame, per-edge obstacles) from the EDGES / NODES parameters
    (in ``frame``'s metric CRS when given, else the UTM zone of the edges)."""
    edges = feature_set(alg.parameterAsSource(parameters, "EDGES", context), "EDGES", feedback)
    node_src = alg.parameterAsSource(parameters, "NODES", context)
    nodes = feature_set(node_src, "NODES", feedback) if node_src is not None else None
    if not len(edges):
        raise InputError("layer has no feature", source="EDGES")
    if frame is None:
        frame = LocalFrame.for_geometries(edges.crs, [f.geometry for f in edges], what="layer 'EDGES'")
    for fs in [edges] + ([nodes] if nodes is not None else []):
        reproject(fs, fs.crs or frame.source.to_wkt(), frame.metric.to_wkt())
    graph = NavGraph.from_edge_features(edges, nodes)
    obstacles = [tuple(o for o in (f.attributes.get("obstacles") or "").split(";") if o) for f in edges]
    return graph, frame, obstacles
