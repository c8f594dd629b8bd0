"""Evaluation as the thesis reports it (§IV.3.1.3, §VI.1.2): confusion matrix (rows
predicted, columns true, E. 59), overall accuracy (E. 60), per-class sensitivity
(E. 61) and precision, geometric macro-means (E. 62–63), the same with Do_Entry+Do_Exit
and EU+ED merged; grouped cross-validation within the training traces and
validation on traces never seen in training.  One table per selector × classifier."""

import html
from dataclasses import dataclass, field

import numpy as np
from sklearn.base import clone
from sklearn.model_selection import GroupKFold, LeaveOneGroupOut

from ..errors import InputError
from . import CLASSES, MERGED
from .classifiers import CLASSIFIERS, make_pipeline
from .datasets import GROUPINGS, group_at
from .selection import SELECTORS


def merge_classes(y):
    """Labels with Do_Entry/Do_Exit → Do and EU/ED → E."""
    return np.array([MERGED.get(v, v) for v in y], dtype=object)


def _order(labels):
    merged_order = [c for c in CLASSES if c not in MERGED] + ["Do", "E"]
    known = [c for c in list(CLASSES) + merged_order if c in labels]
    return list(dict.fromkeys(known + sorted(set(labels) - set(known))))


@dataclass
class Scores:
    """Scores of one prediction set; per-class values are None where undefined (ND)."""

    classes: list
    confusion: np.ndarray  # rows predicted, columns true
    oa: float
    sensitivity: dict
    precision: dict
    mavg_sensitivity: object
    mavg_precision: object
    n: int


def _geo_mean(values):
    if any(v is None for v in values) or not values:
        return None
    v = np.asarray(values, dtype=float)
    return 0.0 if np.any(v <= 0) else float(np.exp(np.mean(np.log(v))))


def score(y_true, y_pred, classes=None):
    """Confusion matrix and the thesis's statistics."""
    y_true, y_pred = np.asarray(y_true, dtype=object), np.asarray(y_pred, dtype=object)
    classes = classes or _order(set(y_true) | set(y_pred))
    index = {c: i for i, c in enumerate(classes)}
    cm = np.zeros((len(classes), len(classes)), dtype=np.int64)
    np.add.at(cm, ([index[p] for p in y_pred], [index[t] for t in y_true]), 1)
    diag = np.diag(cm)
    col, row = cm.sum(axis=0), cm.sum(axis=1)
    true_classes = [c for c in classes if col[index[c]]]
    sens = {c: float(diag[index[c]] / col[index[c]]) for c in true_classes}
    prec = {c: (float(diag[index[c]] / row[index[c]]) if row[index[c]] else None) for c in true_classes}
    return Scores(classes, cm, float(diag.sum() / max(cm.sum(), 1)), sens, prec, _geo_mean(list(sens.values())),
                  _geo_mean(list(prec.values())), int(cm.sum()))


@dataclass
class Evaluation:
    """Scores of one selector × classifier: cross-validation and unseen-trace validation,
    each per class and merged, plus the real-only scores when simulated windows are mixed in."""

    selector: str
    classifier: str
    cv: dict = field(default_factory=dict)  # "classes" / "merged" / "real" -> Scores
    validation: dict = field(default_factory=dict)
    n_selected: int = 0
    selected: list = field(default_factory=list)
    grouping: str = ""  # the cross-validation grouping (phone / user / day / recording / time blocks)
    folds: list = field(default_factory=list)  # Fold per cross-validation fold

    def fold_spread(self):
        """(min, max) of the per-fold OA, or None without folds."""
        oas = [f.oa for f in self.folds]
        return (min(oas), max(oas)) if oas else None


@dataclass
class Fold:
    """One cross-validation fold: the held-out groups, their window count and OA."""

    groups: list
    n: int
    oa: float


@dataclass
class CVResult:
    """Out-of-fold predictions (None where not tested: augmented copies), the grouping and the folds."""

    pred: np.ndarray
    tested: np.ndarray
    grouping: str
    folds: list
    note: str


