#!/usr/bin/env python3
"""Write PedNav's sample site, ``resources/sample/campus.osm``: a small campus we drew ourselves.

Nothing here comes from OpenStreetMap or any third-party source: every
coordinate is invented in a local metric frame (metres east / north of an
origin) and placed at an arbitrary spot near Nantes (47.2°N, 1.55°W) through
WGS 84 / UTM 30N, so that the file opens as ordinary OSM XML.  Ids are small
synthetic numbers (nodes from 1, ways from 1001), unrelated to OSM's database
(GDAL's OSM driver refuses negative ids by default); ``upload='never'`` marks
the file as not for OpenStreetMap.

The site (Simple Indoor Tagging, levels 0 and 1):

- a residential road with a sidewalk on each side, a marked crossing, a
  footway coming from the south (where the sample walks start), a pedestrian
  square, footways to the buildings;
- building A (two levels): an entrance hall (``indoor=area``), a corridor per
  level, rooms with doors, a U-shaped staircase (``indoor=room`` +
  ``stairs=yes`` and a ``highway=steps`` way, ``level=0;1``, ``incline=up``),
  an elevator shaft (``indoor=room`` + ``elevator=yes`` + ``highway=elevator``,
  ``level=0;1``) with a sliding door on each level, the main entrance on the square and a side door
  towards building B;
- building B (one level): an L-shaped corridor, three rooms, two entrances.

Run ``python scripts/make_sample_site.py`` to rewrite the file (the output is
deterministic).  :data:`LOCAL` and :func:`to_lonlat` are used by the other
sample scripts to draw walks in the same frame.
"""

import argparse
from pathlib import Path
from xml.sax.saxutils import quoteattr

from pyproj import Transformer

REPO = Path(__file__).resolve().parent.parent
OUT = REPO / "resources" / "sample" / "campus.osm"

#: UTM 30N (EPSG:32630) coordinates of the local origin (x=0, y=0 of the drawing).
ORIGIN_E, ORIGIN_N = 609_800.0, 5_228_400.0
UTM = "EPSG:32630"
_TO_LONLAT = Transformer.from_crs(UTM, "EPSG:4326", always_xy=True)


def to_utm(x, y):
    """Local drawing metres → UTM 30N metres."""
    return ORIGIN_E + x, ORIGIN_N + y


def to_lonlat(x, y):
    """Local drawing metres → (lon, lat) in WGS 84, rounded to 1e-7° (≈1 cm) as OSM stores them."""
    lon, lat = _TO_LONLAT.transform(*to_utm(x, y))
    return round(lon, 7), round(lat, 7)


