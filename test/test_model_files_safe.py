"""Model files that cannot run code: crafted ``.skops`` files are refused before anything is constructed.

Each crafted file starts from a valid model saved by ``save_model`` and edits its ``schema.json``.  The payloads
write a marker file when they run (``numpy.ndarray.tofile`` reached through a spoofed ``MethodNode``, or
``open`` in a pickle), so "the payload did not run" is "the marker file is absent"."""

import json
import pickle
import struct
import zipfile
import zlib
from pathlib import Path

import numpy as np
import pytest

from pednav.core.errors import InputError
from pednav.core.motion import CLASSES
from pednav.core.motion.classifiers import make_pipeline
from pednav.core.motion.descriptors import FeatureDefinition
from pednav.core.motion.model import MotionModel, load_model, save_model

REPO = Path(__file__).resolve().parent.parent
WALKS = REPO / "resources" / "sample" / "walks"
CAMPUS = REPO / "resources" / "sample" / "campus.gpkg"
POI_XY = (609820.0, 5228440.0)  # EPSG:32630, the first vertex of the sample's edges
SPOOF = {"__class__": "Pipeline", "__module__": "sklearn.pipeline"}  # an allowed type, claimed by a crafted node


@pytest.fixture(scope="module")
def model_file(tmp_path_factory):
    """A valid model file: the FS-RF pipeline (2 trees) fitted on 180 synthetic windows of every class."""
    pipeline = make_pipeline("FS", "RF", n_trees=2).fit(*_synthetic_windows())
    path = tmp_path_factory.mktemp("model") / "valid.skops"
    save_model(MotionModel(pipeline, FeatureDefinition(), list(CLASSES), dict.fromkeys(CLASSES, 1.5)), path)
    return path


def _entries(path):
    with zipfile.ZipFile(path) as zf:
        return {name: zf.read(name) for name in zf.namelist()}


def _write(path, entries):
    with zipfile.ZipFile(path, "w") as zf:
        for name, data in entries.items():
            zf.writestr(name, data)
    return path


def _craft(model_file, out, edit):
    """``out``: ``model_file`` with ``edit(schema, entries)`` applied to its schema.json."""
    entries = _entries(model_file)
    schema = json.loads(entries["schema.json"])
    edit(schema, entries)
    entries["schema.json"] = json.dumps(schema).encode()
    return _write(out, entries)


def _json(value):
    return {"__class__": "str", "__module__": "builtins", "__loader__": "JsonNode", "content": json.dumps(value),
            "is_json": True}


def _dict(content):
    return {"__class__": "dict", "__module__": "builtins", "__loader__": "DictNode", "content": content,
            "key_types": {"__class__": "list", "__module__": "builtins", "__loader__": "ListNode",
                          "content": [{"__class__": "str", "__module__": "builtins", "__loader__": "TypeNode"}
                                      for _ in content]}}


def _tuple(*items):
    return {"__class__": "tuple", "__module__": "builtins", "__loader__": "TupleNode", "content": list(items)}


def _array(entries):
    """An NdArrayNode holding a new 3-byte array stored in the archive."""
    from io import BytesIO

    buf = BytesIO()
    np.save(buf, np.frombuffer(b"pwn", dtype=np.uint8), allow_pickle=False)
    entries["payload.npy"] = buf.getvalue()
    return {"__class__": "ndarray", "__module__": "numpy", "__loader__": "NdArrayNode", "type": "numpy",
            "file": "payload.npy"}


def _file_writer(entries, marker):
    """``functools.partial(<array>.tofile, marker)``: a PartialNode and a MethodNode, both claiming to be the
    allowed ``sklearn.pipeline.Pipeline``; calling it writes ``marker`` (any path: ~/.bashrc, a QGIS startup
    script)."""
    method = {**SPOOF, "__loader__": "MethodNode", "content": {"func": "tofile", "obj": _array(entries)}}
    return {**SPOOF, "__loader__": "PartialNode",
            "content": {"func": method, "args": _tuple(_json(str(marker))), "kwds": _dict({}),
                        "namespace": _dict({})}}


def _first_step(schema):
    """The pipeline's first step (a DropConstantDuplicates ObjectNode)."""
    steps = schema["content"]["pipeline"]["content"]["content"]["steps"]
    return steps["content"][0]["content"][1]


