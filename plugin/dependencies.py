"""Start-up check of PedNav's Python dependencies (QGIS embeds the system
Python, which does not see a venv)."""

import importlib
import importlib.util

# module name -> pip requirement
REQUIRED = {
    "numpy": "numpy",
    "scipy": "scipy",
    "shapely": "shapely>=2.0",
    "networkx": "networkx",
    "sklearn": "scikit-learn",
    "pyproj": "pyproj",
}
OPTIONAL = {"ezdxf": "ezdxf", "skops": "skops"}


def _installed(module):
    """Whether ``module`` can be imported; only shapely is imported (for its version, 2 needed): the others are
    looked up without importing them (importing scikit-learn alone would add a fraction of a second to every
    QGIS and qgis_process start)."""
    try:
        if module != "shapely":
            return importlib.util.find_spec(module) is not None
        return str(getattr(importlib.import_module(module), "__version__", "0")).startswith("2")
    except (ImportError, ValueError):
        return False


def missing(modules=None):
    """Pip requirements of the modules that are not installed (shapely < 2 counts as missing)."""
    return [requirement for module, requirement in (modules or REQUIRED).items() if not _installed(module)]


def install_hint(requirements):
    """How to install ``requirements`` into the Python that QGIS runs, per platform: --user, with the lower
    bounds of requirements.txt and the installed numpy/scipy/pyproj named at their versions, so that pip keeps
    QGIS's (unpinned, it would upgrade numpy for the newest skops or scikit-learn)."""
    from . import installer

    to_install, qgis_owned = installer.split_missing(requirements)
    reqs = " ".join(f'"{r}"' for r in to_install + installer.qgis_owned_constraints())
    return (f"PedNav needs these Python packages: {', '.join(requirements)}. Install them with PedNav › Install "
            f"dependencies… or into QGIS's Python yourself, then restart QGIS. Debian 12 / Ubuntu 23.04 and later "
            f"(pip first: sudo apt install python3-pip): /usr/bin/python3 -m pip install --user "
            f"--break-system-packages {reqs} (the flag is needed for --user installs there; nothing of the "
            f"system is replaced). Older Debian/Ubuntu and other Linux: python3 -m pip install --user {reqs}. "
            f"Windows: in the OSGeo4W Shell, python -m pip install --user {reqs}. macOS: "
            f"/Applications/QGIS-LTR.app/Contents/MacOS/bin/python3 -m pip install --user {reqs}. "
            f"numpy, scipy and pyproj are named at the versions QGIS has so that pip keeps them"
            + (f"; {', '.join(qgis_owned)} must come with QGIS itself (repair or update QGIS)." if qgis_owned else "."))
