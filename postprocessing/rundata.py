"""A run directory: what outputs it has (docs/formats.md), read once and on demand."""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np
from casesetup import CaseParameters, ParameterError, load_parameters

from postprocessing.errors import RunDirectoryError
from postprocessing.events import EventStream, find_event_files, read_events
from postprocessing.particles import (
    FreeJet,
    JetPopulation,
    SteadyJet,
    first_flight,
    time_to_steady_jet,
)
from postprocessing.rebound import (
    ArrivalsRebounds,
    from_events,
)
from postprocessing.runinfo import RunInfo, run_info
from postprocessing.scene import RunScene, run_scene
from postprocessing.snapshots import ParticleSnapshot, find_snapshots, read_snapshots
from postprocessing.window import AnalysisWindow, check_window, resolve_window

_TIME_NAME = re.compile(r"^[0-9.eE+-]+$")

# Bins of the "over time" curves when caseParameters has no run/writeInterval.
DEFAULT_TIME_BINS = 20
MAX_TIME_BINS = 200


@dataclass(frozen=True)
class ReportOptions:
    """Choices of the report that are not properties of the run.

    Attributes
    ----------
    near_wall_distance : float, default: 0.1
        d_w [m]: the near-wall zone of collision counts, and where the free jet ends
        (seed 001 Figs. 11 and 14 use 0.1 m).
    x_bin_width : float, default: 0.1
        Bin width along x of the speed profiles [m].
    centroid_bin_width : float, default: 0.05
        Bin width along x of the jet centroid line [m].
    render_times : tuple of float or None
        Times of the particle renders (nearest snapshot); None: three snapshots spread
        over the run, the last included.
    renders : bool, default: True
        Make the pyvista renders (the slowest part of a small report).
    progress : bool, default: True
        Progress bars on a terminal.
    window : (float, float) or None
        The analysis window [T0, T1] of the steady metrics [s] (`postprocessing.window`);
        None: the steady part the report detects.
    fidelity : Path or None
        A study result ``fidelity.json`` (``python -m studies``) for the fidelity
        section; None: ``RUN_DIR/studies/*/fidelity.json`` if there is one.
    """

    near_wall_distance: float = 0.1
    x_bin_width: float = 0.1
    centroid_bin_width: float = 0.05
    render_times: tuple[float, ...] | None = None
    renders: bool = True
    progress: bool = True
    window: tuple[float, float] | None = None
    fidelity: Path | None = None


