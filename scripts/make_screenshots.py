"""Regenerate the GUI screenshots: real QGIS Desktop under Xvfb on the sample project, driven by
scripts/screenshot_session.py.

    python3 scripts/make_screenshots.py                      # docs/screenshot.png (README) and docs/img/*.png
    python3 scripts/make_screenshots.py --out /tmp/shots     # elsewhere (the test does this)

QGIS runs with a throwaway profile (the checkout linked and enabled as plugin ``pednav``) and a home folder of
its own (``--home``, default a new temporary folder): the sample project is copied to ``<home>/PedNav sample/``
and the dock writes where it writes by default, ``<home>/Documents/PedNav/``, which is the path the pictures
show (the committed ones were made with ``--home /home/pednav``).  Each PNG is kept under 300 KB (reduced to 256
colours when larger).  Needs ``xvfb-run`` and ``qgis``; the venv's packages are put on QGIS's PYTHONPATH.
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
SESSION = Path(__file__).resolve().parent / "screenshot_session.py"
SHOTS = ("toolbox_help", "processing_output", "temporal")  # docs/img/<name>.png; "dock" is the README's
MAX_BYTES = 300_000
SIZE, DIALOG_SIZE = (1680, 1000), (1280, 820)
PROFILE_INI = ("[PythonPlugins]\npednav=true\n\n[qgis]\ncheckVersion=false\nshowTips=false\nshowTips322=false\n"
               "allowVersionCheck=false\n[core]\nNewsFeed\\httpsfeedqgisorg\\disabled=true\n")


def venv_site(venv):
    site = sorted((Path(venv) / "lib").glob("python3*/site-packages"))
    return str(site[0]) if site else ""


def make_profile(folder):
    """A QGIS profiles folder whose default profile has the checkout as plugin ``pednav``, enabled."""
    plugins = folder / "profiles" / "default" / "python" / "plugins"
    plugins.mkdir(parents=True)
    (plugins / "pednav").symlink_to(REPO, target_is_directory=True)
    ini = folder / "profiles" / "default" / "QGIS" / "QGIS3.ini"
    ini.parent.mkdir(parents=True)
    ini.write_text(PROFILE_INI, encoding="utf-8")
    return folder


def shrink(png):
    """Keep ``png`` under MAX_BYTES: recompressed, then reduced to 256 colours when still larger."""
    from PIL import Image

    image = Image.open(png).convert("RGB")
    image.save(png, optimize=True)
    if png.stat().st_size > MAX_BYTES:
        image.quantize(colors=256, method=Image.Quantize.MEDIANCUT).save(png, optimize=True)
    return png.stat().st_size


def take(shots, home, particles=1500, seed=1, timeout=240, venv=None):
    """Run QGIS on the sample project and save ``shots`` (name → PNG path); returns the session's status."""
    xvfb, qgis = shutil.which("xvfb-run"), shutil.which("qgis")
    if not xvfb or not qgis:
        raise SystemExit("make_screenshots: xvfb-run and qgis are needed (apt install xvfb qgis)")
    work = Path(tempfile.mkdtemp(prefix="pednav-screenshots-"))
    try:
        sample = home / "PedNav sample"  # a copy: QGIS touches the GeoPackage header
        shutil.copytree(REPO / "resources" / "sample", sample / "resources" / "sample", dirs_exist_ok=True)
        shutil.copyfile(REPO / "sample_project.qgz", sample / "sample_project.qgz")
        (home / "Documents" / "PedNav").mkdir(parents=True, exist_ok=True)
        status = work / "status.json"
        settings = work / "settings.json"
        settings.write_text(json.dumps({
            "shots": {name: str(path) for name, path in shots.items()}, "status": str(status),
            "particles": particles, "seed": seed, "timeout": timeout - 20, "size": SIZE,
            "dialog_size": DIALOG_SIZE}), encoding="utf-8")
        site = venv_site(venv or REPO / ".venv")
        env = dict(os.environ, HOME=str(home), XDG_RUNTIME_DIR=str(work), PEDNAV_SCREENSHOTS=str(settings),
                   QGIS_CUSTOM_CONFIG_PATH=str(make_profile(work / "profiles")),
                   PYTHONPATH=os.pathsep.join(p for p in (site, os.environ.get("PYTHONPATH")) if p),
                   OGR_SQLITE_JOURNAL="DELETE")  # no -wal/-shm left beside the GeoPackages by os._exit
        for name in ("QT_QPA_PLATFORM", "XDG_DOCUMENTS_DIR", "XDG_CONFIG_HOME"):
            env.pop(name, None)
        cmd = [xvfb, "-a", "-s", f"-screen 0 {SIZE[0]}x{SIZE[1]}x24", qgis, "--nologo", "--noversioncheck",
               "--profiles-path", str(work / "profiles"), "--project", str(sample / "sample_project.qgz"),
               "--code", str(SESSION)]
        done = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=timeout)
        if not status.exists():
            raise SystemExit(f"QGIS ended without a status ({done.returncode}):\n{done.stderr[-3000:]}")
        result = json.loads(status.read_text(encoding="utf-8"))
        if not result.get("ok"):
            raise SystemExit(f"the screenshot session failed:\n{result.get('error')}")
        result["sizes"] = {name: shrink(Path(path)) for name, path in shots.items()}
        return result
    finally:
        shutil.rmtree(work, ignore_errors=True)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path, help="one folder for all the PNGs (default: the README's "
                        "docs/screenshot.png and docs/img/)")
    parser.add_argument("--home", type=Path, help="QGIS's home folder (default: a new temporary folder)")
    parser.add_argument("--particles", type=int, default=1500)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--venv", type=Path, help="the venv whose packages QGIS uses (default: .venv)")
    args = parser.parse_args(argv)
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        shots = {name: args.out / f"{name}.png" for name in ("dock", *SHOTS)}
    else:
        (REPO / "docs" / "img").mkdir(exist_ok=True)
        shots = {"dock": REPO / "docs" / "screenshot.png", **{n: REPO / "docs" / "img" / f"{n}.png" for n in SHOTS}}
    home = args.home or Path(tempfile.mkdtemp(prefix="pednav-home-"))
    result = take(shots, home.resolve(), args.particles, args.seed, venv=args.venv)
    for name, path in shots.items():
        print(f"{path}  {result['sizes'][name] / 1000:.0f} KB")
    json.dump(result, sys.stdout, indent=1)
    print()


if __name__ == "__main__":
    main()
