"""Logging goes to stderr headless and to the QGIS message log in the GUI;
the start-up dependency check names what is missing."""

import logging


def test_logger_writes_to_stderr_headless(capsys):
    from pednav.core.log import get_logger

    get_logger("trace").warning("gap of 3.2 s in gyro")
    assert "WARNING pednav.trace: gap of 3.2 s in gyro" in capsys.readouterr().err


def test_qgis_log_handler_routes_records(qgis_app):
    from qgis.core import QgsApplication

    from pednav.core.log import get_logger
    from pednav.plugin import qgis_log

    logger = get_logger()
    received = []

    def on_message(message, tag, level):
        received.append((message, tag))

    QgsApplication.messageLog().messageReceived.connect(on_message)
    handler = qgis_log.install(logger)
    try:
        get_logger("graph").error("scene 12 has no portal")
    finally:
        QgsApplication.messageLog().messageReceived.disconnect(on_message)
        logger.removeHandler(handler)
        logger.handlers.clear()  # get_logger() re-adds the stderr handler next time
    assert ("pednav.graph: scene 12 has no portal", "PedNav") in received
    assert not any(isinstance(h, logging.StreamHandler) and not isinstance(h, qgis_log.QgisLogHandler)
                   for h in logger.handlers)


def test_missing_dependency_is_named_with_install_hint():
    from pednav.plugin import dependencies

    assert dependencies.missing() == []
    absent = dependencies.missing({"numpy": "numpy", "no_such_module_xyz": "no-such-package>=1"})
    assert absent == ["no-such-package>=1"]
    hint = dependencies.install_hint(absent)
    assert "no-such-package>=1" in hint and "pip install" in hint
    assert all(platform in hint for platform in ("Debian 12", "--break-system-packages", "OSGeo4W", "macOS"))
    # lower bounds from requirements.txt, and QGIS's numpy/scipy/pyproj named at their versions: unpinned, pip
    # upgraded numpy into the user site for the newest skops (numpy 1.26.4 over Debian 12's 1.24.2)
    import numpy

    hint = dependencies.install_hint(["networkx", "skops"])
    assert '"networkx>=2.6" "skops>=0.11"' in hint and f'"numpy=={numpy.__version__}"' in hint
    assert "python3-pip" in hint


def test_plugin_without_dependencies_loads_and_warns(qgis_iface, monkeypatch):
    import pednav
    from pednav.plugin import dependencies

    monkeypatch.setattr(dependencies, "missing", lambda modules=None: ["shapely>=2.0"])
    plugin = pednav.classFactory(qgis_iface)
    plugin.initProcessing()  # must not raise
    assert plugin.provider is None


def test_requirements_leave_qgis_own_packages_alone():
    """requirements.txt is what users install into QGIS's Python: lower bounds, never numpy/scipy/pyproj;
    constraints.txt pins every one of them for CI."""
    from pathlib import Path

    repo = Path(__file__).resolve().parent.parent
    lines = [ln.strip() for ln in (repo / "requirements.txt").read_text().splitlines()
             if ln.strip() and not ln.startswith("#")]
    names = [ln.split(">=")[0].strip().lower() for ln in lines]
    assert not {"numpy", "scipy", "pyproj"} & set(names)
    assert all(">=" in ln and "==" not in ln and "<" not in ln for ln in lines)
    pinned = {ln.split("==")[0].strip().lower() for ln in (repo / "constraints.txt").read_text().splitlines()
              if "==" in ln and not ln.startswith("#")}
    assert set(names) <= pinned
