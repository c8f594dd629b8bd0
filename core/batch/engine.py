"""The batch engine: every (trace, run, seed) replayed by ``core.replay.run_replay`` in worker processes.

Work is cut into tasks of one trace, one graph and some of its (run, seed) jobs, so that a worker reads a
trace and runs its PDR once for all the jobs of the task; each worker process keeps the graphs (and walkable
layers) it has read, keyed by path, and prepares a graph (reading, metric CRS, ``GraphArrays``) only when it
gets a task on it.  On the local pool (one single-process ``concurrent.futures.ProcessPoolExecutor`` per
worker, spawn context) tasks go graph by graph, each graph's longest first (:class:`TaskQueue`): a worker
keeps to the graphs it has prepared and takes another graph's tasks only when its own are done and the rest
is worth the other graph's preparation.  Given a scheduler address, the same tasks, in the same order, go to a
``dask.distributed`` cluster.  Results are handed to the caller's writer as they finish (``outcome.results``
is in job order); the results do not depend on the number of workers.  A job that fails is a result with its
message; the batch goes on.  ``progress(fraction, message)`` may raise CancelledError: pending tasks are
dropped, the running ones finish, and everything finished is kept.
"""

import math
import multiprocessing
import os
import shutil
import socket
import sys
import time
import traceback
import uuid
from collections import OrderedDict, deque
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional

import numpy as np

from ..errors import CancelledError, InputError, PedNavError
from ..log import get_logger
from ..progress import no_progress
from ..trajectory_evaluation import STAT_KEYS
from .manifest import run_config

LOG = get_logger("batch")
METHODS = ("graph", "pdr", "surface")  # ReplayResult.stats keys
TRAJECTORY_ARRAYS = ("time", "x", "y", "level", "error", "spread", "edge", "k")
_TRACE_CACHE_SIZE = 2


@dataclass(frozen=True)
class Task:
    """One trace, one graph and the jobs (job index, run, seed) a worker replays it with."""

    entry: object  # ManifestEntry
    jobs: tuple  # ((index, Run, seed), ...)
    trajectories: bool = True
    graph: str = ""  # the edge layer of every job of the task
    cost: float = 0.0  # estimated work (trace size × particles of the jobs), to schedule the longest first


@dataclass
class TaskResult:
    """What a worker sends back for a task: the job results and the worker's CPU accounting."""

    results: list  # JobResult, one per job
    worker: str  # host:pid of the worker process
    cpu_s: float  # CPU time of the task in the worker
    prepare_s: float  # of which: reading and preparing graphs and layers the worker did not have
    process_cpu_s: float  # CPU time of the worker process since it started (imports and idle included)


@dataclass
class WorkerStats:
    """One worker process over a batch."""

    tasks: int = 0
    jobs: int = 0
    cpu_s: float = 0.0  # CPU time of the process at its last task (since the process started)
    task_cpu_s: float = 0.0  # CPU time in tasks
    prepare_s: float = 0.0  # of which preparing graphs
    graphs: set = field(default_factory=set)


@dataclass
class JobResult:
    """The outcome of one (trace, run, seed): statistics and per-step arrays per method, or a failure."""

    index: int
    trace: str
    run: str
    seed: int
    crs: Optional[str] = None  # the replay's metric CRS (WKT)
    stats: dict = field(default_factory=dict)  # method → error statistics (core.trajectory_evaluation.error_stats)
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
    """What :func:`run_batch` did: the summary rows (no trajectories), counts, whether it was cancelled, and
    where the CPU went (per worker process, and in the submitting process: writing the results included)."""

    jobs: int
    done: int = 0
    failed: int = 0
    cancelled: bool = False
    wall_s: float = 0.0
    results: list = field(default_factory=list)  # JobResult without trajectories, in job order
    workers: dict = field(default_factory=dict)  # worker (host:pid) → WorkerStats
    parent_cpu_s: float = 0.0  # CPU time of the submitting process during the batch
    writer_cpu_s: float = 0.0  # of which in the writer

    @property
    def worker_cpu_s(self):
        """CPU time of all the worker processes (since they started)."""
        return sum(w.cpu_s for w in self.workers.values())

    @property
    def prepare_s(self):
        """CPU time the workers spent reading and preparing graphs (each graph once per worker that used it)."""
        return sum(w.prepare_s for w in self.workers.values())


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
        from ..feature_sets import read_ogr

        _LAYERS[path] = read_ogr(*_split_layer(path))
    return _LAYERS[path]


