"""The navigation-graph model shared by every graph builder and the filter.

A graph is held as numpy arrays (one entry per node / per edge) plus the
edge geometries (shapely LineStrings in the metric CRS, oriented A→B).  Its
public schema, written to GeoPackage by ``processing`` and read back with
:meth:`NavGraph.from_edge_features`, is:

nodes: ``node_id``, ``kind``, ``level``, ``ref`` (portal id or source)
edges: ``id``, ``node_a``, ``node_b``, ``length`` (m), ``azimuth`` (degrees
from grid north, A→B), ``scene_id``, ``kind``, ``indoor``, ``level_from``,
``level_to``, ``sigma_heading`` (degrees), ``sigma_pos`` (m), ``graph_type``,
``oneway`` (+1: only A→B, −1: only B→A, 0: both ways; escalators, moving
walkways), and one ``cost_<profile>`` per mobility profile (NULL = impassable); optionally ``floor_elevation`` (m, the
elevation of the floor of a horizontal edge's level above any datum: the map's storey heights, used to count
barometric level changes, see :attr:`NavGraph.level_elevation`).
"""

from dataclasses import dataclass, field
from typing import NamedTuple, Optional

import numpy as np
import shapely
from shapely.geometry import LineString, Point

from ..angles import azimuth_deg
from ..crs import reproject_features
from ..errors import InputError
from ..feature_sets import Feature, FeatureSet
from ..log import get_logger

EDGE_KINDS = ("corridor", "room", "hall", "footway", "sidewalk", "crossing", "square",
              "stairs", "elevator", "open_area")
EDGE_FIELDS = ("id", "node_a", "node_b", "length", "azimuth", "scene_id", "kind", "indoor",
               "level_from", "level_to", "sigma_heading", "sigma_pos", "graph_type", "oneway")
NODE_FIELDS = ("node_id", "kind", "level", "ref")


def _edge_lines(edges):
    """The features of an edge layer and their 2-D LineStrings (InputError naming a feature that is none)."""
    feats = list(edges.features)
    if not feats:
        raise InputError(f"edge layer '{edges.name}' has no feature")
    missing = [k for k in ("node_a", "node_b") if k not in feats[0].attributes]
    if missing:
        raise InputError(f"edge layer '{edges.name}' lacks field(s) {', '.join(missing)}; "
                         "expected a PedNav graph (node_a, node_b, ...)")
    geoms = []
    for f in feats:
        g = f.geometry
        if g is not None and g.geom_type == "MultiLineString" and len(g.geoms) == 1:
            g = g.geoms[0]
        if g is None or g.is_empty or g.geom_type != "LineString":
            raise InputError("edge geometry must be a LineString", source=edges.name, feature=f.fid)
        line = LineString(np.asarray(g.coords)[:, :2])
        if not np.isfinite(line.length):
            raise InputError("edge geometry has non-finite coordinates", source=edges.name, feature=f.fid)
        geoms.append(line)
    return feats, geoms


def _check_oneway(oneway, source, feats):
    if not np.all(np.isin(oneway, (-1, 0, 1))):
        bad = int(np.flatnonzero(~np.isin(oneway, (-1, 0, 1)))[0])
        raise InputError(f"oneway is {oneway[bad]:g}, expected -1, 0 or 1", source=source,
                         feature=feats[bad].fid, field="oneway")


def level_elevations(level_from, level_to, elevation, source=None, fids=None):
    """level → floor elevation (m) from the ``floor_elevation`` of the horizontal edges that have one
    ({} when none has); InputError naming the edges when two of one level differ by more than 0.5 m."""
    horizontal = (level_from == level_to) & np.isfinite(elevation)
    out = {}
    for level in np.unique(level_from[horizontal]):
        on = np.flatnonzero(horizontal & (level_from == level))
        z = elevation[on]
        if z.max() - z.min() > 0.5:
            lo, hi = on[int(np.argmin(z))], on[int(np.argmax(z))]
            raise InputError(f"level {level:g}: floor_elevation {z.min():g} m and {z.max():g} m on edges of one level "
                             "(expected one elevation per level)", source=source, field="floor_elevation",
                             feature=None if fids is None else f"{fids[lo]} and {fids[hi]}")
        out[float(level)] = float(np.median(z))
    return out


def _column(feats, name, default, source, check=None, what="a finite number"):
    """The float values of field ``name`` of the records, checked (see :func:`_number`)."""
    return np.array([_number(f, name, default, source, check, what) for f in feats], dtype=float)


