"""The plugin loads as ``pednav``, registers its provider and runs checklayers."""

from pathlib import Path

import pytest
from shapely.geometry import Polygon


def test_plugin_loaded_from_symlinked_parent_not_repo_root(plugin, plugin_parent):
    import pednav

    repo = Path(__file__).resolve().parent.parent
    assert Path(pednav.__file__).parent == plugin_parent / "pednav"
    import sys

    assert all(Path(p or ".").resolve() != repo for p in sys.path)
    # QGIS's own processing package is the one imported, not ours
    import processing

    assert "pednav" not in processing.__file__


def test_provider_registered_with_checklayers(provider):
    assert provider.id() == "pednav"
    assert provider.name() == "PedNav"
    ids = [a.id() for a in provider.algorithms()]
    assert "pednav:checklayers" in ids
    for alg in provider.algorithms():
        assert alg.shortHelpString(), f"{alg.id()} has no help text"
        assert alg.displayName() and alg.group()


def test_gui_menu_and_toolbar(plugin, qgis_iface, monkeypatch):
    from qgis.PyQt.QtGui import QDesktopServices
    from qgis.PyQt.QtWidgets import QMessageBox

    from pednav.plugin import plugin as plugin_module

    plugin.initGui()
    try:
        names = [a.text() for a in plugin.actions]
        assert names == ["Check map layers…", "Replay a walk…", "Install dependencies…", "Help", "About PedNav…"]
        assert plugin.toolbar is not None and len(plugin.toolbar.actions()) == 2
        icons = [a.icon().pixmap(16, 16).toImage() for a in plugin.actions]
        assert len({bytes(i.constBits().asarray(i.sizeInBytes())) for i in icons}) == 5, "two actions share an icon"
        opened, shown = [], []
        monkeypatch.setattr(QDesktopServices, "openUrl", lambda url: opened.append(url.toString()))
        monkeypatch.setattr(QMessageBox, "about", lambda parent, title, text: shown.append(text))
        plugin.actions[3].trigger()
        plugin.actions[4].trigger()
        meta = plugin_module.plugin_metadata()
        assert opened == [meta["homepage"]]
        assert f"PedNav {meta['version']}" in shown[0] and "GNU GENERAL PUBLIC LICENSE Version 2" in shown[0]
    finally:
        for action in plugin.actions:
            qgis_iface.removePluginMenu("&PedNav", action)
        plugin.actions = []


def _memory_polygons(name, polys, crs="EPSG:25832"):
    from qgis.core import QgsFeature, QgsField, QgsGeometry, QgsVectorLayer
    from qgis.PyQt.QtCore import QVariant

    layer = QgsVectorLayer(f"Polygon?crs={crs}", name, "memory")
    layer.dataProvider().addAttributes([QgsField("indoor", QVariant.String), QgsField("level", QVariant.String)])
    layer.updateFields()
    feats = []
    for poly, indoor, level in polys:
        f = QgsFeature(layer.fields())
        f.setGeometry(QgsGeometry.fromWkt(poly.wkt))
        f.setAttributes([indoor, level])
        feats.append(f)
    layer.dataProvider().addFeatures(feats)
    return layer


def test_checklayers_reports_invalid_geometry_and_tags(run_alg, tmp_path):
    layer = _memory_polygons("rooms", [
        (Polygon([(0, 0), (4, 0), (4, 3), (0, 3)]), "room", "0"),
        (Polygon([(0, 0), (2, 2), (2, 0), (0, 2)]), "corridor", "0;1"),
    ])
    html = tmp_path / "report.html"
    result = run_alg("checklayers", {"INPUT": [layer], "OUTPUT_HTML": str(html),
                                     "OUTPUT_TABLE": "memory:", "OUTPUT_PROBLEMS": "memory:"})
    assert result["INVALID_COUNT"] == 1
    text = html.read_text(encoding="utf-8")
    assert "Self-intersection" in text and "indoor: room (1), corridor (1)" in text
    summary = result["OUTPUT_TABLE"]
    if isinstance(summary, str):
        from qgis.core import QgsProcessingContext, QgsProcessingUtils

        summary = QgsProcessingUtils.mapLayerFromString(summary, QgsProcessingContext())
    rows = [f.attributes() for f in summary.getFeatures()]
    assert rows[0][0] == "rooms" and rows[0][2] == 2 and rows[0][4] == 1


def test_checklayers_without_input_is_a_readable_error(run_alg, tmp_path):
    from qgis.core import QgsProcessingException

    with pytest.raises(QgsProcessingException):
        run_alg("checklayers", {"INPUT": [], "OUTPUT_HTML": str(tmp_path / "r.html"),
                                "OUTPUT_TABLE": "memory:", "OUTPUT_PROBLEMS": "memory:"})


RELOAD_SCRIPT = """
import sys
sys.path.insert(0, sys.argv[1])
from pednav.processing.provider import algorithm_classes
before = len(algorithm_classes())
# what QGIS's unloadPlugin does: drop the modules it saw imported by import statements; modules imported
# with importlib (the algorithm modules) are not among them and stay in sys.modules
for name in [m for m in sys.modules if m == "pednav" or m.startswith("pednav.")]:
    if not name.startswith("pednav.processing.algorithms."):
        del sys.modules[name]
from pednav.processing.provider import algorithm_classes
print(before, len(algorithm_classes()))
"""


