"""Progress reporting and cancellation for long core computations.

Core functions take ``progress``: a callable ``progress(fraction, message=None)``
with fraction in [0, 1], which raises :class:`~pednav.core.errors.CancelledError`
when the user cancelled.  :func:`sub_progress` maps a part of the work onto a
sub-range.
"""


def no_progress(fraction, message=None):
    """The default: report nothing, never cancel."""


def sub_progress(progress, start, end):
    """A progress callable covering [start, end] of ``progress``."""
    progress = progress or no_progress

    def report(fraction, message=None):
        progress(start + (end - start) * min(max(fraction, 0.0), 1.0), message)

    return report