class _EdgeEnds(NamedTuple):
    """The node ids, levels and plan end points of edge records."""

    a: np.ndarray
    b: np.ndarray
    level_from: np.ndarray
    level_to: np.ndarray
    start: np.ndarray  # (n, 2)
    end: np.ndarray
    length: np.ndarray  # plan length of the geometry


def _edge_ends(source, feats, geoms):
    """:class:`_EdgeEnds` of the edge records; an error for a horizontal edge 0 m long or a bad ``length``
    field (checked only: the geometry's length is the one used)."""
    a = np.array([_node_id(f, "node_a", source) for f in feats], dtype=np.int64)
    b = np.array([_node_id(f, "node_b", source) for f in feats], dtype=np.int64)
    level_from = _column(feats, "level_from", 0.0, source)
    level_to = _column(feats, "level_to", 0.0, source)
    vertical = level_from != level_to  # a lift between stacked doors is 0 m long in plan
    if "length" in feats[0].attributes:
        _column(feats, "length", 1.0, source, lambda v: np.isfinite(v) and v >= 0, "a finite length ≥ 0 m")
    lengths = np.array([g.length for g in geoms])
    flat = np.flatnonzero((lengths <= 0) & ~vertical)
    if flat.size:
        raise InputError("edge geometry has length 0 m on one level; a horizontal edge must join two distinct "
                         "points (only an edge changing level may be 0 m long in plan)", source=source,
                         feature=feats[flat[0]].fid)
    return _EdgeEnds(a, b, level_from, level_to, np.array([g.coords[0] for g in geoms]),
                     np.array([g.coords[-1] for g in geoms]), lengths)


def _edge_values(source, feats, ends):
    """The NavGraph fields of the edges' costs (NULL: impassable), indoor flags, floor elevations, one-way
    directions and σ (NULL: the indoor / outdoor defaults), each field checked as it is read."""
    rows = [f.attributes for f in feats]
    cost = {key[5:]: _column(feats, key, np.nan, source, lambda v: not v < 0, "a cost ≥ 0 (NULL: impassable)")
            for key in rows[0] if key.startswith("cost_")}
    indoor = np.array([bool(r.get("indoor")) for r in rows], dtype=bool)
    elevation = level_elevations(ends.level_from, ends.level_to, _column(feats, "floor_elevation", np.nan, source),
                                 source, [f.fid for f in feats])
    oneway = _column(feats, "oneway", 0, source)
    _check_oneway(oneway, source, feats)
    sigma_h = _column(feats, "sigma_heading", np.nan, source, _positive_or_nan, "a σ > 0 (degrees)")
    sigma_p = _column(feats, "sigma_pos", np.nan, source, _positive_or_nan, "a σ > 0 (m)")
    return {"edge_cost": cost, "edge_indoor": indoor, "level_elevation": elevation,
            "edge_oneway": oneway.astype(np.int8),
            "edge_sigma_heading": np.where(np.isfinite(sigma_h), sigma_h, np.where(indoor, 10.0, 20.0)),
            "edge_sigma_pos": np.where(np.isfinite(sigma_p), sigma_p, np.where(indoor, 1.0, 3.0))}


