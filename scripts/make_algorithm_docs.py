"""Write docs/algorithms.md (every Processing algorithm's help and parameters) from the provider.

    QT_QPA_PLATFORM=offscreen .venv/bin/python scripts/make_algorithm_docs.py [--output docs/algorithms.md]
"""

import argparse
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", type=Path, default=REPO / "docs" / "algorithms.md")
    args = parser.parse_args()
    parent = Path(tempfile.mkdtemp(prefix="pednav-docs-"))  # pednav importable without the root on sys.path
    (parent / "pednav").symlink_to(REPO, target_is_directory=True)
    sys.path.insert(0, str(parent))
    from qgis.core import QgsApplication

    app = QgsApplication([], False)
    app.initQgis()
    from pednav.processing.provider import PedNavProvider
    from pednav.processing.reference_docs import markdown_reference

    provider = PedNavProvider()
    QgsApplication.processingRegistry().addProvider(provider)
    args.output.write_text(markdown_reference(provider.algorithms()), encoding="utf-8")
    print(f"{args.output}: {len(provider.algorithms())} algorithms")
    QgsApplication.processingRegistry().removeProvider(provider)


if __name__ == "__main__":
    main()
