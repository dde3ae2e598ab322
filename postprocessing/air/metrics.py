"""The air-jet metrics of one written time: :class:`AirMetrics` defines each."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from casesetup import load_parameters

from postprocessing.air.fields import FoamFields, open_fields
from postprocessing.air.flows import (
    PatchFlow,
    air_storage_rate,
    fluid_fraction_field,
    patch_flows,
)
from postprocessing.air.scene import AirScene, air_scene
from postprocessing.errors import CorruptInputError, MissingInputError, RunDirectoryError
from postprocessing.jsonvalues import json_safe

if TYPE_CHECKING:
    pass

NEAR_WALL_DISTANCE = 0.1  # [m] the near-wall zone of SPEC section 6 (seed 001 Fig. 11)
EXIT_OFFSET = 1e-4  # [m] exit samples lie this far upstream of the exit plane
SYMMETRY_STATIONS = 20
SYMMETRY_RADII = 10
JET_SAMPLE_SLOPE = 0.2  # symmetry radii reach D3/2 + 0.2 x: about twice the half-width
CENTRELINE_POINTS = 401
PROFILE_POINTS = 81


@dataclass(frozen=True)
class AirMetrics:
    """Air-jet metrics of one written time of a run.

    Coordinates: x along the nozzle axis (exit plane x = 0, nozzle inlet x = x_in,
    sprayed wall x = L_w), r the distance from the axis; U the air velocity, |U| its
    magnitude (speed), u = U_x its axial component. Point values are interpolated
    linearly from the cell-to-point field of VTK's OpenFOAM reader.

    - exit_centre_velocity: |U| at (-1e-4 m, 0, 0), just inside the exit plane [m/s].
    - exit_mean_velocity: inlet air volume flow / (pi D3^2 / 4) [m/s].
    - inlet_mean_velocity: inlet air volume flow / inlet patch area [m/s]: the mean
      superficial velocity alpha U at the inlet (U itself for the air alone).
    - near_wall_axis_velocity: |U| on the axis at x = L_w - d_w, where the jet enters
      the near-wall zone of depth d_w (default 0.1 m) [m/s]; None without a sprayed wall.
    - near_wall_max_velocity: the largest cell |U| with L_w - d_w <= x [m/s]; None
      without a sprayed wall.
    - max_velocity, max_velocity_location: the largest cell |U| and its cell centre.
    - max_mach: max_velocity / air/speedOfSound (the incompressible model's density
      error is about max_mach^2 / 2).
    - plane_symmetry_error: max over the symmetry stations of |U|(x, y=+r, z=0) -
      |U|(x, y=-r, z=0), absolute, divided by exit_centre_velocity: mirror symmetry in
      the plane z = 0 (seed 001 Fig. 5). plane_symmetry_rms: the same, root mean square.
    - axial_symmetry_error: max over the stations of (max - min) of |U| over the four
      directions +y, -y, +z, -z at the same (x, r), divided by exit_centre_velocity.
      Symmetry stations: 20 values of x evenly spaced over [x_in + 0.01, x_end - 0.01]
      (x_end = L_w, or the free-jet length), at each 10 radii r = (j/10) R(x), j = 1..10,
      R = 0.9 times the passage radius inside the nozzle and D3/2 + 0.2 x in the jet
      (about twice the jet half-width), capped at 0.9 times the domain's lateral extent.
      Pairs with a point outside the mesh are skipped. None on a wedge (axisymmetric)
      mesh, which is symmetric by construction.
    - inlet_mass_flow: air entering through ``inlet``; entrained_mass_flow: entering
      through every other patch (``atmosphere``); outflow_mass_flow: leaving through all
      patches [kg/s]; each the sum of rho alpha_f phi_f over the faces (:class:`PatchFlow`;
      fluid_fraction names the field of alpha_f, None for alpha = 1).
    - air_storage_rate: rho d/dt of the air volume in the domain, integral(alpha dV)
      (:func:`air_storage_rate`; None for the air alone, where it is 0) [kg/s]: in a
      two-way coupled run the particles entering the domain displace air.
    - mass_imbalance: (in - out - air_storage_rate) / in, in = inlet + entrained [1].
    - centreline: x, |U|, u and the static gauge pressure [Pa] (rho p_k of an incompressible
      run, p - air/ambientPressure of a compressible one) at 401 points
      from x_in to x_end on the axis; exit_profile: r (signed, along y at z = 0, and
      along z at y = 0), |U| and u at 81 points across the exit, 1e-4 m upstream of it.
    """

    case: str
    time: str
    scene: str
    exit_centre_velocity: float
    exit_mean_velocity: float
    inlet_mean_velocity: float
    near_wall_distance: float
    near_wall_axis_velocity: float | None
    near_wall_max_velocity: float | None
    max_velocity: float
    max_velocity_location: tuple[float, float, float]
    speed_of_sound: float
    max_mach: float
    plane_symmetry_error: float | None
    plane_symmetry_rms: float | None
    axial_symmetry_error: float | None
    inlet_mass_flow: float
    entrained_mass_flow: float
    outflow_mass_flow: float
    fluid_fraction: str | None
    air_storage_rate: float | None
    mass_imbalance: float
    patch_flows: list[PatchFlow] = field(repr=False)
    centreline: dict[str, list[float]] = field(repr=False)
    exit_profile: dict[str, list[float]] = field(repr=False)

    def to_dict(self) -> dict[str, Any]:
        """Plain JSON-ready dictionary (profiles as lists, NaN as None)."""
        return json_safe(asdict(self))


def _speed(u: np.ndarray) -> np.ndarray:
    return np.linalg.norm(u, axis=1)


def _kinematic_pressure(case_dir: Path, time_name: str) -> bool:
    """Whether p is kinematic (m2/s2, incompressible solvers) rather than in Pa."""
    from foamlib import FoamFieldFile

    for root in (case_dir, case_dir / "processor0"):
        path = root / time_name / "p"
        if path.is_file():
            dims = FoamFieldFile(path).dimensions
            return float(getattr(dims, "mass", 0)) == 0
    raise MissingInputError(case_dir / time_name / "p", "no pressure field p")


def _symmetry(
    fields: FoamFields, scene: AirScene, u_ref: float
) -> tuple[float | None, float | None, float | None]:
    if fields.wedge:
        return None, None, None
    x_end = scene.domain_end
    xs = np.linspace(scene.nozzle.inlet_x + 0.01, x_end - 0.01, SYMMETRY_STATIONS)
    fractions = np.arange(1, SYMMETRY_RADII + 1) / SYMMETRY_RADII
    cap = 0.9 * scene.lateral_extent
    radius = np.where(
        xs < 0,
        0.9 * scene.nozzle.inner_radius(np.minimum(xs, 0)),
        np.minimum(scene.nozzle.outlet_diameter / 2 + JET_SAMPLE_SLOPE * np.maximum(xs, 0), cap),
    )
    x = np.repeat(xs, SYMMETRY_RADII)
    r = (radius[:, None] * fractions[None, :]).ravel()
    zero = np.zeros_like(r)
    directions = [(r, zero), (-r, zero), (zero, r), (zero, -r)]
    speeds = np.stack([_speed(fields.sample(np.c_[x, y, z], ("U",))["U"]) for y, z in directions])
    mirror = np.abs(speeds[0] - speeds[1])
    mirror = mirror[np.isfinite(mirror)]
    spread = np.nanmax(speeds, axis=0) - np.nanmin(speeds, axis=0)
    spread = spread[np.all(np.isfinite(speeds), axis=0)]
    if mirror.size == 0 or spread.size == 0:
        return None, None, None
    return (
        float(mirror.max() / u_ref),
        float(np.sqrt(np.mean(mirror**2)) / u_ref),
        float(spread.max() / u_ref),
    )


def air_metrics(
    case_dir: str | Path,
    time: float | str | None = None,
    near_wall_distance: float = NEAR_WALL_DISTANCE,
) -> AirMetrics:
    """Compute :class:`AirMetrics` of a run at one written time (default: the latest).

    Parameters
    ----------
    case_dir : str or Path
        The run directory (``caseParameters``, mesh, written times, reconstructed or
        decomposed).
    time : float or str, optional
        A written time; default the latest one after 0.
    near_wall_distance : float, default: 0.1
        d_w [m], depth of the near-wall zone in front of the sprayed wall.

    Raises
    ------
    casesetup.ParameterError
        A parameter the metrics need is missing or invalid.
    postprocessing.PostprocessingError
        No written solution, the time is missing, or a field cannot be read.
    """
    case_dir = Path(case_dir).resolve()
    if not case_dir.is_dir():
        raise RunDirectoryError(case_dir, "not a directory")
    params = load_parameters(case_dir)
    scene = air_scene(params)
    with open_fields(case_dir, time) as fields:
        time_name = fields.time_name
        kinematic = _kinematic_pressure(case_dir, time_name)
        p_scale = scene.density if kinematic else 1.0
        # A compressible run's p is absolute: the gauge pressure is p - ambient.
        p_offset = 0.0
        if not kinematic and params.has("air/ambientPressure"):
            p_offset = params.scalar("air/ambientPressure", gt=0)

        x_axis = np.linspace(scene.nozzle.inlet_x, scene.domain_end, CENTRELINE_POINTS)
        axis = fields.sample(np.c_[x_axis, np.zeros((x_axis.size, 2))])
        u_exit = float(_speed(fields.sample(np.array([[-EXIT_OFFSET, 0.0, 0.0]]))["U"])[0])
        if not np.isfinite(u_exit):
            raise CorruptInputError(case_dir / time_name / "U", "exit centre outside the mesh")

        r_exit = np.linspace(-1, 1, PROFILE_POINTS) * scene.nozzle.outlet_diameter / 2
        zero = np.zeros_like(r_exit)
        along_y = fields.sample(np.c_[zero - EXIT_OFFSET, r_exit, zero], ("U",))["U"]
        along_z = (
            fields.sample(np.c_[zero - EXIT_OFFSET, zero, r_exit], ("U",))["U"]
            if not fields.wedge
            else np.full_like(along_y, np.nan)
        )

        centres, speed = fields.cell_speed()
        i_max = int(np.argmax(speed))
        near_axis = near_max = None
        if scene.wall is not None:
            x_zone = scene.wall.near_wall_start(near_wall_distance)
            zone_point = np.array([[x_zone, 0.0, 0.0]])
            near_axis = float(_speed(fields.sample(zone_point, ("U",))["U"])[0])
            in_zone = centres[:, 0] >= x_zone
            near_max = float(speed[in_zone].max()) if in_zone.any() else None

        plane_max, plane_rms, axial_max = _symmetry(fields, scene, u_exit)
        inlet_area = fields.inlet_area
        wedge_fraction = fields.wedge_fraction

    fraction = fluid_fraction_field(params, case_dir, time_name)
    flows = patch_flows(case_dir, time_name, scene.density, fraction)
    storage = air_storage_rate(case_dir, time_name, scene.density) if fraction else None
    scale = 1.0 / wedge_fraction  # a wedge carries that fraction of the full jet
    flows = [PatchFlow(f.patch, f.inflow * scale, f.outflow * scale) for f in flows]
    inlet_flow = sum(f.inflow for f in flows if f.patch == "inlet")
    entrained = sum(f.inflow for f in flows if f.patch != "inlet")
    outflow = sum(f.outflow for f in flows)
    total_in = inlet_flow + entrained
    volume_in = inlet_flow / scene.density

    return AirMetrics(
        case=str(case_dir),
        time=time_name,
        scene=scene.scene,
        exit_centre_velocity=u_exit,
        exit_mean_velocity=volume_in / scene.nozzle.outlet_area,
        inlet_mean_velocity=volume_in / inlet_area,
        near_wall_distance=near_wall_distance,
        near_wall_axis_velocity=near_axis,
        near_wall_max_velocity=near_max,
        max_velocity=float(speed[i_max]),
        max_velocity_location=tuple(float(c) for c in centres[i_max]),
        speed_of_sound=scene.speed_of_sound,
        max_mach=float(speed[i_max] / scene.speed_of_sound),
        plane_symmetry_error=plane_max,
        plane_symmetry_rms=plane_rms,
        axial_symmetry_error=axial_max,
        inlet_mass_flow=inlet_flow,
        entrained_mass_flow=entrained,
        outflow_mass_flow=outflow,
        fluid_fraction=fraction,
        air_storage_rate=storage,
        mass_imbalance=(total_in - outflow - (storage or 0.0)) / total_in
        if total_in > 0
        else math.nan,
        patch_flows=flows,
        centreline={
            "x": x_axis.tolist(),
            "speed": _speed(axis["U"]).tolist(),
            "axialVelocity": axis["U"][:, 0].tolist(),
            "staticPressure": (p_scale * axis["p"] - p_offset).tolist(),
        },
        exit_profile={
            "r": r_exit.tolist(),
            "speedAlongY": _speed(along_y).tolist(),
            "axialVelocityAlongY": along_y[:, 0].tolist(),
            "speedAlongZ": _speed(along_z).tolist(),
            "axialVelocityAlongZ": along_z[:, 0].tolist(),
        },
    )
