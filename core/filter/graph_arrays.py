"""A :class:`~pednav.core.navgraph.NavGraph` as flat straight-segment arrays for the filter.

Every edge polyline is split at its vertices into straight segments (the
intermediate vertices become extra nodes), so that a particle on a segment
has one azimuth.  Node ``i < graph.n_nodes`` is row ``i`` of the graph's
nodes; extra nodes follow.  Adjacency node → incident segments is CSR
(``indptr``, ``indices``).  Levels are interpolated along vertical
(stairs/elevator) edges by curvilinear abscissa.
"""

from dataclasses import dataclass
from functools import cached_property

import numpy as np
from scipy.spatial import cKDTree

from ..angles import azimuth
from ..errors import InputError
from ..vocabulary import VERTICAL_KINDS

_EPS = 1e-9
PLACE_CELL = 1.0  # m: side of the cells that make overlapping segments one place (see GraphArrays.places)


@dataclass
class Connectors:
    """Nodes touching stairs/lift segments, and for each the node reached on every level of the graph."""

    node: np.ndarray  # (m,) node indices
    xy: np.ndarray  # (m, 2) relative to the graph arrays' origin
    level: np.ndarray  # (m,)
    reach: np.ndarray  # (m, n_levels): node of the same stairs/lift on each level, −1 where it does not go (or only
    # against an escalator's direction)
    tree: cKDTree = None  # over ``xy`` (None when there is no connector)


@dataclass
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