@dataclass
class NavGraph:
    """Nodes and oriented edges of a navigation graph in a metric CRS."""

    crs: object
    node_id: np.ndarray
    node_xy: np.ndarray  # (n, 2)
    node_level: np.ndarray
    node_kind: np.ndarray  # object array of str
    node_ref: np.ndarray  # object array of str
    edge_id: np.ndarray
    edge_a: np.ndarray  # node ids
    edge_b: np.ndarray
    edge_geometry: list  # LineStrings A→B
    edge_length: np.ndarray
    edge_azimuth: np.ndarray  # degrees, A→B (of the chord)
    edge_scene: np.ndarray  # object array of str
    edge_kind: np.ndarray  # object array of str
    edge_indoor: np.ndarray  # bool
    edge_level_from: np.ndarray
    edge_level_to: np.ndarray
    edge_sigma_heading: np.ndarray  # degrees
    edge_sigma_pos: np.ndarray  # metres
    edge_cost: dict = field(default_factory=dict)  # profile -> float array, NaN = impassable
    graph_type: str = "portal"
    level_elevation: dict = field(default_factory=dict)  # level -> floor elevation (m); {} when the map has none
    edge_oneway: Optional[np.ndarray] = None  # int8: +1 only A→B, -1 only B→A, 0 both (None: all 0)

    def __post_init__(self):
        if self.edge_oneway is None:
            self.edge_oneway = np.zeros(len(self.edge_id), dtype=np.int8)

    @property
    def n_nodes(self):
        return len(self.node_id)

    @property
    def n_edges(self):
        return len(self.edge_id)

    def node_index(self):
        """Map node id → row index."""
        return {int(n): i for i, n in enumerate(self.node_id)}

    def to_networkx(self, profile=None):
        """An undirected ``networkx.Graph``; with ``profile``, impassable edges are left out
        and the weight is that profile's cost, else the length."""
        import networkx as nx

        g = nx.Graph()
        for i, nid in enumerate(self.node_id):
            g.add_node(int(nid), xy=tuple(self.node_xy[i]), level=float(self.node_level[i]),
                       kind=self.node_kind[i])
        costs = self.edge_cost.get(profile) if profile else None
        if profile and costs is None:
            raise InputError(f"graph has no cost for profile '{profile}'; profiles: {', '.join(self.edge_cost)}")
        for j in range(self.n_edges):
            w = float(self.edge_length[j]) if costs is None else float(costs[j])
            if not np.isfinite(w):
                continue
            a, b = int(self.edge_a[j]), int(self.edge_b[j])
            if g.has_edge(a, b) and g[a][b]["weight"] <= w:
                continue
            g.add_edge(a, b, weight=w, index=j)
        return g

    def node_features(self):
        """Node records in the public schema (geometry: Point)."""
        return FeatureSet("nodes", self.crs, [
            Feature(int(self.node_id[i]), Point(self.node_xy[i]),
                    {"node_id": int(self.node_id[i]), "kind": str(self.node_kind[i]),
                     "level": float(self.node_level[i]), "ref": str(self.node_ref[i])})
            for i in range(self.n_nodes)])

    def edge_features(self):
        """Edge records in the public schema (geometry: LineString A→B)."""
        feats = []
        for j in range(self.n_edges):
            attrs = {
                "id": int(self.edge_id[j]), "node_a": int(self.edge_a[j]), "node_b": int(self.edge_b[j]),
                "length": float(self.edge_length[j]), "azimuth": float(self.edge_azimuth[j]),
                "scene_id": str(self.edge_scene[j]), "kind": str(self.edge_kind[j]),
                "indoor": bool(self.edge_indoor[j]), "level_from": float(self.edge_level_from[j]),
                "level_to": float(self.edge_level_to[j]),
                "sigma_heading": float(self.edge_sigma_heading[j]),
                "sigma_pos": float(self.edge_sigma_pos[j]), "graph_type": self.graph_type,
                "oneway": int(self.edge_oneway[j]),
            }
            if self.level_elevation and self.edge_level_from[j] == self.edge_level_to[j]:
                attrs["floor_elevation"] = self.level_elevation.get(float(self.edge_level_from[j]))
            for profile, cost in self.edge_cost.items():
                c = float(cost[j])
                attrs[f"cost_{profile}"] = c if np.isfinite(c) else None
            feats.append(Feature(int(self.edge_id[j]), self.edge_geometry[j], attrs))
        return FeatureSet("edges", self.crs, feats)

    @classmethod
    def from_edge_features(cls, edges, nodes=None):
        """Rebuild a graph from edge records (and optionally node records), validated.

        Node positions come from the node layer when given, else from the
        edge end points.  Refused with an ``InputError`` naming the feature and
        field: missing required fields, NULL or non-integer node ids, node ids
        absent from the node layer (or used twice there), horizontal edges of zero
        or non-finite length (geometry or ``length`` field), negative costs,
        levels and σ that are not finite numbers.  Repaired: a node layer in
        another CRS than the edges is reprojected to the edges' CRS (logged
        with its count); NULL costs mean impassable, NULL levels 0 and NULL σ
        the indoor/outdoor defaults."""
        feats, geoms = _edge_lines(edges)
        rows = [f.attributes for f in feats]
        ends = _edge_ends(edges.name, feats, geoms)
        if nodes is not None:
            node_pos, kinds, refs = _node_records(nodes, edges, feats, ends.a, ends.b)
        else:
            node_pos, kinds, refs = {}, {}, {}
            for j in range(len(rows)):
                node_pos.setdefault(int(ends.a[j]), (ends.start[j], ends.level_from[j]))
                node_pos.setdefault(int(ends.b[j]), (ends.end[j], ends.level_to[j]))
        ids = np.array(sorted(node_pos), dtype=np.int64)
        values = _edge_values(edges.name, feats, ends)
        return cls(
            crs=edges.crs,
            node_id=ids,
            node_xy=np.array([node_pos[int(i)][0] for i in ids], dtype=float).reshape(-1, 2),
            node_level=np.array([node_pos[int(i)][1] for i in ids], dtype=float),
            node_kind=np.array([kinds.get(int(i), "") for i in ids], dtype=object),
            node_ref=np.array([refs.get(int(i), "") for i in ids], dtype=object),
            edge_id=(_column(feats, "id", 0, edges.name).astype(np.int64) if "id" in rows[0]
                     else np.arange(len(rows), dtype=np.int64)),
            edge_a=ends.a, edge_b=ends.b, edge_geometry=geoms, edge_length=ends.length,
            edge_azimuth=azimuth_deg(ends.end[:, 0] - ends.start[:, 0], ends.end[:, 1] - ends.start[:, 1]),
            edge_scene=np.array([str(r.get("scene_id") or "") for r in rows], dtype=object),
            edge_kind=np.array([str(r.get("kind") or "corridor") for r in rows], dtype=object),
            edge_level_from=ends.level_from, edge_level_to=ends.level_to, **values,
            graph_type=str(rows[0].get("graph_type") or "portal"),
        )

    def bounds(self):
        """(minx, miny, maxx, maxy) of the edges."""
        return tuple(shapely.total_bounds(np.asarray(self.edge_geometry, dtype=object)))


