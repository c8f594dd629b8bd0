"""Pure helpers of bench/replay_anywhere.py (no data, no filter): start indices, step slicing, seeded start
errors, the summary of a (start × seed) table of errors, leave-one-walk-out choice, markdown tables."""


import numpy as np


def start_indices(times, every, min_steps, since=-np.inf, eval_times=None, min_eval=1):
    """Step indices every ``every`` steps from the first step at or after ``since`` (the reference's
    start) that leave at least ``min_steps`` steps and, when ``eval_times`` (reference times: landmarks)
    is given, at least ``min_eval`` of them after the start."""
    times = np.asarray(times, dtype=float)
    first = int(np.searchsorted(times, since, side="left"))
    out = []
    for i in range(first, max(len(times) - min_steps + 1, first), max(int(every), 1)):
        if eval_times is not None and np.count_nonzero(np.asarray(eval_times) > times[i]) < min_eval:
            continue
        out.append(i)
    return out


def slice_steps(steps, start):
    """The :class:`~pednav.core.traces.model.Steps` from index ``start`` on (a walk started there): every per-step
    array is cut, the scalars and a copy of ``meta`` (its vertical segments are in time) are kept."""
    return steps.select(np.arange(len(steps)) >= start)


def start_error(seed, start, sigma):
    """(dx, dy) of the stated start: N(0, σ²) per axis, from a generator seeded by (seed, start index)."""
    if sigma <= 0:
        return 0.0, 0.0
    dx, dy = np.random.default_rng([int(seed), int(start)]).normal(0.0, sigma, 2)
    return float(dx), float(dy)


def summarise(errors):
    """Summary of the mean errors of runs, ``errors[start, seed]`` (m): the mean over every run, the 75th
    percentile of the run means, and the worst start (largest mean over the seeds).  NaN runs (nothing
    evaluated) are left out; all-NaN gives None values."""
    e = np.asarray(errors, dtype=float)
    if e.ndim != 2:
        raise ValueError(f"errors must be a (starts, seeds) table, got shape {e.shape}")
    ok = np.isfinite(e)
    if not ok.any():
        return {"mean": None, "p75": None, "worst": None, "runs": 0}
    per_start = np.array([row[np.isfinite(row)].mean() for row in e if np.isfinite(row).any()])
    return {"mean": float(e[ok].mean()), "p75": float(np.percentile(e[ok], 75)), "worst": float(per_start.max()),
            "runs": int(ok.sum())}


def leave_one_out(scores):
    """``scores``: walk → {value: score (m)}.  For every walk, the value chosen on all the *other* walks
    (smallest mean score over them, every walk counting once) and the held-out walk's score with it.

    Returns walk → {"chosen", "held_out", "best", "best_score"}: ``best`` is the value the held-out walk
    alone would pick (what tuning on it would report)."""
    walks = list(scores)
    if len(walks) < 2:
        raise ValueError("leave-one-out needs at least two walks")
    values = sorted(set.intersection(*(set(scores[w]) for w in walks)))
    if not values:
        raise ValueError("no parameter value was scored on every walk")
    out = {}
    for held in walks:
        others = [w for w in walks if w != held]
        chosen = min(values, key=lambda v: (np.mean([scores[w][v] for w in others]), v))
        best = min(values, key=lambda v: (scores[held][v], v))
        out[held] = {"chosen": chosen, "held_out": scores[held][chosen], "best": best,
                     "best_score": scores[held][best]}
    return out


def markdown_table(header, rows):
    """A markdown table (header: column names; rows: lists of cells, printed with ``str``)."""
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)


def cell(summary):
    """'mean / p75 / worst' of a :func:`summarise` result ('–' when nothing was run)."""
    if summary is None or summary["mean"] is None:
        return "–"
    return f"{summary['mean']:.2f} / {summary['p75']:.2f} / {summary['worst']:.2f}"