def test_a_plugin_reload_keeps_every_algorithm(plugin_parent):
    import subprocess
    import sys

    done = subprocess.run([sys.executable, "-c", RELOAD_SCRIPT, str(plugin_parent)], capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    before, after = map(int, done.stdout.split())
    assert before >= 18 and after == before


def test_every_number_widget_shows_its_default(provider):
    """A dialog runs with what its widgets show: no default may round to another value (1e-8 → 0)."""
    from qgis.core import QgsProcessingContext, QgsProcessingParameterNumber
    from qgis.gui import QgsGui, QgsProcessingGui

    context = QgsProcessingContext()
    checked = 0
    for alg in provider.algorithms():
        for definition in alg.parameterDefinitions():
            default = definition.defaultValue()
            if not isinstance(definition, QgsProcessingParameterNumber) or not isinstance(default, (int, float)):
                continue
            wrapper = QgsGui.processingGuiRegistry().createParameterWidgetWrapper(definition, QgsProcessingGui.Standard)
            widget = wrapper.createWrappedWidget(context)  # kept referenced: the wrapper does not own it
            shown = wrapper.widgetValue()
            assert shown == pytest.approx(default, rel=1e-9), f"{alg.id()} {definition.name()}"
            del widget
            checked += 1
    assert checked > 30


def test_the_dock_shows_every_default(plugin):
    from pednav.core.replay import ReplayConfig

    dock = plugin.show_replay_dock()
    config = dock.config()
    defaults = ReplayConfig()
    assert config.filter.vanish_likelihood == defaults.filter.vanish_likelihood == pytest.approx(1e-8)
    for name, (_, default) in dock.param_widgets.items():
        if isinstance(default, float):
            assert config.setting(name) == pytest.approx(default, rel=1e-9), name


def test_missing_dependencies_grey_the_actions(qgis_app, qgis_iface, monkeypatch):
    """With a dependency missing, the actions are disabled and say what to install: no traceback."""
    from pednav.core.log import get_logger
    from pednav.plugin import dependencies
    from pednav.plugin.plugin import PedNavPlugin

    monkeypatch.setattr(dependencies, "missing", lambda modules=None: ["shapely>=2.0"])
    handlers = list(get_logger().handlers)  # initGui routes the log to QGIS; later tests expect stderr
    instance = PedNavPlugin(qgis_iface)
    instance.initGui()
    try:
        assert instance.provider is None and len(instance.actions) == 5
        assert all(action.isEnabled() for action in instance.actions[2:])  # Install, Help and About
        for action in instance.actions[:2]:
            assert not action.isEnabled()
            assert "shapely>=2.0" in action.toolTip()
            action.trigger()  # a disabled action runs nothing
        assert instance.replay_dock is None
    finally:
        instance.unload()
        get_logger().handlers[:] = handlers


def test_every_filter_parameter_has_a_readable_label(provider):
    """One vocabulary for the dock and the Processing dialog: no raw names such as 'sigma k init'."""
    from dataclasses import fields

    from pednav.core.filter.params import PARAMETER_HELP, FilterParams

    numeric = [f.name for f in fields(FilterParams) if f.type in (float, int, "float", "int")]
    assert set(numeric) <= set(PARAMETER_HELP)
    alg = provider.algorithm("replay")
    for name in numeric:
        definition = alg.parameterDefinition(name.upper())
        assert definition.description() == PARAMETER_HELP[name][0] and definition.help(), name


def test_layer_inputs_filter_their_geometry_type(provider):
    """The dialog offers only layers of the right kind (it preselected a point layer as SCENES)."""
    from qgis.core import QgsProcessing

    expected = {"SCENES": QgsProcessing.TypeVectorPolygon, "PORTALS": QgsProcessing.TypeVectorPoint,
                "EDGES": QgsProcessing.TypeVectorLine, "NODES": QgsProcessing.TypeVectorPoint}
    checked = 0
    for alg in provider.algorithms():
        for definition in alg.parameterDefinitions():
            if definition.name() in expected and definition.type() == "source":
                assert definition.dataTypes() == [expected[definition.name()]], f"{alg.id()} {definition.name()}"
                checked += 1
    assert checked >= 8


def test_every_algorithm_links_its_documentation(provider):
    from pathlib import Path

    from pednav.plugin.plugin import plugin_metadata

    docs = Path(__file__).resolve().parent.parent / "docs"
    home = plugin_metadata()["homepage"].rstrip("/")
    for alg in provider.algorithms():
        url = alg.helpUrl()
        assert url.startswith(f"{home}/blob/main/docs/"), alg.id()
        page, anchor = url.rsplit("/", 1)[1].split("#")
        assert f'<a id="{anchor}"></a>' in (docs / page).read_text(encoding="utf-8"), url


def test_the_algorithm_reference_is_current(provider):
    """docs/algorithms.md is what scripts/make_algorithm_docs.py writes from today's algorithms (run it after a
    change of help or parameters)."""
    from pathlib import Path

    from pednav.processing.reference_docs import markdown_reference

    page = Path(__file__).resolve().parent.parent / "docs" / "algorithms.md"
    assert page.read_text(encoding="utf-8") == markdown_reference(provider.algorithms()), \
        "docs/algorithms.md is stale: run scripts/make_algorithm_docs.py"
