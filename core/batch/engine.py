"""The batch engine: every (trace, run, seed) replayed by ``core.replay.run_replay`` in worker processes.

Work is cut into tasks of one trace and some of its (run, seed) jobs, so that a worker reads a trace and
runs its PDR once for all the jobs of the task; each worker process keeps the graphs (and walkable
layers) it has read, keyed by path.  Tasks go to a ``concurrent.futures.ProcessPoolExecutor`` (spawn
context) or, given a scheduler address, to a ``dask.distributed`` cluster; results come back as they
finish and are handed to the caller's writer in job order (a small reorder buffer), so the outputs are
the same whatever the number of workers.  A job that fails is a result with its message; the batch goes
on.  ``progress(fraction, message)`` may raise CancelledError: pending tasks are dropped, the running
ones finish, and everything finished is kept.
"""

import math
import multiprocessing
import os
import shutil
import sys
import time
import traceback
import uuid
from collections import OrderedDict, deque
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional

import numpy as np

from ..errors import CancelledError, InputError, PedNavError
from ..evaluate import STAT_KEYS
from ..log import get_logger
from ..progress import no_progress
from .manifest import run_config

LOG = get_logger("batch")
METHODS = ("graph", "pdr", "surface")  # ReplayResult.stats keys
TRAJECTORY_ARRAYS = ("time", "x", "y", "level", "error", "spread", "edge", "k")
_TRACE_CACHE_SIZE = 2


@dataclass(frozen=True)
class Task:
    """One trace and the jobs (job index, run, seed) a worker replays it with."""

    entry: object  # ManifestEntry
    jobs: tuple  # ((index, Run, seed), ...)
    trajectories: bool = True


@dataclass
class JobResult:
    """The outcome of one (trace, run, seed): statistics and per-step arrays per method, or a failure."""

    index: int
    trace: str
    run: str
    seed: int
    crs: Optional[str] = None  # the replay's metric CRS (WKT)
    stats: dict = field(default_factory=dict)  # method → error statistics (core.evaluate.error_stats)
    steps: int = 0
    trajectory: dict = field(default_factory=dict)  # method → {name: (n,) array} of TRAJECTORY_ARRAYS
    wall_s: float = 0.0  # the replay itself (the trace's reading and PDR are shared by the task's jobs)
    cpu_s: float = 0.0
    error: Optional[str] = None  # failure message; None when the replay ran

    @property
    def key(self):
        return (self.trace, self.run, self.seed)


@dataclass
class BatchOutcome:
    """What :func:`run_batch` did: the summary rows (no trajectories), counts, and whether it was cancelled."""

    jobs: int
    done: int = 0
    failed: int = 0
    cancelled: bool = False
    wall_s: float = 0.0
    results: list = field(default_factory=list)  # JobResult without trajectories, in job order


# ---------------------------------------------------------------- worker side (per process caches)
_GRAPHS = {}
_LAYERS = {}
_TRACES = OrderedDict()
_BLAS_LIMITED = False


def _split_layer(path):
    file, _, rest = str(path).partition("|")
    layer = None
    for option in rest.split("|"):
        key, _, value = option.partition("=")
        if key.strip().lower() == "layername" and value:
            layer = value.strip()
    return file, layer


def read_layer(path):
    """The FeatureSet of ``path`` (``file|layername=name`` allowed), read with OGR once per process."""
    if path not in _LAYERS:
        from ..features import read_ogr

        _LAYERS[path] = read_ogr(*_split_layer(path))
    return _LAYERS[path]


def load_graph(path):
    """The NavGraph (in its metric CRS) of an edge layer, read once per process."""
    if path not in _GRAPHS:
        from ..navgraph import NavGraph
        from ..replay import metric_graph

        _GRAPHS[path] = metric_graph(NavGraph.from_edge_features(read_layer(path)))
    return _GRAPHS[path]


