"""A :class:`~pednav.core.graphs.navgraph.NavGraph` as flat straight-segment arrays for the filter.

Every edge polyline is split at its vertices into straight segments (the
intermediate vertices become extra nodes), so that a particle on a segment
has one azimuth.  Node ``i < graph.n_nodes`` is row ``i`` of the graph's
nodes; extra nodes follow.  Levels are interpolated along vertical
(stairs/elevator) edges by curvilinear abscissa.

:class:`GraphArrays` is made of declared parts, each a frozen dataclass of arrays built once per graph:
:class:`Nodes`, :class:`Segments`, :class:`Adjacency` (node → incident segments, CSR), :class:`SegmentEnds`
(lookups by segment end ``2·s + at_b``), :class:`Chains` (segments joined through nodes without a choice) and
:class:`Bundles` (the ways leaving a node that weigh alike); :class:`Connectors` (stairs/lifts) and
:class:`Places` (1 m cells) are computed on first use.
"""

from dataclasses import dataclass
from functools import cached_property
from typing import NamedTuple

import numpy as np
from scipy.spatial import cKDTree

from ..angles import azimuth
from ..errors import InputError
from ..vocabulary import VERTICAL_KINDS

_EPS = 1e-9
PLACE_CELL = 1.0  # m: side of the cells that make overlapping segments one place (see GraphArrays.places)


class Projection(NamedTuple):
    """Points projected on segments: distance to each segment and abscissa (m from end A) of the foot."""

    distance: np.ndarray
    abscissa: np.ndarray


class SegmentHits(NamedTuple):
    """Segments near a point, in the field order of :class:`Projection` after the segment indices."""

    segment: np.ndarray
    distance: np.ndarray
    abscissa: np.ndarray


@dataclass(frozen=True)
class Nodes:
    """The graph's nodes, then the inner vertices of its edges (all metric)."""

    xy: np.ndarray  # (n_nodes, 2)
    level: np.ndarray  # (n_nodes,)
    degree: np.ndarray  # incident segments (a self-loop counts once)
    vertical: np.ndarray  # bool: touches a stairs/lift segment
    oneway: np.ndarray  # bool: a segment leaves it against its one-way direction (such nodes end chains)


@dataclass(frozen=True)
class Segments:
    """Straight segments A→B (all metric, angles in radians)."""

    a: np.ndarray  # (n_seg,) node index of end A
    b: np.ndarray  # node index of end B
    ax: np.ndarray
    ay: np.ndarray
    bx: np.ndarray
    by: np.ndarray
    length: np.ndarray  # metres (0 for a purely vertical elevator segment)
    azimuth: np.ndarray  # A→B, radians clockwise from grid north
    level_a: np.ndarray
    level_b: np.ndarray
    sigma_heading: np.ndarray  # radians
    sigma_pos: np.ndarray  # metres
    vertical: np.ndarray  # bool: stairs / elevator
    oneway: np.ndarray  # int8: +1 only A→B, −1 only B→A, 0 both (escalators, moving walkways)
    edge_row: np.ndarray  # row of the source edge in the NavGraph
    edge_id: np.ndarray  # id of the source edge
    table: np.ndarray  # (n_seg, 8) packed values for one gather per step (see _segments)
    local_table: np.ndarray  # float32 copy of ``table``, coordinates relative to GraphArrays.origin
    length32: np.ndarray  # float32 ``length``

    def __len__(self):
        return len(self.a)

    @cached_property
    def bbox(self):
        """(4, n_seg) bounding boxes: min x, max x, min y, max y (computed once)."""
        return np.stack([np.minimum(self.ax, self.bx), np.maximum(self.ax, self.bx),
                         np.minimum(self.ay, self.by), np.maximum(self.ay, self.by)])


@dataclass(frozen=True)
class Adjacency:
    """Node → incident segments as CSR (segments of node n: ``indices[indptr[n]:indptr[n+1]]``), with the values
    of each entry (node, segment) the filter's branch choice reads."""

    indptr: np.ndarray
    indices: np.ndarray
    owner: np.ndarray  # node of each entry
    slot_a: np.ndarray  # (n_seg,) position of each segment in the slice of its end A (−1 for none)
    slot_b: np.ndarray  # the same at end B (−1 for a self-loop's B)
    leave: np.ndarray  # azimuth leaving the node along the segment
    var: np.ndarray  # heading variance σθ² of the segment
    far_level: np.ndarray  # level at the segment's far end
    vertical: np.ndarray  # the segment is stairs/lift
    against: np.ndarray  # leaving the node along the segment runs against its one-way direction


