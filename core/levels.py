"""OSM level values (``level=*``, ``repeat_on=*``) parsed to sets of floats.

Accepted forms: ``0``, ``-1``, ``0.5``, lists ``0;1`` and ranges ``-2--1``
or ``1-3`` (integer steps; half-levels at the ends are kept).  Garbage raises
``InputError`` naming the value.  :func:`storey_level` reads the storey a file or
layer name gives (``PlanEG`` → 0, ``Plan4OG`` → 4).
"""

import math
import re

from .errors import InputError

_NUMBER = r"-?\d+(?:[.,]\d+)?"
_RANGE = re.compile(rf"^\s*({_NUMBER})\s*-\s*({_NUMBER})\s*$")
_SINGLE = re.compile(rf"^\s*({_NUMBER})\s*$")
# a storey token at a word or camel-case boundary: EG / GF (ground), 1OG / 1.OG (German upper floors), UG / 2UG
# (below ground), F1 (first floor = ground, the Microsoft competition's naming), B1 (first basement)
_STOREY = re.compile(r"(?:^|(?<=[^A-Za-z])|(?<=[a-z]))(?:(EG|GF)|(\d+)\.?OG|(\d*)\.?UG|F(\d+)|B(\d+))(?![A-Za-z0-9])")


def _number(text):
    return float(text.replace(",", "."))


def _parse_part(part, value):
    single = _SINGLE.match(part)
    if single:
        return {_number(single.group(1))}
    rng = _RANGE.match(part)
    if rng:
        lo, hi = sorted((_number(rng.group(1)), _number(rng.group(2))))
        if hi - lo > 200:
            raise InputError(f"level range '{value}' spans more than 200 levels")
        levels = {lo, hi}
        step = math.ceil(lo)
        while step < hi:
            levels.add(float(step))
            step += 1
        return levels
    raise InputError(f"'{value}' is not a level value (expected e.g. 0, -1, 0.5, 0;1 or -2--1)")


def parse_levels(value, repeat_on=None):
    """Return the frozenset of levels in ``value`` (and ``repeat_on``).

    ``None`` or an empty string gives an empty set (level unknown)."""
    levels = set()
    for text in (value, repeat_on):
        if text is None:
            continue
        text = str(text).strip()
        if not text:
            continue
        for part in text.split(";"):
            if part.strip():
                levels |= _parse_part(part, text)
    return frozenset(levels)


def format_levels(levels):
    """Inverse of :func:`parse_levels` for a set of levels: ``'0;0.5;1'``."""
    return ";".join(f"{lv:g}" for lv in sorted(levels))


def storey_level(name):
    """The level a name gives by its storey token (see ``_STOREY``): ``PlanEG`` → 0, ``Plan1OG`` / ``1.OG``
    → 1, ``UG`` → −1, ``2UG`` → −2, ``F1`` → 0, ``F3`` → 2, ``B1`` → −1; None when it names no storey or
    several."""
    found = [m.groups() for m in _STOREY.finditer(str(name or ""))]
    if len(found) != 1:
        return None
    ground, upper, below, floor, basement = found[0]
    if ground:
        return 0.0
    if upper is not None:
        return float(int(upper))
    if below is not None:
        return -float(int(below or 1))
    if floor is not None:
        return float(int(floor) - 1)
    return -float(int(basement))
