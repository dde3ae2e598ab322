"""The report's analysis window [T0, T1]: the span of time its steady metrics are taken over.

``python -m postprocessing report RUN --window T0 T1`` chooses it; by default it is the
steady part of the run, from the time to steady jet t_s (`particles.time_to_steady_jet`)
to the last output, or the whole run when the jet never became steady. Every section
states the window it used (``metrics.json``: ``<section>.window``).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from postprocessing.errors import WindowError

if TYPE_CHECKING:
    from postprocessing.events import EventStream
    from postprocessing.rebound import ArrivalsRebounds
    from postprocessing.snapshots import ParticleSnapshot

# Times within this relative distance of a window bound count as on it (snapshot and
# event times are written with ~9 significant digits).
TIME_TOLERANCE = 1e-9

SOURCES = {
    "option": "chosen with --window",
    "steadyJet": "the steady jet, from the time to steady jet to the last output",
    "wholeRun": "the whole run (the jet never became steady by the criterion)",
}


def in_interval(times: ArrayLike, start: float, end: float) -> NDArray[np.bool_]:
    """Which of ``times`` lie in [start, end], a bound within `TIME_TOLERANCE` (relative
    to max(|end|, 1 s)) counting as on it."""
    t = np.asarray(times, dtype=np.float64)
    slack = TIME_TOLERANCE * max(abs(end), 1.0)
    return (t >= start - slack) & (t <= end + slack)


@dataclass(frozen=True)
class AnalysisWindow:
    """The closed time interval [start, end] of the window metrics.

    Attributes
    ----------
    start, end : float
        T0 and T1 [s].
    source : str
        ``option`` (``--window``), ``steadyJet`` ([t_s, last output]) or ``wholeRun``
        ([0, last output], no steady jet).
    """

    start: float
    end: float
    source: str

    @property
    def duration(self) -> float:
        """T1 - T0 [s]."""
        return self.end - self.start

    def contains(self, times: ArrayLike) -> NDArray[np.bool_]:
        """Which of ``times`` lie in [T0, T1] (within `TIME_TOLERANCE`)."""
        return in_interval(times, self.start, self.end)

    def snapshots(self, snapshots: Sequence[ParticleSnapshot]) -> list[ParticleSnapshot]:
        """The snapshots whose time lies in the window."""
        inside = self.contains([s.time for s in snapshots])
        return [s for s, keep in zip(snapshots, inside, strict=True) if keep]

    def events(self, stream: EventStream) -> EventStream:
        """The events whose ``time`` (onset, for contacts) lies in the window."""
        keep = self.contains(stream.records["time"])
        return dataclasses.replace(stream, records=stream.records[keep])

    def arrivals(self, record: ArrivalsRebounds) -> ArrivalsRebounds:
        """Arrivals with arrival time, and rebounds with rebound time, in the window."""
        a = self.contains(record.arrived_time)
        r = self.contains(record.rebounded_time)
        return dataclasses.replace(
            record,
            arrived_id=record.arrived_id[a],
            arrived_time=record.arrived_time[a],
            arrived_diameter=record.arrived_diameter[a],
            arrived_y=record.arrived_y[a],
            rebounded_id=record.rebounded_id[r],
            rebounded_time=record.rebounded_time[r],
            rebounded_diameter=record.rebounded_diameter[r],
        )

    def describe(self) -> str:
        """One line for the HTML page."""
        return f"t = {self.start:g}-{self.end:g} s: {SOURCES[self.source]}"

    def to_dict(self) -> dict[str, float | str]:
        """The ``window`` entry of ``metrics.json``."""
        return {"start": self.start, "end": self.end, "source": self.source}


def check_window(requested: tuple[float, float], end_time: float, run_dir: Path) -> None:
    """Refuse a ``--window T0 T1`` that the run cannot fill, before any metric is computed.

    Raises
    ------
    WindowError
        T0 < 0, T1 <= T0, or T1 after the run's last particle output (end_time).
    """
    start, end = requested
    if not (np.isfinite(start) and np.isfinite(end)):
        raise WindowError(run_dir, f"--window {start:g} {end:g}: bounds must be finite")
    if start < 0.0:
        raise WindowError(run_dir, f"--window start T0 = {start:g} s must be >= 0")
    if end <= start:
        raise WindowError(run_dir, f"--window end T1 = {end:g} s must be > T0 = {start:g} s")
    if end > end_time * (1.0 + TIME_TOLERANCE):
        raise WindowError(
            run_dir,
            f"--window end T1 = {end:g} s is after the run's last output at {end_time:g} s",
        )


def resolve_window(
    requested: tuple[float, float] | None,
    steady_time: float | None,
    end_time: float,
) -> AnalysisWindow:
    """The window of a report: the requested one, else the steady jet, else the whole run.

    Parameters
    ----------
    requested : (float, float) or None
        ``--window T0 T1`` (checked by `check_window`).
    steady_time : float or None
        The time to steady jet t_s, None when the jet never became steady.
    end_time : float
        The run's last output time [s].

    Returns
    -------
    AnalysisWindow
    """
    if requested is not None:
        return AnalysisWindow(float(requested[0]), float(requested[1]), "option")
    if steady_time is not None:
        return AnalysisWindow(float(steady_time), float(end_time), "steadyJet")
    return AnalysisWindow(0.0, float(end_time), "wholeRun")