def load_graph(path):
    """The NavGraph (in its metric CRS, its GraphArrays built) of an edge layer, read once per process."""
    if path not in _GRAPHS:
        from ..filter.graph_arrays import GraphArrays
        from ..graphs.navgraph import NavGraph
        from ..replay import metric_graph

        graph = metric_graph(NavGraph.from_edge_features(read_layer(path)))
        GraphArrays.of(graph)  # kept on the graph: its replays reuse it
        _GRAPHS[path] = graph
    return _GRAPHS[path]


def _prepared(task):
    """Read and prepare the graph and walkable layer of ``task`` if this process has not yet; the CPU time it
    took (0 when they were there).  A failure is left to the jobs, which report it."""
    cpu = time.process_time()
    try:
        load_graph(task.graph)
        if task.entry.walkable:
            read_layer(task.entry.walkable)
    except Exception:  # noqa: BLE001 - each job records the error
        pass
    return time.process_time() - cpu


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
    """Run every job of ``task`` (the function the workers call): a :class:`TaskResult`."""
    _one_blas_thread()
    cpu = time.process_time()
    prepare = _prepared(task)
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
    now = time.process_time()
    return TaskResult(out, f"{socket.gethostname()}:{os.getpid()}", now - cpu, prepare, now)


# ---------------------------------------------------------------- parent side
def trace_size(path):
    """Bytes of a trace file, or of all the files of a trace folder (0 when it is missing): the cost estimate
    of reading it and of its replays (their steps grow with its duration)."""
    p = Path(path)
    try:
        if p.is_dir():
            return sum(f.stat().st_size for f in p.rglob("*") if f.is_file())
        return p.stat().st_size
    except OSError:
        return 0


def plan_tasks(entries, runs, seeds, workers=1, trajectories=True):
    """The tasks of a batch: per trace and graph, its (run, seed) jobs, cut in chunks so that no task holds
    more than 1 / (4 × workers) of the batch's estimated work (a long trace at the end does not leave the
    other workers idle; the trace is read again for each chunk).  Job indices follow the job order (trace,
    run, seed, as given); the tasks come trace by trace."""
    from ..replay import ReplayConfig

    size = {e.trace: trace_size(e.trace) for e in entries}
    particles = {r.name: r.params.get("particles", ReplayConfig().particles) for r in runs}
    jobs_of, index = [], 0
    for entry in entries:
        by_graph = {}
        for run in runs:
            for seed in seeds:
                by_graph.setdefault(run.edges or entry.edges, []).append((index, run, int(seed)))
                index += 1
        jobs_of += [(entry, graph, jobs) for graph, jobs in by_graph.items()]

    def cost(entry, jobs):
        return max(size[entry.trace], 1) * sum(particles[run.name] for _, run, _ in jobs) / 1e9

    cap = sum(cost(e, jobs) for e, _, jobs in jobs_of) / (4 * max(int(workers), 1))
    tasks = []
    for entry, graph, jobs in jobs_of:
        chunks = min(len(jobs), max(1, math.ceil(cost(entry, jobs) / cap - 1e-9))) if cap > 0 else 1
        step = math.ceil(len(jobs) / chunks)
        tasks += [Task(entry, tuple(part), trajectories, graph, cost(entry, part))
                  for part in (jobs[i:i + step] for i in range(0, len(jobs), step))]
    return tasks


