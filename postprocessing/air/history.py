"""The air jet over an analysis window: :class:`AirWindowMeans` defines each mean.

A two-way coupled jet is unsteady (the particles load it in bursts), so one written time
is one sample of a fluctuating field: between two quick-mesh runs that differ only in the
insertion seed, the exit centre speed at the last write differed by 2.9 % of U_exit. The
window means average what the run recorded while it ran: the exit-centre probe of
``air_probes`` (every CFD step) and the axis line of ``air_lines`` (every write time),
both function objects of ``cases/common/air/system/functionObjects``.
"""

from __future__ import annotations

import csv
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from postprocessing.air.fields import probe_history
from postprocessing.errors import CorruptInputError, MissingInputError
from postprocessing.jsonvalues import json_safe
from postprocessing.window import in_interval

LINES_DIR = "postProcessing/air_lines"
CENTRELINE_FILE = "centreline_U.csv"


@dataclass(frozen=True)
class AirWindowMeans:
    """The air jet averaged over the window [T0, T1].

    - start, end: T0 and T1 [s].
    - exit_centre_velocity: the time mean of |U| at the exit-centre probe (-1e-4 m, 0, 0),
      (1 / (t_N - t_1)) integral |U| dt over the probe's samples t_1..t_N in [T0, T1]
      (trapezoidal rule: every CFD step weighted by its length) [m/s]; None with fewer
      than two samples in the window.
    - exit_centre_velocity_std: the standard deviation in time of the same, weighted
      alike [m/s]: how much the jet fluctuates, not an error of the mean.
    - exit_centre_min, exit_centre_max: the extremes of the samples [m/s].
    - probe_samples: N, the probe samples in the window.
    - centreline_times: the write times in [T0, T1] whose axis line was averaged.
    - centreline: x [m] and the mean over those times of |U| (``speed``) and of U_x
      (``axialVelocity``) at the line's points, and the standard deviation of |U| over
      the times (``speedStd``) [m/s]; empty without a write time in the window.
    """

    start: float
    end: float
    exit_centre_velocity: float | None
    exit_centre_velocity_std: float | None
    exit_centre_min: float | None
    exit_centre_max: float | None
    probe_samples: int
    centreline_times: list[str]
    centreline: dict[str, list[float]] = field(repr=False)

    def to_dict(self) -> dict[str, Any]:
        """Plain JSON-ready dictionary (NaN as None)."""
        return json_safe(asdict(self))

    def centreline_at(self, x: float) -> float | None:
        """Mean |U| on the axis at ``x`` [m], linear between the line's points."""
        xs = np.asarray(self.centreline.get("x", []), dtype=float)
        speed = np.asarray(self.centreline.get("speed", []), dtype=float)
        if xs.size < 2 or not xs.min() <= x <= xs.max():
            return None
        return float(np.interp(x, xs, speed))


def _exit_probe(
    case_dir: Path, locations: np.ndarray, exit_point: tuple[float, float, float]
) -> int:
    distance = np.linalg.norm(locations - np.asarray(exit_point), axis=1)
    index = int(np.argmin(distance))
    if distance[index] > 1e-9:
        raise MissingInputError(
            case_dir / "postProcessing/air_probes",
            f"no probe at the exit centre {exit_point}; probes at {locations.tolist()}",
        )
    return index


def exit_probe_mean(
    case_dir: str | Path, start: float, end: float, exit_point: tuple[float, float, float]
) -> tuple[float | None, float | None, float | None, float | None, int]:
    """Time mean, weighted standard deviation, min and max of |U| at the exit-centre
    probe over [start, end], and the number of samples (see :class:`AirWindowMeans`).

    A restarted run's probe file supersedes what earlier ones recorded after its start
    (`postprocessing.air.probe_history`).
    """
    case_dir = Path(case_dir)
    times, locations, velocity = probe_history(case_dir)
    index = _exit_probe(case_dir, locations, exit_point)
    speed = np.linalg.norm(velocity[:, index, :], axis=1)
    inside = in_interval(times, start, end) & np.isfinite(speed)
    t, u = times[inside], speed[inside]
    if t.size < 2 or t[-1] <= t[0]:
        return None, None, None, None, int(t.size)
    span = t[-1] - t[0]
    mean = float(np.trapezoid(u, t) / span)
    variance = float(np.trapezoid((u - mean) ** 2, t) / span)
    return mean, math.sqrt(max(variance, 0.0)), float(u.min()), float(u.max()), int(t.size)


def _read_line(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """x and U (N x 3) of an ``air_lines`` CSV file (columns x, U_0, U_1, U_2)."""
    with path.open() as handle:
        rows = list(csv.DictReader(handle))
    try:
        x = np.array([float(r["x"]) for r in rows])
        u = np.array([[float(r[f"U_{i}"]) for i in range(3)] for r in rows])
    except (KeyError, ValueError) as exc:
        raise CorruptInputError(path, f"not an x,U_0,U_1,U_2 line sample ({exc})") from exc
    if x.size < 2:
        raise CorruptInputError(path, f"{x.size} points; a line needs at least 2")
    return x, u


def centreline_mean(
    case_dir: str | Path, start: float, end: float
) -> tuple[list[str], dict[str, list[float]]]:
    """The axis line of ``air_lines`` averaged over its write times in [start, end].

    Returns the times used and ``{"x", "speed", "axialVelocity", "speedStd"}`` (see
    :class:`AirWindowMeans`); no times and an empty dict without a line in the window.
    """
    root = Path(case_dir) / LINES_DIR
    entries = []
    if root.is_dir():
        for directory in root.iterdir():
            try:
                t = float(directory.name)
            except ValueError:
                continue
            if (directory / CENTRELINE_FILE).is_file():
                entries.append((t, directory))
    entries.sort(key=lambda e: e[0])
    inside = in_interval([t for t, _ in entries], start, end)
    chosen = [d for (_, d), keep in zip(entries, inside, strict=True) if keep]
    if not chosen:
        return [], {}
    x0, _ = _read_line(chosen[0] / CENTRELINE_FILE)
    speeds, axial = [], []
    for directory in chosen:
        x, u = _read_line(directory / CENTRELINE_FILE)
        if x.shape != x0.shape or not np.allclose(x, x0, rtol=0, atol=1e-9):
            raise CorruptInputError(
                directory / CENTRELINE_FILE, f"its points differ from those of {chosen[0].name}"
            )
        speeds.append(np.linalg.norm(u, axis=1))
        axial.append(u[:, 0])
    speed = np.array(speeds)
    return [d.name for d in chosen], {
        "x": x0.tolist(),
        "speed": speed.mean(axis=0).tolist(),
        "axialVelocity": np.array(axial).mean(axis=0).tolist(),
        "speedStd": speed.std(axis=0).tolist(),
    }


def air_window_means(
    case_dir: str | Path, start: float, end: float, exit_point: tuple[float, float, float]
) -> AirWindowMeans:
    """:class:`AirWindowMeans` of a run over [start, end].

    Raises
    ------
    MissingInputError
        The run wrote no probe output, or none at ``exit_point``.
    CorruptInputError
        A line sample cannot be read.
    """
    mean, std, low, high, samples = exit_probe_mean(case_dir, start, end, exit_point)
    times, line = centreline_mean(case_dir, start, end)
    return AirWindowMeans(
        start=start,
        end=end,
        exit_centre_velocity=mean,
        exit_centre_velocity_std=std,
        exit_centre_min=low,
        exit_centre_max=high,
        probe_samples=samples,
        centreline_times=times,
        centreline=line,
    )
