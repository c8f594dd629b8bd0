"""One qgis_process call stays cheap (issue 18 item 5): scripts/qgis-process starts QGIS once, and registering
PedNav's algorithms imports none of the heavy modules only some algorithms need (skops, scikit-learn,
matplotlib: seconds of every start before; networkx: 0.2 s, needed by the graph building, routing and graph
filter's connectors only)."""

import configparser
import json
import os
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
SCRIPT = REPO / "scripts" / "qgis-process"
QGIS_PROCESS = Path("/usr/bin/qgis_process.bin")
HEAVY = ("skops", "sklearn", "matplotlib", "networkx")


def test_registering_the_algorithms_imports_no_heavy_module(plugin_parent):
    code = textwrap.dedent(f"""
        import json, sys
        sys.path.insert(0, {str(plugin_parent)!r})
        from qgis.core import QgsApplication
        app = QgsApplication([], False)
        app.initQgis()
        import pednav
        pednav.classFactory(None).initProcessing()  # what qgis_process does with the enabled plugin
        provider = QgsApplication.processingRegistry().providerById("pednav")
        algs = provider.algorithms() if provider else []
        print(json.dumps({{"algorithms": len(algs), "parameters": min((len(a.parameterDefinitions()) for a in algs),
                                                                       default=0),
                          "heavy": sorted(m for m in sys.modules if m.split(".")[0] in {HEAVY!r})}}))
    """)
    env = dict(os.environ, QT_QPA_PLATFORM="offscreen")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, env=env)
    assert out.returncode == 0, out.stderr
    result = json.loads(out.stdout.strip().splitlines()[-1])
    assert result["algorithms"] >= 20 and result["parameters"] > 0  # registered, parameters defined
    assert result["heavy"] == []


FAKE_QGIS_PROCESS = """#!/usr/bin/env bash
printf '%s\\n' "$*" >>"{log}/calls"
cp "$QGIS_CUSTOM_CONFIG_PATH/profiles/default/QGIS/QGIS3.ini" "{log}/QGIS3.ini"
ls "$QGIS_PLUGINPATH/pednav/scripts/qgis-process" >"{log}/plugin"
"""


def run_script_on_a_fake_qgis(tmp_path, *args):
    """scripts/qgis-process with a qgis_process that records its arguments, the profile's settings and the
    plugin folder: (the calls, the settings as a ConfigParser, the plugin check)."""
    fake = tmp_path / "qgis_process.bin"
    fake.write_text(FAKE_QGIS_PROCESS.format(log=tmp_path), encoding="utf-8")
    fake.chmod(0o755)
    out = subprocess.run([str(SCRIPT), *args], capture_output=True, text=True, timeout=60,
                         env=dict(os.environ, QGIS_PROCESS_BIN=str(fake)))
    assert out.returncode == 0, out.stderr
    settings = configparser.ConfigParser()
    settings.read(tmp_path / "QGIS3.ini")
    return (tmp_path / "calls").read_text(encoding="utf-8").splitlines(), settings, (tmp_path / "plugin").read_text()


def test_script_starts_qgis_once_with_the_plugin_enabled(tmp_path):
    calls, settings, plugin = run_script_on_a_fake_qgis(tmp_path, "help", "pednav:pdr")
    assert calls == ["help pednav:pdr"]  # no second start for `plugins enable`
    assert dict(settings["PythonPlugins"]) == {"pednav": "true"}
    assert plugin.strip().endswith("pednav/scripts/qgis-process")  # QGIS_PLUGINPATH holds the checkout


@pytest.mark.skipif(not QGIS_PROCESS.exists() and not shutil.which("qgis_process"),
                    reason="qgis_process is not installed")
def test_the_setting_is_what_plugins_enable_writes(tmp_path, plugin_parent):
    """The profile settings the script writes, against those `qgis_process plugins enable pednav` writes."""
    profile = tmp_path / "profile"
    env = {k: v for k, v in os.environ.items() if not k.startswith("QGIS")}
    env.update(QGIS_PLUGINPATH=str(plugin_parent), QGIS_CUSTOM_CONFIG_PATH=str(profile), QT_QPA_PLATFORM="offscreen")
    site = next(Path(sys.prefix).glob("lib/python3*/site-packages"), None)
    if site is not None:
        env["PYTHONPATH"] = str(site)
    binary = str(QGIS_PROCESS) if QGIS_PROCESS.exists() else shutil.which("qgis_process")
    out = subprocess.run([binary, "plugins", "enable", "pednav"], capture_output=True, text=True, timeout=180,
                         env=env)
    assert out.returncode == 0, out.stdout + out.stderr
    by_qgis = configparser.ConfigParser()
    by_qgis.read(profile / "profiles" / "default" / "QGIS" / "QGIS3.ini")
    _, by_script, _ = run_script_on_a_fake_qgis(tmp_path, "list")
    assert dict(by_qgis["PythonPlugins"]) == dict(by_script["PythonPlugins"]) == {"pednav": "true"}
