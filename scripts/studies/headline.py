"""The headline metrics of a run, read from its report (``report/metrics.json``).

These are the figures the fidelity ladder compares between levels (SPEC sections 6 and
8). Each is taken from the report, never recomputed here (docs/report.md defines them):

- ``air.exitCentreVelocity``: ``air.window.exitCentreVelocity``, the time mean of the
  exit-centre probe over the analysis window (``postprocessing.air.AirWindowMeans``);
  ``air.exit_centre_velocity`` (the last written time) for a report without it;
- ``air.centreline.0.4``, ``air.centreline.0.8``: the window mean of |U| on the axis at
  x = 0.4 and 0.8 m (``air.window.centrelineSpeed0.4``, ``...0.8``), else the last written
  time's, linear in x between the points of the report's ``air_centreline.csv``;
- ``particles.peakMeanSpeed.<d>mm``: ``particles.byClass[].peakMeanSpeedAlongX``, the
  headline speed of each size class;
- ``particles.diffusion.<small|large>.halfAngle`` and ``.halfAngleXY``: the 95 %
  half-angles, 3-D and projected on XY;
- ``rebound.ratio``: ``rebound.window.ratio``, R_W over the analysis window;
- ``collisions.nearWall.particleParticle`` and ``.particleSprayedWall``:
  ``collisions.window.nearWallRates``, events per second within d_w of the wall;
- ``deposit.mass``: ``deposit.window.depositedMass``, at the window's end.

Error scales: air velocities are compared in units of the reference's exit centre
velocity (as docs/air_verification.md does), so that a slow far-jet value does not turn a
small absolute difference into a large relative one; everything else relative to the
reference value.
"""

from __future__ import annotations

import csv
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

CENTRELINE_STATIONS = (0.4, 0.8)  # [m] from the nozzle exit
DIFFUSION_GROUPS = ("small", "large")
NEAR_WALL_KINDS = ("particleParticle", "particleSprayedWall")

# Error scales: "self" = |reference value|; "airExit" = reference exit centre velocity.
SCALE_SELF = "self"
SCALE_AIR_EXIT = "airExit"


@dataclass(frozen=True)
class Metric:
    """One headline metric: its key, label, unit, group (for plots) and error scale."""

    key: str
    label: str
    unit: str
    group: str
    scale: str


def metric_catalogue(diameters: list[float]) -> list[Metric]:
    """The headline metrics of a scene with these size classes [m], in table order."""
    out = [
        Metric("air.exitCentreVelocity", "air exit centre", "m/s", "air", SCALE_AIR_EXIT),
        *[
            Metric(f"air.centreline.{x:g}", f"air centreline {x:g} m", "m/s", "air", SCALE_AIR_EXIT)
            for x in CENTRELINE_STATIONS
        ],
        *[
            Metric(
                f"particles.peakMeanSpeed.{d * 1e3:g}mm",
                f"peak mean speed {d * 1e3:g} mm",
                "m/s",
                "speed",
                SCALE_SELF,
            )
            for d in diameters
        ],
    ]
    for group in DIFFUSION_GROUPS:
        out.append(
            Metric(
                f"particles.diffusion.{group}.halfAngle",
                f"diffusion half-angle {group}, 3-D",
                "rad",
                "angle",
                SCALE_SELF,
            )
        )
        out.append(
            Metric(
                f"particles.diffusion.{group}.halfAngleXY",
                f"diffusion half-angle {group}, XY",
                "rad",
                "angle",
                SCALE_SELF,
            )
        )
    out.append(Metric("rebound.ratio", "rebound ratio (window)", "1", "wall", SCALE_SELF))
    out += [
        Metric(
            f"collisions.nearWall.{kind}",
            f"near-wall {kind} rate",
            "1/s",
            "wall",
            SCALE_SELF,
        )
        for kind in NEAR_WALL_KINDS
    ]
    out.append(Metric("deposit.mass", "deposited mass (window end)", "kg", "wall", SCALE_SELF))
    return out


def _get(data: Any, *keys: str | int) -> Any:
    for key in keys:
        try:
            data = data[key]
        except (KeyError, IndexError, TypeError):
            return None
    return data


def _number(value: Any) -> float | None:
    if value is None or isinstance(value, bool):
        return None
    value = float(value)
    return value if np.isfinite(value) else None


def centreline_at(report_dir: Path, stations: tuple[float, ...]) -> dict[float, float | None]:
    """|U| on the axis at ``stations`` [m], linear in x, from ``air_centreline.csv``."""
    path = report_dir / "air_centreline.csv"
    if not path.is_file():
        return dict.fromkeys(stations)
    x, speed = [], []
    with path.open() as handle:
        for row in csv.DictReader(handle):
            if row.get("x_m") and row.get("speed_m_s"):
                x.append(float(row["x_m"]))
                speed.append(float(row["speed_m_s"]))
    xs, us = np.array(x), np.array(speed)
    out: dict[float, float | None] = {}
    for station in stations:
        inside = xs.size > 1 and xs.min() <= station <= xs.max()
        out[station] = float(np.interp(station, xs, us)) if inside else None
    return out


def size_classes(metrics: dict[str, Any]) -> list[float]:
    """The report's size classes [m] (empty without a particles section)."""
    return [float(d) for d in (_get(metrics, "particles", "sizeClasses") or [])]


def headline_values(metrics: dict[str, Any], report_dir: Path) -> dict[str, float | None]:
    """Every headline metric of one report (None where the report has no such figure)."""
    window = _get(metrics, "air", "window")
    exit_centre = _get(window, "exitCentreVelocity") if window else None
    if exit_centre is None:
        exit_centre = _get(metrics, "air", "exit_centre_velocity")
    values: dict[str, float | None] = {"air.exitCentreVelocity": _number(exit_centre)}
    has_air = "air" in (metrics.get("sections") or [])
    line = centreline_at(report_dir, CENTRELINE_STATIONS) if has_air else {}
    for x in CENTRELINE_STATIONS:
        mean = _number(_get(window, f"centrelineSpeed{x:g}")) if window else None
        values[f"air.centreline.{x:g}"] = mean if mean is not None else line.get(x)
    for entry in _get(metrics, "particles", "byClass") or []:
        d = float(entry["diameter"])
        values[f"particles.peakMeanSpeed.{d * 1e3:g}mm"] = _number(entry.get("peakMeanSpeedAlongX"))
    for group in DIFFUSION_GROUPS:
        for key in ("halfAngle", "halfAngleXY"):
            values[f"particles.diffusion.{group}.{key}"] = _number(
                _get(metrics, "particles", "diffusion", group, key)
            )
    values["rebound.ratio"] = _number(_get(metrics, "rebound", "window", "ratio"))
    for kind in NEAR_WALL_KINDS:
        values[f"collisions.nearWall.{kind}"] = _number(
            _get(metrics, "collisions", "window", "nearWallRates", kind)
        )
    values["deposit.mass"] = _number(_get(metrics, "deposit", "window", "depositedMass"))
    return values


def read_report(run_dir: Path) -> tuple[dict[str, Any], Path] | None:
    """A run's ``report/metrics.json`` and report directory, or None without a report."""
    report = run_dir / "report"
    path = report / "metrics.json"
    if not path.is_file():
        return None
    return json.loads(path.read_text()), report
