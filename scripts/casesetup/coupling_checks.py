"""Checks of a coupled case's CFD-DEM settings, before any compute (SPEC section 5).

The solver checks the same things again while it runs (docs/coupling.md); these
refuse a bad parameter file before meshing and before LIGGGHTS starts:

- the first CFD step ``cfdDem/deltaT``, ``cfdDem/maxDeltaT`` and the write interval
  ``run/writeInterval`` are whole multiples of the DEM step ``dem/timeStep`` (the
  coupling interval is a whole number of DEM steps and lands on the write times);
- ``cfdDem/maxCo`` (the Courant number the adjustable step aims at) is below
  ``cfdDem/maxCourant`` (the one at which the run stops);
- ``0 < cfdDem/minVoidFraction < 1``;
- particles larger than the nozzle cells of the mesh level need a smoothing length of at
  least one particle diameter, or the void fraction depends on the mesh
  (tests/test_coupling_void_fraction.py shows it);
- the first step's Courant number, estimated with the nozzle exit speed of the air
  (inlet velocity times the area ratio) and the nozzle cell size, is below
  ``cfdDem/maxCourant``.
"""

from __future__ import annotations

from dataclasses import dataclass

from casesetup.errors import ParameterError
from casesetup.nozzle import nozzle_geometry
from casesetup.parameters import CaseParameters

# A CFD step counts as a whole number of DEM steps within this relative tolerance.
WHOLE_MULTIPLE_TOLERANCE = 1e-9
# cfdDemFoam's tolerance on the DEM steps in a write interval (createDEM.H)
WRITE_INTERVAL_TOLERANCE = 1e-6


@dataclass(frozen=True)
class CouplingCheck:
    """The figures the checks looked at."""

    demSteps: int  # DEM steps in the first CFD step
    nozzleCellSize: float  # [m], at the mesh level
    largestParticle: float  # [m]
    smoothingLength: float  # [m]
    exitSpeed: float  # [m/s], air at the nozzle exit
    firstCourant: float

    def report(self) -> str:
        """A few lines for the log."""
        return (
            f"coupling: {self.demSteps} DEM steps in the first CFD step; nozzle cells "
            f"{self.nozzleCellSize * 1e3:g} mm, largest particle "
            f"{self.largestParticle * 1e3:g} mm, smoothing length "
            f"{self.smoothingLength * 1e3:g} mm; first-step Courant number "
            f"~{self.firstCourant:.3g} at the exit speed {self.exitSpeed:.1f} m/s"
        )


def whole_dem_steps(
    params: CaseParameters, name: str, dem_dt: float, tolerance: float = WHOLE_MULTIPLE_TOLERANCE
) -> int:
    """The number of DEM steps in the step ``name``; refused unless a whole number
    (to ``tolerance``, relative: the solver's own)."""
    value = params.scalar(name, gt=0)
    steps = round(value / dem_dt)
    if steps < 1 or abs(steps * dem_dt - value) > tolerance * value:
        raise ParameterError(
            f"{params.source}: parameter {name} = {value:g} s must be a whole multiple of "
            f"dem/timeStep = {dem_dt:g} s (ratio {value / dem_dt:g})"
        )
    return steps


def check_coupling(params: CaseParameters) -> CouplingCheck:
    """Refuse unsafe coupling settings with a message naming parameter, value and limit."""
    from casesetup.mesh_spec import read_spec

    dem_dt = params.scalar("dem/timeStep", gt=0)
    steps = whole_dem_steps(params, "cfdDem/deltaT", dem_dt)
    whole_dem_steps(params, "cfdDem/maxDeltaT", dem_dt)
    # The coupling step lands on the write times in whole DEM steps: cfdDemFoam refuses a
    # write interval between two DEM steps at start (createDEM.H), after the mesh is built.
    whole_dem_steps(params, "run/writeInterval", dem_dt, WRITE_INTERVAL_TOLERANCE)
    max_courant = params.scalar("cfdDem/maxCourant", gt=0)
    params.scalar("cfdDem/maxCo", gt=0, lt=max_courant)
    params.scalar("cfdDem/minVoidFraction", gt=0, lt=1)
    length = params.scalar("cfdDem/smoothingLength", ge=0)

    nozzle_cell = read_spec(params).sizes.nozzle
    largest = max(params.vector("particles/diameters", len(params.get("particles/diameters"))))
    if largest > nozzle_cell and length < largest:
        raise ParameterError(
            f"{params.source}: parameter cfdDem/smoothingLength = {length:g} m must be >= "
            f"the largest particle diameter {largest:g} m, since the particles are larger "
            f"than the nozzle cells ({nozzle_cell:g} m at mesh level "
            f"{params.word('mesh/level')})"
        )

    area_ratio = nozzle_geometry(params, need_wall=False).area_ratio
    exit_speed = params.scalar("air/inletVelocity", gt=0) * area_ratio
    first_courant = exit_speed * steps * dem_dt / nozzle_cell
    if first_courant > max_courant:
        raise ParameterError(
            f"{params.source}: parameter cfdDem/deltaT = {steps * dem_dt:g} s gives a "
            f"Courant number of ~{first_courant:.3g} at the nozzle exit "
            f"({exit_speed:.1f} m/s, {nozzle_cell:g} m cells), above cfdDem/maxCourant = "
            f"{max_courant:g}"
        )
    return CouplingCheck(steps, nozzle_cell, largest, length, exit_speed, first_courant)