@dataclass(frozen=True)
class SegmentEnds:
    """Lookups by segment end, index ``2·s + at_b`` (``at_b`` 1 for end B)."""

    node: np.ndarray  # node there
    slot: np.ndarray  # slot of the segment in that node's adjacency (−1 for a self-loop's end B)
    branching: np.ndarray  # the node offers more than one way on to a particle arriving through that end
    bundle: np.ndarray  # the arrival segment's bundle, relative to its node's first bundle (−1: no slot)
    rank: np.ndarray  # the arrival segment's rank in that bundle


@dataclass(frozen=True)
class Chains:
    """Segments joined at *through* nodes (two segments, no stairs/lift, no self-loop, no one-way choice: no
    choice to make there), laid end to end on one global abscissa (1 m between chains), so that a particle
    crossing through nodes is carried along its chain in one go.  A ring of through nodes is cut at one of
    them; a segment leaving a chain-end node is always the first or last of its chain."""

    segments: np.ndarray  # the segments, chain after chain, in chain order
    start: np.ndarray  # global abscissa of the start of each of ``segments``
    top: np.ndarray  # global abscissa of its end
    lo: np.ndarray  # (n_chain,) global abscissa of the chain's lo end
    hi: np.ndarray  # of its hi end
    length: np.ndarray  # (n_chain,)
    arrival: np.ndarray  # [2·c]: segment end (2·s + at_b) at the lo end, [2·c + 1]: at the hi end
    node: np.ndarray  # [2·c]: node at the lo end, [2·c + 1]: at the hi end
    of_segment: np.ndarray  # (n_seg,) chain of each segment
    position: np.ndarray  # (n_seg,) index of each segment in ``segments``
    forward: np.ndarray  # (n_seg,) bool: A→B runs along the chain


@dataclass(frozen=True)
class Bundles:
    """The segments leaving each node alike (same leaving azimuth to 0.01°, heading variance, stairs/lift flag,
    far-end level and one-way refusal), hence the same branch weight: the filter draws a bundle ∝ weight ×
    members, then a member uniformly (the same distribution as drawing a segment ∝ its weight)."""

    ptr: np.ndarray  # bundles of node n: [ptr[n], ptr[n + 1])
    degree: np.ndarray  # bundles per node
    count: np.ndarray  # float32 members per bundle
    log_count: np.ndarray  # float32 log of the members (the filter draws in the log domain)
    log_count_less1: np.ndarray  # float32 log of the members less the arrival segment (−∞ for none)
    start: np.ndarray  # members of bundle b: members[start[b]:start[b] + count[b]]
    members: np.ndarray
    against: np.ndarray  # leads against a one-way segment: never a way on
    leave_var: np.ndarray  # (n_bundle, 2) float32: leaving azimuth in [0, 2π), −2·σθ²
    level_dir: np.ndarray  # float32 sign of the level change of a stairs/lift bundle (0 otherwise)
    away_below: np.ndarray  # float32: leads away from target level T unless level_dir·T > away_below (see _bundles)


@dataclass(frozen=True)
class Connectors:
    """Nodes touching stairs/lift segments, and for each the node reached on every level of the graph."""

    node: np.ndarray  # (m,) node indices
    xy: np.ndarray  # (m, 2) relative to the graph arrays' origin
    level: np.ndarray  # (m,)
    reach: np.ndarray  # (m, n_levels): node of the same stairs/lift on each level, −1 where it does not go (or only
    # against an escalator's direction)
    tree: cKDTree = None  # over ``xy`` (None when there is no connector)