class OsmBuilder:
    """Nodes and ways with synthetic ids; nodes are shared per (position, group)."""

    def __init__(self):
        self.nodes = {}  # key -> [id, x, y, tags]
        self.ways = []  # (id, [node ids], tags)

    def node(self, x, y, group="out", **tags):
        """The node at (x, y) in ``group`` (created on first use); ``tags`` are added to it."""
        key = (round(x, 3), round(y, 3), group)
        if key not in self.nodes:
            self.nodes[key] = [len(self.nodes) + 1, x, y, {}]
        self.nodes[key][3].update(_tags(tags))
        return self.nodes[key][0]

    def way(self, points, groups=("out",), closed=False, **tags):
        """A way through ``points`` ((x, y) in ``groups[0]``, or (x, y, group)); tagged nodes of
        ``groups`` lying on its segments are inserted in order, so doors and entrances become part
        of every outline they sit on."""
        pts = [p if len(p) == 3 else (p[0], p[1], groups[0]) for p in points]
        pts += [pts[0]] if closed else []
        ids = []
        for (x0, y0, g0), (x1, y1, _) in zip(pts[:-1], pts[1:]):
            ids.append(self.node(x0, y0, g0))
            ids.extend(self._nodes_on_segment(x0, y0, x1, y1, groups))
        ids.append(ids[0] if closed else self.node(*pts[-1]))
        self.ways.append((1001 + len(self.ways), ids, _tags(tags)))
        return self.ways[-1][0]

    def _nodes_on_segment(self, x0, y0, x1, y1, groups):
        dx, dy = x1 - x0, y1 - y0
        length2 = dx * dx + dy * dy
        found = []
        for (_, _, group), (nid, x, y, tags) in self.nodes.items():
            if group not in groups or not tags:
                continue
            t = ((x - x0) * dx + (y - y0) * dy) / length2
            cross = (x - x0) * dy - (y - y0) * dx
            if 1e-9 < t < 1 - 1e-9 and abs(cross) < 1e-6 * length2:
                found.append((t, nid))
        return [nid for _, nid in sorted(found)]

    def to_xml(self):
        lonlat = {nid: to_lonlat(x, y) for nid, x, y, _ in self.nodes.values()}
        lons = [p[0] for p in lonlat.values()]
        lats = [p[1] for p in lonlat.values()]
        lines = ["<?xml version='1.0' encoding='UTF-8'?>",
                 "<osm version='0.6' generator='PedNav scripts/make_sample_site.py' upload='never'>",
                 f"  <bounds minlat='{min(lats):.7f}' minlon='{min(lons):.7f}' "
                 f"maxlat='{max(lats):.7f}' maxlon='{max(lons):.7f}' />"]
        for nid, _, _, tags in sorted(self.nodes.values(), key=lambda n: n[0]):
            lon, lat = lonlat[nid]
            head = f"  <node id='{nid}' visible='true' lat='{lat:.7f}' lon='{lon:.7f}'"
            if not tags:
                lines.append(head + " />")
                continue
            lines.append(head + ">")
            lines.extend(f"    <tag k={quoteattr(k)} v={quoteattr(v)} />" for k, v in tags.items())
            lines.append("  </node>")
        for wid, nids, tags in self.ways:
            lines.append(f"  <way id='{wid}' visible='true'>")
            lines.extend(f"    <nd ref='{n}' />" for n in nids)
            lines.extend(f"    <tag k={quoteattr(k)} v={quoteattr(v)} />" for k, v in tags.items())
            lines.append("  </way>")
        lines.append("</osm>")
        return "\n".join(lines) + "\n"


def _tags(tags):
    """Python keyword names → OSM keys (``building_levels`` → ``building:levels``)."""
    return {k.replace("__", ":").rstrip("_"): str(v) for k, v in tags.items()}


def rect(x0, y0, x1, y1):
    """Corners of an axis-aligned rectangle, counter-clockwise."""
    return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]


def building_a(osm):
    """Two levels: entrance hall, corridors, rooms, stairs, elevator, two entrances."""
    a0, a1 = "A0", "A1"
    osm.node(20, 40, a0, entrance="main", door="hinged", level="0", name="Main entrance A")
    osm.node(40, 50, a0, entrance="secondary", door="hinged", level="0", name="East door A")
    osm.node(20, 48, a0, door="no", level="0")  # open passage hall → corridor
    for x, y in ((9, 48), (31, 48), (8, 52), (20, 52)):
        osm.node(x, y, a0, door="hinged", level="0")
    for x, y in ((11, 48), (29, 48), (8, 52), (20, 52)):
        osm.node(x, y, a1, door="hinged", level="1")
    osm.node(33, 52, a0, door="hinged", level="0", name="Stairs, ground floor")
    osm.node(37, 52, a1, door="hinged", level="1", name="Stairs, first floor")
    osm.node(28, 52, a0, door="sliding", level="0", name="Elevator, ground floor")
    osm.node(28, 52, a1, door="sliding", level="1", name="Elevator, first floor")

    osm.way(rect(0, 40, 40, 60), (a0,), closed=True, building="university", building__levels="2",
            name="Building A", addr__housename="A")
    osm.way(rect(16, 40, 24, 48), (a0,), closed=True, indoor="area", level="0", name="Entrance hall A")
    osm.way(rect(2, 48, 40, 52), (a0,), closed=True, indoor="corridor", level="0", name="Corridor A0")
    osm.way(rect(2, 48, 38, 52), (a1,), closed=True, indoor="corridor", level="1", name="Corridor A1")
    rooms0 = {"A.001": rect(2, 40.5, 16, 48), "A.002": rect(24, 40.5, 38, 48),
              "A.003": rect(2, 52, 14, 59.5), "A.004": rect(14, 52, 26, 59.5)}
    rooms1 = {"A.101": rect(2, 40.5, 20, 48), "A.102": rect(20, 40.5, 38, 48),
              "A.103": rect(2, 52, 14, 59.5), "A.104": rect(14, 52, 26, 59.5)}
    for name, ring in rooms0.items():
        osm.way(ring, (a0,), closed=True, indoor="room", level="0", ref=name, name=f"Room {name}")
    for name, ring in rooms1.items():
        osm.way(ring, (a1,), closed=True, indoor="room", level="1", ref=name, name=f"Room {name}")
    osm.way(rect(32, 52, 38, 58.5), (a0, a1), closed=True, indoor="room", stairs="yes", level="0;1",
            name="Staircase A")
    osm.way([(33, 52), (33, 57.5), (37, 57.5), (37, 52)], (a0, a1), highway="steps", indoor="yes",
            level="0;1", incline="up", step_count="20", handrail="yes", name="Stairs A")
    osm.way(rect(26.5, 52, 29.5, 55.5), (a0, a1), closed=True, indoor="room", elevator="yes", highway="elevator",
            level="0;1", name="Elevator A")


