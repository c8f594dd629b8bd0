"""Test harness: loads the plugin as package ``pednav`` from a temporary parent
folder (a symlink to the checkout), never with the repo root on sys.path."""

import os
import sys
import tempfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
DATA = REPO.parent / "shared" / "data"

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
_PARENT = Path(tempfile.mkdtemp(prefix="pednav-plugin-"))
(_PARENT / "pednav").symlink_to(REPO, target_is_directory=True)
sys.path.insert(0, str(_PARENT))
sys.path = [p for p in sys.path if Path(p or ".").resolve() != REPO]


@pytest.fixture(scope="session")
def plugin_parent():
    """The folder holding the ``pednav`` link (a QGIS_PLUGINPATH for qgis_process)."""
    return _PARENT


@pytest.fixture(scope="session")
def data_dir():
    """``../shared/data``; tests using it skip when it is absent."""
    if not DATA.is_dir():
        pytest.skip(f"real data not found at {DATA} (../shared/data beside the checkout)")
    return DATA


@pytest.fixture(scope="session")
def plugin(qgis_app, qgis_iface, qgis_processing):
    """The PedNav plugin, created by ``classFactory(iface)`` with its provider initialised."""
    import pednav

    instance = pednav.classFactory(qgis_iface)
    instance.initProcessing()
    yield instance
    instance.unload()


@pytest.fixture(scope="session")
def provider(plugin):
    """The registered ``pednav`` Processing provider."""
    from qgis.core import QgsApplication

    registered = QgsApplication.processingRegistry().providerById("pednav")
    assert registered is not None, "provider 'pednav' was not registered by initProcessing()"
    return registered


@pytest.fixture()
def run_alg(provider):
    """Run ``pednav:<id>`` through ``processing.run`` and return its results."""
    import processing
    from qgis.core import QgsProcessingContext, QgsProcessingFeedback

    def _run(alg_id, params, feedback=None):
        context = QgsProcessingContext()
        return processing.run(f"pednav:{alg_id}", params, context=context,
                              feedback=feedback or QgsProcessingFeedback())

    return _run