def spoofed_method_node(schema, entries, marker):
    """The first step's state becomes an allowed StandardScaler whose ``keys`` attribute is the file writer:
    restoring the step calls ``state.keys()`` (``dict.update``), which writes the marker."""
    scaler = {"__class__": "StandardScaler", "__module__": "sklearn.preprocessing._data", "__loader__": "ObjectNode",
              "content": _dict({"keys": _file_writer(entries, marker), "_sklearn_version": _json("1.9.1")})}
    _first_step(schema)["content"] = scaler


def operator_func_node(schema, entries, marker):
    """An OperatorFuncNode claiming the allowed module ``sklearn.pipeline`` that resolves to ``operator.call``
    of the file writer."""
    call = {"__class__": "call", "__module__": "sklearn.pipeline", "__loader__": "OperatorFuncNode",
            "attrs": _tuple(_file_writer(entries, marker))}
    _first_step(schema)["content"]["content"]["fitted_with"] = call
    _first_step(schema)["content"]["key_types"]["content"].append(
        {"__class__": "str", "__module__": "builtins", "__loader__": "TypeNode"})


class _OpenOnUnpickle:
    def __init__(self, marker):
        self.marker = str(marker)

    def __reduce__(self):
        return (open, (self.marker, "w"))


def _zip_of_zeros(path, names, size, first=None):
    """A zip whose entries ``names`` each inflate to ``size`` zero bytes (deflated once, stored as is in every
    entry), after the optional ``first`` entries (name -> bytes, stored)."""
    zeros = zlib.compressobj(9, zlib.DEFLATED, -15)
    chunk = bytes(1 << 20)
    crc, deflated = 0, []
    for _ in range(size >> 20):
        crc = zlib.crc32(chunk, crc)
        deflated.append(zeros.compress(chunk))
    deflated = b"".join(deflated) + zeros.flush()
    plain = [(n, d, zlib.crc32(d), len(d), len(d), 0) for n, d in (first or {}).items()]
    rows = plain + [(n, deflated, crc, len(deflated), size, 8) for n in names]
    local, central = bytearray(), bytearray()
    for name, data, crc32, csize, usize, method in rows:
        raw = name.encode()
        head = struct.pack("<HHHHHIII", 20, 0, method, 0, 0, crc32, csize, usize)
        central += b"PK\x01\x02" + struct.pack("<H", 20) + head + struct.pack("<HHHHHII", len(raw), 0, 0, 0, 0, 0,
                                                                                 len(local)) + raw
        local += b"PK\x03\x04" + head + struct.pack("<HH", len(raw), 0) + raw + data
    count, directory, tail = len(rows), len(central), b""
    if count > 0xFFFF:  # the entry count goes in the zip64 end records
        tail = (b"PK\x06\x06" + struct.pack("<QHHIIQQQQ", 44, 45, 45, 0, 0, count, count, directory, len(local))
                + b"PK\x06\x07" + struct.pack("<IQI", 0, len(local) + directory, 1))
        count = 0xFFFF
    end = tail + b"PK\x05\x06" + struct.pack("<HHHHIIH", 0, 0, count, count, directory, len(local), 0)
    path.write_bytes(bytes(local + central + end))
    return path


def _refused(path, *fragments):
    with pytest.raises(InputError) as info:
        load_model(path)
    message = str(info.value)
    assert str(path) in message
    for fragment in fragments:
        assert fragment in message, message
    return message


def _synthetic_windows():
    """180 windows of every class with 80 features: low-rank (so PCA keeps some) plus a class signal."""
    rng = np.random.default_rng(0)
    n_features = len(FeatureDefinition().columns())
    labels = np.arange(180) % len(CLASSES)
    X = rng.normal(size=(180, 6)) @ rng.normal(size=(6, n_features)) + 0.01 * rng.normal(size=(180, n_features))
    X[:, :len(CLASSES)] += 3.0 * np.eye(len(CLASSES))[labels]
    return X, np.array(CLASSES, dtype=object)[labels]


def test_valid_model_still_loads(model_file):
    model = load_model(model_file)
    assert model.classes == list(CLASSES)
    assert len(model.predict(np.zeros((3, len(FeatureDefinition().columns()))))) == 3


