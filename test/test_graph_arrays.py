"""GraphArrays is made of declared parts (issue #20 item 4): no attribute outside the declared fields, and the
projection helpers return named tuples with one field order."""

import dataclasses

import numpy as np
import pytest

from pednav.core.filter.graph_arrays import GraphArrays, Projection, SegmentHits
from pednav.core.filter.synthetic import graph_from_lines

X0, Y0 = 500000.0, 5930000.0


def corridor_and_stairs():
    """A 10 m corridor (two segments: one inner vertex) then 5 m of stairs up to level 1."""
    return graph_from_lines([[(X0, Y0), (X0 + 4, Y0), (X0 + 10, Y0)], [(X0 + 10, Y0), (X0 + 15, Y0)]],
                            kinds=["corridor", "stairs"], levels=[0.0, (0.0, 1.0)])


def test_every_attribute_is_a_declared_field_of_a_frozen_part():
    ga = GraphArrays.from_navgraph(corridor_and_stairs())
    declared = {f.name for f in dataclasses.fields(GraphArrays)}
    assert set(vars(ga)) <= declared  # nothing made outside the declared fields (cached parts come on use)
    _ = ga.connectors, ga.places
    assert set(vars(ga)) <= declared | {"connectors", "places"}
    for name in ("nodes", "segments", "adjacency", "ends", "chains", "bundles"):
        part = getattr(ga, name)
        assert dataclasses.is_dataclass(part) and set(vars(part)) <= {f.name for f in dataclasses.fields(part)} | {
            "bbox"}
        with pytest.raises(dataclasses.FrozenInstanceError):
            setattr(part, dataclasses.fields(part)[0].name, None)


def test_parts_hold_the_known_values_of_a_small_graph():
    ga = GraphArrays.from_navgraph(corridor_and_stairs())
    assert ga.segments.length.tolist() == [4.0, 6.0, 5.0]
    assert ga.segments.vertical.tolist() == [False, False, True]
    assert ga.nodes.degree.tolist() == [1, 2, 1, 2]  # corridor start, corridor end, stairs top, then the inner vertex
    # the inner vertex (node 3) is a through node: the corridor is one chain of 10 m, the stairs another
    assert ga.chains.length.tolist() == [10.0, 5.0]
    assert ga.chains.of_segment.tolist() == [0, 0, 1]
    assert ga.bundles.degree.tolist() == [1, 2, 1, 2]
    # no flat alias beside the parts: one name for each array
    assert not hasattr(ga, "seg_a") and not hasattr(ga, "bundle_ptr")


def test_within_and_project_return_named_tuples_in_one_order():
    ga = GraphArrays.from_navgraph(corridor_and_stairs())
    hits = ga.within(X0 + 7.0, Y0 + 1.0, 1.5)
    assert isinstance(hits, SegmentHits) and hits._fields == ("segment", "distance", "abscissa")
    assert hits.segment.tolist() == [1] and hits.distance.tolist() == [1.0] and hits.abscissa.tolist() == [3.0]
    proj = ga.project(X0 + 7.0, Y0 + 1.0)
    assert isinstance(proj, Projection) and proj._fields == SegmentHits._fields[1:]
    np.testing.assert_allclose(proj.abscissa, [4.0, 3.0, 0.0])
    np.testing.assert_allclose(proj.distance, [np.hypot(3.0, 1.0), 1.0, np.hypot(3.0, 1.0)])
