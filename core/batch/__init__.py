"""Batch replay and evaluation over whole datasets, on all cores or a Dask cluster, without QGIS.

::

    from pednav.core.batch import read_manifest, read_runs, run_batch, open_writer
    entries = read_manifest("walks.csv")
    writer = open_writer("results.gpkg")
    outcome = run_batch(entries, read_runs("runs.csv"), seeds=[0, 1, 2], workers=4, writer=writer)
    writer.close()

Command line: ``python -m pednav.core.batch MANIFEST.csv|FOLDER|TRACE... --out results.gpkg --workers N
[--scheduler ADDR]`` (see docs/batch.md).  The manifest and runs formats: :mod:`.manifest`; the tables: :mod:`.output`.
"""

from .engine import BatchOutcome, JobResult, default_workers, plan_tasks, replay_task, run_batch
from .manifest import (
    ManifestEntry,
    Run,
    entries_for_traces,
    expand_grid,
    find_traces,
    is_manifest,
    make_run,
    read_manifest,
    read_runs,
    run_config,
)
from .output import SUMMARY_FIELDS, TRAJECTORY_FIELDS, CollectingWriter, CsvWriter, GpkgWriter, open_writer

__all__ = ["BatchOutcome", "CollectingWriter", "CsvWriter", "GpkgWriter", "JobResult", "ManifestEntry", "Run",
           "SUMMARY_FIELDS", "TRAJECTORY_FIELDS", "default_workers", "entries_for_traces", "expand_grid",
           "find_traces", "is_manifest", "make_run", "open_writer", "plan_tasks", "read_manifest", "read_runs",
           "replay_task", "run_batch", "run_config"]
