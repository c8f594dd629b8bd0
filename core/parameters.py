"""One kind of settings dataclass for the filter, the POI detection, the PDR and the replay.

A settings class is declared with :func:`settings`: a frozen dataclass whose fields carry their label,
unit, help and range in ``field(metadata=…)`` (written with :func:`param`), checked once when an instance
is made (``InputError`` naming the first field out of range and what was expected).  A class composes
others as fields (``ReplayConfig.filter`` is a ``FilterParams``) rather than inheriting them.  The dock's
tool tips and the Processing dialog's labels are read from the metadata (:func:`help_table`).
"""

import math
from dataclasses import dataclass, field, fields, replace

from .errors import InputError


@dataclass(frozen=True)
class Range:
    """A closed or half-open interval a number must lie in (None: unbounded on that side)."""

    lo: float = None
    hi: float = None
    lo_open: bool = False
    hi_open: bool = False

    def __call__(self, value):
        if isinstance(value, bool) or not isinstance(value, (int, float)) or math.isnan(value):
            return False
        above = self.lo is None or (value > self.lo if self.lo_open else value >= self.lo)
        below = self.hi is None or (value < self.hi if self.hi_open else value <= self.hi)
        return above and below

    def __str__(self):
        if self.hi is None:
            return f"{'>' if self.lo_open else '≥'} {self.lo:g}"
        if self.lo is None:
            return f"{'<' if self.hi_open else '≤'} {self.hi:g}"
        return f"in {'(' if self.lo_open else '['}{self.lo:g}, {self.hi:g}{')' if self.hi_open else ']'}"


POSITIVE = Range(0, lo_open=True)
NON_NEGATIVE = Range(0)
UNIT_INTERVAL = Range(0, 1)


@dataclass(frozen=True)
class OneOf:
    """The value must be one of ``values`` (e.g. the members of a vocabulary enum)."""

    values: tuple

    def __call__(self, value):
        return value in self.values

    def __str__(self):
        return "one of " + ", ".join(map(str, self.values))


def param(default, label, help="", unit="", check=None):
    """A settings field: its default, label (without the unit), help text, unit and check (a callable
    value → bool whose ``str`` says what is expected, e.g. a :class:`Range`)."""
    return field(default=default, metadata={"label": label, "help": help, "unit": unit, "check": check})


def label_of(f):
    """The label of field ``f`` with its unit, e.g. ``'Start σ (m)'`` (its name when it has no metadata)."""
    text = f.metadata.get("label") or f.name.replace("_", " ")
    unit = f.metadata.get("unit")
    return f"{text} ({unit})" if unit else text


def help_table(cls):
    """Field name → (label with unit, help) of a settings class, in declaration order."""
    return {f.name: (label_of(f), f.metadata.get("help") or f.name) for f in fields(cls)}


def settings(what):
    """Class decorator: a frozen dataclass of settings named ``what`` in its errors (e.g. "filter parameter").

    Each field's ``check`` runs once, when an instance is made; a class may add checks (those that relate fields)
    in an ``extra_checks(self)`` method returning ``{field name: (ok, expected)}``.  ``with_(**changes)`` makes
    a changed copy and refuses unknown names."""

    def decorate(cls):
        def check_fields(self):
            for f in fields(self):
                check = f.metadata.get("check")
                value = getattr(self, f.name)
                if check is not None and not check(value):
                    raise InputError(f"{what} {f.name}={value!r} is out of range (expected {check})", field=f.name)
            for name, (ok, expected) in (self.extra_checks() if hasattr(self, "extra_checks") else {}).items():
                if not ok:
                    raise InputError(f"{what} {name}={getattr(self, name)!r} is out of range (expected {expected})",
                                     field=name)

        def with_(self, **changes):
            """A copy with some settings changed (unknown names raise InputError)."""
            unknown = set(changes) - {f.name for f in fields(self)}
            if unknown:
                raise InputError(f"unknown {what}(s): {', '.join(sorted(unknown))}")
            return replace(self, **changes)

        cls.__post_init__ = check_fields
        cls.with_ = with_
        return dataclass(frozen=True)(cls)

    return decorate



@dataclass(frozen=True)
class Probabilities:
    """``n`` probabilities: each ≥ 0, with a positive sum (they are normalised where used)."""

    n: int

    def __call__(self, value):
        try:
            return len(value) == self.n and min(value) >= 0 and sum(value) > 0
        except TypeError:
            return False

    def __str__(self):
        return f"{self.n} numbers ≥ 0 with a positive sum"
