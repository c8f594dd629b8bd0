"""``python -m pednav.core.batch MANIFEST.csv|TRACE_FOLDER|TRACE... --out results.gpkg|folder [options]``: the
batch replay without QGIS (see docs/batch.md)."""

import argparse
import json
import sys
from pathlib import Path

from ..errors import InputError
from ..traces import is_trace_folder
from .engine import default_workers, run_batch
from .manifest import (
    entries_for_traces,
    expand_grid,
    find_traces,
    is_manifest,
    make_run,
    read_manifest,
    read_runs,
    resolve_path,
)
from .output import CollectingWriter, open_writer


def _grid(items):
    """``name=v1,v2`` items → {name: [values]} (values parsed as JSON when they can be, else text)."""
    grid = {}
    for item in items:
        name, sep, values = item.partition("=")
        if not sep or not values:
            raise InputError(f"--grid expects NAME=V1,V2,... (got {item!r})", field="--grid")
        parsed = []
        for v in values.split(","):
            try:
                parsed.append(json.loads(v))
            except json.JSONDecodeError:
                parsed.append(v)
        grid[name.strip()] = parsed
    return grid


def _entries(sources, edges):
    """The entries of the command line's traces: one manifest, one folder to search, or trace paths."""
    first = Path(sources[0])
    if len(sources) == 1 and is_manifest(first):
        return read_manifest(first, default_edges=edges)
    if len(sources) == 1 and first.is_dir() and not is_trace_folder(first):
        paths, skipped = find_traces(first)
        for _, reason in skipped:
            print(f"not a trace, skipped: {reason}", file=sys.stderr)
        if not paths:
            raise InputError("no trace found in the folder", source=first)
        return entries_for_traces(paths, first, edges)
    missing = [s for s in sources if not Path(s).exists()]
    if missing:
        raise InputError("trace not found", source=missing[0])
    return entries_for_traces(sources, None, edges)


def parser():
    ap = argparse.ArgumentParser(prog="python -m pednav.core.batch", description=__doc__.splitlines()[0])
    ap.add_argument("traces", nargs="+", help="a manifest CSV (trace, edges, reference, walkable, start_x, start_y, "
                                              "start_level, height, name), or a folder searched recursively for "
                                              "traces, or trace files and folders (each one trace)")
    ap.add_argument("--out", required=True, help="results.gpkg (GeoPackage) or a folder (summary.csv, "
                                                 "trajectories.csv)")
    ap.add_argument("--edges", help="graph edge layer for the traces whose manifest line has none "
                                    "(file or file.gpkg|layername=edges)")
    ap.add_argument("--runs", help="runs file (CSV or JSON: name + ReplayConfig fields); default: one run 'default'")
    ap.add_argument("--grid", nargs="*", default=[], metavar="NAME=V1,V2",
                    help="a parameter grid instead of --runs: every combination is a run")
    ap.add_argument("--particles", type=int, help="particles of every run that does not set its own")
    ap.add_argument("--seeds", type=int, nargs="+", default=[0])
    ap.add_argument("--workers", type=int, default=default_workers(), help="local worker processes (default: "
                                                                           "all cores)")
    ap.add_argument("--scheduler", help="dask.distributed scheduler address (tcp://host:port) instead of the "
                                        "local pool")
    ap.add_argument("--report", help="HTML comparison report to write")
    ap.add_argument("--no-trajectories", action="store_true", help="write the summary only")
    return ap


def main(argv=None):
    args = parser().parse_args(argv)
    try:
        edges = resolve_path(args.edges, Path.cwd()) if args.edges else None
        entries = _entries(args.traces, edges)
        runs = read_runs(args.runs) if args.runs else \
            expand_grid(_grid(args.grid)) if args.grid else [make_run("default", {})]
        if args.particles:
            runs = [make_run(r.name, {"particles": args.particles, **r.params}, r.edges) for r in runs]
        writer = open_writer(args.out)
        rows = CollectingWriter(trajectories=False)

        def write(res):
            writer(res)
            rows(res)

        def progress(fraction, message=None):
            print(message or f"{100 * fraction:5.1f} %", file=sys.stderr, flush=True)

        try:
            outcome = run_batch(entries, runs, args.seeds, args.workers, args.scheduler, write, progress,
                                trajectories=not args.no_trajectories)
        finally:
            out = writer.close()
    except InputError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted: the finished replays are written", file=sys.stderr)
        return 130
    if args.report:
        from .report import write_batch_report

        write_batch_report(args.report, rows.summary)
    print(f"{outcome.done} replays in {outcome.wall_s:.1f} s, {outcome.failed} failed; written to {out}")
    for r in rows.summary:
        if r["error"]:
            print(f"failed: {r['trace']} / {r['run']} / seed {r['seed']}: {r['error']}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
