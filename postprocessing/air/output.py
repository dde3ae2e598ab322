"""Writing the air metrics: CSV and JSON under ``CASE/postProcessing/air/<time>/``, and
the one-screen summary.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import TYPE_CHECKING

from postprocessing.air.metrics import AirMetrics
from postprocessing.atomic import write_atomically

if TYPE_CHECKING:
    pass

OUTPUT_DIR = "postProcessing/air"


def csv_text(columns: dict[str, list[float]]) -> str:
    """Columns of equal length as CSV text with a header line; NaN as an empty field."""
    names = list(columns)
    rows = zip(*(columns[n] for n in names), strict=True)
    lines = [",".join(names)]
    lines += [",".join("" if not math.isfinite(v) else f"{v:.10g}" for v in row) for row in rows]
    return "\n".join(lines) + "\n"


def write_air_metrics(metrics: AirMetrics, directory: str | Path | None = None) -> list[Path]:
    """Write ``airMetrics.json``, ``centreline.csv`` and ``exitProfile.csv``.

    The default directory is ``CASE/postProcessing/air/<time>/``. Each file is written
    atomically (:mod:`postprocessing.atomic`).
    """
    out = Path(directory) if directory else Path(metrics.case) / OUTPUT_DIR / metrics.time
    files = {
        out / "airMetrics.json": json.dumps(metrics.to_dict(), indent=2, allow_nan=False) + "\n",
        out / "centreline.csv": csv_text(
            {
                "x [m]": metrics.centreline["x"],
                "|U| [m/s]": metrics.centreline["speed"],
                "Ux [m/s]": metrics.centreline["axialVelocity"],
                "p [Pa]": metrics.centreline["staticPressure"],
            }
        ),
        out / "exitProfile.csv": csv_text(
            {
                "r [m]": metrics.exit_profile["r"],
                "|U| along y [m/s]": metrics.exit_profile["speedAlongY"],
                "Ux along y [m/s]": metrics.exit_profile["axialVelocityAlongY"],
                "|U| along z [m/s]": metrics.exit_profile["speedAlongZ"],
                "Ux along z [m/s]": metrics.exit_profile["axialVelocityAlongZ"],
            }
        ),
    }
    for path, text in files.items():
        write_atomically(path, text)
    return list(files)


def summary(metrics: AirMetrics) -> str:
    """A few lines for a terminal or a log."""

    def fmt(value: float | None, unit: str = "", digits: int = 4) -> str:
        return "n/a" if value is None else f"{value:.{digits}g} {unit}".strip()

    total_in = metrics.inlet_mass_flow + metrics.entrained_mass_flow
    return "\n".join(
        [
            f"air metrics of {metrics.case} at time {metrics.time} ({metrics.scene} scene)",
            f"  exit centre velocity      {fmt(metrics.exit_centre_velocity, 'm/s')}",
            f"  exit mean velocity        {fmt(metrics.exit_mean_velocity, 'm/s')}",
            f"  inlet mean velocity       {fmt(metrics.inlet_mean_velocity, 'm/s')}",
            f"  near-wall axis velocity   {fmt(metrics.near_wall_axis_velocity, 'm/s')}",
            f"  near-wall max velocity    {fmt(metrics.near_wall_max_velocity, 'm/s')}",
            f"  max Mach number           {fmt(metrics.max_mach)}",
            f"  symmetry error (z=0, max) {fmt(metrics.plane_symmetry_error)}",
            f"  symmetry error (axial)    {fmt(metrics.axial_symmetry_error)}",
            f"  mass flow in / out        {fmt(total_in, 'kg/s')}"
            f" / {fmt(metrics.outflow_mass_flow, 'kg/s')}",
            f"  air storage rate          {fmt(metrics.air_storage_rate, 'kg/s')}",
            f"  mass imbalance            {fmt(metrics.mass_imbalance)}",
        ]
    )
