"""The dialog of *PedNav › Install dependencies…*: the pip command, its output as it runs, the outcome."""

import tempfile
from pathlib import Path

from qgis.PyQt.QtCore import QCoreApplication
from qgis.PyQt.QtWidgets import QDialog, QDialogButtonBox, QLabel, QPlainTextEdit, QVBoxLayout

from . import installer


class InstallDialog(QDialog):
    """Shows ``command`` and, once :meth:`run` is called, its output; ``succeeded`` afterwards."""

    def __init__(self, requirements, parent=None):
        super().__init__(parent)
        self.setWindowTitle(self.tr("PedNav: install dependencies"))
        self.resize(720, 420)
        self.requirements = requirements
        self.succeeded = False
        self.lines = []  # pip's output
        self._constraints = Path(tempfile.mkdtemp(prefix="pednav-pip-")) / "qgis-owned.txt"
        self.command = installer.pip_command(requirements, installer.qgis_python(), self._constraints,
                                             installer.externally_managed())
        self.status = QLabel(self.tr("Installing {0} for your user with QGIS's Python…").format(
            ", ".join(requirements)))
        self.status.setWordWrap(True)
        self.output = QPlainTextEdit(readOnly=True)
        self.output.appendPlainText("$ " + " ".join(self.command))
        buttons = QDialogButtonBox(QDialogButtonBox.Close)
        buttons.rejected.connect(self.reject)
        layout = QVBoxLayout(self)
        for widget in (self.status, self.output, buttons):
            layout.addWidget(widget)

    def _append(self, line):
        self.lines.append(line)
        self.output.appendPlainText(line)
        QCoreApplication.processEvents()

    def run(self):
        """Run pip (numpy/scipy/pyproj pinned to QGIS's versions); True when it exits with 0."""
        self._constraints.write_text("\n".join(installer.qgis_owned_constraints()) + "\n", encoding="utf-8")
        try:
            code = installer.run(self.command, self._append)
        except OSError as error:
            self._append(self.tr("Cannot start {0}: {1}").format(self.command[0], error))
            code = None
        self.succeeded = code == 0
        if self.succeeded:
            installer.refresh_import_paths()
            self.status.setText(self.tr("Installed. Restart QGIS so that every part of PedNav uses them."))
        elif any("No module named pip" in line for line in self.lines):
            self.status.setText(self.tr("QGIS's Python has no pip: install it (Debian/Ubuntu: sudo apt install "
                                        "python3-pip; elsewhere: {0} -m ensurepip --user), then try again. Nothing "
                                        "of QGIS was changed.").format(self.command[0]))
        else:
            self.status.setText(self.tr("pip failed (exit code {0}): see its output below. Nothing of QGIS was "
                                        "changed.").format(code))
        return self.succeeded