class TaskQueue:
    """The tasks grouped by graph, each group longest first, and which worker takes what next.

    A worker keeps to the graphs it has (the largest of them left first); with none left it claims the
    largest group no worker has; when every group left is another worker's, it takes the largest one's
    longest task only if what is left there (estimated from the CPU time per unit of cost of the finished
    tasks) is more than twice the time that graph's preparation took, otherwise it stays idle: preparing the
    graph would cost more than sharing its last tasks saves."""

    def __init__(self, tasks):
        self.groups = {}  # graph → deque of tasks, longest first
        self._left = {}  # graph → estimated work of its tasks left
        for task in sorted(tasks, key=lambda t: -t.cost):  # stable: equal costs keep the plan's order
            self.groups.setdefault(task.graph, deque()).append(task)
            self._left[task.graph] = self._left.get(task.graph, 0.0) + task.cost
        self.holders = {graph: set() for graph in self.groups}  # workers given a task on the graph
        self.prepare_s = {}  # graph → CPU time its preparation took (the first worker's)
        self._cost_done = self._replay_cpu = 0.0

    def __len__(self):
        return sum(map(len, self.groups.values()))

    def clear(self):
        for graph, group in self.groups.items():
            group.clear()
            self._left[graph] = 0.0

    def left(self, graph):
        """Estimated work of the graph's tasks not taken yet."""
        return self._left[graph]

    def in_order(self):
        """All the tasks, graph by graph (largest group first), each graph's longest first (for Dask)."""
        while len(self):
            yield self.take(None)

    def _worth_sharing(self, graph):
        prepare = self.prepare_s.get(graph)
        if prepare is None or self._cost_done <= 0:
            return True  # nothing measured yet: at the start, share
        return self.left(graph) * self._replay_cpu / self._cost_done > 2 * prepare

    def take(self, worker):
        """The next task for ``worker`` (None: nothing for it)."""
        left = [g for g, q in self.groups.items() if q]
        own = [g for g in left if worker in self.holders[g]]
        free = [g for g in left if not self.holders[g]]
        shared = [g for g in left if self._worth_sharing(g)]
        choice = own or free or shared
        if not choice:
            return None
        graph = max(choice, key=self.left)
        self.holders[graph].add(worker)
        task = self.groups[graph].popleft()
        self._left[graph] -= task.cost
        return task

    def finished(self, task, result):
        """Learn from a finished task: its graph's preparation time, the CPU time per unit of cost."""
        if result.prepare_s > 0 and task.graph not in self.prepare_s:
            self.prepare_s[task.graph] = result.prepare_s
        self._cost_done += task.cost
        self._replay_cpu += max(result.cpu_s - result.prepare_s, 0.0)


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
    """The tasks on worker processes, one single-process executor per worker so that each worker is given
    its own tasks (:class:`TaskQueue`): submit, wait for the next finished, cancel."""

    DEPTH = 2  # tasks given to a worker at a time: the next one is there when one ends

    def __init__(self, workers):
        self.context = multiprocessing.get_context("spawn")
        self.context.set_executable(_python_executable())
        self.executors = [self._executor() for _ in range(workers)]
        self.slot_of = {}  # future → index of its executor

    def _executor(self):
        return ProcessPoolExecutor(max_workers=1, mp_context=self.context)

    def _submit(self, slot, task):
        """``task`` on worker ``slot``; a worker process that died (its tasks are failed) is replaced."""
        try:
            return self.executors[slot].submit(replay_task, task)
        except BrokenProcessPool:
            self.executors[slot].shutdown(wait=True)
            self.executors[slot] = self._executor()
            return self.executors[slot].submit(replay_task, task)

    def fill(self, queue, pending):
        """Give every worker tasks up to DEPTH; ``pending``: future → task."""
        self.slot_of = {f: slot for f, slot in self.slot_of.items() if f in pending}  # finished ones let go
        for slot in range(len(self.executors)):
            busy = sum(1 for f in pending if self.slot_of.get(f) == slot)
            while busy < self.DEPTH:
                task = queue.take(slot)
                if task is None:
                    break
                fut = self._submit(slot, task)
                self.slot_of[fut] = slot
                pending[fut] = task
                busy += 1

    @staticmethod
    def finished(pending):
        done, _ = wait(list(pending), return_when=FIRST_COMPLETED)
        return done

    @staticmethod
    def cancel(pending):
        """Cancel the tasks not started; returns those still running (future → task)."""
        return {f: t for f, t in pending.items() if not f.cancel()}

    def close(self):
        """Drop the tasks not started, then wait for the running ones and for the processes to end."""
        for fut in self.slot_of:
            fut.cancel()
        for executor in self.executors:
            executor.shutdown(wait=True, cancel_futures=True)


class _DaskPool:
    """The same tasks on a ``dask.distributed`` cluster, all submitted at once in the queue's order, each with a
    preferred worker: the queue's order cut in shares of the work proportional to the workers' threads, so that
    a worker gets whole graphs where it can (a loose restriction: Dask's work stealing still evens them out)."""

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
        try:
            self.client = Client(address, timeout=30)
        except (OSError, ValueError) as exc:
            raise InputError(f"cannot reach the Dask scheduler at {address!r}: {exc}", field="SCHEDULER") from exc

    def fill(self, queue, pending):
        tasks = list(queue.in_order())
        workers = {a: w.get("nthreads", 1) for a, w in self.client.scheduler_info().get("workers", {}).items()}
        addresses = sorted(workers)
        ends = np.cumsum([workers[a] for a in addresses], dtype=float)  # the workers' shares, in thread counts
        total = sum(t.cost for t in tasks) or 1.0
        done = 0.0
        for task in tasks:
            preferred = None
            if addresses:
                share = (done + task.cost / 2) / total * ends[-1]
                preferred = [addresses[min(int(np.searchsorted(ends, share, side="right")), len(addresses) - 1)]]
            done += task.cost
            # pure=False: tasks are never merged by Dask's key hashing; the key names the job for the dashboard
            fut = self.client.submit(replay_task, task, pure=False, key=f"pednav-batch-{self.batch}-{task.jobs[0][0]}",
                                     workers=preferred, allow_other_workers=True)
            pending[fut] = task

    def finished(self, pending):
        return self._wait(list(pending), return_when="FIRST_COMPLETED").done

    def cancel(self, pending):
        """Cancel every pending task (a running one is abandoned: its result is not waited for)."""
        self.client.cancel(list(pending))
        return {}

    def close(self):
        self.client.close()


