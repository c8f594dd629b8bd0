"""Mobility profiles as data (SPEC §3; thesis §III.1.1.1, Figure 11 and Table 2).

A profile table is a CSV file (``#`` lines are comments): columns
``profile``, ``label``, ``min_width`` (m), ``penalty_1``, ``penalty_2`` and one
column per obstacle kind holding its impact 0–3 for that profile.  The
default table is ``resources/profiles.csv``; users pass their own.

Cost of an edge for a profile: NaN (impassable) when an obstacle on it has
impact 3 or when its width is below ``min_width``; else
``length × (1 + Σ penalty_<impact>)`` over its obstacles of impact 1 or 2.
"""

import csv
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .errors import InputError

DEFAULT_TABLE = Path(__file__).resolve().parent.parent / "resources" / "profiles.csv"
FIXED_COLUMNS = ("profile", "label", "min_width", "penalty_1", "penalty_2")
NARROW_WIDTH = 1.20  # m: Table 2 "Etroitesse (<1,20m)"


@dataclass(frozen=True)
class Profile:
    """One mobility profile: narrowest passage, impact of each obstacle kind, penalties per impact."""

    name: str
    label: str
    min_width: float
    impacts: dict
    penalties: tuple  # (penalty for impact 1, penalty for impact 2)

    def impact(self, obstacle):
        return self.impacts.get(obstacle, 0)

    def blockers(self, obstacles, width=None):
        """The reasons an edge is impassable for this profile (empty when passable)."""
        out = [o for o in obstacles if self.impact(o) >= 3]
        if width is not None and np.isfinite(width) and width < self.min_width:
            out.append(f"width {width:.2f} m < {self.min_width:.2f} m")
        return out

    def factor(self, obstacles):
        """Cost multiplier of the passable obstacles (≥ 1)."""
        f = 1.0
        for o in obstacles:
            level = self.impact(o)
            if level in (1, 2):
                f += self.penalties[level - 1]
        return f


def load_profiles(path=None):
    """Read a profile table; ``InputError`` names the line and column of anything wrong."""
    path = Path(path) if path else DEFAULT_TABLE
    if not path.is_file():
        raise InputError("profile table not found", source=path)
    with path.open(newline="", encoding="utf-8") as fh:
        rows = [(n, r) for n, r in enumerate(csv.reader(fh), start=1)
                if r and not r[0].lstrip().startswith("#") and any(c.strip() for c in r)]
    if not rows:
        raise InputError("profile table is empty", source=path)
    header_line, header = rows[0]
    header = [h.strip() for h in header]
    missing = [c for c in FIXED_COLUMNS if c not in header]
    if missing:
        raise InputError(f"missing column(s) {', '.join(missing)}; expected {', '.join(FIXED_COLUMNS)} "
                         "then one column per obstacle kind", source=path, line=header_line)
    obstacles = [h for h in header if h not in FIXED_COLUMNS]
    profiles = {}
    for line, row in rows[1:]:
        if len(row) != len(header):
            raise InputError(f"{len(row)} values for {len(header)} columns", source=path, line=line)
        rec = dict(zip(header, (c.strip() for c in row)))
        name = rec["profile"]
        if not name.isidentifier():
            raise InputError(f"profile name '{name}' must be a plain identifier (letters, digits, _)",
                             source=path, line=line, field="profile")
        if name in profiles:
            raise InputError(f"profile '{name}' appears twice", source=path, line=line, field="profile")
        nums = {}
        for col in ("min_width", "penalty_1", "penalty_2"):
            try:
                nums[col] = float(rec[col])
            except ValueError:
                raise InputError(f"'{rec[col]}' is not a number", source=path, line=line, field=col) from None
            if not np.isfinite(nums[col]) or nums[col] < 0:
                raise InputError(f"'{rec[col]}' must be a finite number ≥ 0", source=path, line=line, field=col)
        impacts = {}
        for col in obstacles:
            if rec[col] not in ("0", "1", "2", "3"):
                raise InputError(f"impact '{rec[col]}' must be 0, 1, 2 or 3", source=path, line=line, field=col)
            impacts[col] = int(rec[col])
        profiles[name] = Profile(name, rec["label"] or name, nums["min_width"], impacts,
                                 (nums["penalty_1"], nums["penalty_2"]))
    if not profiles:
        raise InputError("profile table has a header but no profile", source=path)
    return profiles


def select_profiles(profiles, names):
    """The profiles named in ``names`` (all when empty); unknown names raise ``InputError``."""
    if not names:
        return profiles
    unknown = [n for n in names if n not in profiles]
    if unknown:
        raise InputError(f"unknown profile(s) {', '.join(unknown)}; the table has {', '.join(profiles)}")
    return {n: profiles[n] for n in names}


def edge_costs(lengths, widths, obstacles, profiles):
    """Per-profile cost arrays (NaN = impassable) for edges with ``lengths``, ``widths`` (NaN unknown) and
    ``obstacles`` (one tuple of obstacle kinds per edge)."""
    lengths = np.asarray(lengths, dtype=float)
    widths = np.asarray(widths, dtype=float)
    out = {}
    for name, prof in profiles.items():
        cost = np.empty(len(lengths))
        for j, obs in enumerate(obstacles):
            cost[j] = np.nan if prof.blockers(obs, widths[j]) else lengths[j] * prof.factor(obs)
        out[name] = cost
    return out
