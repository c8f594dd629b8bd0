"""Where the replay opens the walkable polygons: at the graph's doors (edges of two scenes or a level change meet)
and at nodes in a wall gap, not at every node, so that a one-hall map (the Microsoft mall) is walkable as drawn
whichever graph of it is given."""

import numpy as np
import shapely

from pednav.core.filter.surface_filter import walkable_by_level
from pednav.core.filter.synthetic import graph_from_lines
from pednav.core.replay import door_openings

UTM = "EPSG:32651"
X0, Y0 = 300000.0, 3350000.0


def mall():
    """A 40 × 20 m hall with three shops cut out."""
    shops = [shapely.box(X0 + 5, Y0 + 5, X0 + 12, Y0 + 12), shapely.box(X0 + 20, Y0 + 10, X0 + 30, Y0 + 20),
             shapely.box(X0 + 32, Y0, X0 + 40, Y0 + 6)]
    return shapely.box(X0, Y0, X0 + 40, Y0 + 20).difference(shapely.union_all(shops))


def opened_area(walk, graph):
    return walkable_by_level({0.0: walk}, UTM, door_openings(graph))[0.0].area.area  # _Level.area: the polygon


def test_one_hall_is_walkable_as_drawn_whatever_the_graph():
    """A mesh-like graph with nodes 0.3 m from the shop walls and a centerline-like one: the walkable area the
    replay uses is the hall itself with both (it was widened by 0.45 m into the shops at the mesh nodes)."""
    walk = mall()
    ys = np.arange(0.3, 20, 1.0)
    mesh = graph_from_lines([[(X0 + 0.3, Y0 + y), (X0 + 4.7, Y0 + y)] for y in ys]
                            + [[(X0 + 12.3, Y0 + y), (X0 + 19.7, Y0 + y)] for y in ys], crs=UTM)
    centre = graph_from_lines([[(X0 + 2, Y0 + 2), (X0 + 16, Y0 + 3), (X0 + 31, Y0 + 8)]], crs=UTM)
    assert opened_area(walk, mesh) == opened_area(walk, centre) == walk.area


def test_doors_between_scenes_and_in_wall_gaps_are_opened():
    """Two rooms 0.3 m apart: the door node in the wall gap opens it (no scene ids needed); a door node just inside
    one room's threshold, where the edges of both rooms meet, opens it too; a node of one room near the wall
    does not."""
    rooms = shapely.union_all([shapely.box(X0, Y0 - 2, X0 + 10, Y0 + 2), shapely.box(X0 + 10.3, Y0 - 2, X0 + 20,
                                                                                    Y0 + 2)])
    gap = graph_from_lines([[(X0 + 2, Y0), (X0 + 10.15, Y0)], [(X0 + 10.15, Y0), (X0 + 18, Y0)]], crs=UTM)
    assert opened_area(rooms, gap) > rooms.area + 0.3
    threshold = graph_from_lines([[(X0 + 2, Y0), (X0 + 9.9, Y0)], [(X0 + 9.9, Y0), (X0 + 18, Y0)]], crs=UTM)
    assert opened_area(rooms, threshold) == rooms.area  # one scene: no door
    threshold.edge_scene = np.array(["room a", "room b"], dtype=object)
    assert opened_area(rooms, threshold) > rooms.area + 0.3
    xy, _, is_door = door_openings(threshold)
    assert is_door.tolist() == [False, True, False] and np.allclose(xy[1], (X0 + 9.9, Y0))


def test_stair_ends_are_doors():
    g = graph_from_lines([[(X0, Y0), (X0 + 5, Y0)], [(X0 + 5, Y0), (X0 + 8, Y0)]], levels=[0.0, (0.0, 1.0)],
                         crs=UTM)
    assert door_openings(g)[2].tolist() == [False, True, True]