def _failure(task, message):
    return [JobResult(i, task.entry.name, run.name, int(seed), error=message) for i, run, seed in task.jobs]


def run_batch(entries, runs, seeds=(0,), workers=None, scheduler=None, writer=None, progress=None,
              trajectories=True):
    """Replay every entry with every run and seed.

    ``entries``: ManifestEntry list; ``runs``: Run list; ``workers``: local processes (default: all cores;
    1 still uses one worker process, so that a job never runs in the caller's process); it also sets the
    tasks' size with a ``scheduler``: a ``dask.distributed`` address (``tcp://host:port``) instead of the
    local pool; ``writer(result)``: called in the caller's process with each JobResult as it finishes (the
    order varies with the number of workers; ``outcome.results`` is in job order);
    ``progress(fraction, message)`` may raise CancelledError (finished jobs are kept)."""
    seeds, workers = _checked_batch(entries, runs, seeds, workers)
    progress = progress or no_progress
    tasks = plan_tasks(entries, runs, seeds, workers, trajectories)
    outcome = BatchOutcome(jobs=sum(len(t.jobs) for t in tasks))
    start, cpu = time.perf_counter(), time.process_time()
    queue = TaskQueue(tasks)
    pool = _DaskPool(scheduler) if scheduler else _LocalPool(workers)
    pending = {}  # future → task
    try:
        pool.fill(queue, pending)
        progress(0.0, f"{outcome.jobs} replays ({len(entries)} traces × {len(runs)} runs × {len(seeds)} seeds, "
                      f"{len(tasks)} tasks on {len(queue.groups)} graphs) on "
                      f"{'Dask at ' + scheduler if scheduler else f'{workers} worker processes'}")
        while pending:
            for fut in pool.finished(pending):
                for res in _task_results(fut, pending.pop(fut), queue, outcome):
                    _emit(res, outcome, writer)
            pool.fill(queue, pending)
            try:
                progress(outcome.done / outcome.jobs, None)
            except CancelledError:
                outcome.cancelled = True
                queue.clear()
                pending = pool.cancel(pending)
                progress = no_progress
    finally:
        pool.close()
    outcome.results.sort(key=lambda r: r.index)
    outcome.wall_s, outcome.parent_cpu_s = time.perf_counter() - start, time.process_time() - cpu
    return outcome


def _checked_batch(entries, runs, seeds, workers):
    """(seeds as ints, the number of workers) once the batch is known to be possible; else InputError."""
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
    workers = int(workers or default_workers())
    if workers < 1:
        raise InputError(f"WORKERS must be ≥ 1 (got {workers})", field="WORKERS")
    return seeds, workers


def _task_results(fut, task, queue, outcome):
    """The JobResults of a finished task (failed ones when its worker died), its work accounted."""
    try:
        result = fut.result()
    except Exception as exc:  # noqa: BLE001 - a worker died: its jobs are recorded as failed
        return _failure(task, f"worker failed: {type(exc).__name__}: {exc}")
    queue.finished(task, result)
    _account(outcome.workers.setdefault(result.worker, WorkerStats()), task, result)
    return result.results


def _account(stats, task, result):
    stats.tasks += 1
    stats.jobs += len(task.jobs)
    stats.cpu_s = max(stats.cpu_s, result.process_cpu_s)
    stats.task_cpu_s += result.cpu_s
    stats.prepare_s += result.prepare_s
    stats.graphs.add(task.graph)


def _emit(res, outcome, writer):
    outcome.done += 1
    outcome.failed += res.error is not None
    if writer is not None:
        cpu = time.process_time()
        writer(res)
        outcome.writer_cpu_s += time.process_time() - cpu
    outcome.results.append(JobResult(**{**res.__dict__, "trajectory": {}}))