@pytest.mark.slow
@pytest.mark.filterwarnings("ignore::sklearn.exceptions.ConvergenceWarning")  # NN on synthetic windows
@pytest.mark.parametrize("selector", ["PCA", "FS", "MI"])
@pytest.mark.parametrize("classifier", ["RF", "NN", "SVM"])
def test_every_pednav_pipeline_passes_the_audit(tmp_path, selector, classifier):
    """The allow-list is what make_pipeline builds: each of the 9 fitted pipelines loads and predicts alike."""
    X, y = _synthetic_windows()
    pipeline = make_pipeline(selector, classifier, n_trees=3).fit(X, y)
    path = tmp_path / f"{selector}-{classifier}.skops"
    save_model(MotionModel(pipeline, FeatureDefinition(), list(CLASSES), dict.fromkeys(CLASSES, 1.5)), path)
    np.testing.assert_array_equal(load_model(path).predict(X[:30]), pipeline.predict(X[:30]))


def test_method_node_spoofing_an_allowed_type_is_refused_and_does_not_run(model_file, tmp_path):
    marker = tmp_path / "method_ran"
    bad = _craft(model_file, tmp_path / "method.skops", lambda s, e: spoofed_method_node(s, e, marker))
    _refused(bad, "MethodNode", "numpy.ndarray.tofile", "sklearn.pipeline.Pipeline")
    assert not marker.exists()


def test_operator_func_node_is_refused_and_does_not_run(model_file, tmp_path):
    marker = tmp_path / "operator_ran"
    bad = _craft(model_file, tmp_path / "operator.skops", lambda s, e: operator_func_node(s, e, marker))
    _refused(bad, "OperatorFuncNode", "operator.call")
    assert not marker.exists()


@pytest.mark.parametrize("loader, state, named", [
    ("FunctionNode", {"__class__": "system", "__module__": "os"}, "os.system"),
    ("TypeNode", {"__class__": "Popen", "__module__": "subprocess"}, "subprocess.Popen"),
    ("ObjectNode", {"__class__": "Popen", "__module__": "subprocess", "content": _dict({})}, "subprocess.Popen"),
    ("DefaultDictNode", {"__class__": "defaultdict", "__module__": "collections"}, "DefaultDictNode"),
    ("NoSuchNode", {"__class__": "Pipeline", "__module__": "sklearn.pipeline"}, "NoSuchNode"),
])
def test_nodes_off_the_allow_list_are_refused_by_type_and_name(model_file, tmp_path, loader, state, named):
    def edit(schema, entries):
        _first_step(schema)["content"]["content"]["extra"] = {**state, "__loader__": loader}
    bad = _craft(model_file, tmp_path / "off_list.skops", edit)
    _refused(bad, loader, named, "steps")


def test_object_state_that_is_not_a_dict_is_refused(model_file, tmp_path):
    """An allowed object whose state is another object (restoring it would call that object's ``keys``)."""
    def edit(schema, entries):
        step = _first_step(schema)
        step["content"] = {"__class__": "StandardScaler", "__module__": "sklearn.preprocessing._data",
                           "__loader__": "ObjectNode", "content": step["content"]}
    _refused(_craft(model_file, tmp_path / "nested.skops", edit), "state", "DictNode")


def test_pickle_renamed_skops_is_refused_and_does_not_run(tmp_path):
    marker = tmp_path / "pickle_ran"
    bad = tmp_path / "model.skops"
    bad.write_bytes(pickle.dumps(_OpenOnUnpickle(marker)))
    _refused(bad, "not a skops model file", "a Python pickle")
    assert not marker.exists()


def test_zip_bomb_is_refused_from_the_directory(model_file, tmp_path):
    """2.5 GiB of zeros in 40 entries of a 2.6 MB file, beside a valid model's own entries."""
    bomb = _zip_of_zeros(tmp_path / "bomb.skops", [f"pad{i}.npy" for i in range(40)], 64 << 20,
                         first=_entries(model_file))
    assert bomb.stat().st_size < 3 << 20
    _refused(bomb, "uncompressed", "limit")


def test_too_many_entries_is_refused(model_file, tmp_path):
    many = _zip_of_zeros(tmp_path / "many.skops", [f"e{i}" for i in range(100_001)], 0, first=_entries(model_file))
    _refused(many, "entries", "limit")


