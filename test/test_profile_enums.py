"""Mobility profiles are enums in Processing (a list in the dialog, not free text), by name, so that qgis_process
commands written for the old free-text parameter keep working."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
SITE = REPO / "resources" / "sample" / "campus.gpkg"
GRAPH_ALGS = ("buildportalgraph", "buildcenterlinegraph", "buildmeshgraph")


def test_profile_parameters_are_enums_of_the_profile_table(provider):
    from qgis.core import QgsProcessingParameterEnum

    from pednav.core.profiles import load_profiles

    names = list(load_profiles())
    for alg_id, multiple in [(a, True) for a in GRAPH_ALGS] + [("planroute", False)]:
        definition = provider.algorithm(alg_id).parameterDefinition("PROFILE")
        assert isinstance(definition, QgsProcessingParameterEnum), alg_id
        assert definition.options() == names and definition.usesStaticStrings(), alg_id
        assert definition.allowMultiple() == multiple, alg_id
    assert provider.algorithm("planroute").parameterDefinition("PROFILE").defaultValue() == "pedestrian"


@pytest.mark.slow
def test_qgis_process_takes_profile_names_as_before(tmp_path):
    env = dict(os.environ, PEDNAV_VENV=os.environ.get("PEDNAV_VENV", str(Path(sys.executable).parents[1])))
    edges = tmp_path / "edges.gpkg"
    done = subprocess.run([str(REPO / "scripts" / "qgis-process"), "run", "pednav:buildportalgraph", "--",
                           f"SCENES={SITE}|layername=scenes", f"PORTALS={SITE}|layername=portals",
                           "PROFILE=wheelchair,stroller", f"OUTPUT_NODES={tmp_path / 'nodes.gpkg'}",
                           f"OUTPUT_EDGES={edges}"], capture_output=True, text=True, timeout=300, env=env)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    from pednav.core.feature_sets import read_ogr

    fields = set(read_ogr(edges).features[0].attributes)
    assert {"cost_wheelchair", "cost_stroller"} <= fields and "cost_pedestrian" not in fields