def building_b(osm):
    """One level: L-shaped corridor, three rooms, west and south entrances."""
    b0 = "B0"
    osm.node(60, 50, b0, entrance="main", door="hinged", level="0", name="West entrance B")
    osm.node(72, 40, b0, entrance="secondary", door="hinged", level="0", name="South door B")
    for x, y in ((67, 52), (74, 46), (65, 48)):
        osm.node(x, y, b0, door="hinged", level="0")
    osm.way(rect(60, 40, 85, 60), (b0,), closed=True, building="university", building__levels="1",
            name="Building B")
    osm.way([(60, 48), (70, 48), (70, 40), (74, 40), (74, 52), (60, 52)], (b0,), closed=True,
            indoor="corridor", level="0", name="Corridor B0")
    osm.way(rect(60, 52, 85, 60), (b0,), closed=True, indoor="room", level="0", ref="B.001",
            name="Lecture hall B.001")
    osm.way(rect(74, 40.5, 85, 52), (b0,), closed=True, indoor="room", level="0", ref="B.002", name="Room B.002")
    osm.way(rect(60, 40.5, 70, 48), (b0,), closed=True, indoor="room", level="0", ref="B.003", name="Room B.003")


def outdoor(osm):
    """Road, sidewalks, crossing, square and footways; the footways share the entrance nodes."""
    osm.way([(-20, 20), (110, 20)], highway="residential", name="Rue des Exemples", sidewalk="both",
            maxspeed="30")
    for x in (20, 50, 72):
        osm.node(x, 23)
    osm.node(50, 17)
    osm.way([(-10, 23), (100, 23)], highway="footway", footway="sidewalk", width="2", surface="asphalt")
    osm.way([(-10, 17), (100, 17)], highway="footway", footway="sidewalk", width="2", surface="asphalt")
    osm.way([(50, 17), (50, 23)], highway="footway", footway="crossing", crossing="marked", width="3",
            kerb="lowered")
    osm.way([(50, 0), (50, 17)], highway="footway", width="2.5", surface="asphalt", name="Allée Sud")
    osm.node(20, 27)
    osm.node(20, 37)
    osm.way(rect(8, 27, 32, 37), closed=True, highway="pedestrian", area="yes", surface="paving_stones",
            name="Place du Campus")
    osm.way([(20, 23), (20, 27)], highway="footway", width="2.5")
    osm.way([(20, 37), (20, 40, "A0")], highway="footway", width="3")
    osm.way([(40, 50, "A0"), (60, 50, "B0")], highway="footway", width="3", surface="asphalt", name="Passage A-B")
    osm.way([(72, 40, "B0"), (72, 23)], highway="footway", width="2.5")


def build():
    """The whole site as an :class:`OsmBuilder`."""
    osm = OsmBuilder()
    building_a(osm)
    building_b(osm)
    outdoor(osm)
    return osm


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", type=Path, default=OUT)
    args = parser.parse_args()
    args.output.parent.mkdir(parents=True, exist_ok=True)
    osm = build()
    args.output.write_text(osm.to_xml(), encoding="utf-8")
    print(f"wrote {args.output} ({len(osm.nodes)} nodes, {len(osm.ways)} ways)")


if __name__ == "__main__":
    main()