@dataclass(frozen=True)
class Places:
    """The walkable graph as places: cells of ``PLACE_CELL`` (x, y, half-level) each holding the pieces
    (*entries*) of the segments that cross it.  A cell's length is the mean length of its entries: overlapping
    or coincident segments (the portal graph's edges of one corridor) make one place, not one per segment."""

    xy: np.ndarray  # (m, 2) cell centres (graph CRS)
    level: np.ndarray  # (m,) level of the cell (to half a level)
    length: np.ndarray  # (m,) metres of walkable line the cell represents (mean over its entries)
    sigma_pos: np.ndarray  # (m,) σp of the cell (mean over its entries): how far from its edges people walk
    entry_ptr: np.ndarray  # (m + 1,) entries of cell c: [entry_ptr[c], entry_ptr[c + 1])
    entry_seg: np.ndarray  # segment of each entry
    entry_lo: np.ndarray  # abscissa range of the segment inside the cell
    entry_hi: np.ndarray
    tree: cKDTree = None  # over ``xy``

    def near(self, x, y, radius, level=np.nan, tolerance=0.5):
        """Cells whose centre lies within ``radius`` of (x, y) (on ``level`` ± ``tolerance`` if finite)."""
        if self.tree is None:
            return np.zeros(0, dtype=np.int64)
        cells = np.asarray(self.tree.query_ball_point((x, y), radius), dtype=np.int64)
        if np.isfinite(level) and cells.size:
            cells = cells[np.abs(self.level[cells] - level) <= tolerance]
        return cells


