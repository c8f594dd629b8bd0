"""Translations: the plugin loads i18n/pednav_<locale>.qm when it exists (menu, dock, Processing strings in the
contexts pylupdate5 gives them), and the Makefile's i18n targets say cleanly what is missing."""

import shutil
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
TS = """<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS><TS version="2.1" language="fr">
<context><name>PedNavPlugin</name>
 <message><source>Replay a walk…</source><translation>Rejouer une marche…</translation></message></context>
<context><name>ReplayDock</name>
 <message><source>Run replay</source><translation>Lancer le rejeu</translation></message></context>
<context><name>Replay</name>
 <message><source>Particles</source><translation>Particules</translation></message></context>
</TS>
"""


@pytest.fixture()
def french(tmp_path, monkeypatch):
    """A compiled French translation in a temporary i18n folder, and QGIS running in French."""
    lrelease = shutil.which("lrelease")
    if lrelease is None:
        pytest.skip("lrelease (qttools5-dev-tools) is not installed")
    from pednav.plugin import translation

    (tmp_path / "pednav_fr.ts").write_text(TS, encoding="utf-8")
    subprocess.run([lrelease, str(tmp_path / "pednav_fr.ts")], check=True, capture_output=True)
    monkeypatch.setattr(translation, "I18N", tmp_path)
    monkeypatch.setattr(translation, "qgis_locale", lambda: "fr_FR")
    return tmp_path


def test_translation_file_for_the_locale(tmp_path):
    from pednav.plugin.translation import translation_file

    assert translation_file("fr_FR", tmp_path) is None
    (tmp_path / "pednav_fr.qm").write_bytes(b"")
    assert translation_file("fr_FR", tmp_path) == tmp_path / "pednav_fr.qm"
    (tmp_path / "pednav_fr_FR.qm").write_bytes(b"")
    assert translation_file("fr_FR", tmp_path) == tmp_path / "pednav_fr_FR.qm"
    assert translation_file("de_DE", tmp_path) is None


def test_plugin_loads_the_translation_of_the_qgis_locale(french, qgis_iface, provider):
    from qgis.core import QgsApplication
    from qgis.PyQt.QtCore import QCoreApplication

    from pednav.core.log import get_logger
    from pednav.plugin.plugin import PedNavPlugin

    instance = PedNavPlugin(qgis_iface)
    assert instance.translator is not None
    instance.initProcessing = lambda: None  # the session's provider is registered already
    instance.initGui()
    try:
        assert "Rejouer une marche…" in [a.text() for a in instance.actions]
        # the dock's self.tr() is PyQt's, in its class's context, as pylupdate5 extracts it (no dock built here:
        # one left after the test makes a later QgsProject.read() abort under pytest-qgis)
        assert QCoreApplication.translate("ReplayDock", "Run replay") == "Lancer le rejeu"
        replay = QgsApplication.processingRegistry().algorithmById("pednav:replay").create()
        replay.initAlgorithm()
        assert replay.parameterDefinition("PARTICLES").description() == "Particules"
    finally:
        instance.unload()
        get_logger().handlers.clear()  # initGui routed the log to QGIS: back to stderr for the next tests
        get_logger()
    assert instance.translator is None
    assert QCoreApplication.translate("PedNavPlugin", "Replay a walk…") == "Replay a walk…"  # removed on unload


@pytest.mark.parametrize("target, tool", [("i18n-update", "PYLUPDATE"), ("i18n-compile", "LRELEASE")])
def test_make_i18n_targets_say_what_is_missing(target, tool):
    done = subprocess.run(["make", "-s", "-C", str(REPO), target, f"{tool}=no-such-tool-xyz"], capture_output=True,
                          text=True)
    assert done.returncode != 0
    assert "no-such-tool-xyz not found: install it (Debian/Ubuntu: sudo apt install" in done.stdout
    assert "Traceback" not in done.stdout + done.stderr

