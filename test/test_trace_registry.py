"""The trace readers as a registry: every reader module declares one TraceFormat, and a format added to
``READERS`` is detected and read with no other edit."""

import pkgutil

import numpy as np
import pytest

import pednav.core.traces as traces
from pednav.core.errors import InputError
from pednav.core.traces.model import SensorSeries, Trace
from pednav.core.traces.registry import TraceFormat


def test_every_reader_module_declares_its_format():
    modules = {m.name for m in pkgutil.iter_modules(traces.__path__)} - {"common", "model", "registry", "summary"}
    declared = {name for name in modules if isinstance(getattr(__import__(f"pednav.core.traces.{name}",
                                                                         fromlist=["FORMAT"]), "FORMAT", None),
                                                           TraceFormat)}
    assert declared == modules
    assert traces.FORMATS == ("pednav", "gpx", "ipin", "msilc", "oxford", "hcu", "table")


def _read_fake(path, skip_bad_lines=False, gain=1.0):
    t = np.arange(3.0)
    return Trace(name=path.stem, source=str(path), acc=SensorSeries(t, gain * np.ones((3, 3)), "m/s²"))


FAKE = TraceFormat("fake", _read_fake, "a fake trace", sniff=lambda head: head.startswith("#fake"),
                   options=("gain",))


def test_a_new_format_is_one_declaration(tmp_path, monkeypatch):
    monkeypatch.setattr(traces, "READERS", (*traces.READERS, FAKE))
    path = tmp_path / "walk.txt"
    path.write_text("#fake\n1 2 3\n")
    assert traces.detect_format(path) == "fake"
    assert traces.load_trace(path, gain=2.0).acc.values[0, 0] == 2.0
    with pytest.raises(InputError, match="option not understood by the fake reader"):
        traces.load_trace(path, floor=3)
    other = tmp_path / "other.txt"
    other.write_text("nothing known\n")
    with pytest.raises(InputError, match="expected .*a fake trace"):
        traces.detect_format(other)
