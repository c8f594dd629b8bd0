"""PedNav › Install dependencies…: the pip command for a given missing set (subprocess mocked: nothing is
installed), QGIS-owned packages never installed, greyed actions re-enabled after a successful install."""

import sys
from pathlib import Path

import pytest


def test_only_missing_packages_with_their_lower_bounds(tmp_path):
    from pednav.plugin import installer

    requirements = tmp_path / "requirements.txt"
    requirements.write_text("# comment\nshapely>=2.0\nnetworkx>=2.6  # graphs\nscikit-learn>=1.1\nskops>=0.11\n")
    to_install, qgis_owned = installer.split_missing(["shapely>=2.0", "scikit-learn", "numpy", "skops"],
                                                     requirements)
    assert to_install == ["shapely>=2.0", "scikit-learn>=1.1", "skops>=0.11"]
    assert qgis_owned == ["numpy"]


def test_pip_command_user_install_with_qgis_packages_pinned(tmp_path):
    from pednav.plugin import installer

    constraints = tmp_path / "c.txt"
    command = installer.pip_command(["networkx>=2.6"], "/usr/bin/python3", constraints, True)
    assert command == ["/usr/bin/python3", "-m", "pip", "install", "--user", "--disable-pip-version-check",
                       "--break-system-packages", "--constraint", str(constraints), "networkx>=2.6"]
    assert "--break-system-packages" not in installer.pip_command(["networkx>=2.6"], "python", constraints, False)
    pins = installer.qgis_owned_constraints()
    import numpy
    assert f"numpy=={numpy.__version__}" in pins and all(p.split("==")[0] in installer.QGIS_OWNED for p in pins)


@pytest.mark.parametrize("platform, expected", [
    ("linux", "/usr/bin/python3"),
    ("darwin", "/Applications/QGIS-LTR.app/Contents/MacOS/bin/python3"),
    ("win32", "python"),  # no python.exe in that exec_prefix: the one OSGeo4W's launcher puts on PATH
])
def test_qgis_python_is_not_the_qgis_binary(platform, expected, tmp_path):
    from pednav.plugin import installer

    found = installer.qgis_python(platform, executable="/usr/bin/python3",
                                  prefix="/Applications/QGIS-LTR.app/Contents/MacOS", exec_prefix=str(tmp_path))
    assert found.replace("\\", "/") == expected
    (tmp_path / "python.exe").write_text("")
    if platform == "win32":
        assert installer.qgis_python(platform, exec_prefix=str(tmp_path)) == str(tmp_path / "python.exe")


class _FakePopen:
    """Records the command; prints two lines and exits with ``code``."""
    calls = []
    code = 0

    lines = ["Collecting networkx>=2.6\n", "Successfully installed networkx-3.6.1\n"]

    def __init__(self, command, **kwargs):
        self.calls.append(command)
        self.stdout = iter(self.lines)

    def wait(self):
        return self.code


def _install(qgis_iface, monkeypatch, code, missing_after):
    from qgis.PyQt.QtWidgets import QMessageBox

    from pednav.core.log import get_logger
    from pednav.plugin import dependencies, installer
    from pednav.plugin.plugin import PedNavPlugin

    state = {"missing": ["networkx"]}
    monkeypatch.setattr(dependencies, "missing",
                        lambda modules=None: [] if modules is dependencies.OPTIONAL else list(state["missing"]))
    monkeypatch.setattr(installer.subprocess, "Popen", _FakePopen)
    monkeypatch.setattr(installer, "refresh_import_paths", lambda: state.update(missing=missing_after))
    told = []
    monkeypatch.setattr(QMessageBox, "information", lambda parent, title, text: told.append(text))
    _FakePopen.calls, _FakePopen.code = [], code
    instance = PedNavPlugin(qgis_iface)
    opened = []
    instance.show_replay_dock = lambda: opened.append("dock")  # what the action calls, without building a dock
    instance.initProcessing = lambda: opened.append("provider")  # the session's provider may be registered
    instance.opened = opened
    instance.initGui()
    assert not instance.actions[0].isEnabled() and not instance.actions[1].isEnabled()
    try:
        dialog = instance.install_dependencies()
        yield instance, dialog, told
    finally:
        dialog.close()
        instance.unload()
        get_logger().handlers.clear()  # initGui routed the log to QGIS: back to stderr for the next tests
        get_logger()


def test_install_runs_qgis_pip_and_reenables_the_actions(qgis_app, qgis_iface, monkeypatch):
    from pednav.plugin import installer

    for instance, dialog, told in _install(qgis_iface, monkeypatch, code=0, missing_after=[]):
        assert _FakePopen.calls == [dialog.command]
        command = dialog.command
        assert command[:5] == [installer.qgis_python(), "-m", "pip", "install", "--user"]
        assert command[-1] == "networkx>=2.6"  # the lower bound from requirements.txt, nothing else
        constraints_at = command.index("--constraint") + 1
        assert not set(installer.QGIS_OWNED) & {installer._name(c) for c in command[constraints_at + 1:]}
        constraints = Path(command[constraints_at]).read_text().split()
        assert any(line.startswith("numpy==") for line in constraints)
        assert "Successfully installed networkx-3.6.1" in dialog.output.toPlainText()
        assert dialog.succeeded and all(action.isEnabled() for action in instance.actions)
        assert instance.opened == ["provider", "provider"]  # at initGui, and again once installed: no restart
        instance.actions[1].trigger()
        assert instance.opened[-1] == "dock"  # and the re-enabled actions work
        assert told and "restart QGIS" in told[-1]


def test_failed_install_keeps_the_actions_greyed(qgis_app, qgis_iface, monkeypatch):
    for instance, dialog, told in _install(qgis_iface, monkeypatch, code=1, missing_after=["networkx"]):
        assert not dialog.succeeded and "exit code 1" in dialog.status.text()
        assert not instance.actions[0].isEnabled() and not instance.actions[1].isEnabled()
        assert instance.opened == ["provider"] and not told


def test_a_python_without_pip_is_told_how_to_get_it(qgis_app, qgis_iface, monkeypatch):
    monkeypatch.setattr(_FakePopen, "lines", ["/usr/bin/python3: No module named pip\n"])
    for instance, dialog, told in _install(qgis_iface, monkeypatch, code=1, missing_after=["networkx"]):
        assert not dialog.succeeded and "python3-pip" in dialog.status.text()
        assert not instance.actions[0].isEnabled() and not told


def test_qgis_owned_packages_are_never_pip_installed(qgis_app, qgis_iface, monkeypatch):
    from qgis.PyQt.QtWidgets import QMessageBox

    from pednav.plugin import dependencies, installer
    from pednav.plugin.plugin import PedNavPlugin

    monkeypatch.setattr(dependencies, "missing", lambda modules=None: [] if modules else ["numpy"])
    monkeypatch.setattr(installer.subprocess, "Popen", _FakePopen)
    warned = []
    monkeypatch.setattr(QMessageBox, "warning", lambda parent, title, text: warned.append(text))
    _FakePopen.calls = []
    instance = PedNavPlugin(qgis_iface)
    instance.iface = qgis_iface
    assert instance.install_dependencies() is None
    assert _FakePopen.calls == [] and "numpy" in warned[0] and "QGIS" in warned[0]
    assert sys.modules.get("numpy") is not None