@dataclass(frozen=True)
class GraphArrays:
    """A navigation graph's straight segments and the filter's lookups over them, as declared parts."""

    nodes: Nodes
    segments: Segments
    adjacency: Adjacency
    ends: SegmentEnds
    chains: Chains
    bundles: Bundles
    levels: np.ndarray  # sorted distinct levels of the graph
    origin: np.ndarray  # (2,) mean node position: float32 coordinates are relative to it (so that they keep mm)
    has_oneway: bool  # some segment is one-way

    @classmethod
    def of(cls, graph):
        """The arrays of ``graph``, built once per NavGraph object and kept on it (a batch of replays, or a
        replay from every start of a walk, reuses them; NavGraphs are not changed in place)."""
        arrays = graph.__dict__.get("_graph_arrays")
        if arrays is None:
            arrays = graph.__dict__["_graph_arrays"] = cls.from_navgraph(graph)
        return arrays

    @classmethod
    def from_navgraph(cls, graph):
        """Split ``graph``'s edges into straight segments (see module doc), then derive the other parts."""
        if graph.n_edges == 0:
            raise InputError("the navigation graph has no edge")
        node_xy, node_level, pieces = _split_edges(graph)
        origin = node_xy.mean(axis=0) if len(node_xy) else np.zeros(2)
        segments = _segments(graph, pieces, origin)
        adjacency = _adjacency(segments, len(node_xy))
        nodes = _nodes(node_xy, node_level, segments, adjacency)
        end_node = np.column_stack([segments.a, segments.b]).ravel()
        end_slot = np.column_stack([adjacency.slot_a, adjacency.slot_b]).ravel()
        bundles, end_bundle, end_rank = _bundles(nodes, adjacency, end_node, end_slot)
        ends = SegmentEnds(node=end_node, slot=end_slot, branching=nodes.degree[end_node] - (end_slot >= 0) > 1,
                           bundle=end_bundle, rank=end_rank)
        levels = np.unique(np.concatenate([graph.edge_level_from, graph.edge_level_to]))
        return cls(nodes=nodes, segments=segments, adjacency=adjacency, ends=ends,
                   chains=_chains(segments, adjacency, nodes, end_node), bundles=bundles,
                   levels=levels[np.isfinite(levels)], origin=origin, has_oneway=bool(segments.oneway.any()))

    @property
    def n_segments(self):
        return len(self.segments)

    @property
    def max_degree(self):
        return int(np.max(self.nodes.degree)) if len(self.nodes.degree) else 0

    @cached_property
    def connectors(self):
        """:class:`Connectors` of the graph (computed once; the filter's stairs/lift transfers use them)."""
        import networkx as nx

        s, nodes = self.segments, self.nodes
        vert = np.flatnonzero(s.vertical)
        if vert.size == 0:
            return Connectors(np.zeros(0, np.int64), np.zeros((0, 2)), np.zeros(0),
                              np.zeros((0, len(self.levels)), np.int64))
        # the ways a stairs/lift/escalator segment can be taken: both, or only its one-way direction
        a, b, oneway = s.a[vert], s.b[vert], s.oneway[vert]
        vg = nx.DiGraph()
        vg.add_edges_from(zip(a[oneway >= 0].tolist(), b[oneway >= 0].tolist()))
        vg.add_edges_from(zip(b[oneway <= 0].tolist(), a[oneway <= 0].tolist()))
        connected = np.array(sorted(vg.nodes), dtype=np.int64)
        reach = np.full((len(connected), len(self.levels)), -1, dtype=np.int64)
        for i, node in enumerate(connected.tolist()):  # few stairs/lifts: a Python loop once per graph
            ahead = np.array(sorted(nx.descendants(vg, node) | {node}), dtype=np.int64)
            for li, level in enumerate(self.levels):
                on = ahead[np.abs(nodes.level[ahead] - level) < 0.25]
                if on.size:  # each node reaches the nearest node on that level it can get to (never against
                    # an escalator's direction)
                    reach[i, li] = on[np.argmin(np.hypot(*(nodes.xy[on] - nodes.xy[node]).T))]
        xy = nodes.xy[connected] - self.origin
        return Connectors(connected, xy, nodes.level[connected], reach, cKDTree(xy))

    @cached_property
    def places(self):
        """:class:`Places` of the graph (computed once): every segment cut where it crosses the lines of a grid of
        ``PLACE_CELL``; each piece is one entry of the cell (x, y, half-level) holding its middle."""
        c = PLACE_CELL
        entry_seg, lo_t, hi_t = _grid_pieces(self.segments, c)
        ln = self.segments.length[entry_seg]
        x, y, level, _ = self.positions(entry_seg, (lo_t + hi_t) / 2.0 * ln)
        key = np.column_stack([np.floor(x / c), np.floor(y / c), np.round(2.0 * level)]).astype(np.int64)
        key -= key.min(axis=0)
        span = key.max(axis=0) + 1
        code = (key[:, 0] * span[1] + key[:, 1]) * span[2] + key[:, 2]
        _, first, cell_of = np.unique(code, return_index=True, return_inverse=True)
        order = np.argsort(cell_of.ravel(), kind="stable")
        cell_of = cell_of.ravel()[order]
        entry_seg, lo, hi = entry_seg[order], (lo_t * ln)[order], (hi_t * ln)[order]
        n_cells = len(first)
        per_cell = np.bincount(cell_of, minlength=n_cells)
        length = np.bincount(cell_of, weights=hi - lo, minlength=n_cells) / np.maximum(per_cell, 1)
        sigma = np.bincount(cell_of, weights=self.segments.sigma_pos[entry_seg], minlength=n_cells) / np.maximum(
            per_cell, 1)
        xy = (np.floor(np.column_stack([x[first], y[first]]) / c) + 0.5) * c
        return Places(xy=xy, level=np.round(2.0 * level[first]) / 2.0, length=length, sigma_pos=np.nan_to_num(sigma),
                      entry_ptr=np.concatenate([[0], np.cumsum(per_cell)]), entry_seg=entry_seg, entry_lo=lo,
                      entry_hi=hi, tree=cKDTree(xy) if n_cells else None)

    def positions(self, seg, dp):
        """(x, y, level, rows) of particles at abscissa ``dp`` on segments ``seg``; ``rows`` is the
        gathered ``segments.table`` of their segments."""
        rows = self.segments.table.take(seg, axis=0)
        x = rows[:, 0] + dp * rows[:, 2]
        y = rows[:, 1] + dp * rows[:, 3]
        level = rows[:, 4] + dp * rows[:, 5]
        return x, y, level, rows

    def local_positions(self, seg, dp):
        """float32 (x, y, level, rows) of particles, x and y relative to ``origin`` (rows of one (3, n)
        array: ``x.base`` stacks them for one matrix product); ``rows`` is the gathered
        ``segments.local_table`` (ax, ay, ux, uy, level_a, level slope, azimuth, σθ²)."""
        rows = self.segments.local_table.take(seg, axis=0)
        xyl = np.empty((3, len(seg)), dtype=np.float32)
        for i, (start, slope) in enumerate(((0, 2), (1, 3), (4, 5))):
            np.multiply(rows[:, slope], dp, out=xyl[i])
            xyl[i] += rows[:, start]
        return xyl[0], xyl[1], xyl[2], rows

    def level_index(self, level):
        """Index into ``levels`` of the nearest graph level of each value."""
        if len(self.levels) < 2:
            return np.zeros(np.shape(level), dtype=np.int64)
        return np.searchsorted((self.levels[1:] + self.levels[:-1]) / 2.0, level)

    def _project_on(self, sel, x, y):
        """:class:`Projection` of (x, y) on the segments ``sel`` (an index array or a slice)."""
        s = self.segments
        ax, ay = s.ax[sel], s.ay[sel]
        dx, dy = s.bx[sel] - ax, s.by[sel] - ay
        l2 = dx * dx + dy * dy
        t = np.divide((x - ax) * dx + (y - ay) * dy, l2, out=np.zeros_like(l2), where=l2 > 0)
        t = np.clip(t, 0.0, 1.0)
        return Projection(np.hypot(ax + t * dx - x, ay + t * dy - y), t * s.length[sel])

    def project(self, x, y):
        """Project one point on every segment: :class:`Projection` (distance, abscissa) arrays over segments."""
        return self._project_on(slice(None), x, y)

    def within(self, x, y, radius):
        """:class:`SegmentHits` (segment, distance, abscissa) within ``radius`` of (x, y), only the segments whose
        bounding box comes within ``radius`` projected (POI resets and recoveries call this at run time)."""
        lo_x, hi_x, lo_y, hi_y = self.segments.bbox
        near = (lo_x <= x + radius) & (hi_x >= x - radius) & (lo_y <= y + radius) & (hi_y >= y - radius)
        idx = near.nonzero()[0]
        dist, dp = self._project_on(idx, x, y)
        keep = dist <= radius
        return SegmentHits(idx[keep], dist[keep], dp[keep])

    def level_at(self, seg, dp):
        """Level of the particles at abscissa ``dp`` on segments ``seg``."""
        table = self.segments.table
        return table[seg, 4] + dp * table[seg, 5]

    def segments_on_level(self, level, seg=slice(None), tolerance=0.5):
        """Mask of the segments ``seg`` (default: all) whose level span comes within ``tolerance`` of ``level``."""
        level_a, level_b = self.segments.level_a[seg], self.segments.level_b[seg]
        lo = np.minimum(level_a, level_b) - tolerance
        hi = np.maximum(level_a, level_b) + tolerance
        return (level >= lo) & (level <= hi)


