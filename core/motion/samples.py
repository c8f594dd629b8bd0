"""From labelled traces to a feature matrix: one row per training window.

Channels a set lacks are handled explicitly: by default the matrix uses the
channels *every* trace can give (their intersection); with explicit channels a
trace lacking one is left out and reported.  No column is ever filled with zeros."""

from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError
from . import CLASSES
from .descriptors import (
    ALL_CHANNELS,
    CHANNELS,
    DEFAULT_WINDOWS,
    FeatureDefinition,
    available_channels,
    compute_channels,
    segment_windows,
    window_features,
)


@dataclass
class Samples:
    X: np.ndarray
    y: np.ndarray
    groups: np.ndarray
    trace_ids: np.ndarray
    simulated: np.ndarray
    t_start: np.ndarray
    t_end: np.ndarray
    definition: FeatureDefinition
    notes: list = field(default_factory=list)
    #: {trace_id: LabelledTrace.group_labels()}: the phone / user / day / recording groups of each trace
    trace_groups: dict = field(default_factory=dict)

    def __len__(self):
        return len(self.y)

    @property
    def columns(self):
        return self.definition.columns()

    def classes(self):
        return [c for c in CLASSES if c in set(self.y)]

    def mean_durations(self):
        """Mean window duration per class (t_moy of E. 76)."""
        d = self.t_end - self.t_start
        return {c: float(d[self.y == c].mean()) for c in self.classes()}

    def subset(self, mask):
        return Samples(self.X[mask], self.y[mask], self.groups[mask], self.trace_ids[mask], self.simulated[mask],
                       self.t_start[mask], self.t_end[mask], self.definition, list(self.notes), self.trace_groups)


def choose_channels(labelled, channels=None, default_channels=None):
    """The channels to use and the traces that cannot give them: (channels, kept, notes).  Without
    ``channels``: those of ``default_channels`` (default: Table 6) that every trace gives."""
    if not labelled:
        raise InputError("no labelled trace to build samples from")
    if channels:
        wanted = FeatureDefinition().for_channels(channels).channels
        kept, notes = [], []
        for lt in labelled:
            lacking = [c for c in wanted if c not in available_channels(lt.trace, ALL_CHANNELS)]
            if lacking:
                notes.append(f"{lt.trace.name}: left out, it cannot give channel(s) {', '.join(lacking)}")
            else:
                kept.append(lt)
        return wanted, kept, notes
    default_channels = tuple(default_channels or CHANNELS)
    common = set(available_channels(labelled[0].trace, default_channels))
    for lt in labelled[1:]:
        common &= set(available_channels(lt.trace, default_channels))
    wanted = FeatureDefinition().for_channels(common).channels
    if not wanted:
        raise InputError(f"the labelled traces share none of the channels {', '.join(default_channels)} "
                         "(check their sensors)")
    dropped = sorted({c for lt in labelled for c in available_channels(lt.trace, default_channels)} - common)
    notes = [f"channels {', '.join(dropped)} left out: not every trace has their sensor"] if dropped else []
    return wanted, list(labelled), notes


def build_samples(labelled, channels=None, windows=None, hop=None, progress=None, default_channels=None):
    """Samples for ``labelled`` traces (see :func:`choose_channels` for ``channels``)."""
    channels, kept, notes = choose_channels(labelled, channels, default_channels)
    definition = FeatureDefinition().for_channels(channels)
    windows = windows or DEFAULT_WINDOWS
    parts = []
    for i, lt in enumerate(kept):
        if progress:
            progress(i / max(len(kept), 1), None)
        if not lt.segments:
            continue
        ch = compute_channels(lt.trace, definition)
        w = segment_windows(lt.segments, windows, hop)
        X, ok = window_features(ch, w["t_start"], w["t_end"])
        n_bad = int((~ok).sum())
        if n_bad:
            notes.append(f"{lt.trace.name}: {n_bad} of {len(ok)} windows outside the sensor data or in a gap")
        n = int(ok.sum())
        parts.append((X[ok], w["label"][ok], np.full(n, lt.group, dtype=object),
                      np.full(n, lt.trace.name, dtype=object), np.full(n, lt.simulated), w["t_start"][ok],
                      w["t_end"][ok]))
    if not parts or not sum(len(p[1]) for p in parts):
        raise InputError("no training window could be cut from the labelled segments")
    cols = [np.concatenate([p[k] for p in parts]) for k in range(7)]
    return Samples(cols[0], cols[1].astype(str), cols[2].astype(str), cols[3].astype(str), cols[4].astype(bool),
                   cols[5], cols[6], definition, notes, {lt.trace.name: lt.group_labels() for lt in kept})

