"""HTML comparison report of a batch: box plots per run across traces, a ranking, the worst traces."""

import html
from collections import defaultdict

import numpy as np

METRIC = "p75"  # the per-replay figure the runs are compared on (75th percentile of the error, m)


def _groups(rows):
    """(run, method) → [(trace, seed, value of METRIC)] over the successful replays with statistics."""
    groups = defaultdict(list)
    for r in rows:
        if r.get("error") is None and r.get(METRIC) is not None:
            groups[(r["run"], r["method"])].append((r["trace"], r["seed"], float(r[METRIC])))
    return groups


def _table(head, body):
    cells = "".join(f"<th>{html.escape(str(h))}</th>" for h in head)
    rows = "".join("<tr>" + "".join(f"<td>{html.escape(str(c))}</td>" for c in r) + "</tr>" for r in body)
    return f"<table><tr>{cells}</tr>{rows}</table>"


def html_batch_report(rows, title="PedNav batch replay", worst=5):
    """The report of summary rows (dicts with the ``summary`` fields)."""
    from ..report import figure_html, pyplot

    plt = pyplot()

    groups = _groups(rows)
    ranking = sorted(groups.items(), key=lambda kv: (float(np.median([v for *_, v in kv[1]])), kv[0]))
    failed = [r for r in rows if r.get("error") is not None]
    parts = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{html.escape(title)}</title>",
             "<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}"
             "td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}</style></head><body>",
             f"<h1>{html.escape(title)}</h1>",
             f"<p>{len({(r['trace'], r['run'], r['seed']) for r in rows})} replays, {len(failed)} failed. "
             f"Figure compared: {METRIC} = 75th percentile of the planimetric error of one replay (m); each box "
             "holds one value per trace and seed.</p>"]
    if ranking:
        fig, ax = plt.subplots(figsize=(max(5, 1.2 * len(ranking)), 4.4))
        ax.boxplot([[v for *_, v in vals] for _, vals in ranking], labels=[f"{r}\n{m}" for (r, m), _ in ranking],
                   sym="r+")
        ax.set_ylabel(f"{METRIC} of the error per replay (m)")
        ax.set_title("runs across traces (best first)", fontsize=9)
        plt.setp(ax.get_xticklabels(), fontsize=7)
        parts += ["<h2>Runs across traces</h2>", figure_html(fig), "<h2>Ranking</h2>", _table(
            ("rank", "run", "method", "replays", f"median {METRIC}", f"mean {METRIC}", f"max {METRIC}"),
            [(i + 1, run, m, len(v), f"{np.median([x for *_, x in v]):.2f}", f"{np.mean([x for *_, x in v]):.2f}",
              f"{max(x for *_, x in v):.2f}") for i, ((run, m), v) in enumerate(ranking)])]
        parts.append(f"<h2>Worst traces per run</h2><p>The {worst} replays with the largest {METRIC}; their rows "
                     "are those of that trace, run and seed in the summary and trajectories tables.</p>")
        body = [(run, m, tr, seed, f"{v:.2f}") for (run, m), vals in ranking
                for tr, seed, v in sorted(vals, key=lambda t: (-t[2], t[0], t[1]))[:worst]]
        parts.append(_table(("run", "method", "trace", "seed", METRIC), body))
    if failed:
        parts += ["<h2>Failed replays</h2>",
                  _table(("trace", "run", "seed", "message"), [(r["trace"], r["run"], r["seed"], r["error"])
                                                               for r in failed])]
    parts.append("</body></html>")
    return "\n".join(parts)


def write_batch_report(path, rows, title="PedNav batch replay"):
    """Write :func:`html_batch_report` to ``path``; returns the path."""
    with open(path, "w", encoding="utf-8") as fh:
        fh.write(html_batch_report(rows, title))
    return path