def _positive_or_nan(value):
    return np.isnan(value) or (np.isfinite(value) and value > 0)


def _number(feature, name, default, source, check=None, what="a finite number"):
    """The attribute ``name`` of ``feature`` as a float (``default`` when NULL/absent), else InputError;
    ``check(value)`` (default: finite) says which values are valid."""
    value = feature.attributes.get(name)
    if value is None:
        return default
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{value!r} is not {what}", source=source, feature=feature.fid, field=name) from None
    if not (check or np.isfinite)(number):
        raise InputError(f"{value!r} is not {what}", source=source, feature=feature.fid, field=name)
    return number


def _node_id(feature, name, source):
    """An integer node id from ``feature.attributes[name]``, else InputError (NULL, text, 1.5...)."""
    value = feature.attributes.get(name)
    if value is None:
        raise InputError("node id is NULL; every edge needs both its end nodes", source=source,
                         feature=feature.fid, field=name)
    number = _number(feature, name, None, source, what="an integer node id")
    if not float(number).is_integer():
        raise InputError(f"{value!r} is not an integer node id", source=source, feature=feature.fid, field=name)
    return int(number)


def _node_records(nodes, edges, edge_feats, a, b):
    """({id: (xy, level)}, {id: kind}, {id: ref}) from the node layer, checked against the edges' node ids;
    a node layer in another CRS is reprojected to the edges' CRS."""
    if nodes.crs is not None and edges.crs is not None:
        nodes, moved = reproject_features(nodes, edges.crs, f"node layer '{nodes.name}'")
        if moved:
            get_logger("graph").warning("node layer '%s': %d node(s) reprojected to the CRS of edge layer '%s'",
                                        nodes.name, moved, edges.name)
    pos, kinds, refs = {}, {}, {}
    for f in nodes.features:
        nid = _node_id(f, "node_id", nodes.name) if "node_id" in f.attributes else int(f.fid)
        if nid in pos:
            raise InputError(f"node id {nid} is used twice", source=nodes.name, feature=f.fid, field="node_id")
        if f.geometry is None or f.geometry.is_empty:
            raise InputError("node has no geometry", source=nodes.name, feature=f.fid)
        xy = np.asarray(f.geometry.coords[0][:2], dtype=float)
        if not np.isfinite(xy).all():
            raise InputError("node has non-finite coordinates", source=nodes.name, feature=f.fid)
        pos[nid] = (xy, _number(f, "level", 0.0, nodes.name))
        kinds[nid] = f.attributes.get("kind") or ""
        refs[nid] = f.attributes.get("ref") or ""
    for ids, name in ((a, "node_a"), (b, "node_b")):
        unknown = np.flatnonzero(~np.isin(ids, np.fromiter(pos, dtype=np.int64, count=len(pos))))
        if unknown.size:
            j = int(unknown[0])
            raise InputError(f"node {int(ids[j])} is not in node layer '{nodes.name}' ({unknown.size} edge(s) "
                             "refer to unknown nodes)", source=edges.name, feature=edge_feats[j].fid, field=name)
    return pos, kinds, refs
