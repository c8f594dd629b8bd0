"""The plugin's translations: ``i18n/pednav_<language>.qm`` for the QGIS locale, when it exists (``make
i18n-update`` extracts the strings into i18n/*.ts with pylupdate5, ``make i18n-compile`` builds the .qm files)."""

from pathlib import Path

from qgis.core import QgsApplication, QgsSettings
from qgis.PyQt.QtCore import QCoreApplication, QLocale, QTranslator

I18N = Path(__file__).resolve().parent.parent / "i18n"


def qgis_locale():
    """The locale QGIS runs in (Settings › Options › General › Override system locale, else the system's)."""
    settings = QgsSettings()
    if settings.value("locale/overrideFlag", False, type=bool):
        return settings.value("locale/userLocale", "") or QLocale.system().name()
    return QLocale.system().name()


def translation_file(locale, folder=None):
    """``pednav_<ll_CC>.qm`` or else ``pednav_<ll>.qm`` for ``locale`` ("fr_FR"), or None."""
    for name in (locale, locale.split("_")[0]):
        candidate = Path(folder or I18N) / f"pednav_{name}.qm"
        if name and candidate.is_file():
            return candidate
    return None


def install(locale=None, folder=None):
    """Load and install the translator for ``locale`` (default: QGIS's); the translator, or None."""
    path = translation_file(locale or qgis_locale(), folder)
    if path is None:
        return None
    translator = QTranslator(QgsApplication.instance())
    if not translator.load(str(path)):
        return None
    QCoreApplication.installTranslator(translator)
    return translator


def remove(translator):
    if translator is not None:
        QCoreApplication.removeTranslator(translator)