def _edge_vertices(graph, j):
    """(xy, level) of the distinct vertices of edge ``j`` (a purely vertical edge, an elevator shaft, keeps two
    coincident ones: one zero-length segment), levels interpolated by curvilinear abscissa."""
    xy = np.asarray(graph.edge_geometry[j].coords, dtype=float)[:, :2]
    steps = np.hypot(*np.diff(xy, axis=0).T)
    xy = xy[np.concatenate([[True], steps > _EPS])]  # drop repeated vertices
    if len(xy) < 2:
        xy = np.vstack([xy[0], xy[0]])
    cum = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))])
    frac = cum / cum[-1] if cum[-1] > 0 else np.linspace(0.0, 1.0, len(cum))
    return xy, graph.edge_level_from[j] + (graph.edge_level_to[j] - graph.edge_level_from[j]) * frac


class _Pieces(NamedTuple):
    """The straight segments of a graph's edges, before their derived values."""

    a: np.ndarray
    b: np.ndarray
    pa: np.ndarray  # (n, 2) coordinates of end A
    pb: np.ndarray
    level_a: np.ndarray
    level_b: np.ndarray
    rows: np.ndarray  # source edge row


def _split_edges(graph):
    """(node xy, node level, :class:`_Pieces`): each edge cut at its vertices, the inner vertices numbered as
    nodes after the graph's own."""
    index = graph.node_index()
    node_xy = [np.asarray(graph.node_xy, dtype=float).reshape(-1, 2)]
    node_level = [np.asarray(graph.node_level, dtype=float)]
    n_nodes = graph.n_nodes
    seg_a, seg_b, coords_a, coords_b, lev_a, lev_b, rows = [], [], [], [], [], [], []
    for j in range(graph.n_edges):
        a, b = int(graph.edge_a[j]), int(graph.edge_b[j])
        if a not in index or b not in index:
            raise InputError(f"edge {int(graph.edge_id[j])} joins node(s) absent from the node list",
                             feature=int(graph.edge_id[j]))
        xy, lv = _edge_vertices(graph, j)
        inner = len(xy) - 2
        ids = [index[a]] + list(range(n_nodes, n_nodes + inner)) + [index[b]]
        if inner:
            node_xy.append(xy[1:-1])
            node_level.append(lv[1:-1])
            n_nodes += inner
        seg_a.extend(ids[:-1])
        seg_b.extend(ids[1:])
        coords_a.append(xy[:-1])
        coords_b.append(xy[1:])
        lev_a.append(lv[:-1])
        lev_b.append(lv[1:])
        rows.extend([j] * (len(xy) - 1))
    pieces = _Pieces(np.asarray(seg_a, dtype=np.int64), np.asarray(seg_b, dtype=np.int64), np.vstack(coords_a),
                     np.vstack(coords_b), np.concatenate(lev_a), np.concatenate(lev_b),
                     np.asarray(rows, dtype=np.int64))
    return np.vstack(node_xy), np.concatenate(node_level), pieces


