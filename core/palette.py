"""PedNav's colours (``resources/palette.json``): one palette for the QML styles, the replay dock and the
HTML reports, so a run has the same colour everywhere."""

import json
from functools import lru_cache
from pathlib import Path

PALETTE_FILE = Path(__file__).resolve().parent.parent / "resources" / "palette.json"


@lru_cache(maxsize=1)
def palette():
    """The palette as a dict (see resources/palette.json for its keys)."""
    return json.loads(PALETTE_FILE.read_text(encoding="utf-8"))


def run_colour(run):
    """The colour of a run: "graph" (also "filtered"), "pdr", "surface", "reference"."""
    runs = palette()["runs"]
    return runs.get("graph" if run == "filtered" else run, palette()["no_error"])
