#!/usr/bin/env bash
# Idempotent set-up on Debian 12 (as root): QGIS from Debian, a venv that sees
# the system Python (for qgis), PedNav's pinned Python dependencies.
# A second run only checks: nothing is reinstalled unless a requirements file changed.
set -euo pipefail
cd "$(dirname "$0")/.."
VENV=${PEDNAV_VENV:-.venv}

need_apt=()
for pkg in qgis python3-qgis python3-venv xvfb xauth; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || need_apt+=("$pkg")
done
if [ ${#need_apt[@]} -gt 0 ]; then
    if [ "$(id -u)" != 0 ]; then
        echo "PedNav set-up: missing Debian packages ${need_apt[*]}; run as root or install them with apt-get" >&2
        exit 1
    fi
    echo "PedNav set-up: installing Debian packages ${need_apt[*]}"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need_apt[@]}" >/dev/null
fi

if [ ! -x "$VENV/bin/python" ]; then
    echo "PedNav set-up: creating $VENV (system site packages visible, for qgis)"
    /usr/bin/python3 -m venv --system-site-packages "$VENV"
fi
stamp="$VENV/.pednav-$(cat requirements.txt requirements-dev.txt constraints.txt | sha256sum | cut -c1-16)"
if [ ! -f "$stamp" ]; then
    echo "PedNav set-up: installing Python dependencies into $VENV"
    "$VENV/bin/pip" install -q --disable-pip-version-check -c constraints.txt -r requirements-dev.txt
    rm -f "$VENV"/.pednav-*
    touch "$stamp"
fi
