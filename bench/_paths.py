"""The bootstrap every bench script imports first (``import _paths``; a script's own folder is on ``sys.path``).

It makes ``pednav`` this checkout, imported through a symlink in a temporary folder (the repository root itself
must never be on ``sys.path``: its ``processing/`` would shadow QGIS's), unless a test or a caller imported
``pednav`` already, and makes ``bench/`` and ``scripts/`` importable.  ``HERE`` (bench/), ``REPO``, ``DATA``
(the shared real data) and ``PARENT`` (the temporary folder on ``sys.path``, where a bench may link other
checkouts to compare) are what the scripts use."""

import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parent
DATA = REPO.parent / "shared" / "data"
PARENT = Path(tempfile.mkdtemp(prefix="pednav-bench-"))
if "pednav" not in sys.modules:
    (PARENT / "pednav").symlink_to(REPO, target_is_directory=True)
sys.path.insert(0, str(PARENT))
for _position, _folder in ((0, HERE), (1, REPO / "scripts")):
    if str(_folder) not in sys.path:
        sys.path.insert(_position, str(_folder))
