"""OSM level values (``level=*``, ``repeat_on=*``) parsed to sets of floats.

Accepted forms: ``0``, ``-1``, ``0.5``, lists ``0;1`` and ranges ``-2--1``
or ``1-3`` (integer steps; half-levels at the ends are kept).  Garbage raises
``InputError`` naming the value.
"""

import math
import re

from .errors import InputError

_NUMBER = r"-?\d+(?:[.,]\d+)?"
_RANGE = re.compile(rf"^\s*({_NUMBER})\s*-\s*({_NUMBER})\s*$")
_SINGLE = re.compile(rf"^\s*({_NUMBER})\s*$")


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
