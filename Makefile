# PedNav: `make test` runs the whole suite, `make demo` the main job on the sample, `make zip` the
# plugin zip for the QGIS plugin repository (build/pednav-<version>.zip).
# Both set everything up first (idempotently) on Debian 12.
VENV ?= .venv
PY := $(VENV)/bin/python
export QT_QPA_PLATFORM ?= offscreen

.PHONY: setup test lint demo bench zip clean i18n-update i18n-compile

setup:
	@bash scripts/setup.sh

lint: setup
	$(VENV)/bin/ruff check .

test: setup
	$(VENV)/bin/ruff check .
	$(PY) -m pytest

demo: setup
	$(PY) scripts/demo.py

bench: setup
	@for b in bench/*.py; do echo "== $$b"; $(PY) $$b || exit 1; done

zip:
	@python3 scripts/make_zip.py

# Translations: i18n/LANGUAGES lists the languages (one code a line, e.g. fr); i18n-update extracts every tr()
# string of plugin/ and processing/ into i18n/pednav_<language>.ts (edit them with Qt Linguist), i18n-compile
# builds the i18n/pednav_<language>.qm files the plugin loads for the QGIS locale.
PYLUPDATE ?= pylupdate5
LRELEASE ?= lrelease
TS := $(foreach lang,$(shell grep -v '^\#' i18n/LANGUAGES 2>/dev/null),i18n/pednav_$(lang).ts)

i18n-update:
	@command -v $(PYLUPDATE) >/dev/null || { echo "$(PYLUPDATE) not found: install it (Debian/Ubuntu: sudo apt install \
	pyqt5-dev-tools; OSGeo4W: the qt5-devel package) or give its path: make i18n-update PYLUPDATE=/path/to/pylupdate5"; exit 1; }
	$(PYLUPDATE) -noobsolete $$(git ls-files 'plugin/*.py' 'processing/*.py' 'processing/algorithms/*.py') -ts $(TS)

i18n-compile:
	@command -v $(LRELEASE) >/dev/null || { echo "$(LRELEASE) not found: install it (Debian/Ubuntu: sudo apt install \
	qttools5-dev-tools; OSGeo4W: the qt5-devel package) or give its path: make i18n-compile LRELEASE=/path/to/lrelease"; exit 1; }
	@ls i18n/*.ts >/dev/null 2>&1 || { echo "no i18n/*.ts yet: run make i18n-update first"; exit 1; }
	$(LRELEASE) i18n/*.ts

clean:
	rm -rf $(VENV) .pytest_cache build
