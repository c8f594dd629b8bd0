"""Train a motion model end to end: labelled traces → samples → evaluation of every
selector × classifier → the chosen pipeline fitted on all training traces."""

from dataclasses import replace

import numpy as np
from scipy.spatial.transform import Rotation
from sklearn.model_selection import GroupShuffleSplit

from ..errors import InputError
from .classifiers import CLASSIFIERS
from .datasets import class_counts, group_at
from .descriptors import CHANNELS, DEFAULT_WINDOWS, PHYSICAL_CHANNELS
from .model import MotionModel
from .samples import Samples, build_samples
from .selection import SELECTORS
from .validation import cv_groups, evaluate, html_report


def split_unseen(labelled, fraction=0.3, seed=0, grouping="auto"):
    """Hold out whole groups for validation: (train, validation).  ``grouping`` auto: each data set's own
    group (subject / session / trace), else the groups at that grouping (phone / user / day / recording)."""
    groups = np.array([lt.group if grouping == "auto" else group_at(lt.group_labels(), grouping)
                       for lt in labelled])
    if len(set(groups)) < 3:
        raise InputError(f"need at least 3 groups of traces to hold some out for validation, got {len(set(groups))}")
    split = GroupShuffleSplit(n_splits=1, test_size=fraction, random_state=seed)
    tr, va = next(split.split(groups, groups, groups))
    return [labelled[i] for i in tr], [labelled[i] for i in va]


def shift_pressure(labelled, offset_hpa, seed=0):
    """Copies of ``labelled`` whose pressure is shifted by a seeded offset in ±``offset_hpa`` per trace.

    The absolute pressure says where (site altitude) and when (weather) a trace was recorded, not how the
    walker moves: without this, the pressure level descriptors (Pres_Moy, Pres_RMS...) let a model tell one
    data set from another, and a walk recorded elsewhere is misclassified.  The inputs are not modified."""
    if not offset_hpa:
        return list(labelled)
    rng = np.random.default_rng(seed)
    out = []
    for lt in labelled:
        p = lt.trace.pressure
        if p is None or not len(p):
            out.append(lt)
            continue
        shifted = replace(p, values=np.asarray(p.values, dtype=float) + rng.uniform(-offset_hpa, offset_hpa))
        out.append(replace(lt, trace=replace(lt.trace, pressure=shifted)))
    return out


#: Augmentation defaults: the phone turned at random, ±5 % sensor gain, ±3 % clock, resampled at 50/100/200 Hz.
AUGMENT_GAIN = 0.05
AUGMENT_CLOCK = 0.03
AUGMENT_RATES = (50.0, 100.0, 200.0)


def _resampled(series, clock, rate, matrix=None, gain=1.0):
    """``series`` with its clock stretched by ``clock``, on a uniform grid at ``rate`` Hz (linear
    interpolation per axis), its axes turned by ``matrix`` and scaled by ``gain``."""
    t = np.asarray(series.t, dtype=float) * clock
    values = np.asarray(series.values, dtype=float)
    grid = t[0] + np.arange(int(np.floor((t[-1] - t[0]) * rate)) + 1) / rate
    cols = values.reshape(len(t), -1)
    out = np.column_stack([np.interp(grid, t, c) for c in cols.T])  # NaN next to a NaN row: gaps stay gaps
    if matrix is not None:
        out = out @ matrix.T
    return replace(series, t=grid, values=(out * gain).reshape((len(grid),) + values.shape[1:]))


def augment(labelled, copies=1, seed=0, rotate=True, gain=AUGMENT_GAIN, clock=AUGMENT_CLOCK, rates=AUGMENT_RATES):
    """``copies`` augmented copies of every labelled trace (seeded), as a phone absent from the data
    would record the same motion: its axes turned by a random rotation (``rotate``), the accelerometer and
    gyroscope gains drawn in 1 ± ``gain``, the clock stretched by 1 ± ``clock`` (the label times with it)
    and the inertial sensors resampled at a rate drawn from ``rates``.  The pressure keeps its samples
    (clock stretched).  A copy keeps the labels, the data set and the grouping keys of its original
    (``recording`` names the original, so cross-validation never splits them) and is marked
    ``keys["augmented"]`` (trained on, never tested).  The inputs are not modified."""
    rng = np.random.default_rng(seed)
    out = []
    for lt in labelled:
        for k in range(copies):
            stretch = 1.0 + rng.uniform(-clock, clock)
            rate = float(rng.choice(rates))
            matrix = Rotation.random(random_state=rng).as_matrix() if rotate else None
            gains = 1.0 + rng.uniform(-gain, gain, size=2)
            tr = lt.trace
            name = f"{tr.name}~aug{k + 1}"
            sensors = {}
            for s, g in (("acc", gains[0]), ("gyro", gains[1]), ("mag", 1.0)):
                if getattr(tr, s) is not None and len(getattr(tr, s)):
                    sensors[s] = _resampled(getattr(tr, s), stretch, rate, matrix, g)
            if tr.pressure is not None and len(tr.pressure):
                sensors["pressure"] = replace(tr.pressure, t=np.asarray(tr.pressure.t, dtype=float) * stretch)
            copy = replace(tr, name=name, reference=None, gnss=None, meta=dict(tr.meta, augmented_from=tr.name),
                           **sensors)
            segments = [replace(seg, trace_id=name, t_start=seg.t_start * stretch, t_end=seg.t_end * stretch)
                        for seg in lt.segments]
            keys = dict(lt.keys, recording=lt.keys.get("recording") or tr.name, augmented=True)
            out.append(replace(lt, trace=copy, segments=segments, keys=keys))
    return out