def _trace(entry):
    """(trace, reference, steps cache) of an entry, kept for the last few traces of this process."""
    key = (entry.trace, entry.reference)
    if key not in _TRACES:
        from ..traces import load_reference, load_trace

        trace = load_trace(entry.trace)
        reference = load_reference(entry.reference, trace) if entry.reference else None
        _TRACES[key] = (trace, reference, {})
        while len(_TRACES) > _TRACE_CACHE_SIZE:
            _TRACES.popitem(last=False)
    _TRACES.move_to_end(key)
    return _TRACES[key]


def _message(exc):
    if isinstance(exc, PedNavError):
        return str(exc)
    return f"{type(exc).__name__}: {exc} (PedNav error; traceback in the log)"


def _arrays(result, method):
    """The per-step arrays of one method of a replay (NaN where a method has no such value)."""
    n = len(result.t)
    nan = np.full(n, np.nan)
    if method == "graph":
        f = result.filtered
        x, y, level, spread, edge, k = f["x"], f["y"], f["level"], f["spread"], f["edge"], f["k"]
    elif method == "pdr":
        x, y, level, spread, edge, k = result.pdr_xy[:, 0], result.pdr_xy[:, 1], result.pdr_level, nan, nan, nan
    else:
        s = result.surface
        x, y, level, spread, edge, k = s["x"], s["y"], s["level"], s["spread"], nan, nan
    values = (result.t, x, y, level, result.error.get(method, nan), spread, edge, k)
    return {name: np.asarray(v, dtype=float).copy() for name, v in zip(TRAJECTORY_ARRAYS, values)}


def replay_job(entry, run, seed, trajectories=True):
    """Replay one (trace, run, seed) in this process: the statistics and, if asked, the per-step arrays.
    Raises what ``run_replay`` raises."""
    from ..replay import replay_steps, run_replay, transform_point

    trace, reference, steps_cache = _trace(entry)
    graph = load_graph(run.edges or entry.edges)
    walkable = read_layer(entry.walkable) if entry.walkable else None
    config = run_config(run, seed, entry.height)
    key = (config.height, repr(config.pdr))
    if key not in steps_cache:
        steps_cache[key] = replay_steps(trace, config)
    start = None
    if entry.start is not None:
        x, y = transform_point(entry.start[0], entry.start[1], _graph_source_crs(run.edges or entry.edges),
                               graph.crs)
        start = (x, y, entry.start[2])
    wall, cpu = time.perf_counter(), time.process_time()
    result = run_replay(trace, graph, config, reference=reference, start=start, walkable=walkable,
                        steps=steps_cache[key])
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    stats = {m: dict(result.stats[m]) for m in METHODS if m in result.stats}
    if not stats:  # no reference: the methods that ran, without statistics
        stats = {m: dict.fromkeys(STAT_KEYS) for m in result.runs()}
    traj = {m: _arrays(result, m) for m in stats} if trajectories else {}
    crs = graph.crs if isinstance(graph.crs, str) else str(graph.crs)
    return stats, traj, len(result.t), crs, wall, cpu


def _graph_source_crs(path):
    return read_layer(path).crs


def _one_blas_thread():
    """Once per worker process: BLAS on one thread (the workers already use every core; N workers × N BLAS
    threads would oversubscribe them).  threadpoolctl comes with scikit-learn."""
    global _BLAS_LIMITED
    if not _BLAS_LIMITED:
        try:
            from threadpoolctl import threadpool_limits
        except ImportError:  # pragma: no cover - scikit-learn's dependency
            pass
        else:
            threadpool_limits(1)
        _BLAS_LIMITED = True