def _segments(graph, pieces, origin):
    """:class:`Segments` of the pieces, with the edge values they inherit and their packed tables."""
    pa, pb, rows = pieces.pa, pieces.pb, pieces.rows
    ax, ay, bx, by = pa[:, 0].copy(), pa[:, 1].copy(), pb[:, 0].copy(), pb[:, 1].copy()
    length = np.hypot(bx - ax, by - ay)
    az = azimuth(bx - ax, by - ay)
    kinds = np.asarray(graph.edge_kind, dtype=object)[rows]
    sloped = graph.edge_level_from[rows] != graph.edge_level_to[rows]
    sigma_heading = np.radians(np.asarray(graph.edge_sigma_heading, dtype=float)[rows])
    # rows of 8 values: ax, ay, ux, uy (A→B unit vector, 0 for a lift shaft), level_a, level slope per metre,
    # azimuth, heading variance σθ² (infinite in a lift shaft: no heading there); as float32, 32 bytes, which
    # numpy gathers with a fixed-size copy
    inv = np.divide(1.0, length, out=np.zeros_like(length), where=length > 0)
    table = np.column_stack([ax, ay, (bx - ax) * inv, (by - ay) * inv, pieces.level_a,
                             (pieces.level_b - pieces.level_a) * inv, az,
                             np.where(length > 0, sigma_heading ** 2, np.inf)])
    local = table.copy()
    local[:, :2] -= origin
    return Segments(a=pieces.a, b=pieces.b, ax=ax, ay=ay, bx=bx, by=by, length=length, azimuth=az,
                    level_a=pieces.level_a, level_b=pieces.level_b, sigma_heading=sigma_heading,
                    sigma_pos=np.asarray(graph.edge_sigma_pos, dtype=float)[rows],
                    vertical=np.isin(kinds.astype(str), VERTICAL_KINDS) | sloped,
                    oneway=np.asarray(graph.edge_oneway, dtype=np.int8)[rows],  # segments run A→B like their edge
                    edge_row=rows, edge_id=np.asarray(graph.edge_id, dtype=np.int64)[rows], table=table,
                    local_table=local.astype(np.float32), length32=length.astype(np.float32))


def _adjacency(s, n_nodes):
    """:class:`Adjacency` of segments ``s`` over ``n_nodes`` nodes: each segment under both of its end nodes
    (once for a self-loop), ordered by node then segment."""
    n_seg = len(s.a)
    ends = np.concatenate([s.a, s.b])
    segs = np.concatenate([np.arange(n_seg), np.arange(n_seg)])
    loop = np.concatenate([np.zeros(n_seg, bool), s.a == s.b])
    ends, segs = ends[~loop], segs[~loop]
    indices = segs[np.lexsort((segs, ends))].astype(np.int64)
    indptr = np.zeros(n_nodes + 1, dtype=np.int64)
    np.add.at(indptr, ends + 1, 1)
    indptr = np.cumsum(indptr)
    # position of each segment in the adjacency slice of its end A / end B (−1 for a self-loop's B)
    slot = np.arange(len(indices)) - np.repeat(indptr[:-1], np.diff(indptr))
    owner = np.repeat(np.arange(n_nodes), np.diff(indptr))
    at_a = owner == s.a[indices]
    slot_a = np.full(n_seg, -1, dtype=np.int64)
    slot_b = np.full(n_seg, -1, dtype=np.int64)
    slot_a[indices[at_a]] = slot[at_a]
    slot_b[indices[~at_a]] = slot[~at_a]
    return Adjacency(indptr=indptr, indices=indices, owner=owner, slot_a=slot_a, slot_b=slot_b,
                     leave=s.azimuth[indices] + np.where(at_a, 0.0, np.pi), var=s.table[indices, 7],
                     far_level=np.where(at_a, s.level_b[indices], s.level_a[indices]), vertical=s.vertical[indices],
                     against=s.oneway[indices] == np.where(at_a, -1, 1))


