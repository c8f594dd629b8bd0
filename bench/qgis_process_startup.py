"""The cost of one qgis_process call: a bare QGIS start, and scripts/qgis-process help / run pednav:pdr on the
sample walk (the figures of docs/batch.md, "Cheaper single calls").

    .venv/bin/python bench/qgis_process_startup.py [--repeat 3] [--checkout DIR ...]

Each command runs ``--repeat`` times, alternating with the others; the medians of its wall time and CPU time
(user + system of the process tree, from getrusage) are printed.  ``bare``: qgis_process.bin help native:buffer
with the environment scripts/qgis-process sets (venv on PYTHONPATH, offscreen, a fresh profile) but PedNav not
enabled; then for each checkout (default: this one; e.g. a worktree of an older commit for the "before"
figures) its scripts/qgis-process help pednav:pdr and run pednav:pdr on resources/sample's campus_tour walk.
"""

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
QGIS_PROCESS = Path(os.environ.get("QGIS_PROCESS_BIN", "/usr/bin/qgis_process.bin"))


def measured(cmd, env):
    """(wall s, CPU s) of ``cmd``, which must succeed."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    out = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=600)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if out.returncode != 0:
        sys.exit(f"{' '.join(map(str, cmd))} failed ({out.returncode}):\n{out.stdout}\n{out.stderr}")
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--checkout", type=Path, nargs="+", default=[HERE.parent])
    args = ap.parse_args()
    work = Path(tempfile.mkdtemp(prefix="pednav-startup-"))
    venv = Path(os.environ.get("PEDNAV_VENV", HERE.parent / ".venv"))
    site = next(venv.glob("lib/python3*/site-packages"), None)
    bare_env = dict(os.environ, QT_QPA_PLATFORM="offscreen", QGIS_CUSTOM_CONFIG_PATH=str(work / "bare-profile"),
                    XDG_RUNTIME_DIR=str(work), PYTHONWARNINGS="ignore:setapi() is deprecated:DeprecationWarning")
    if site is not None:
        bare_env["PYTHONPATH"] = str(site)
    commands = {"bare: qgis_process.bin help native:buffer": ([str(QGIS_PROCESS), "help", "native:buffer"], bare_env)}
    for checkout in args.checkout:
        script = str(checkout.resolve() / "scripts" / "qgis-process")
        trace = checkout.resolve() / "resources" / "sample" / "walks" / "campus_tour" / "trace.json"
        env = dict(os.environ, PEDNAV_VENV=str(venv))
        commands[f"{checkout}: scripts/qgis-process help pednav:pdr"] = ([script, "help", "pednav:pdr"], env)
        commands[f"{checkout}: scripts/qgis-process run pednav:pdr"] = (
            [script, "run", "pednav:pdr", "--", f"TRACE={trace}", f"OUTPUT_STEPS={work / 'steps.gpkg'}",
             f"OUTPUT_TRACK={work / 'track.gpkg'}"], env)
    times = {name: [] for name in commands}
    print(f"load average before: {', '.join(f'{v:.1f}' for v in os.getloadavg())}", flush=True)
    for _ in range(args.repeat):
        for name, (cmd, env) in commands.items():
            times[name].append(measured(cmd, env))
    for name, values in times.items():
        wall, cpu = (statistics.median(v) for v in zip(*values))
        print(f"{name}: {wall:.2f} s wall, {cpu:.2f} s CPU (median of {len(values)})")
    print(f"load average after: {', '.join(f'{v:.1f}' for v in os.getloadavg())}")


if __name__ == "__main__":
    main()
