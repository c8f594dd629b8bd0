"""Shared structure (issue #20 "done"): one bench path bootstrap, one template for the graph builders."""

import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent


def test_bench_scripts_share_one_path_bootstrap(tmp_path):
    scripts = sorted(p for p in (REPO / "bench").glob("*.py") if p.name != "_paths.py")
    own = [p.name for p in scripts if "symlink_to(REPO" in p.read_text() or "symlink_to(HERE.parent" in p.read_text()]
    assert not own, f"bench scripts with their own pednav bootstrap: {own}"
    # run from elsewhere, as a script is: pednav is this checkout (through the symlink), the root is not on sys.path
    code = ("import sys; sys.path.insert(0, sys.argv[1]); import _paths, pednav; from pathlib import Path; "
            "print(Path(pednav.__file__).resolve().parent); "
            "print(any(Path(p or '.').resolve() == Path(sys.argv[2]) for p in sys.path))")
    out = subprocess.run([sys.executable, "-c", code, str(REPO / "bench"), str(REPO)], capture_output=True,
                         text=True, cwd=tmp_path, check=True).stdout.split()
    assert out == [str(REPO), "False"]


def test_graph_builders_are_one_template(provider):
    from pednav.processing.graph_build import GraphBuildAlgorithm

    params = {}
    for alg in provider.algorithms():
        if alg.id().startswith("pednav:build") and alg.id().endswith("graph"):
            assert isinstance(alg, GraphBuildAlgorithm), alg.id()
            params[alg.id()] = [p.name() for p in alg.parameterDefinitions()]
    assert sorted(params) == ["pednav:buildcenterlinegraph", "pednav:buildmeshgraph", "pednav:buildportalgraph"]
    common = params["pednav:buildportalgraph"]
    assert params["pednav:buildmeshgraph"] == common[:-2] + ["CELL_SIZE", "SHAPE"] + common[-2:]
    assert params["pednav:buildcenterlinegraph"] == common[:-2] + ["SPACING", "PRUNE"] + common[-2:]