def _nodes(xy, level, s, adj):
    """:class:`Nodes` at ``xy``/``level`` with their degree and the stairs/lift and one-way flags."""
    n_nodes = len(adj.indptr) - 1
    touches = np.zeros(n_nodes, dtype=bool)
    touches[s.a[s.vertical]] = True
    touches[s.b[s.vertical]] = True
    oneway = np.zeros(n_nodes, dtype=bool)
    oneway[adj.owner[adj.against]] = True
    return Nodes(xy=xy, level=level, degree=np.diff(adj.indptr), vertical=touches, oneway=oneway)


def _chains(s, adj, nodes, end_node):
    """:class:`Chains` of the segments (see its doc)."""
    beyond = _beyond_through_nodes(s, adj, nodes)
    order, forward, chain_of, starts = _walk_chains(s.a.tolist(), s.b.tolist(), beyond)
    n_chain = len(starts) - 1
    lengths = s.length[order]
    chain_len = np.add.reduceat(lengths, starts[:-1]) if n_chain else np.zeros(0)
    base = np.concatenate([[0.0], np.cumsum(chain_len + 1.0)])[:-1]  # 1 m between consecutive chains
    run = np.concatenate([[0.0], np.cumsum(lengths)])[:-1]
    cum = run + np.repeat(base - run[starts[:-1]], np.diff(starts))  # global abscissa of each segment's start
    position = np.empty(len(s.a), dtype=np.int64)
    position[order] = np.arange(len(order))
    first_seg, last_seg = order[starts[:-1]], order[starts[1:] - 1]
    lo_end = 2 * first_seg + ~forward[first_seg]  # lo end of the first segment: A when it runs forward
    hi_end = 2 * last_seg + forward[last_seg]
    arrival = np.column_stack([lo_end, hi_end]).ravel()
    return Chains(segments=order, start=cum, top=cum + lengths, lo=base, hi=base + chain_len, length=chain_len,
                  arrival=arrival, node=end_node[arrival], of_segment=chain_of, position=position, forward=forward)


def _beyond_through_nodes(s, adj, nodes):
    """(n_seg, 2): the segment beyond end A / end B of each segment, −1 where that end is not a *through* node
    (two segments, no stairs/lift, no self-loop, no one-way choice)."""
    n_seg = len(s.a)
    loop = s.a == s.b
    loop_node = np.zeros(len(nodes.degree), dtype=bool)
    loop_node[s.a[loop]] = True
    through = (nodes.degree == 2) & ~nodes.vertical & ~loop_node & ~nodes.oneway
    first = adj.indices[adj.indptr[:-1].clip(max=len(adj.indices) - 1)]
    second = adj.indices[(adj.indptr[:-1] + 1).clip(max=len(adj.indices) - 1)]
    beyond = np.full((n_seg, 2), -1, dtype=np.int64)
    for col, node in ((0, s.a), (1, s.b)):
        ok = through[node]
        other = np.where(first[node] == np.arange(n_seg), second[node], first[node])
        beyond[ok, col] = other[ok]
    return beyond


def _walk_chains(seg_a, seg_b, beyond):
    """(order, forward, chain of each segment, chain starts in ``order`` + its length): each chain walked from an
    end segment, then the rings (a Python walk over segments, once per graph: the chain order is inherently
    sequential)."""
    n_seg = len(seg_a)
    order, fwd, chain_of, starts = [], np.zeros(n_seg, dtype=bool), np.full(n_seg, -1, dtype=np.int64), []
    beyond_l = beyond.tolist()
    ends_first = np.flatnonzero((beyond[:, 0] < 0) | (beyond[:, 1] < 0)).tolist()
    for start in ends_first + list(range(n_seg)):
        if chain_of[start] >= 0:
            continue
        c = len(starts)
        starts.append(len(order))
        # orientation of the first segment: leave its chain end (or, in a ring, any end) behind
        forward = beyond_l[start][0] < 0 or beyond_l[start][1] >= 0
        s = start
        while s >= 0 and chain_of[s] < 0:
            chain_of[s] = c
            fwd[s] = forward
            order.append(s)
            nxt = beyond_l[s][1 if forward else 0]
            if nxt < 0:
                break
            node = seg_b[s] if forward else seg_a[s]
            forward = seg_a[nxt] == node
            s = nxt
    return (np.asarray(order, dtype=np.int64), fwd, chain_of, np.asarray(starts + [len(order)], dtype=np.int64))