#: The classes that change under a flip of the vertical: up becomes down.
VERTICAL_MIRROR = {"US": "DS", "DS": "US", "EU": "ED", "ED": "EU"}


def mirror_vertical(labelled):
    """A copy of every labelled trace with a barometer as the same motion in the opposite vertical direction:
    the pressure mirrored about its mean (p' = 2·mean − p), US ↔ DS and EU ↔ ED.  The vertical speed's sign
    is the only thing that tells up from down in the physical channels, so a class seen going one way only
    (descending lifts: 8 s of simulated ride outside the iPhone set) is learnt both ways.  A copy is marked
    like an augmented one (``keys["augmented"]``, ``recording`` names its original: trained on, never
    tested, never split from its original).  The inputs are not modified."""
    out = []
    for lt in labelled:
        p = lt.trace.pressure
        if p is None or not len(p):
            continue
        values = np.asarray(p.values, dtype=float)
        name = f"{lt.trace.name}~mirror"
        trace = replace(lt.trace, name=name, reference=None, gnss=None,
                        meta=dict(lt.trace.meta, mirrored_from=lt.trace.name),
                        pressure=replace(p, values=2.0 * np.nanmean(values) - values))
        segments = [replace(seg, trace_id=name, label=VERTICAL_MIRROR.get(seg.label, seg.label)) for seg in lt.segments]
        keys = dict(lt.keys, recording=lt.keys.get("recording") or lt.trace.name, augmented=True)
        out.append(replace(lt, trace=trace, segments=segments, keys=keys))
    return out


#: The default channels with a barometer in every trace: the physical ones, and the magnetic field's norm and
#: gradient where every trace has a magnetometer (building entries and exits are a change of the magnetic
#: environment: without them no door is recognised, and the sample walks lose their door resets).
PHYSICAL_DEFAULT = PHYSICAL_CHANNELS + ("Mag", "Grad_Mag")


def default_recipe(labelled, channels=None):
    """The default channels and classifier for ``labelled``, as grouped validation chose them
    (docs/motion.md, "Physical channels"): with a barometer in every trace, :data:`PHYSICAL_DEFAULT` (those
    every trace gives) and the SVM (leave-one-dataset-out 72 % against 66 % for the RF); else Table 6's
    channels and the RF (without the vertical speed, the cadence and the turn rate alone score 17 % against
    50 % on the pool with the Galaxy set).  With ``channels`` given (a list, or ``["table6"]``), the SVM only
    for channels with Vert among :data:`PHYSICAL_DEFAULT`.  Returns (channels or None, default_channels,
    classifier, note)."""
    if channels and [c.lower() for c in channels] == ["table6"]:
        return None, CHANNELS, "RF", "Table 6's channels every trace gives, the RF"
    if channels:
        physical = "Vert" in channels and set(channels) <= set(PHYSICAL_DEFAULT)
        return list(channels), None, "SVM" if physical else "RF", f"channels {', '.join(channels)}"
    if labelled and all(lt.trace.pressure is not None and len(lt.trace.pressure) for lt in labelled):
        return None, PHYSICAL_DEFAULT, "SVM", ("default: the physical channels (with Mag, Grad_Mag where every "
                                               "trace has a magnetometer) and the SVM (every trace has a barometer)")
    return None, CHANNELS, "RF", ("default: Table 6's channels and the RF (some training trace has no barometer, "
                                  "which the physical channels need)")