@dataclass
class GraphArrays:
    """Straight segments of a navigation graph (all metric, angles in radians)."""

    node_xy: np.ndarray  # (n_nodes, 2)
    node_level: np.ndarray  # (n_nodes,)
    seg_a: np.ndarray  # (n_seg,) node index of end A
    seg_b: np.ndarray  # node index of end B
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
    edge_row: np.ndarray  # row of the source edge in the NavGraph
    edge_id: np.ndarray  # id of the source edge
    indptr: np.ndarray  # CSR: segments incident to node n are indices[indptr[n]:indptr[n+1]]
    indices: np.ndarray
    levels: np.ndarray  # sorted distinct levels of the graph
    table: np.ndarray = None  # (n_seg, 8) packed per-segment values for one gather per step (see _pack)
    seg_oneway: np.ndarray = None  # int8: +1 only A→B, −1 only B→A, 0 both (escalators, moving walkways)

    def __post_init__(self):
        self.table = self._pack()
        if self.seg_oneway is None:
            self.seg_oneway = np.zeros(len(self.seg_a), dtype=np.int8)
        self.has_oneway = bool(self.seg_oneway.any())
        # position of each segment in the adjacency slice of its end A / end B (−1 for a self-loop's B)
        slot = np.arange(len(self.indices)) - np.repeat(self.indptr[:-1], np.diff(self.indptr))
        owner = np.repeat(np.arange(len(self.indptr) - 1), np.diff(self.indptr))
        self.slot_a = np.full(len(self.seg_a), -1, dtype=np.int64)
        self.slot_b = np.full(len(self.seg_a), -1, dtype=np.int64)
        at_a = owner == self.seg_a[self.indices]
        self.slot_a[self.indices[at_a]] = slot[at_a]
        at_b = ~at_a
        self.slot_b[self.indices[at_b]] = slot[at_b]
        touches = np.zeros(len(self.indptr) - 1, dtype=bool)
        touches[self.seg_a[self.vertical]] = True
        touches[self.seg_b[self.vertical]] = True
        self.node_vertical = touches  # node touches a stairs/lift segment
        # per CSR entry (node, incident segment): leaving azimuth, heading variance, level at the far end
        at = owner == self.seg_a[self.indices]
        self.csr_leave = self.azimuth[self.indices] + np.where(at, 0.0, np.pi)
        self.csr_var = self.table[self.indices, 7]
        self.csr_far_level = np.where(at, self.level_b[self.indices], self.level_a[self.indices])
        self.csr_vertical = self.vertical[self.indices]
        # per CSR entry: leaving the node along the segment runs against its one-way direction; such nodes end
        # chains, so that the filter chooses (and refuses) the way on there
        self.csr_against = self.seg_oneway[self.indices] == np.where(at, -1, 1)
        self.node_oneway = np.zeros(len(self.indptr) - 1, dtype=bool)
        self.node_oneway[owner[self.csr_against]] = True
        self._pack_fast()
        self._bundle()

    def _pack_fast(self):
        """float32 copies for the filter's hot loop: per-segment rows of 8 values (32 bytes: numpy gathers
        such rows with a fixed-size copy) with coordinates relative to ``origin`` (so that float32 keeps mm),
        flat (segment, end) → node / slot lookups, and the chains (:meth:`_chain`)."""
        self.origin = self.node_xy.mean(axis=0) if len(self.node_xy) else np.zeros(2)
        local = self.table.copy()
        local[:, :2] -= self.origin
        self.fast_table = local.astype(np.float32)
        self.length32 = self.length.astype(np.float32)
        self.degree = np.diff(self.indptr)
        self.end_node = np.column_stack([self.seg_a, self.seg_b]).ravel()  # [2·s + at_b]
        # [2·s + at_b]: slot of segment s in its node's adjacency (−1 for a self-loop's end B)
        self.end_slot = np.column_stack([self.slot_a, self.slot_b]).ravel()
        # [2·s + at_b]: the node there offers more than one way on to a particle arriving through that end
        self.end_branching = self.degree[self.end_node] - (self.end_slot >= 0) > 1
        self._chain()

    def _chain(self):
        """Join the segments meeting at *through* nodes (two segments, no stairs/lift, no self-loop: no choice
        to make there) into *chains*, laid end to end on one global abscissa ``chain_cum`` (1 m apart), so
        that a particle crossing through nodes is carried along its chain in one go and located on it by a short
        walk (the portal graph's polylines have ~4 vertices, and short stubs at every door).

        Per segment: ``seg_chain``, ``seg_pos`` (its index in ``chain_seg``), ``seg_fwd`` (A→B runs along the
        chain).  Per chain: ``chain_lo`` / ``chain_hi`` (global abscissae of its ends), ``chain_node`` (2·c:
        node at the lo end, 2·c + 1: at the hi end) and ``chain_arrival`` (the same, as the segment end of the
        chain's first / last segment there), ``chain_len``.  A ring of through nodes is cut at one of them.  A
        segment leaving a chain-end node is always the first or last of its chain: it is entered at a chain end."""
        n_seg = len(self.seg_a)
        loop = self.seg_a == self.seg_b
        loop_node = np.zeros(len(self.indptr) - 1, dtype=bool)
        loop_node[self.seg_a[loop]] = True
        through = (self.degree == 2) & ~self.node_vertical & ~loop_node & ~self.node_oneway
        first = self.indices[self.indptr[:-1].clip(max=len(self.indices) - 1)]
        second = self.indices[(self.indptr[:-1] + 1).clip(max=len(self.indices) - 1)]
        # segment beyond end A / end B of each segment (−1 when that end is not a through node)
        beyond = np.full((n_seg, 2), -1, dtype=np.int64)
        for col, node in ((0, self.seg_a), (1, self.seg_b)):
            ok = through[node]
            other = np.where(first[node] == np.arange(n_seg), second[node], first[node])
            beyond[ok, col] = other[ok]
        order, fwd, chain_of, starts = [], np.zeros(n_seg, dtype=bool), np.full(n_seg, -1, dtype=np.int64), []
        seg_a, seg_b, beyond_l = self.seg_a.tolist(), self.seg_b.tolist(), beyond.tolist()
        # walk each chain from an end segment, then the rings (a Python walk over segments, once per graph: the
        # chain order is inherently sequential)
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
        order = np.asarray(order, dtype=np.int64)
        n_chain = len(starts)
        starts = np.asarray(starts + [len(order)], dtype=np.int64)
        lengths = self.length[order]
        chain_len = np.add.reduceat(lengths, starts[:-1]) if n_chain else np.zeros(0)
        base = np.concatenate([[0.0], np.cumsum(chain_len + 1.0)])[:-1]  # 1 m between consecutive chains
        run = np.concatenate([[0.0], np.cumsum(lengths)])[:-1]
        cum = run + np.repeat(base - run[starts[:-1]], np.diff(starts))  # global abscissa of each segment's start
        self.chain_seg, self.chain_cum, self.chain_top = order, cum, cum + lengths  # top: end of each segment
        self.seg_chain, self.seg_fwd = chain_of, fwd
        self.seg_pos = np.empty(n_seg, dtype=np.int64)
        self.seg_pos[order] = np.arange(len(order))
        self.chain_lo, self.chain_hi, self.chain_len = base, base + chain_len, chain_len
        first_seg, last_seg = order[starts[:-1]], order[starts[1:] - 1]
        lo_end = 2 * first_seg + ~fwd[first_seg]  # lo end of the first segment: A when it runs forward
        hi_end = 2 * last_seg + fwd[last_seg]
        self.chain_arrival = np.column_stack([lo_end, hi_end]).ravel()
        self.chain_node = self.end_node[self.chain_arrival]

    def _bundle(self):
        """Group the segments leaving each node alike into *bundles*: same leaving azimuth (to 0.01°), heading
        variance, stairs/lift flag and far-end level, hence the same branch weight.  The portal graph joins
        every pair of portals of a scene, so the segments leaving a door mostly overlap: on HCU a node crossing
        weighs ~7 bundles instead of ~80 segments.  The filter draws a bundle ∝ weight × members, then a member
        uniformly (the same distribution as drawing a segment ∝ its weight)."""
        n_nodes = len(self.indptr) - 1
        owner = np.repeat(np.arange(n_nodes), self.degree)
        leave = np.mod(self.csr_leave, 2 * np.pi)
        keys = np.column_stack([owner, np.round(np.degrees(leave) * 100.0), np.nan_to_num(self.csr_var, posinf=-1.0),
                                self.csr_vertical, np.nan_to_num(self.csr_far_level), self.csr_against])
        first, bundle, count = np.unique(keys, axis=0, return_index=True, return_inverse=True,
                                         return_counts=True)[1:]
        bundle = bundle.ravel()  # numpy < 2 and ≥ 2 shape the inverse differently
        self.bundle_ptr = np.searchsorted(owner[first], np.arange(n_nodes + 1))  # bundles of node n: [ptr[n], ptr[n+1])
        self.bundle_degree = np.diff(self.bundle_ptr)
        self.bundle_count = count.astype(np.float32)
        self.bundle_against = self.csr_against[first]  # leads against a one-way segment: never a way on
        with np.errstate(divide="ignore"):  # log 0 = −∞: a bundle holding only the arrival segment is no way on
            # log of the members, and of the members less the arrival segment (the filter draws in the log domain)
            self.bundle_log_count = np.log(count).astype(np.float32)
            self.bundle_log_count_less1 = np.log(count - 1.0).astype(np.float32)
        self.bundle_start = np.cumsum(count) - count  # members of bundle b: members[start[b]:start[b] + count[b]]
        order = np.argsort(bundle, kind="stable")
        self.bundle_members = self.indices[order]
        rank = np.empty(len(bundle), dtype=np.int64)
        rank[order] = np.arange(len(bundle)) - self.bundle_start[bundle[order]]
        # [2·s + at_b]: the arrival segment's bundle, relative to its node's first bundle (−1 where the end has no
        # slot), and its rank in it
        has = self.end_slot >= 0
        csr = self.indptr[self.end_node[has]] + self.end_slot[has]
        self.end_bundle = np.full(len(self.end_slot), -1, dtype=np.int64)
        self.end_bundle[has] = bundle[csr] - self.bundle_ptr[self.end_node[has]]
        self.end_rank = np.zeros(len(self.end_slot), dtype=np.int64)
        self.end_rank[has] = rank[csr]
        # per bundle: leaving azimuth in [0, 2π) and −2·σθ² (float32 pairs: one 8-byte gather per bundle)
        self.bundle_leave_var = np.column_stack([leave[first], -2.0 * self.csr_var[first]]).astype(np.float32)
        # the filter's barometric test per bundle: a stairs/lift bundle leads away from a target level T (is
        # farther from it at its far end than at its node, to 1e-6) unless level_dir·T > away_below, with level_dir
        # the sign of its level change and away_below = level_dir·(mid-level) + 5e-7; non-vertical bundles:
        # level_dir 0 and away_below −1, never away
        rise = self.csr_far_level[first] - self.node_level[owner[first]]
        vertical = self.csr_vertical[first]
        self.bundle_level_dir = np.where(vertical, np.sign(rise), 0.0).astype(np.float32)
        mid = self.node_level[owner[first]] + rise / 2.0
        self.bundle_away_below = np.where(vertical, self.bundle_level_dir * np.nan_to_num(mid) + 5e-7,
                                          -1.0).astype(np.float32)

    def _pack(self):
        """Columns: ax, ay, ux, uy (A→B unit vector, 0 for a lift shaft), level_a, level slope per metre,
        azimuth, heading variance σθ² (infinite in a lift shaft: no heading there)."""
        inv = np.divide(1.0, self.length, out=np.zeros_like(self.length), where=self.length > 0)
        var = np.where(self.length > 0, self.sigma_heading ** 2, np.inf)
        return np.column_stack([self.ax, self.ay, (self.bx - self.ax) * inv, (self.by - self.ay) * inv,
                                self.level_a, (self.level_b - self.level_a) * inv, self.azimuth, var])

    @cached_property
    def connectors(self):
        """:class:`Connectors` of the graph (computed once; the filter's stairs/lift transfers use them)."""
        import networkx as nx

        vert = np.flatnonzero(self.vertical)
        if vert.size == 0:
            return Connectors(np.zeros(0, np.int64), np.zeros((0, 2)), np.zeros(0),
                              np.zeros((0, len(self.levels)), np.int64))
        # the ways a stairs/lift/escalator segment can be taken: both, or only its one-way direction
        a, b, oneway = self.seg_a[vert], self.seg_b[vert], self.seg_oneway[vert]
        vg = nx.DiGraph()
        vg.add_edges_from(zip(a[oneway >= 0].tolist(), b[oneway >= 0].tolist()))
        vg.add_edges_from(zip(b[oneway <= 0].tolist(), a[oneway <= 0].tolist()))
        nodes = np.array(sorted(vg.nodes), dtype=np.int64)
        reach = np.full((len(nodes), len(self.levels)), -1, dtype=np.int64)
        for i, node in enumerate(nodes.tolist()):  # few stairs/lifts: a Python loop once per graph
            ahead = np.array(sorted(nx.descendants(vg, node) | {node}), dtype=np.int64)
            for li, level in enumerate(self.levels):
                on = ahead[np.abs(self.node_level[ahead] - level) < 0.25]
                if on.size:  # each node reaches the nearest node on that level it can get to (never against
                    # an escalator's direction)
                    reach[i, li] = on[np.argmin(np.hypot(*(self.node_xy[on] - self.node_xy[node]).T))]
        xy = self.node_xy[nodes] - self.origin
        return Connectors(nodes, xy, self.node_level[nodes], reach, cKDTree(xy))

    @cached_property
    def places(self):
        """:class:`Places` of the graph (computed once): every segment cut where it crosses the lines of a grid of
        ``PLACE_CELL``; each piece is one entry of the cell (x, y, half-level) holding its middle."""
        c = PLACE_CELL
        seg = np.flatnonzero(self.length > 0)  # a lift shaft has no length: no place
        ax, ay, bx, by = self.ax[seg], self.ay[seg], self.bx[seg], self.by[seg]
        cuts, owner = [np.zeros(seg.size), np.ones(seg.size)], [np.arange(seg.size)] * 2
        for a, b in ((ax, bx), (ay, by)):  # the grid lines x = k·c (then y = k·c) between the two ends
            first = np.floor(np.minimum(a, b) / c) + 1.0
            count = np.maximum(np.floor(np.maximum(a, b) / c) - first + 1.0, 0).astype(np.int64)
            who = np.repeat(np.arange(seg.size), count)
            line = (first[who] + np.arange(who.size) - np.repeat(np.cumsum(count) - count, count)) * c
            cuts.append(np.clip((line - a[who]) / (b[who] - a[who]), 0.0, 1.0))
            owner.append(who)
        t, who = np.concatenate(cuts), np.concatenate(owner)
        order = np.lexsort((t, who))
        t, who = t[order], who[order]
        piece = (who[1:] == who[:-1]) & (t[1:] > t[:-1] + 1e-12)  # consecutive cuts of one segment
        lo_t, hi_t, who = t[:-1][piece], t[1:][piece], who[:-1][piece]
        entry_seg = seg[who]
        ln = self.length[entry_seg]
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
        sigma = np.bincount(cell_of, weights=self.sigma_pos[entry_seg], minlength=n_cells) / np.maximum(per_cell, 1)
        xy = (np.floor(np.column_stack([x[first], y[first]]) / c) + 0.5) * c
        return Places(xy=xy, level=np.round(2.0 * level[first]) / 2.0, length=length, sigma_pos=np.nan_to_num(sigma),
                      entry_ptr=np.concatenate([[0], np.cumsum(per_cell)]), entry_seg=entry_seg, entry_lo=lo,
                      entry_hi=hi, tree=cKDTree(xy) if n_cells else None)

    @property
    def n_segments(self):
        return len(self.seg_a)

    @property
    def max_degree(self):
        return int(np.max(np.diff(self.indptr))) if len(self.indptr) > 1 else 0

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
        """Split ``graph``'s edges into straight segments (see module doc)."""
        if graph.n_edges == 0:
            raise InputError("the navigation graph has no edge")
        index = graph.node_index()
        node_xy = [np.asarray(graph.node_xy, dtype=float).reshape(-1, 2)]
        node_level = [np.asarray(graph.node_level, dtype=float)]
        n_nodes = graph.n_nodes
        seg_a, seg_b, coords_a, coords_b, lev_a, lev_b, rows = [], [], [], [], [], [], []
        for j, geom in enumerate(graph.edge_geometry):
            xy = np.asarray(geom.coords, dtype=float)[:, :2]
            a, b = int(graph.edge_a[j]), int(graph.edge_b[j])
            if a not in index or b not in index:
                raise InputError(f"edge {int(graph.edge_id[j])} joins node(s) absent from the node list",
                                 feature=int(graph.edge_id[j]))
            steps = np.hypot(*np.diff(xy, axis=0).T)
            keep = np.concatenate([[True], steps > _EPS])  # drop repeated vertices
            xy = xy[keep]
            if len(xy) < 2:  # a purely vertical edge (elevator shaft): one zero-length segment
                xy = np.vstack([xy[0], xy[0]])
            cum = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))])
            frac = cum / cum[-1] if cum[-1] > 0 else np.linspace(0.0, 1.0, len(cum))
            lv = graph.edge_level_from[j] + (graph.edge_level_to[j] - graph.edge_level_from[j]) * frac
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
        node_xy = np.vstack(node_xy)
        node_level = np.concatenate(node_level)
        seg_a = np.asarray(seg_a, dtype=np.int64)
        seg_b = np.asarray(seg_b, dtype=np.int64)
        pa, pb = np.vstack(coords_a), np.vstack(coords_b)
        rows = np.asarray(rows, dtype=np.int64)
        length = np.hypot(pb[:, 0] - pa[:, 0], pb[:, 1] - pa[:, 1])
        az = azimuth(pb[:, 0] - pa[:, 0], pb[:, 1] - pa[:, 1])
        kinds = np.asarray(graph.edge_kind, dtype=object)[rows]
        sloped = graph.edge_level_from[rows] != graph.edge_level_to[rows]
        vertical = np.isin(kinds.astype(str), VERTICAL_KINDS) | sloped
        sigma_h = np.radians(np.asarray(graph.edge_sigma_heading, dtype=float)[rows])
        sigma_p = np.asarray(graph.edge_sigma_pos, dtype=float)[rows]
        # CSR adjacency: each segment appears under both of its end nodes (once for a self-loop)
        ends = np.concatenate([seg_a, seg_b])
        segs = np.concatenate([np.arange(len(seg_a)), np.arange(len(seg_a))])
        loop = np.concatenate([np.zeros(len(seg_a), bool), seg_a == seg_b])
        ends, segs = ends[~loop], segs[~loop]
        order = np.lexsort((segs, ends))
        indices = segs[order]
        indptr = np.zeros(n_nodes + 1, dtype=np.int64)
        np.add.at(indptr, ends + 1, 1)
        indptr = np.cumsum(indptr)
        levels = np.unique(np.concatenate([graph.edge_level_from, graph.edge_level_to]))
        seg_oneway = np.asarray(graph.edge_oneway, dtype=np.int8)[rows]  # segments run A→B like their edge
        return cls(node_xy=node_xy, node_level=node_level, seg_a=seg_a, seg_b=seg_b,
                   ax=pa[:, 0].copy(), ay=pa[:, 1].copy(), bx=pb[:, 0].copy(), by=pb[:, 1].copy(),
                   length=length, azimuth=az,
                   level_a=np.concatenate(lev_a), level_b=np.concatenate(lev_b),
                   sigma_heading=sigma_h, sigma_pos=sigma_p, vertical=vertical, edge_row=rows,
                   edge_id=np.asarray(graph.edge_id, dtype=np.int64)[rows],
                   indptr=indptr, indices=indices.astype(np.int64), levels=levels[np.isfinite(levels)],
                   seg_oneway=seg_oneway)

    def positions(self, seg, dp):
        """(x, y, level, rows) of particles at abscissa ``dp`` on segments ``seg``; ``rows`` is the
        gathered ``table`` of their segments."""
        rows = self.table.take(seg, axis=0)
        x = rows[:, 0] + dp * rows[:, 2]
        y = rows[:, 1] + dp * rows[:, 3]
        level = rows[:, 4] + dp * rows[:, 5]
        return x, y, level, rows

    def local_positions(self, seg, dp):
        """float32 (x, y, level, rows) of particles, x and y relative to ``origin`` (rows of one (3, n)
        array: ``x.base`` stacks them for one matrix product); ``rows`` is the gathered ``fast_table``
        (ax, ay, ux, uy, level_a, level slope, azimuth, σθ²)."""
        rows = self.fast_table.take(seg, axis=0)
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

    @cached_property
    def seg_bbox(self):
        """(4, n_seg) bounding boxes of the segments: min x, max x, min y, max y (computed once)."""
        return np.stack([np.minimum(self.ax, self.bx), np.maximum(self.ax, self.bx),
                         np.minimum(self.ay, self.by), np.maximum(self.ay, self.by)])

    def _project_on(self, sel, x, y):
        """(distance, abscissa) of (x, y) projected on the segments ``sel`` (an index array or a slice)."""
        ax, ay = self.ax[sel], self.ay[sel]
        dx, dy = self.bx[sel] - ax, self.by[sel] - ay
        l2 = dx * dx + dy * dy
        t = np.divide((x - ax) * dx + (y - ay) * dy, l2, out=np.zeros_like(l2), where=l2 > 0)
        t = np.clip(t, 0.0, 1.0)
        return np.hypot(ax + t * dx - x, ay + t * dy - y), t * self.length[sel]

    def project(self, x, y):
        """Project one point on every segment: (distance, abscissa) arrays over segments."""
        return self._project_on(slice(None), x, y)

    def within(self, x, y, radius):
        """Segments within ``radius`` of (x, y): (indices, distances, abscissae), only the segments whose
        bounding box comes within ``radius`` projected (POI resets and recoveries call this at run time)."""
        lo_x, hi_x, lo_y, hi_y = self.seg_bbox
        near = (lo_x <= x + radius) & (hi_x >= x - radius) & (lo_y <= y + radius) & (hi_y >= y - radius)
        idx = near.nonzero()[0]
        dist, dp = self._project_on(idx, x, y)
        keep = dist <= radius
        return idx[keep], dist[keep], dp[keep]

    def level_at(self, seg, dp):
        """Level of the particles at abscissa ``dp`` on segments ``seg``."""
        return self.table[seg, 4] + dp * self.table[seg, 5]

    def segments_on_level(self, level, seg=slice(None), tolerance=0.5):
        """Mask of the segments ``seg`` (default: all) whose level span comes within ``tolerance`` of ``level``."""
        level_a, level_b = self.level_a[seg], self.level_b[seg]
        lo = np.minimum(level_a, level_b) - tolerance
        hi = np.maximum(level_a, level_b) + tolerance
        return (level >= lo) & (level <= hi)