def _bundles(nodes, adj, end_node, end_slot):
    """(:class:`Bundles`, bundle of each segment end, its rank there): the entries of each node grouped by leaving
    azimuth (to 0.01°), heading variance, stairs/lift flag, far-end level and one-way refusal."""
    n_nodes = len(nodes.degree)
    owner = adj.owner
    leave = np.mod(adj.leave, 2 * np.pi)
    keys = np.column_stack([owner, np.round(np.degrees(leave) * 100.0), np.nan_to_num(adj.var, posinf=-1.0),
                            adj.vertical, np.nan_to_num(adj.far_level), adj.against])
    first, bundle, count = np.unique(keys, axis=0, return_index=True, return_inverse=True, return_counts=True)[1:]
    bundle = bundle.ravel()  # numpy < 2 and ≥ 2 shape the inverse differently
    ptr = np.searchsorted(owner[first], np.arange(n_nodes + 1))
    with np.errstate(divide="ignore"):  # log 0 = −∞: a bundle holding only the arrival segment is no way on
        log_count = np.log(count).astype(np.float32)
        log_count_less1 = np.log(count - 1.0).astype(np.float32)
    start = np.cumsum(count) - count
    order = np.argsort(bundle, kind="stable")
    rank = np.empty(len(bundle), dtype=np.int64)
    rank[order] = np.arange(len(bundle)) - start[bundle[order]]
    has = end_slot >= 0
    csr = adj.indptr[end_node[has]] + end_slot[has]
    end_bundle = np.full(len(end_slot), -1, dtype=np.int64)
    end_bundle[has] = bundle[csr] - ptr[end_node[has]]
    end_rank = np.zeros(len(end_slot), dtype=np.int64)
    end_rank[has] = rank[csr]
    # the filter's barometric test per bundle: a stairs/lift bundle leads away from a target level T (is farther
    # from it at its far end than at its node, to 1e-6) unless level_dir·T > away_below, with level_dir the sign
    # of its level change and away_below = level_dir·(mid-level) + 5e-7; non-vertical bundles: level_dir 0 and
    # away_below −1, never away
    rise = adj.far_level[first] - nodes.level[owner[first]]
    vertical = adj.vertical[first]
    level_dir = np.where(vertical, np.sign(rise), 0.0).astype(np.float32)
    mid = nodes.level[owner[first]] + rise / 2.0
    bundles = Bundles(ptr=ptr, degree=np.diff(ptr), count=count.astype(np.float32), log_count=log_count,
                      log_count_less1=log_count_less1, start=start, members=adj.indices[order],
                      against=adj.against[first],
                      leave_var=np.column_stack([leave[first], -2.0 * adj.var[first]]).astype(np.float32),
                      level_dir=level_dir,
                      away_below=np.where(vertical, level_dir * np.nan_to_num(mid) + 5e-7, -1.0).astype(np.float32))
    return bundles, end_bundle, end_rank


def _grid_pieces(s, cell):
    """(segment, lo, hi fraction) of the pieces of the segments of positive length cut at the grid lines
    x = k·cell and y = k·cell."""
    seg = np.flatnonzero(s.length > 0)  # a lift shaft has no length: no place
    ax, ay, bx, by = s.ax[seg], s.ay[seg], s.bx[seg], s.by[seg]
    cuts, owner = [np.zeros(seg.size), np.ones(seg.size)], [np.arange(seg.size)] * 2
    for a, b in ((ax, bx), (ay, by)):  # the grid lines x = k·c (then y = k·c) between the two ends
        first = np.floor(np.minimum(a, b) / cell) + 1.0
        count = np.maximum(np.floor(np.maximum(a, b) / cell) - first + 1.0, 0).astype(np.int64)
        who = np.repeat(np.arange(seg.size), count)
        line = (first[who] + np.arange(who.size) - np.repeat(np.cumsum(count) - count, count)) * cell
        cuts.append(np.clip((line - a[who]) / (b[who] - a[who]), 0.0, 1.0))
        owner.append(who)
    t, who = np.concatenate(cuts), np.concatenate(owner)
    order = np.lexsort((t, who))
    t, who = t[order], who[order]
    piece = (who[1:] == who[:-1]) & (t[1:] > t[:-1] + 1e-12)  # consecutive cuts of one segment
    return seg[who[:-1][piece]], t[:-1][piece], t[1:][piece]