def replay_task(task):
    """Run every job of ``task`` (the function the workers call): a list of JobResult, one per job."""
    _one_blas_thread()
    out = []
    for index, run, seed in task.jobs:
        res = JobResult(index, task.entry.name, run.name, int(seed))
        try:
            res.stats, res.trajectory, res.steps, res.crs, res.wall_s, res.cpu_s = replay_job(
                task.entry, run, seed, task.trajectories)
        except Exception as exc:  # noqa: BLE001 - a failed job is recorded and the batch goes on
            res.error = _message(exc)
            if not isinstance(exc, PedNavError):
                LOG.warning("batch job %s failed:\n%s", res.key, traceback.format_exc())
        out.append(res)
    return out


# ---------------------------------------------------------------- parent side
def plan_tasks(entries, runs, seeds, workers=1, trajectories=True):
    """Tasks in job order: each trace's (run, seed) jobs, cut in chunks so that there are at least
    about 4 tasks per worker when the traces alone are too few."""
    jobs_per_trace = len(runs) * len(seeds)
    chunks = max(1, min(jobs_per_trace, math.ceil(4 * workers / max(len(entries), 1))))
    size = math.ceil(jobs_per_trace / chunks)
    tasks, index = [], 0
    for entry in entries:
        jobs = []
        for run in runs:
            for seed in seeds:
                jobs.append((index, run, int(seed)))
                index += 1
        tasks += [Task(entry, tuple(jobs[i:i + size]), trajectories) for i in range(0, len(jobs), size)]
    return tasks