def _scores(y_true, y_pred, simulated):
    out = {"classes": score(y_true, y_pred), "merged": score(merge_classes(y_true), merge_classes(y_pred))}
    if simulated.any() and (~simulated).any():
        out["real"] = score(y_true[~simulated], y_pred[~simulated])
    return out


def _time_blocks(samples, n_blocks):
    """Contiguous time blocks of each recording (an augmented copy's blocks are its original's)."""
    recordings = groups_at(samples, "recording") if samples.trace_groups else samples.trace_ids
    blocks = np.empty(len(samples), dtype=object)
    for rec in set(recordings):
        m = recordings == rec
        t = samples.t_start[m]
        edges = np.quantile(t, np.linspace(0, 1, n_blocks + 1)[1:-1])
        blocks[m] = [f"{rec}#{k}" for k in np.searchsorted(edges, t)]
    return blocks


def groups_at(samples, grouping):
    """The group of every window at ``grouping`` (see :func:`~pednav.core.motion.datasets.group_at`)."""
    if not samples.trace_groups:  # samples built by hand, without the traces' keys
        return np.asarray(samples.groups, dtype=object)
    per_trace = {tid: group_at(labels, grouping) for tid, labels in samples.trace_groups.items()}
    return np.array([per_trace[t] for t in samples.trace_ids], dtype=object)


def choose_grouping(samples, min_groups=3):
    """The coarsest grouping the data supports, and why the coarser ones were not: the data must say it
    for some trace, give ``min_groups`` groups or more, and every class must occur in two groups or more
    (else a class is only ever tested on a model that never saw it).  Falls back to the recording."""
    refused = []
    for grouping in GROUPINGS[:-1]:
        if not any(labels.get(grouping) for labels in samples.trace_groups.values()):
            continue
        groups = groups_at(samples, grouping)
        n = len(set(groups))
        lonely = sorted(c for c in set(samples.y) if len(set(groups[samples.y == c])) < 2)
        if n < min_groups:
            refused.append(f"{grouping}: {n} group(s)")
        elif lonely:
            refused.append(f"{grouping}: class(es) {', '.join(lonely)} in one group only")
        else:
            return grouping, refused
    return "recording", refused


def cv_groups(samples, grouping="auto", n_blocks=3):
    """The CV groups of the windows at ``grouping`` (``auto``: :func:`choose_grouping`): returns
    (groups, grouping used, note).  With a single recording, contiguous time blocks of it (so that
    neighbouring, overlapping windows never straddle train and test)."""
    if grouping != "auto" and grouping not in GROUPINGS:
        raise InputError(f"unknown grouping '{grouping}'; expected auto or one of {', '.join(GROUPINGS)}",
                         field="GROUPING")
    refused = []
    if grouping == "auto":
        grouping, refused = choose_grouping(samples) if samples.trace_groups else ("group", [])
    groups = groups_at(samples, grouping) if grouping != "group" else np.asarray(samples.groups, dtype=object)
    n = len(set(groups))
    note = f"cross-validation grouped by {grouping}: {n} groups" + (
        f" (coarser groupings refused: {'; '.join(refused)})" if refused else "")
    if n >= 2:
        return groups, grouping, note
    if grouping not in ("recording", "group") and len(set(samples.trace_ids)) >= 2:
        raise InputError(f"grouping '{grouping}' gives a single group of traces; choose a finer one",
                         field="GROUPING")
    return _time_blocks(samples, n_blocks), "time blocks", \
        f"a single group of traces: cross-validation over {n_blocks} contiguous time blocks per trace"


