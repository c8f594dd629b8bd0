"""Make the checkout importable as package ``pednav`` for the scripts in this folder.

The repo root must never be on ``sys.path`` (its ``processing/`` would shadow
QGIS's), so a temporary folder holding a ``pednav`` link to the checkout is
put there instead — the same trick as test/conftest.py."""

import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent


def import_pednav():
    """Put a ``pednav`` link on ``sys.path`` (once) and return the checkout's path."""
    if "pednav" not in sys.modules:
        parent = Path(tempfile.mkdtemp(prefix="pednav-scripts-"))
        (parent / "pednav").symlink_to(REPO, target_is_directory=True)
        sys.path.insert(0, str(parent))
        sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != REPO]
    return REPO