@pytest.mark.parametrize("header, named", [
    ({"format": "something-else", "version": 1}, "format something-else v1"),
    ({"format": "pednav-motion-model", "version": 99}, "format pednav-motion-model v99"),
    (None, "no header"),
])
def test_format_and_version_are_checked_before_anything_is_constructed(model_file, tmp_path, header, named):
    """The wrong header comes with the spoofed MethodNode: the header is refused and the payload never runs."""
    marker = tmp_path / "header_ran"

    def edit(schema, entries):
        spoofed_method_node(schema, entries, marker)
        if header is None:
            del schema["content"]["header"]
        else:
            schema["content"]["header"] = _json(json.dumps(header))
    _refused(_craft(model_file, tmp_path / "header.skops", edit), named)
    assert not marker.exists()


def test_truncated_or_damaged_files_give_input_errors_only(model_file, tmp_path):
    """40 truncations and 40 files with 1-3 random bytes changed (seeded): each is an InputError naming the file."""
    good = model_file.read_bytes()
    rng = np.random.default_rng(0)
    damaged = [good[:n] for n in rng.integers(0, len(good), 40)]
    for _ in range(40):
        data = np.frombuffer(good, dtype=np.uint8).copy()
        data[rng.integers(0, len(data), rng.integers(1, 4))] = rng.integers(0, 256)
        damaged.append(data.tobytes())
    bad = tmp_path / "damaged.skops"
    for data in damaged:
        bad.write_bytes(data)
        try:
            load_model(bad)
        except InputError as exc:
            assert str(bad) in str(exc)


def test_missing_array_file_and_other_protocol_are_refused(model_file, tmp_path):
    def missing(schema, entries):
        del entries[next(n for n in entries if n.endswith(".npy"))]
    _refused(_craft(model_file, tmp_path / "missing.skops", missing), ".npy", "not in the archive")

    def protocol(schema, entries):
        schema["protocol"] = 3
    _refused(_craft(model_file, tmp_path / "protocol.skops", protocol), "protocol 3")


# --- through Processing -----------------------------------------------------------------------------------------

def _poi_layer():
    from qgis.core import QgsFeature, QgsField, QgsGeometry, QgsPointXY, QgsVectorLayer
    from qgis.PyQt.QtCore import QVariant

    layer = QgsVectorLayer("Point?crs=EPSG:32630", "pois", "memory")
    layer.dataProvider().addAttributes([QgsField("poi_id", QVariant.String), QgsField("type", QVariant.String),
                                        QgsField("level", QVariant.String), QgsField("source", QVariant.String)])
    layer.updateFields()
    feature = QgsFeature(layer.fields())
    feature.setAttributes(["p0", "Co", None, "test"])
    feature.setGeometry(QgsGeometry.fromPointXY(QgsPointXY(*POI_XY)))
    layer.dataProvider().addFeatures([feature])
    return layer


@pytest.mark.parametrize("alg", ["detectpois", "evaluatemotionmodel", "replay"])
def test_processing_refuses_the_crafted_model_cleanly(run_alg, model_file, tmp_path, alg):
    from qgis.core import QgsProcessingException

    marker = tmp_path / f"{alg}_ran"
    bad = _craft(model_file, tmp_path / "crafted.skops", lambda s, e: spoofed_method_node(s, e, marker))
    trace = str(WALKS / "campus_tour_back" / "trace.json")
    params = {
        "detectpois": {"INPUT": trace, "MODEL": str(bad), "POIS": _poi_layer(), "OUTPUT_DETECTIONS": "memory:"},
        "evaluatemotionmodel": {"MODEL": str(bad), "INPUT": str(WALKS / "campus_tour_back"),
                                "OUTPUT_TABLE": "memory:", "OUTPUT_REPORT": str(tmp_path / "e.html")},
        "replay": {"TRACE": trace, "EDGES": f"{CAMPUS}|layername=edges", "PARTICLES": 50, "MODEL": str(bad),
                   "POIS": _poi_layer(), "OUTPUT_TRAJECTORY": "memory:", "OUTPUT_LINES": "memory:",
                   "OUTPUT_DETECTIONS": "memory:"},
    }[alg]
    with pytest.raises(QgsProcessingException, match="MethodNode.*numpy.ndarray.tofile"):
        run_alg(alg, params)
    assert not marker.exists()
    assert not (tmp_path / "e.html").exists()
