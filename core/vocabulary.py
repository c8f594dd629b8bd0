"""PedNav's closed sets of names, in one place: vertical kinds, POI types (Table 5), motion classes
(Table 4, with their Table 7 windows and the POI each names), the branch proposal of the graph filter.

Each set is a ``StrEnum`` (its members compare equal to their text and print as it), plus a tuple of the
plain strings for numpy, checks and messages.  Every module that needs one of these names imports it from here.
Level values and their text forms (``0``, ``0;1``, ``-2--1``) are parsed and written by
:mod:`pednav.core.levels` only; QGIS field types and CRSs are converted by ``processing/base.py`` only
(``VARIANT_TYPES``, ``qgis_crs``).
"""

from dataclasses import dataclass
from enum import Enum
from typing import Optional

try:
    from enum import StrEnum
except ImportError:  # Python < 3.11 (QGIS 3.22 on Windows ships 3.9)
    class StrEnum(str, Enum):
        """A ``str`` enum whose text is its value, as ``enum.StrEnum`` of Python 3.11."""

        __str__ = str.__str__
        __format__ = str.__format__


class VerticalKind(StrEnum):
    """Scene / edge kinds that change level."""

    STAIRS = "stairs"
    ELEVATOR = "elevator"


VERTICAL_KINDS = tuple(k.value for k in VerticalKind)


class PoiType(StrEnum):
    """POI types of Table 5."""

    CORNER = "Co"
    STAIRS_TOP = "US"
    STAIRS_BOTTOM = "DS"
    ELEVATOR = "E"
    DOOR = "Do"


POI_TYPES = tuple(p.value for p in PoiType)


class MotionClass(StrEnum):
    """Motion classes of Table 4."""

    CORNER = "Co"
    UPSTAIRS = "US"
    DOWNSTAIRS = "DS"
    WALK = "NW"
    STATIC = "Static"
    ELEVATOR_UP = "EU"
    ELEVATOR_DOWN = "ED"
    DOOR_ENTRY = "Do_Entry"
    DOOR_EXIT = "Do_Exit"


@dataclass(frozen=True)
class MotionClassSpec:
    """What PedNav knows of a motion class: its Table 7 window (s; None: the labelled segment's own length)
    and the POI type it names when recognised (Figure 56, thin arrows; None: no POI by itself)."""

    window_s: Optional[float]
    poi: Optional[PoiType]


#: The motion classes, declared once (the order is Table 4's, the order of the model files' classes).
MOTION_CLASSES = {
    MotionClass.CORNER: MotionClassSpec(None, PoiType.CORNER),
    MotionClass.UPSTAIRS: MotionClassSpec(1.5, None),
    MotionClass.DOWNSTAIRS: MotionClassSpec(1.5, None),
    MotionClass.WALK: MotionClassSpec(1.5, None),
    MotionClass.STATIC: MotionClassSpec(1.5, None),
    MotionClass.ELEVATOR_UP: MotionClassSpec(1.0, PoiType.ELEVATOR),
    MotionClass.ELEVATOR_DOWN: MotionClassSpec(1.0, PoiType.ELEVATOR),
    MotionClass.DOOR_ENTRY: MotionClassSpec(None, PoiType.DOOR),
    MotionClass.DOOR_EXIT: MotionClassSpec(None, PoiType.DOOR),
}
CLASSES = tuple(c.value for c in MOTION_CLASSES)
#: A class that names a POI directly (Figure 56, thin arrows).  Static gives no update.
CLASS_TO_POI = {c.value: s.poi.value for c, s in MOTION_CLASSES.items() if s.poi is not None}
#: Classes merged for the second line of each thesis table (they name the same POI type).
MERGED = {c: p for c, p in CLASS_TO_POI.items() if c != p}
#: Table 7 window lengths (s) per class.
TABLE7_WINDOWS = {c.value: s.window_s for c, s in MOTION_CLASSES.items()}


class BranchProposal(StrEnum):
    """How a graph-filter particle picks the segment it leaves a node along."""

    HEADING = "heading"  # ∝ the heading likelihood of leaving along it (PedNav addition)
    UNIFORM = "uniform"  # uniform among the other incident segments (thesis, Figure 80)


BRANCH_PROPOSALS = tuple(b.value for b in BranchProposal)

