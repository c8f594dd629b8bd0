"""Processing help: every algorithm says what it does, what to give it and what you get, in the user's words, the
thesis references last (METHOD); every algorithm has a help URL; parameter labels are words, not raw names."""

import re
import shutil
import subprocess
from pathlib import Path

import pytest

SCRIPT = Path(__file__).resolve().parent.parent / "scripts" / "qgis-process"

#: The help before METHOD, as qgis_process prints it, stays under this many characters: about 300 words, one
#: screen of the dialog's help panel (the longest, PDR, Train motion model and Replay a walk once rewritten,
#: are about 1,970).
MAX_HELP_CHARS = 2000
#: A thesis reference: section, equation, figure or table number.
THESIS_REFERENCE = re.compile(r"§|\bE\. ?\d|\b(?:Figure|Table|Fig\.) ?\d")


def algorithms(provider):
    return sorted(provider.algorithms(), key=lambda alg: alg.id())


def test_render_help_html_and_plain_text():
    from pednav.processing.base import render_help

    parts = [("What it does", ["Plans a route."], False), ("What you get", ["cost_<profile> & length", "x"], True)]
    assert render_help(parts) == ("<h3>What it does</h3><p>Plans a route.</p>"
                                  "<h3>What you get</h3><ul><li>cost_&lt;profile&gt; &amp; length</li><li>x</li></ul>")
    assert render_help(parts, as_html=False) == ("What it does\n------------\nPlans a route.\n\n"
                                                 "What you get\n------------\n- cost_<profile> & length\n- x")


def test_every_algorithm_says_what_it_does_takes_and_gives(provider):
    from pednav.processing.base import render_help

    for alg in algorithms(provider):
        assert alg.helpUrl().startswith("https://") and "/docs/" in alg.helpUrl(), alg.id()
        assert alg.DOES and alg.GIVE and alg.GET, f"{alg.id()}: DOES, GIVE and GET are all needed"
        assert isinstance(alg.GIVE, tuple) and isinstance(alg.GET, tuple), alg.id()
        assert not hasattr(alg, "HELP"), f"{alg.id()}: a plain HELP beside the help parts is never shown"
        assert alg.shortDescription() == alg.DOES
        user_part = [p for p in alg.help_parts() if p[0] != "Method and thesis references"]
        text = render_help(user_part, as_html=False)
        found = THESIS_REFERENCE.search(text)
        assert found is None, f"{alg.id()}: thesis reference {found.group()!r} before METHOD: {text[found.start():]}"
        assert len(text) < MAX_HELP_CHARS, f"{alg.id()}: {len(text)} characters before METHOD"
        html = alg.shortHelpString()
        assert html.startswith("<h3>What it does</h3>") and "\n" not in html, alg.id()
        if alg.METHOD:
            assert html.index("<h3>Method and thesis references</h3>") > html.index("<h3>What you get</h3>")


@pytest.mark.slow
@pytest.mark.skipif(not Path("/usr/bin/qgis_process.bin").exists() and not shutil.which("qgis_process"),
                    reason="qgis_process is not installed")
def test_qgis_process_help_is_plain_text(provider):
    """``qgis_process help`` prints the short description (DOES) then the help: plain text, DOES not repeated."""
    done = subprocess.run([str(SCRIPT), "help", "pednav:planroute"], capture_output=True, text=True, timeout=180)
    assert done.returncode == 0, done.stderr
    description = done.stdout.split("Description\n----------------\n", 1)[1].split("\n----------------\nArguments")[0]
    alg = provider.algorithm("planroute")
    assert description.startswith(alg.DOES + "\n\nWhat to give it\n---------------\n- Graph edges / Graph nodes: ")
    assert description.count(alg.DOES) == 1 and "<" not in description.replace("cost_<profile>", "")
    assert "\n\nMethod and thesis references\n----------------------------\nThesis §I.1.1" in description


def raw_label_words(description):
    """Why a parameter label is not words (None when it is): an identifier with '_' (file names aside), or a first
    word that is a symbol (σk, βmax, k min, p(U-turn))."""
    identifier = re.search(r"\b\w+_\w+\b(?!\.)", description)
    if identifier:
        return f"identifier {identifier.group()!r}"
    first = re.match(r"[A-Za-z][A-Za-z-]+\b", description)
    return None if first else f"starts with a symbol ({description.split()[0]!r})"


def test_parameter_labels_are_words(provider):
    from pednav.core.filter.params import PARAMETER_HELP

    raw = [f"{name}: {label!r}: {why}" for name, (label, _) in PARAMETER_HELP.items()
           if (why := raw_label_words(label))]
    for alg in algorithms(provider):
        for definition in alg.parameterDefinitions():
            why = raw_label_words(definition.description())
            if why:
                raw.append(f"{alg.id()} {definition.name()}: {definition.description()!r}: {why}")
    assert not raw, "\n".join(raw)


@pytest.mark.parametrize("label, raw", [("Window-length tolerance ρ (±)", False), ("Floor map geojson_map.json", False),
                                        ("σk initial", True), ("k min", True), ("p(U-turn)", True),
                                        ("Surface n_s (m)", True), ("ρ rejection band", True)])
def test_raw_label_rule(label, raw):
    assert (raw_label_words(label) is not None) == raw
