"""Start-up check of PedNav's Python dependencies (QGIS embeds the system
Python, which does not see a venv)."""

import importlib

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


def missing(modules=None):
    """Pip requirements of the modules that cannot be imported (shapely < 2 counts as missing)."""
    absent = []
    for module, requirement in (modules or REQUIRED).items():
        try:
            mod = importlib.import_module(module)
        except ImportError:
            absent.append(requirement)
            continue
        if module == "shapely" and not str(getattr(mod, "__version__", "0")).startswith("2"):
            absent.append(requirement)
    return absent


def install_hint(requirements):
    """How to install ``requirements`` into the Python that QGIS runs, per platform (--user: never over
    the numpy/scipy/pyproj QGIS ships)."""
    reqs = " ".join(f'"{r}"' for r in requirements)
    return (f"PedNav needs these Python packages: {', '.join(requirements)}. Install them with PedNav › Install "
            f"dependencies… or into QGIS's Python yourself, then restart QGIS. Debian 12 / Ubuntu 23.04 and later: "
            f"/usr/bin/python3 -m pip install --user "
            f"--break-system-packages {reqs} (the flag is needed for --user installs there; nothing of the "
            f"system is replaced). Older Debian/Ubuntu and other Linux: python3 -m pip install --user {reqs}. "
            f"Windows: in the OSGeo4W Shell, python -m pip install --user {reqs}. macOS: "
            f"/Applications/QGIS-LTR.app/Contents/MacOS/bin/python3 -m pip install --user {reqs}.")
