"""Position observations fed to the filter between propagation and update
(POI resets, §V.3.5), and the protocol of the object that produces them."""

from dataclasses import dataclass
from typing import List, Protocol, Sequence


@dataclass(frozen=True)
class PositionObservation:
    """A position the walker is known to be at, at step ``step``.

    The filter re-initialises its particles on the graph within ``radius``
    metres of (x, y) (metric CRS of the graph), on ``level`` when it is
    finite (NaN: any level), keeping their step-scale and heading-offset
    statistics.  ``source`` says where it came from (e.g. ``"poi:Co:17"``)."""

    step: int
    x: float
    y: float
    radius: float
    level: float
    source: str


class Observer(Protocol):
    """Called by the filter at each step after propagation, before the update.

    ``estimate_xy`` is the propagated weighted mean position (metric), and
    ``level`` the propagated level estimate.  Returns the observations that
    apply at this step (usually none).

    ``keep_consistent``: whether a reset keeps the particles already within
    its radius in proportion to their weight (the observation's indicator
    likelihood) instead of re-drawing them all (see
    :meth:`~pednav.core.filter.graph_filter.GraphParticleFilter.reset_at`)."""

    keep_consistent: bool

    def observe(self, step_index: int, t: float, estimate_xy: Sequence[float],
                level: float) -> List[PositionObservation]:
        ...
