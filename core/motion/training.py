"""Train a motion model end to end: labelled traces → samples → evaluation of every
selector × classifier → the chosen pipeline fitted on all training traces."""

import numpy as np
from sklearn.model_selection import GroupShuffleSplit

from ..errors import InputError
from .classifiers import CLASSIFIERS
from .datasets import class_counts
from .evaluation import cv_groups, evaluate, html_report
from .features import DEFAULT_WINDOWS
from .model import MotionModel
from .samples import build_samples
from .selection import SELECTORS


def split_unseen(labelled, fraction=0.3, seed=0):
    """Hold out whole groups (subjects / sessions / traces) for validation: (train, validation)."""
    groups = np.array([lt.group for lt in labelled])
    if len(set(groups)) < 3:
        raise InputError(f"need at least 3 groups of traces to hold some out for validation, got {len(set(groups))}")
    split = GroupShuffleSplit(n_splits=1, test_size=fraction, random_state=seed)
    tr, va = next(split.split(groups, groups, groups))
    return [labelled[i] for i in tr], [labelled[i] for i in va]


def train_model(train, validation=None, selector="MI", classifier="RF", channels=None, selectors=None,
                classifiers=None, windows=None, hop=None, seed=0, n_trees=500, n_splits=5, progress=None):
    """Fit the ``selector``-``classifier`` model on ``train`` (LabelledTrace list) and evaluate
    every combination of ``selectors`` × ``classifiers`` (default: all 3 × 3).

    Returns (MotionModel, evaluations, samples_train, samples_validation, html report)."""
    if selector not in SELECTORS or classifier not in CLASSIFIERS:
        raise InputError(f"unknown selector/classifier {selector}-{classifier}; expected one of "
                         f"{'/'.join(SELECTORS)} and {'/'.join(CLASSIFIERS)}")
    windows = dict(windows or DEFAULT_WINDOWS)
    S = build_samples(train, channels, windows, hop)
    V = build_samples(validation, S.definition.channels, windows, hop) if validation else None
    selectors = list(selectors or SELECTORS)
    classifiers = list(classifiers or CLASSIFIERS)
    if selector not in selectors:
        selectors.append(selector)
    if classifier not in classifiers:
        classifiers.append(classifier)
    evaluations, fitted = evaluate(S, V, selectors, classifiers, seed, n_trees, n_splits, progress)
    meta = {"selector": selector, "classifier": classifier, "n_trees": n_trees, "seed": seed,
            "training": {k: {c: [n, round(sec, 1)] for c, (n, sec) in v.items()}
                         for k, v in class_counts(train).items()},
            "simulated_windows": int(S.simulated.sum()), "windows_total": len(S),
            "groups": sorted(set(S.groups))}
    chosen = next(ev for ev in evaluations if ev.selector == selector and ev.classifier == classifier)
    meta["selected_features"] = chosen.selected
    model = MotionModel(fitted[(selector, classifier)], S.definition, S.classes(), S.mean_durations(), windows, meta)
    notes = list(S.notes) + ([f"validation: {n}" for n in V.notes] if V is not None else [])
    block_note = cv_groups(S)[1]
    if block_note:
        notes.append(block_note)
    report = html_report(evaluations, S, V, notes)
    return model, evaluations, S, V, report
