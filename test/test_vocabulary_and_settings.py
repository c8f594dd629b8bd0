"""One vocabulary (core.vocabulary) and one kind of settings dataclass (core.parameters)."""

import ast
import dataclasses
from pathlib import Path

import pytest

from pednav.core import vocabulary
from pednav.core.errors import InputError
from pednav.core.filter.params import PARAMETER_HELP, FilterParams
from pednav.core.motion.detection import DetectionParams
from pednav.core.pdr import PdrParams
from pednav.core.replay import ReplayConfig

ROOT = Path(__file__).resolve().parents[1]
VOCABULARY_NAMES = {"VERTICAL_KINDS", "POI_TYPES", "CLASSES", "LABEL_CLASSES", "MERGED", "CLASS_TO_POI",
                    "TABLE7_WINDOWS", "BRANCH_MODELS", "BRANCH_PROPOSALS"}


def test_the_vocabulary_is_defined_once():
    """No module but core/vocabulary.py assigns one of its names (they import it)."""
    twins = []
    for path in sorted(p for d in ("core", "processing", "plugin") for p in (ROOT / d).rglob("*.py")):
        if path.name == "vocabulary.py":
            continue
        for node in ast.parse(path.read_text(encoding="utf-8")).body:
            targets = node.targets if isinstance(node, ast.Assign) else [node.target] \
                if isinstance(node, ast.AnnAssign) else []
            twins += [f"{path.relative_to(ROOT)}: {t.id}" for t in targets
                      if isinstance(t, ast.Name) and t.id in VOCABULARY_NAMES]
    assert twins == []


def test_motion_classes_name_their_poi_and_window():
    """Table 4 classes in order, the POI each names (Figure 56) and its Table 7 window."""
    assert vocabulary.CLASSES == ("Co", "US", "DS", "NW", "Static", "EU", "ED", "Do_Entry", "Do_Exit")
    assert vocabulary.CLASS_TO_POI == {"Co": "Co", "EU": "E", "ED": "E", "Do_Entry": "Do", "Do_Exit": "Do"}
    assert vocabulary.MERGED == {"Do_Entry": "Do", "Do_Exit": "Do", "EU": "E", "ED": "E"}
    assert vocabulary.TABLE7_WINDOWS == {"Co": None, "US": 1.5, "DS": 1.5, "NW": 1.5, "Static": 1.5, "EU": 1.0,
                                         "ED": 1.0, "Do_Entry": None, "Do_Exit": None}
    assert vocabulary.POI_TYPES == ("Co", "US", "DS", "E", "Do")
    assert vocabulary.VerticalKind.ELEVATOR == "elevator" and f"{vocabulary.BranchProposal.UNIFORM}" == "uniform"


def test_settings_are_frozen_and_checked_when_made():
    for cls in (FilterParams, DetectionParams, PdrParams, ReplayConfig):
        with pytest.raises(dataclasses.FrozenInstanceError):
            cls().seed = 1
    with pytest.raises(InputError, match=r"p_uturn=2 is out of range \(expected in \[0, 1\]\)"):
        FilterParams(p_uturn=2)
    with pytest.raises(InputError, match=r"k_min=2.0 is out of range \(expected < k_max = 1.6\)"):
        FilterParams(k_min=2.0)
    with pytest.raises(InputError, match="branch_proposal='sideways'.*one of heading, uniform"):
        FilterParams(branch_proposal="sideways")
    with pytest.raises(InputError, match="confirm=0"):
        DetectionParams(confirm=0)
    with pytest.raises(InputError, match="particles=0"):
        ReplayConfig(particles=0)
    assert FilterParams().with_(p_uturn=0.1).p_uturn == 0.1
    with pytest.raises(InputError, match="unknown filter parameter"):
        FilterParams().with_(p_uturn_typo=0.1)


def test_the_help_comes_from_the_field_metadata():
    meta = {f.name: f.metadata for f in dataclasses.fields(FilterParams)}
    assert all(m.get("label") and m.get("help") for m in meta.values())
    assert PARAMETER_HELP["init_radius"][0] == "Start search radius (m)"
    assert PARAMETER_HELP["beta_max_deg"][0] == "Largest heading misalignment (°)"
    assert "E. 118" in PARAMETER_HELP["beta_max_deg"][1]


def test_the_replay_config_composes_pdr_and_filter_parameters():
    config = ReplayConfig.of(seed=4, p_uturn=0.05, pdr_params={"a": 0.3})
    assert (config.seed, config.filter.p_uturn, config.pdr.a) == (4, 0.05, 0.3)
    assert config.filter == FilterParams(p_uturn=0.05) and config.pdr == PdrParams(a=0.3)
    assert config.setting("p_uturn") == 0.05 and config.setting("pdr_params") == {"a": 0.3}
    assert ReplayConfig.setting_names()[:6] == ["particles", "seed", "height", "cloud_size", "model", "pdr_params"]
    with pytest.raises(InputError, match="unknown replay setting"):
        ReplayConfig.of(p_utrun=0.05)
    with pytest.raises(InputError, match="unknown PDR parameter"):
        ReplayConfig.of(pdr_params={"alpha": 1})
