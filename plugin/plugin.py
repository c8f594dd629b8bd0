"""The PedNav plugin: Processing provider, menu and toolbar."""

from pathlib import Path

from qgis.core import Qgis, QgsApplication
from qgis.PyQt.QtGui import QIcon
from qgis.PyQt.QtWidgets import QAction

from . import dependencies
from .metadata import plugin_metadata

ROOT = Path(__file__).resolve().parent.parent
ICONS = ROOT / "resources" / "icons"
ICON = ICONS / "pednav.svg"
MENU = "&PedNav"


def about_text():
    """Name, version, licence, homepage and the QGIS version, for the About box."""
    meta = plugin_metadata()
    licence = " ".join(line.strip() for line in (ROOT / "LICENSE").read_text(encoding="utf-8").splitlines()[:2])
    return (f"<b>{meta['name']} {meta['version']}</b><p>{meta['description']}</p>"
            f"<p>Licence: {licence}<br>Home page: <a href='{meta['homepage']}'>{meta['homepage']}</a><br>"
            f"QGIS {Qgis.QGIS_VERSION}</p>")


class PedNavPlugin:
    """Created by ``classFactory``; ``iface`` is None under qgis_process."""

    def __init__(self, iface):
        self.iface = iface
        self.provider = None
        self.actions = []
        self.greyed = []  # (action, callback) disabled while a dependency is missing
        self.toolbar = None
        self.log_handler = None
        self.replay_dock = None
        from . import translation

        self.translator = translation.install()
        self.missing = dependencies.missing()

    def initProcessing(self):
        """Register the provider once (needs no iface: also called by qgis_process)."""
        if self.provider is not None:
            return
        if self.missing:
            self._warn_missing()
            return
        from ..processing.provider import PedNavProvider

        self.provider = PedNavProvider()
        QgsApplication.processingRegistry().addProvider(self.provider)

    def initGui(self):
        from ..core.log import get_logger
        from . import qgis_log

        self.log_handler = qgis_log.install(get_logger())
        self.initProcessing()
        self.toolbar = self.iface.addToolBar("PedNav")
        self.toolbar.setObjectName("PedNavToolbar")
        self._add_action(self.tr("Check map layers…"), self._open_algorithm("pednav:checklayers"), ICONS / "check.svg")
        self._add_action(self.tr("Replay a walk…"), self.show_replay_dock, ICONS / "replay.svg")
        self._add_action(self.tr("Install dependencies…"), self.install_dependencies, ICONS / "install.svg",
                         toolbar=False, always=True)
        self._add_action(self.tr("Help"), self.show_help, ICONS / "help.svg", toolbar=False, always=True)
        self._add_action(self.tr("About PedNav…"), self.show_about, ICON, toolbar=False, always=True)

    def _add_action(self, text, callback, icon=ICON, toolbar=True, always=False):
        """A menu (and toolbar) action; unless ``always``, greyed with the install hint as tooltip while a
        dependency is missing."""
        action = QAction(QIcon(str(icon)), text, self.iface.mainWindow())
        if self.missing and not always:
            action.setEnabled(False)
            action.setToolTip(dependencies.install_hint(self.missing))
            self.greyed.append((action, callback))
        else:
            action.triggered.connect(callback)
        self.iface.addPluginToMenu(MENU, action)
        if toolbar:
            self.toolbar.addAction(action)
        self.actions.append(action)
        return action

    def install_dependencies(self):
        """Install the missing packages with QGIS's pip (--user), show its output, re-enable the actions
        and register the algorithms when nothing required is missing any more, ask for a restart."""
        from qgis.PyQt.QtWidgets import QMessageBox

        from . import installer
        from .install_dialog import InstallDialog

        parent = self.iface.mainWindow()
        requirements, qgis_owned = installer.split_missing(installer.all_missing())
        if qgis_owned:
            QMessageBox.warning(parent, self.tr("PedNav"), self.tr(
                "{0} must come with QGIS itself (PedNav never installs them with pip): update or repair your "
                "QGIS installation (OSGeo4W Setup on Windows, your distribution's python3-numpy, python3-scipy, "
                "python3-pyproj on Linux).").format(", ".join(qgis_owned)))
        if not requirements:
            if not qgis_owned:
                QMessageBox.information(parent, self.tr("PedNav"), self.tr("All PedNav dependencies are installed."))
            return None
        dialog = InstallDialog(requirements, parent)
        dialog.show()
        if dialog.run():
            self.missing = dependencies.missing()
            if not self.missing:
                for action, callback in self.greyed:
                    action.triggered.connect(callback)
                    action.setEnabled(True)
                    action.setToolTip(action.text())
                self.greyed = []
                self.initProcessing()
            QMessageBox.information(parent, self.tr("PedNav"), self.tr(
                "The dependencies are installed. Please restart QGIS."))
        return dialog

    @staticmethod
    def tr(text):
        from qgis.PyQt.QtCore import QCoreApplication

        return QCoreApplication.translate("PedNavPlugin", text)  # pylupdate5's context: the class name

    def _open_algorithm(self, alg_id):
        def open_dialog():
            import processing

            processing.execAlgorithmDialog(alg_id, {})

        return open_dialog

    def show_help(self):
        """Open the documentation (the home page of metadata.txt)."""
        from qgis.PyQt.QtCore import QUrl
        from qgis.PyQt.QtGui import QDesktopServices

        QDesktopServices.openUrl(QUrl(plugin_metadata()["homepage"]))

    def show_about(self):
        from qgis.PyQt.QtWidgets import QMessageBox

        QMessageBox.about(self.iface.mainWindow(), self.tr("About PedNav"), about_text())

    def show_replay_dock(self):
        """Open (or raise) the replay dock."""
        if self.replay_dock is None:
            from qgis.PyQt.QtCore import Qt

            from .replay_dock import ReplayDock

            self.replay_dock = ReplayDock(self.iface, self.iface.mainWindow())
            self.iface.addDockWidget(Qt.RightDockWidgetArea, self.replay_dock)
        self.replay_dock.show()
        self.replay_dock.raise_()
        return self.replay_dock

    def _warn_missing(self):
        message = dependencies.install_hint(self.missing)
        from qgis.core import QgsMessageLog

        QgsMessageLog.logMessage(message, "PedNav", Qgis.Critical)
        if self.iface is not None:
            self.iface.messageBar().pushMessage("PedNav", message, level=Qgis.Critical, duration=0)

    def unload(self):
        if self.replay_dock is not None:
            self.replay_dock.shutdown()
            self.iface.removeDockWidget(self.replay_dock)
            self.replay_dock.deleteLater()
            self.replay_dock = None
        for action in self.actions:
            if self.iface is not None:
                self.iface.removePluginMenu(MENU, action)
        self.actions = []
        self.greyed = []
        if self.toolbar is not None:
            self.toolbar.deleteLater()
            self.toolbar = None
        if self.provider is not None:
            QgsApplication.processingRegistry().removeProvider(self.provider)
            self.provider = None
        if self.log_handler is not None:
            from ..core.log import get_logger

            get_logger().removeHandler(self.log_handler)
            self.log_handler = None
        from . import translation

        translation.remove(self.translator)
        self.translator = None
