"""The air section: the air-jet module's metrics, its profiles, and a render of |U| on z = 0."""

from __future__ import annotations

import importlib
from pathlib import Path
from typing import Any

from casesetup import ParameterError

from postprocessing import figures, renders
from postprocessing.errors import RunDirectoryError
from postprocessing.rundata import RunData
from postprocessing.sections.common import (
    Row,
    Section,
    SkipSection,
    definition,
    fmt,
    paper_text,
    write_csv,
)

# AirMetrics fields shown with a paper value beside them (SPEC section 6).
_PAPER_KEYS = {
    "exit_centre_velocity": "air.exitCentreVelocity",
    "near_wall_axis_velocity": "air.velocityAtWall",
}


def air_section(run: RunData, out: Path) -> Section:
    """Air metrics of `postprocessing.air` (the air-jet module), its profiles, a render."""
    try:
        air = importlib.import_module("postprocessing.air")
    except ImportError as exc:
        raise SkipSection(f"the air module postprocessing.air is not available ({exc})") from exc
    if not air.solution_times(run.path):
        raise SkipSection(f"no OpenFOAM solution: no time directory after 0 with U in {run.path}")
    if "inlet" not in air.patch_names(run.path):
        raise SkipSection(
            f"the mesh of {run.path} has no inlet patch: the air metrics (exit, inlet and "
            "entrained flows, near-wall zone) are those of the nozzle scenes"
        )
    try:
        metrics = air.air_metrics(run.path)
    except (ParameterError, RunDirectoryError, FileNotFoundError) as exc:
        raise SkipSection(f"air metrics not computable: {exc}") from exc
    data = metrics.to_dict()
    centreline = data.pop("centreline")
    profile = data.pop("exit_profile")
    section = Section("air", "Air jet")
    section.metrics = data
    section.definitions = [("air metrics", definition(type(metrics)))]
    for key, value in data.items():
        if isinstance(value, (list, dict)):
            continue
        ref = _PAPER_KEYS.get(key)
        section.rows.append(Row(key, _text(value), paper_text(ref, "m/s") if ref else ""))

    write_csv(
        out / "air_centreline.csv",
        ["x_m", "speed_m_s", "axial_velocity_m_s", "static_pressure_Pa"],
        centreline["x"],
        centreline["speed"],
        centreline["axialVelocity"],
        centreline["staticPressure"],
    )
    write_csv(out / "air_exit_profile.csv", [f"{k}" for k in profile], *profile.values())
    section.tables += ["air_centreline.csv", "air_exit_profile.csv"]
    # the scene air_metrics read: its sprayed wall (None for the free jet)
    scene = air.air_scene(run.parameters).wall if run.parameters is not None else None
    wall = scene.wall_distance if scene is not None else None
    figures.centreline(
        centreline["x"],
        centreline["speed"],
        centreline["staticPressure"],
        wall,
        out / "air_centreline.png",
    )
    figures.exit_profile(profile, out / "air_exit_profile.png")
    section.figures += [
        ("air_centreline.png", "Air speed and static pressure on the axis"),
        ("air_exit_profile.png", "Air speed across the nozzle exit"),
    ]
    if run.options.renders:
        with air.open_fields(run.path, metrics.time) as fields:
            renders.render_air_plane(fields.mesh, metrics.time, out / "air_speed_z0.png")
        section.figures.append(
            ("air_speed_z0.png", f"|U| on the plane z = 0 at time {metrics.time}")
        )
    return section


def _text(value: Any) -> str:
    return fmt(value) if isinstance(value, float) else str(value)