def default_workers():
    """All the cores this process may use."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        return os.cpu_count() or 1


def _python_executable():
    """The Python interpreter for the worker processes: this one.  In a venv that is ``sys.executable``;
    otherwise the installation's own ``bin/pythonX.Y`` (inside QGIS ``sys.executable`` is QGIS, or whatever
    ``python3`` comes first on PATH, possibly another Python whose stdlib does not match)."""
    version = f"python{sys.version_info[0]}.{sys.version_info[1]}"
    own = Path(sys.base_prefix) / "bin" / version
    if sys.prefix == sys.base_prefix and own.is_file():
        return str(own)
    if Path(sys.executable or "").name.startswith("python"):
        return sys.executable
    found = shutil.which(version)
    if not found:
        raise InputError(f"no {version} interpreter found for the batch's worker processes (QGIS runs Python "
                         f"{sys.version_info[0]}.{sys.version_info[1]} from {sys.base_prefix}); put it on PATH")
    return found


class _LocalPool:
    """The tasks on a process pool: submit, wait for the next finished, cancel."""

    def __init__(self, workers):
        ctx = multiprocessing.get_context("spawn")
        ctx.set_executable(_python_executable())
        self.executor = ProcessPoolExecutor(max_workers=workers, mp_context=ctx)
        self.window = 2 * workers  # tasks submitted at a time: a cancellation drops the rest at once

    def submit(self, task):
        return self.executor.submit(replay_task, task)

    @staticmethod
    def finished(pending):
        done, _ = wait(pending, return_when=FIRST_COMPLETED)
        return done

    @staticmethod
    def cancel(pending):
        """Cancel the tasks not started; returns those still running."""
        return {f for f in pending if not f.cancel()}

    def close(self):
        self.executor.shutdown(wait=True, cancel_futures=True)


class _DaskPool:
    """The same tasks on a ``dask.distributed`` cluster."""

    def __init__(self, address):
        try:
            from distributed import Client
            from distributed import wait as dask_wait
        except ImportError as exc:
            raise InputError("a SCHEDULER needs Dask: pip install \"dask[distributed]\" (on the machine that "
                             "submits and on every worker), or leave SCHEDULER empty for the local process pool",
                             field="SCHEDULER") from exc
        self._wait = dask_wait
        self.batch = uuid.uuid4().hex[:12]
        self.window = math.inf  # the scheduler balances the whole batch over the cluster
        try:
            self.client = Client(address, timeout=30)
        except (OSError, ValueError) as exc:
            raise InputError(f"cannot reach the Dask scheduler at {address!r}: {exc}", field="SCHEDULER") from exc

    def submit(self, task):
        # pure=False: tasks are never merged by Dask's key hashing; the key names the job for the dashboard
        return self.client.submit(replay_task, task, pure=False, key=f"pednav-batch-{self.batch}-{task.jobs[0][0]}")

    def finished(self, pending):
        return self._wait(list(pending), return_when="FIRST_COMPLETED").done

    def cancel(self, pending):
        """Cancel every pending task (a running one is abandoned: its result is not waited for)."""
        self.client.cancel(list(pending))
        return set()

    def close(self):
        self.client.close()


def _failure(task, message):
    return [JobResult(i, task.entry.name, run.name, int(seed), error=message) for i, run, seed in task.jobs]


def run_batch(entries, runs, seeds=(0,), workers=None, scheduler=None, writer=None, progress=None,
              trajectories=True):
    """Replay every entry with every run and seed.

    ``entries``: ManifestEntry list; ``runs``: Run list; ``workers``: local processes (default: all cores;
    1 still uses one worker process, so that a job never runs in the caller's process);
    ``scheduler``: a ``dask.distributed`` address (``tcp://host:port``) instead of the local pool;
    ``writer(result)``: called in the caller's process with each JobResult in job order;
    ``progress(fraction, message)`` may raise CancelledError (finished jobs are kept)."""
    if not entries:
        raise InputError("no trace to replay")
    if not runs:
        raise InputError("no run to make")
    seeds = [int(s) for s in seeds]
    if not seeds:
        raise InputError("no seed given")
    missing = [e.name for e in entries if not e.edges and any(r.edges is None for r in runs)]
    if missing:
        raise InputError(f"no graph (edges) for trace(s) {', '.join(missing[:5])}: give one in the manifest, "
                         "the runs or the batch", field="edges")
    progress = progress or no_progress
    workers = int(workers or default_workers())
    if workers < 1:
        raise InputError(f"WORKERS must be ≥ 1 (got {workers})", field="WORKERS")
    tasks = plan_tasks(entries, runs, seeds, workers, trajectories)
    outcome = BatchOutcome(jobs=sum(len(t.jobs) for t in tasks))
    start = time.perf_counter()
    pool = _DaskPool(scheduler) if scheduler else _LocalPool(workers)
    buffered, next_index = {}, 0
    try:
        queue, pending, task_of = deque(tasks), set(), {}

        def refill():
            while queue and len(pending) < pool.window:
                task = queue.popleft()
                fut = pool.submit(task)
                task_of[fut] = task
                pending.add(fut)

        refill()
        progress(0.0, f"{outcome.jobs} replays ({len(entries)} traces × {len(runs)} runs × {len(seeds)} seeds) "
                      f"on {'Dask at ' + scheduler if scheduler else f'{workers} worker processes'}")
        while pending:
            for fut in pool.finished(pending):
                pending.discard(fut)
                try:
                    results = fut.result()
                except Exception as exc:  # noqa: BLE001 - a worker died: its jobs are recorded as failed
                    results = _failure(task_of[fut], f"worker failed: {type(exc).__name__}: {exc}")
                for res in results:
                    buffered[res.index] = res
            refill()
            while next_index in buffered:
                next_index = _emit(buffered.pop(next_index), outcome, writer) + 1
            try:
                progress(outcome.done / outcome.jobs, None)
            except CancelledError:
                outcome.cancelled = True
                queue.clear()
                pending = pool.cancel(pending)
                progress = no_progress
    finally:
        pool.close()
    for index in sorted(buffered):  # after a cancellation: what finished beyond a gap
        _emit(buffered[index], outcome, writer)
    outcome.wall_s = time.perf_counter() - start
    return outcome


def _emit(res, outcome, writer):
    outcome.done += 1
    outcome.failed += res.error is not None
    if writer is not None:
        writer(res)
    summary = JobResult(**{**res.__dict__, "trajectory": {}})
    outcome.results.append(summary)
    return res.index
