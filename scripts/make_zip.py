"""Build the plugin zip the QGIS plugin repository accepts: one top folder ``pednav/`` holding the plugin's
tracked files only (no tests, benches, CI, scripts, docs or venv), with metadata.txt's ``changelog`` taken
from CHANGELOG.md.

    python scripts/make_zip.py [--output build/pednav-<version>.zip]
"""

import argparse
import configparser
import io
import re
import subprocess
import sys
import zipfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
TOP = "pednav"
SHIPPED_DIRS = ("core", "i18n", "plugin", "processing", "resources")
SHIPPED_FILES = ("__init__.py", "metadata.txt", "LICENSE", "README.md", "CHANGELOG.md", "requirements.txt",
                 "sample_project.qgz")


def shipped_files(repo=REPO):
    """The tracked files that go into the zip (``git ls-files``: never caches, builds or local files)."""
    listed = subprocess.run(["git", "ls-files", "-z"], cwd=repo, capture_output=True, check=True).stdout
    names = [n for n in listed.decode().split("\0") if n]
    return sorted(n for n in names if n in SHIPPED_FILES or n.split("/", 1)[0] in SHIPPED_DIRS)


def changelog_entries(text, limit=4000):
    """CHANGELOG.md's bullets as one plain-text changelog for metadata.txt (section headings kept)."""
    lines = []
    for line in text.splitlines():
        heading = re.match(r"^##\s+(.*)", line)
        if heading:
            lines.append(heading.group(1).strip("[] "))
        elif line.startswith("- "):
            lines.append("  " + line)
        elif line.startswith("  ") and lines:
            lines[-1] += " " + line.strip()
    return "\n".join(lines)[:limit]


def metadata_with_changelog(metadata_text, changelog_text):
    """metadata.txt with its ``changelog`` replaced by the CHANGELOG.md entries."""
    parser = configparser.ConfigParser(interpolation=None)
    parser.optionxform = str
    parser.read_string(metadata_text)
    parser["general"]["changelog"] = changelog_entries(changelog_text)
    out = io.StringIO()
    parser.write(out)
    return out.getvalue()


def build(output=None, repo=REPO):
    """Write the zip and return its path."""
    parser = configparser.ConfigParser(interpolation=None)
    parser.read(repo / "metadata.txt", encoding="utf-8")
    version = parser["general"]["version"]
    output = Path(output or repo / "build" / f"{TOP}-{version}.zip")
    output.parent.mkdir(parents=True, exist_ok=True)
    partial = output.with_name(output.name + ".part")
    with zipfile.ZipFile(partial, "w", zipfile.ZIP_DEFLATED) as archive:
        for name in shipped_files(repo):
            if name == "metadata.txt":
                text = metadata_with_changelog((repo / name).read_text(encoding="utf-8"),
                                               (repo / "CHANGELOG.md").read_text(encoding="utf-8"))
                archive.writestr(f"{TOP}/{name}", text)
            else:
                archive.write(repo / name, f"{TOP}/{name}")
    partial.replace(output)  # whole or not at all
    return output


def main(argv=None):
    args = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    args.add_argument("--output", help="zip to write (default: build/pednav-<version>.zip)")
    path = build(args.parse_args(argv).output)
    with zipfile.ZipFile(path) as archive:
        print(f"{path}: {len(archive.namelist())} files")


if __name__ == "__main__":
    sys.exit(main())