def cross_validate(pipeline, samples, n_splits=10, progress=None, grouping="auto"):
    """Out-of-fold predictions with whole groups held out (see :func:`cv_groups`): leave-one-group-out
    up to ``n_splits`` groups, else GroupKFold(``n_splits``).  Windows of augmented copies
    (``trace_groups[..]["augmented"]``) are trained on, never tested.  Returns a :class:`CVResult`."""
    groups, used, note = cv_groups(samples, grouping)
    n_groups = len(set(groups))
    augmented = {tid for tid, labels in samples.trace_groups.items() if labels.get("augmented")}
    tested = ~np.isin(samples.trace_ids, list(augmented)) if augmented else np.ones(len(samples), bool)
    pred = np.full(len(samples), None, dtype=object)
    splitter = LeaveOneGroupOut() if n_groups <= n_splits else GroupKFold(n_splits=n_splits)
    splits = list(splitter.split(samples.X, samples.y, groups))
    folds = []
    for k, (train, test) in enumerate(splits):
        if progress:
            progress(k / len(splits), None)
        test = test[tested[test]]
        if not len(test):
            continue
        model = clone(pipeline).fit(samples.X[train], samples.y[train])
        pred[test] = model.predict(samples.X[test])
        folds.append(Fold(sorted(set(groups[test])), len(test), float(np.mean(pred[test] == samples.y[test]))))
    return CVResult(pred, tested, used, folds, note)


def leave_one_dataset_out(pipeline, samples, datasets):
    """Out-of-set predictions: for every data set with real windows, ``pipeline`` fitted on the windows of
    every *other* set (simulated walks included; copies of a trace, augmented or mirrored, belong to their
    original's set, so they leave with it) and tested on that set's real, non-copied windows.  Whatever the
    pipeline chooses when it is fitted (features, thresholds, trees) is chosen without the set it is scored
    on.  ``datasets``: the set of every window.  Returns (predictions, None where not tested;
    {set: Scores})."""
    datasets = np.asarray(datasets, dtype=object)
    copies = {tid for tid, labels in samples.trace_groups.items() if labels.get("augmented")}
    original = ~np.isin(samples.trace_ids, list(copies)) if copies else np.ones(len(samples), bool)
    pred = np.full(len(samples), None, dtype=object)
    per_set = {}
    for d in sorted(set(datasets[~samples.simulated])):
        test = (datasets == d) & original & ~samples.simulated
        model = clone(pipeline).fit(samples.X[datasets != d], samples.y[datasets != d])
        pred[test] = model.predict(samples.X[test])
        per_set[d] = score(samples.y[test], pred[test])
    return pred, per_set


def evaluate(train, validation=None, selectors=tuple(SELECTORS), classifiers=CLASSIFIERS, seed=0, n_trees=500,
             n_splits=10, progress=None, grouping="auto"):
    """Every selector × classifier: grouped CV on ``train`` (see :func:`cross_validate`), then a fit on
    all of ``train`` scored on ``validation`` (traces never seen in training).  Returns (evaluations, fitted)."""
    if validation is not None:
        overlap = set(train.trace_ids) & set(validation.trace_ids)
        if overlap:
            raise InputError(f"validation traces also used in training: {sorted(overlap)[:5]}")
    results, fitted = [], {}
    combos = [(s, c) for s in selectors for c in classifiers]
    for i, (sel, clf) in enumerate(combos):
        if progress:
            progress(i / len(combos), f"evaluating {sel}-{clf}")
        pipe = make_pipeline(sel, clf, seed, n_trees)
        ev = Evaluation(sel, clf)
        cv = cross_validate(pipe, train, n_splits, grouping=grouping)
        ev.cv = _scores(train.y[cv.tested], cv.pred[cv.tested], train.simulated[cv.tested])
        ev.grouping, ev.folds = cv.grouping, cv.folds
        model = clone(pipe).fit(train.X, train.y)
        fitted[(sel, clf)] = model
        ev.selected = selected_columns(model, train.columns)
        ev.n_selected = len(ev.selected)
        if validation is not None and len(validation):
            ev.validation = _scores(validation.y, model.predict(validation.X), validation.simulated)
        results.append(ev)
    return results, fitted


