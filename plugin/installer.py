"""*PedNav › Install dependencies…*: runs the pip of QGIS's own Python with ``--user`` for exactly the
missing packages (lower bounds from requirements.txt), never numpy, scipy or pyproj (QGIS ships them and its
own modules are built against them: they are pinned to the installed versions as pip constraints, so pip
cannot replace them as a dependency either).

The interpreter is found as the Deepness plugin (PUTvision/qgis-plugin-deepness) does, because
``sys.executable`` is the QGIS binary on Windows and macOS: Linux ``sys.executable``, macOS
``<sys.prefix>/bin/python3``, Windows ``python.exe`` in ``sys.exec_prefix`` (OSGeo4W's apps/Python3x, which the
QGIS launcher also puts on PATH)."""

import importlib
import os
import re
import site
import subprocess
import sys
import sysconfig
from importlib import metadata
from pathlib import Path

from . import dependencies

REQUIREMENTS = Path(__file__).resolve().parent.parent / "requirements.txt"
QGIS_OWNED = ("numpy", "scipy", "pyproj")


def _name(requirement):
    """The normalised distribution name of a requirement string ("scikit-learn>=1.1" -> "scikit-learn")."""
    return re.split(r"[<>=!~ \[;]", requirement.strip(), maxsplit=1)[0].lower().replace("_", "-")


def requirement_lines(path=REQUIREMENTS):
    """requirements.txt as {distribution name: requirement with its lower bound}."""
    lines = [ln.split("#")[0].strip() for ln in Path(path).read_text(encoding="utf-8").splitlines()]
    return {_name(ln): ln for ln in lines if ln}


def all_missing():
    """Every missing dependency, required and optional (pip requirement strings of dependencies.py)."""
    return dependencies.missing() + dependencies.missing(dependencies.OPTIONAL)


def split_missing(missing, path=REQUIREMENTS):
    """(what pip installs: requirements.txt lines of the missing packages, what only QGIS's installer can
    provide: missing numpy / scipy / pyproj)."""
    bounds = requirement_lines(path)
    names = [_name(r) for r in missing]
    owned = [n for n in names if n in QGIS_OWNED]
    return [bounds.get(n, r) for n, r in zip(names, missing) if n not in QGIS_OWNED], owned


def qgis_python(platform=None, executable=None, prefix=None, exec_prefix=None):
    """The Python interpreter QGIS runs (not the QGIS binary)."""
    platform = platform or sys.platform
    if platform == "darwin":
        return str(Path(prefix or sys.prefix) / "bin" / "python3")
    if platform == "win32":
        candidate = Path(exec_prefix or sys.exec_prefix) / "python.exe"
        return str(candidate) if candidate.exists() else "python"
    return executable or sys.executable


def externally_managed():
    """PEP 668: the system Python (Debian 12, Ubuntu 23.04+) refuses even ``--user`` installs without
    ``--break-system-packages`` (which replaces nothing of the system's with --user)."""
    return (Path(sysconfig.get_path("stdlib")) / "EXTERNALLY-MANAGED").exists()


def qgis_owned_constraints():
    """``numpy==<installed>``... for the QGIS-owned packages that are installed."""
    pins = []
    for name in QGIS_OWNED:
        try:
            pins.append(f"{name}=={metadata.version(name)}")
        except metadata.PackageNotFoundError:
            continue
    return pins


def pip_command(requirements, python, constraints_file, break_system_packages):
    """The pip command line installing ``requirements`` for the user only."""
    command = [python, "-m", "pip", "install", "--user", "--disable-pip-version-check"]
    if break_system_packages:
        command.append("--break-system-packages")
    return command + ["--constraint", str(constraints_file), *requirements]


def run(command, on_line):
    """Run ``command``, give every output line to ``on_line``; the exit code."""
    flags = subprocess.CREATE_NO_WINDOW if os.name == "nt" else 0
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                               creationflags=flags)
    for line in process.stdout:
        on_line(line.rstrip("\n"))
    return process.wait()


def refresh_import_paths():
    """Make packages just installed with --user importable in this session (the user site folder is only on
    sys.path at start-up when it existed then)."""
    user_site = site.getusersitepackages()
    if Path(user_site).is_dir() and user_site not in sys.path:
        site.addsitedir(user_site)
    importlib.invalidate_caches()