class RunData:
    """The outputs of one run directory; snapshots and events are read when first used.

    Parameters
    ----------
    path : str or Path
        The run (case) directory.
    options : ReportOptions

    Raises
    ------
    RunDirectoryError
        ``path`` is not a directory, or has no caseParameters, no OpenFOAM time
        directory, no DEM output and no log.
    """

    def __init__(self, path: str | Path, options: ReportOptions) -> None:
        self.path = Path(path).resolve()
        self.options = options
        if not self.path.is_dir():
            raise RunDirectoryError(self.path, "no such directory")
        self.parameters: CaseParameters | None = None
        self.parameter_problem: str | None = None
        try:
            self.parameters = load_parameters(self.path)
        except FileNotFoundError:
            self.parameter_problem = f"no caseParameters file in {self.path}"
        except ParameterError as exc:
            self.parameter_problem = str(exc)
        self.scene: RunScene | None = None
        self.scene_problem: str | None = self.parameter_problem
        if self.parameters is not None:
            try:
                self.scene = run_scene(self.parameters)
            except ParameterError as exc:
                self.scene_problem = str(exc)
        self.snapshot_paths, self.incomplete_snapshots = find_snapshots(self.path / "DEM" / "post")
        self.event_paths = find_event_files(self.path / "DEM" / "post" / "events")
        self.time_names = self._time_names()
        self.info: RunInfo = run_info(self.path)
        if not (
            self.parameters is not None
            or self.time_names
            or self.snapshot_paths
            or self.event_paths
            or self.info.logs
        ):
            raise RunDirectoryError(
                self.path,
                "not a run directory: no caseParameters, no OpenFOAM time directory, "
                "no DEM/post output and no log.* file",
            )

    def _time_names(self) -> list[str]:
        """OpenFOAM time directories (reconstructed, else of processor0), in time order."""
        names = []
        for root in (self.path, self.path / "processor0"):
            if root.is_dir():
                names = [
                    p.name
                    for p in root.iterdir()
                    if p.is_dir() and _TIME_NAME.match(p.name) and _is_number(p.name)
                ]
            if len(names) > 1:
                break
        return sorted(names, key=float)

    @cached_property
    def snapshots(self) -> list[ParticleSnapshot]:
        """All complete particle snapshots, in step order."""
        return read_snapshots(self.snapshot_paths, progress=self.options.progress)

    @cached_property
    def events(self) -> EventStream | None:
        """The merged event stream, or None when the run wrote no event file."""
        if not self.event_paths:
            return None
        return read_events(
            self.event_paths, progress=self.options.progress, end_time=self.run_end_time
        )

    @cached_property
    def run_end_time(self) -> float | None:
        """The end time the run was set up for (``run/endTime``, else ``cfd/endTime``) [s]."""
        for name in ("run/endTime", "cfd/endTime"):
            if self.parameters is not None and self.parameters.has(name):
                try:
                    return self.parameters.scalar(name, gt=0)
                except ParameterError:
                    return None
        return None

    @cached_property
    def arrivals(self) -> ArrivalsRebounds | None:
        """Arrivals and rebounds, from the DEM's events (kinds 7, 8 and 10)."""
        if self.events is None or self.scene is None:
            return None
        return from_events(self.events)

    @cached_property
    def end_time(self) -> float:
        """Latest simulated time of the particle outputs (snapshots, events) [s]."""
        times = [0.0]
        if self.snapshot_paths:
            times.append(self.snapshots[-1].time)
        if self.events is not None and self.events.records.size:
            times.append(float(self.events.records["time"].max()))
        return max(times)

    @cached_property
    def jet(self) -> JetPopulation | None:
        """The jet: `FirstFlight` from the events, else `FreeJet`; None without a scene."""
        if self.scene is None:
            return None
        d_w = self.options.near_wall_distance
        flight = None
        if self.events is not None:
            flight = first_flight(self.events, self.scene.geometry, d_w)
        return flight or FreeJet(self.scene.geometry, d_w)

    @cached_property
    def steady_jet(self) -> SteadyJet | None:
        """The steady-jet signals and t_s; None without snapshots or scene."""
        if self.jet is None or not self.snapshot_paths:
            return None
        return time_to_steady_jet(self.snapshots, self.jet)

    @cached_property
    def window(self) -> AnalysisWindow:
        """The analysis window: ``options.window`` (checked), else the steady jet, else all.

        Raises
        ------
        WindowError
            The requested window does not fit the run (`postprocessing.window.check_window`).
        """
        if self.options.window is not None:
            check_window(self.options.window, self.end_time, self.path)
        steady = self.steady_jet
        return resolve_window(
            self.options.window, None if steady is None else steady.time, self.end_time
        )

    @cached_property
    def time_edges(self) -> np.ndarray:
        """Bins of the "over time" curves: width run/writeInterval, else end / 20 [s]."""
        end = self.end_time
        width = None
        if self.parameters is not None and self.parameters.has("run/writeInterval"):
            width = self.parameters.scalar("run/writeInterval", gt=0)
        if end <= 0:
            return np.array([0.0, 1.0])
        if width is None or end / width > MAX_TIME_BINS:
            width = end / DEFAULT_TIME_BINS
        n = max(1, int(np.ceil(end / width - 1e-9)))
        return width * np.arange(n + 1)


def _is_number(name: str) -> bool:
    try:
        float(name)
    except ValueError:
        return False
    return True
