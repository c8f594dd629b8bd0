"""What a trace format declares: its name, how it is recognised (``sniff`` on the first 8 kB of a file,
``sniff_folder`` on a folder) and how it is read (``read(path, skip_bad_lines=False, **options)`` →
:class:`~pednav.core.traces.model.Trace`).  Each reader module ends with one ``FORMAT = TraceFormat(...)``;
:mod:`pednav.core.traces` lists them once, in the order they are sniffed (docs/architecture.md: how to add
a trace format)."""

from dataclasses import dataclass
from typing import Callable, Optional


@dataclass(frozen=True)
class TraceFormat:
    """One trace format."""

    name: str  # the ``format=`` of load_trace
    read: Callable  # read(path, skip_bad_lines=False, **options) -> Trace
    expected: str  # what it is, for the error of an unknown file ("an IPIN logfile")
    sniff: Optional[Callable] = None  # sniff(head text) -> bool: a file of this format
    sniff_folder: Optional[Callable] = None  # sniff_folder(path) -> bool: a folder of this format
    member: Optional[Callable] = None  # member(file path) -> bool: one of the files such a folder holds
    expected_folder: str = ""  # what such a folder holds, for the error of an unknown folder
    options: tuple = ()  # the reader's keyword options besides skip_bad_lines (open_trace passes those it has)
    last: bool = False  # a loose sniff: tried only when no other format and no trace folder claims the file


def one_of(texts):
    """'a, b or c'."""
    texts = list(texts)
    return texts[0] if len(texts) == 1 else f"{', '.join(texts[:-1])} or {texts[-1]}"