def selected_columns(pipeline, columns):
    """The feature names a fitted pipeline keeps after cleaning and selection."""
    cols = np.asarray(columns)[pipeline.named_steps["clean"].get_support()]
    return list(cols[pipeline.named_steps["select"].get_support()])


def _pct(v):
    return "ND" if v is None else f"{100 * v:.2f}"


def _table(evaluations, part, stat, title):
    """A thesis-style table (Tables 9–20): one row per classifier with per-class values and OA,
    and a second row with the merged classes."""
    classes = _order({c for ev in evaluations if getattr(ev, part)
                      for c in getattr(ev, part)["classes"].sensitivity})
    merged = _order({c for ev in evaluations if getattr(ev, part)
                     for c in getattr(ev, part)["merged"].sensitivity})
    cols = list(dict.fromkeys(classes + [m for m in merged if m not in classes]))
    head = "".join(f"<th>{html.escape(c)}</th>" for c in cols)
    rows = []
    for ev in evaluations:
        res = getattr(ev, part)
        if not res:
            continue
        for key, label in (("classes", ev.classifier), ("merged", "&nbsp;&nbsp;merged")):
            s = res[key]
            values = getattr(s, stat)
            cells = "".join(f"<td>{_pct(values[c]) if c in values else '~'}</td>" for c in cols)
            rows.append(f"<tr><th>{label}</th>{cells}<td>{_pct(s.oa)}</td>"
                        f"<td>{_pct(s.mavg_sensitivity)}</td><td>{_pct(s.mavg_precision)}</td></tr>")
    return (f"<h4>{html.escape(title)}</h4><table><tr><th>Classifier \\ Class</th>{head}<th>OA</th>"
            f"<th>MAvG sens.</th><th>MAvG prec.</th></tr>{''.join(rows)}</table>")


def _confusion_html(s, title):
    head = "".join(f"<th>{html.escape(c)}</th>" for c in s.classes)
    body = "".join(f"<tr><th>{html.escape(c)}</th>" + "".join(f"<td>{v}</td>" for v in s.confusion[i]) + "</tr>"
                   for i, c in enumerate(s.classes))
    return (f"<h5>{html.escape(title)} (rows predicted, columns true)</h5>"
            f"<table><tr><th></th>{head}</tr>{body}</table>")


def _folds_html(evaluations):
    """The grouping and the per-fold spread of OA of each classifier's cross-validation."""
    rows = []
    for ev in evaluations:
        if not ev.folds:
            continue
        lo, hi = ev.fold_spread()
        worst = min(ev.folds, key=lambda f: f.oa)
        per_fold = ", ".join(f"{'+'.join(g.split(':', 1)[-1] for g in f.groups)} {_pct(f.oa)}" for f in ev.folds)
        rows.append(f"<tr><th>{html.escape(ev.classifier)}</th><td>{html.escape(ev.grouping)}</td>"
                    f"<td>{len(ev.folds)}</td><td>{_pct(lo)}</td><td>{_pct(ev.cv['classes'].oa)}</td>"
                    f"<td>{_pct(hi)}</td><td>{html.escape(', '.join(worst.groups))}</td></tr>"
                    f"<tr><td colspan='7' class='small' style='text-align:left'>per fold (held-out group, OA %): "
                    f"{html.escape(per_fold)}</td></tr>")
    if not rows:
        return ""
    return ("<h4>Cross-validation folds (whole groups held out)</h4><table><tr><th>Classifier</th><th>grouping</th>"
            "<th>folds</th><th>min fold OA</th><th>OA</th><th>max fold OA</th><th>worst fold</th></tr>"
            + "".join(rows) + "</table>")