def train_model(train, validation=None, selector="FS", classifier="RF", channels=None, selectors=None,
                classifiers=None, windows=None, hop=None, seed=0, n_trees=500, n_splits=10, progress=None,
                pressure_offset_hpa=0.0, online_lengths=False, grouping="auto", mirror=False,
                default_channels=None):
    """Fit the ``selector``-``classifier`` model on ``train`` (LabelledTrace list) and evaluate
    every combination of ``selectors`` × ``classifiers`` (default: all 3 × 3).
    ``pressure_offset_hpa`` > 0 shifts each training trace's pressure (see :func:`shift_pressure`);
    ``online_lengths`` adds every class cut at the other online segmentation lengths (see
    :func:`_with_online_lengths`).  t_moy (E. 76) is always the mean of the class's own windows.
    ``mirror`` adds a vertically mirrored copy of every training trace (:func:`mirror_vertical`; trained on,
    never tested).  Without ``channels``, the channels of ``default_channels`` (default: Table 6) that
    every trace gives.
    The cross-validation holds out whole groups at ``grouping`` (auto: the coarsest the data supports,
    see :func:`~pednav.core.motion.validation.cv_groups`), leave-one-group-out up to ``n_splits`` groups.

    Returns (MotionModel, evaluations, samples_train, samples_validation, html report)."""
    if selector not in SELECTORS or classifier not in CLASSIFIERS:
        raise InputError(f"unknown selector/classifier {selector}-{classifier}; expected one of "
                         f"{'/'.join(SELECTORS)} and {'/'.join(CLASSIFIERS)}")
    train = shift_pressure(train, pressure_offset_hpa, seed)
    if mirror:
        train = train + mirror_vertical(train)
    windows = dict(windows or DEFAULT_WINDOWS)
    S = build_samples(train, channels, windows, hop, default_channels=default_channels)
    durations = S.mean_durations()
    if online_lengths:
        S = _with_online_lengths(S, train, windows, durations, hop)
    V = build_samples(validation, S.definition.channels, windows, hop) if validation else None
    selectors = list(selectors or SELECTORS)
    classifiers = list(classifiers or CLASSIFIERS)
    if selector not in selectors:
        selectors.append(selector)
    if classifier not in classifiers:
        classifiers.append(classifier)
    groups, used, grouping_note = cv_groups(S, grouping)
    evaluations, fitted = evaluate(S, V, selectors, classifiers, seed, n_trees, n_splits, progress, grouping)
    meta = {"selector": selector, "classifier": classifier, "n_trees": n_trees, "seed": seed,
            "training": {k: {c: [n, round(sec, 1)] for c, (n, sec) in v.items()}
                         for k, v in class_counts(train).items()},
            "simulated_windows": int(S.simulated.sum()), "windows_total": len(S),
            "pressure_offset_hpa": float(pressure_offset_hpa), "online_lengths": bool(online_lengths),
            "mirror": bool(mirror),
            "groups": sorted(set(S.groups)), "cv_grouping": used, "cv_groups": len(set(groups))}
    chosen = next(ev for ev in evaluations if ev.selector == selector and ev.classifier == classifier)
    meta["selected_features"] = chosen.selected
    model = MotionModel(fitted[(selector, classifier)], S.definition, S.classes(), durations, windows, meta)
    notes = list(S.notes) + ([f"validation: {n}" for n in V.notes] if V is not None else [])
    notes.append(grouping_note)
    report = html_report(evaluations, S, V, notes)
    return model, evaluations, S, V, report


def _with_online_lengths(S, train, windows, durations, hop):
    """``S`` plus windows of every class at each online segmentation length that is not its own (§IV.4.6).

    Online, every window length sees every motion; a model trained on doors only at ≈ 3.5 s and on walking
    only at 1.5 s recognises the window's length (the duration descriptor) rather than the motion, and
    every 3.5 s window becomes a door with ρ = 1.  Trained on all lengths, a corner seen on a 3.5 s window
    is called Co and rejected by ρ, as E. 76 intends.  Fixed classes give consecutive windows of that
    length; a variable-length segment one window of that length centred on it."""
    lengths = sorted({round(durations[c], 3) for c, v in windows.items() if v is None and c in durations} |
                     {round(v, 3) for v in windows.values() if v is not None})
    parts = [S]
    for length in lengths:
        recut = []
        for lt in train:
            segs = []
            for seg in lt.segments:
                own = windows.get(seg.label)
                own = durations.get(seg.label) if own is None else own
                if own is None or abs(own - length) < 0.05:
                    continue
                if windows.get(seg.label) is None:  # variable class: one window centred on the segment
                    mid = 0.5 * (seg.t_start + seg.t_end)
                    seg = replace(seg, t_start=mid - length / 2, t_end=mid + length / 2)
                segs.append(seg)
            if segs:
                recut.append(replace(lt, segments=segs))
        if recut:
            fixed = {c: (length if v is not None else None) for c, v in windows.items()}
            extra = build_samples(recut, S.definition.channels, fixed, hop or length)
            parts.append(extra)
    if len(parts) == 1:
        return S
    cols = [np.concatenate([getattr(p, k) for p in parts]) for k in
            ("X", "y", "groups", "trace_ids", "simulated", "t_start", "t_end")]
    return Samples(*cols, S.definition, S.notes + [f"online lengths {lengths} s: {len(cols[1]) - len(S)} more "
                                                   "windows (every class at every segmentation length)"],
                   S.trace_groups)
