"""Evaluation as the thesis reports it (§IV.3.1.3, §VI.1.2): confusion matrix (rows
predicted, columns true, E. 59), overall accuracy (E. 60), per-class sensitivity
(E. 61) and precision, geometric macro-means (E. 62–63), the same with Do_Entry+Do_Exit
and EU+ED merged; grouped cross-validation within the training traces and
validation on traces never seen in training.  One table per selector × classifier."""

import html
from dataclasses import dataclass, field

import numpy as np
from sklearn.base import clone
from sklearn.model_selection import GroupKFold

from ..errors import InputError
from . import CLASSES, MERGED
from .classifiers import CLASSIFIERS, make_pipeline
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


def _scores(y_true, y_pred, simulated):
    out = {"classes": score(y_true, y_pred), "merged": score(merge_classes(y_true), merge_classes(y_pred))}
    if simulated.any() and (~simulated).any():
        out["real"] = score(y_true[~simulated], y_pred[~simulated])
    return out


def cv_groups(samples, n_blocks=3):
    """The CV groups: subject / session / trace; with a single group, contiguous time blocks
    of each trace (so that neighbouring, overlapping windows never straddle train and test)."""
    if len(set(samples.groups)) >= 2:
        return samples.groups, None
    blocks = np.empty(len(samples), dtype=object)
    for tid in set(samples.trace_ids):
        m = samples.trace_ids == tid
        t = samples.t_start[m]
        edges = np.quantile(t, np.linspace(0, 1, n_blocks + 1)[1:-1])
        blocks[m] = [f"{tid}#{k}" for k in np.searchsorted(edges, t)]
    return blocks, f"a single group of traces: cross-validation over {n_blocks} contiguous time blocks per trace"


def cross_validate(pipeline, samples, n_splits=5, progress=None):
    """Out-of-fold predictions with GroupKFold (groups = subject / session / trace)."""
    groups, _ = cv_groups(samples)
    n_groups = len(set(groups))
    if n_groups < 2:
        raise InputError(f"cross-validation needs at least 2 groups of training windows, got {n_groups}")
    pred = np.empty(len(samples), dtype=object)
    folds = GroupKFold(n_splits=min(n_splits, n_groups))
    for k, (train, test) in enumerate(folds.split(samples.X, samples.y, groups)):
        if progress:
            progress(k / folds.n_splits, None)
        model = clone(pipeline).fit(samples.X[train], samples.y[train])
        pred[test] = model.predict(samples.X[test])
    return pred


def evaluate(train, validation=None, selectors=tuple(SELECTORS), classifiers=CLASSIFIERS, seed=0, n_trees=500,
             n_splits=5, progress=None):
    """Every selector × classifier: grouped CV on ``train``, then a fit on all of ``train``
    scored on ``validation`` (traces never seen in training).  Returns (evaluations, fitted)."""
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
        pred = cross_validate(pipe, train, n_splits)
        ev.cv = _scores(train.y, pred, train.simulated)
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
                train_title="Training (cross-validation grouped by subject/session/trace)"):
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