def _counts_html(samples, title):
    if samples is None or not len(samples):
        return f"<p>{html.escape(title)}: none.</p>"
    rows = []
    for c in samples.classes():
        m = samples.y == c
        rows.append(f"<tr><th>{c}</th><td>{int((m & ~samples.simulated).sum())}</td>"
                    f"<td>{int((m & samples.simulated).sum())}</td></tr>")
    groups = ", ".join(sorted(set(samples.groups)))
    return (f"<h4>{html.escape(title)}: {len(samples)} windows, {len(set(samples.trace_ids))} traces, "
            f"{len(set(samples.groups))} groups</h4><table><tr><th>class</th><th>real windows</th>"
            f"<th>SIMULATED windows</th></tr>{''.join(rows)}</table><p class='small'>groups: {html.escape(groups)}</p>")


def evaluate_model(pipeline, samples, selector="", classifier=""):
    """Scores of an already fitted pipeline on ``samples`` (as a validation)."""
    ev = Evaluation(selector, classifier)
    ev.validation = _scores(samples.y, np.asarray(pipeline.predict(samples.X), dtype=object), samples.simulated)
    ev.selected = selected_columns(pipeline, samples.columns)
    ev.n_selected = len(ev.selected)
    return ev


def html_report(evaluations, train, validation=None, notes=(), title="PedNav motion model evaluation",
                train_title="Training (cross-validation holds out whole groups)"):
    """The evaluation report: data summary, then per selector the sensitivity and precision tables
    (CV and unseen validation) and the confusion matrices."""
    sim_note = ""
    for name, s in (("training", train), ("validation", validation)):
        if s is not None and s.simulated.any():
            sim_note += (f"<p class='warn'>The {name} set includes {int(s.simulated.sum())} SIMULATED windows "
                         f"({100 * s.simulated.mean():.1f} %); tables marked 'real' leave them out.</p>")
    parts = [f"<html><head><meta charset='utf-8'><title>{html.escape(title)}</title><style>"
             "table{border-collapse:collapse;margin:6px 0}td,th{border:1px solid #999;padding:2px 6px;"
             "text-align:right}.warn{color:#b00;font-weight:bold}.small{font-size:80%}</style></head><body>",
             f"<h1>{html.escape(title)}</h1>", sim_note,
             f"<p>Channels: {html.escape(', '.join(train.definition.channels))}; "
             f"{len(train.columns)} features before cleaning.</p>",
             _counts_html(train, train_title),
             _counts_html(validation, "Validation (traces never seen in training)")]
    if notes:
        parts.append("<h4>Notes</h4><ul>" + "".join(f"<li>{html.escape(str(n))}</li>" for n in notes) + "</ul>")
    for sel in dict.fromkeys(ev.selector for ev in evaluations):
        evs = [ev for ev in evaluations if ev.selector == sel]
        parts.append(f"<h2>Selection {html.escape(sel)}</h2><p>features kept: " + "; ".join(
            f"{ev.classifier}: {ev.n_selected}" for ev in evs) + f"<br><span class='small'>"
            f"{html.escape(', '.join(evs[0].selected))}</span></p>")
        parts.append(_folds_html(evs))
        for part, name in (("cv", "cross-validation"), ("validation", "validation on unseen traces")):
            if not any(getattr(ev, part) for ev in evs):
                continue
            parts.append(_table(evs, part, "sensitivity", f"{sel}: sensitivity (%), {name}"))
            parts.append(_table(evs, part, "precision", f"{sel}: precision (%), {name}"))
            for ev in evs:
                res = getattr(ev, part)
                if "real" in res:
                    s = res["real"]
                    parts.append(f"<p>{ev.classifier}, real windows only: OA {_pct(s.oa)}, MAvG sens. "
                                 f"{_pct(s.mavg_sensitivity)}, MAvG prec. {_pct(s.mavg_precision)}</p>")
        for ev in evs:
            for part, name in (("cv", "CV"), ("validation", "validation")):
                if getattr(ev, part):
                    parts.append(_confusion_html(getattr(ev, part)["classes"], f"{sel}-{ev.classifier} {name}"))
    parts.append("</body></html>")
    return "\n".join(parts)
