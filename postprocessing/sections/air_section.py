"""The air section: the air-jet module's metrics, its profiles, and a render of |U| on z = 0."""

from __future__ import annotations

import importlib
from pathlib import Path
from typing import Any

from casesetup import ParameterError

from postprocessing import figures, renders
from postprocessing.errors import CorruptInputError, MissingInputError, RunDirectoryError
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

# Axis stations [m] of the window means in metrics.json (the ladder's centreline metrics).
WINDOW_STATIONS = (0.4, 0.8)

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
    if _transient(run):
        _window_means(run, air, section, out)
    if run.options.renders:
        with air.open_fields(run.path, metrics.time) as fields:
            renders.render_air_plane(fields.mesh, metrics.time, out / "air_speed_z0.png")
        section.figures.append(
            ("air_speed_z0.png", f"|U| on the plane z = 0 at time {metrics.time}")
        )
    return section


def _transient(run: RunData) -> bool:
    """A time-accurate run (``cfd/mode transient``): only its times are physical times."""
    params = run.parameters
    return params is not None and params.has("cfd/mode") and params.word("cfd/mode") == "transient"


def _window_means(run: RunData, air: Any, section: Section, out: Path) -> None:
    """``air.window``: the exit-centre probe and the axis line averaged over the window."""
    window = run.window
    try:
        means = air.air_window_means(
            run.path, window.start, window.end, (-air.EXIT_OFFSET, 0.0, 0.0)
        )
    except (MissingInputError, CorruptInputError) as exc:
        section.notes.append(f"no window means of the air: {exc}")
        return
    data = means.to_dict()
    line = data.pop("centreline")
    section.metrics["window"] = {
        **window.to_dict(),
        "exitCentreVelocity": data["exit_centre_velocity"],
        "exitCentreVelocityStd": data["exit_centre_velocity_std"],
        "exitCentreMin": data["exit_centre_min"],
        "exitCentreMax": data["exit_centre_max"],
        "probeSamples": data["probe_samples"],
        "centrelineTimes": data["centreline_times"],
    }
    for x in WINDOW_STATIONS:
        section.metrics["window"][f"centrelineSpeed{x:g}"] = means.centreline_at(x)
    section.definitions.append(("air window means", definition(type(means))))
    label = f"mean over t = {window.start:g}-{window.end:g} s"
    section.rows.append(
        Row(
            f"exit centre velocity, {label}",
            _text(means.exit_centre_velocity),
            paper_text("air.exitCentreVelocity", "m/s"),
        )
    )
    section.rows.append(
        Row(
            "exit centre velocity, standard deviation in time",
            _text(means.exit_centre_velocity_std),
            "",
        )
    )
    for x in WINDOW_STATIONS:
        section.rows.append(
            Row(f"axis |U| at x = {x:g} m, {label}", _text(means.centreline_at(x)), "")
        )
    if line:
        write_csv(
            out / "air_centreline_window.csv",
            ["x_m", "speed_mean_m_s", "axial_velocity_mean_m_s", "speed_std_m_s"],
            line["x"],
            line["speed"],
            line["axialVelocity"],
            line["speedStd"],
        )
        section.tables.append("air_centreline_window.csv")


def _text(value: Any) -> str:
    return fmt(value) if isinstance(value, float) else str(value)
