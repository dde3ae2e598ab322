"""The fidelity ladder of the coupled scene (SPEC section 8): its levels, from the case.

One level per setting, each changing one thing from the base (the case as it is), plus
the reference (SPEC: "the finest affordable two-way run"):

- base: ``base``, the case's own parameters;
- mesh: ``mesh-<level>`` for the mesh levels asked (default quick, coarse, medium;
  the base's own is the base):
  ``mesh/level``;
- CFD step: ``maxCo-2``, ``maxCo-4``: ``cfdDem/maxCo`` (those below
  ``cfdDem/maxCourant``);
- DEM step: ``demStep-guard`` (the time-step guard's proposed step) and ``demStep-half``:
  ``dem/timeStep``, with ``cfdDem/deltaT`` and ``cfdDem/maxDeltaT`` kept whole multiples
  of it (`dem_step_parameters`);
- coupling interval: ``couplingInterval-2``, ``-4`` (CFD steps per exchange):
  ``cfdDem/couplingInterval``; listed as unavailable while the case has no such
  parameter (the solver exchanges every CFD step);
- smoothing: ``smoothing-1.5d``, ``-2d``, ``-3d`` (times the largest diameter; the one
  equal to the base's is the base): ``cfdDem/smoothingLength``;
- coupling mode: ``mode-oneWay``, ``mode-frozenAir`` (air of a steady solution on the
  level's mesh): ``cfdDem/mode``;
- run-to-run scatter: ``seed-2``, the base with another insertion seed
  (``particles/insertionSeed``; a statistically independent run of the same settings):
  its change against the base is the scatter the other levels' changes are read against;
- reference: ``reference``, the finest mesh asked, half the guard's step, maxCo 1,
  two-way.

The base and the mesh levels form the mesh group of Richardson extrapolation (their mesh
factors ``mesh/levelFactors``).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from casesetup import CaseParameters
from casesetup.timestep_guard import timestep_limits

from studies.plan import Level

# quick below the default scene's coarse: three mesh levels, so Richardson extrapolation
MESH_LEVELS = ("quick", "coarse", "medium")
MAX_CO = (2.0, 4.0)
COUPLING_INTERVALS = (2, 4)
SMOOTHING_DIAMETERS = (1.5, 2.0, 3.0)
MODES = ("oneWay", "frozenAir")
SEED_PARAMETER = "particles/insertionSeed"
# The 6,000,000th prime; the cases' default seed is the 5,000,000th (86028121).
SCATTER_SEED = 104395301
COUPLING_INTERVAL_PARAMETER = "cfdDem/couplingInterval"


def _round_down(value: float, digits: int = 3) -> float:
    exponent = math.floor(math.log10(value)) - (digits - 1)
    return math.floor(value / 10**exponent * (1 + 1e-12)) * 10**exponent


def dem_step_parameters(
    params: CaseParameters, dem_step: float, write_interval: float | None = None
) -> dict[str, float]:
    """``dem/timeStep`` at most dem_step, with every coupled interval a whole multiple of it.

    The step is shortened to the write interval divided by a whole number (the solver
    writes only at DEM steps; ``write_interval`` default ``run/writeInterval``), so a
    guard's step such as 6.13e-7 s becomes 1e-3 / 1632. ``cfdDem/deltaT`` (the first CFD
    step) keeps its number of DEM steps; ``cfdDem/maxDeltaT`` becomes the largest whole
    multiple of the new step not above the case's value. Values are written at full
    precision: rounded, they would not be whole multiples of one another.
    """
    old = params.scalar("dem/timeStep", gt=0)
    first = params.scalar("cfdDem/deltaT", gt=0)
    largest = params.scalar("cfdDem/maxDeltaT", gt=0)
    if write_interval is None and params.has("run/writeInterval"):
        write_interval = params.scalar("run/writeInterval", gt=0)
    if write_interval is not None:
        dem_step = write_interval / math.ceil(write_interval / dem_step * (1 - 1e-12))
    steps = max(1, round(first / old))
    return {
        "dem/timeStep": dem_step,
        "cfdDem/deltaT": steps * dem_step,
        "cfdDem/maxDeltaT": max(1, math.floor(largest / dem_step * (1 + 1e-12))) * dem_step,
    }


def end_time_parameters(params: CaseParameters, end_time: float) -> dict[str, float]:
    """``run/endTime`` = end_time, and ``run/writeInterval`` <= end_time / 2 (two outputs)."""
    out = {"run/endTime": float(end_time)}
    if params.has("run/writeInterval") and params.scalar("run/writeInterval") > end_time / 2:
        out["run/writeInterval"] = float(f"{end_time / 2:.6g}")
    return out


def ladder_levels(
    params: CaseParameters,
    mesh_levels: Sequence[str] = MESH_LEVELS,
    end_time: float | None = None,
    common: dict[str, Any] | None = None,
) -> list[Level]:
    """The ladder's levels for a coupled case (the table of the module docstring).

    Parameters
    ----------
    params : CaseParameters
        The case's parameters (a coupled scene: ``cfdDem``, ``dem``, ``mesh``).
    mesh_levels : sequence of str, default: ("quick", "coarse", "medium")
        Mesh levels besides the case's own; the finest is the reference's.
    end_time : float, optional
        ``run/endTime`` of every level (default the case's; `end_time_parameters`).
    common : dict, optional
        Parameters every level sets (a back-end's `level_parameters`).

    Returns
    -------
    list of Level
    """
    shared = dict(common or {})
    if end_time is not None:
        shared.update(end_time_parameters(params, end_time))
    factors = params.get("mesh/levelFactors")
    base_mesh = params.word("mesh/level", tuple(factors))
    write_interval = shared.get("run/writeInterval")  # None: the case's own
    guard = timestep_limits(params).proposed_step
    guard_step = _round_down(guard)
    half_step = _round_down(guard / 2)
    max_courant = params.scalar("cfdDem/maxCourant", gt=0)
    largest = max(float(d) for d in params.get("particles/diameters"))
    smoothing = params.scalar("cfdDem/smoothingLength", ge=0)

    def level(name: str, axis: str, parameters: dict[str, Any], text: str, **kw: Any) -> Level:
        return Level(name, axis, {**shared, **parameters}, text, **kw)

    levels = [
        level(
            "base",
            "base",
            {},
            f"the case as it is: mesh {base_mesh}, maxCo {params.scalar('cfdDem/maxCo'):g}, "
            f"DEM step {params.scalar('dem/timeStep'):g} s, {params.word('cfdDem/mode')}",
            mesh_factor=float(factors[base_mesh]),
        )
    ]
    for mesh in mesh_levels:
        if mesh == base_mesh:
            continue
        levels.append(
            level(
                f"mesh-{mesh}",
                "mesh",
                {"mesh/level": mesh},
                f"mesh level {mesh} (factor {float(factors[mesh]):g})",
                mesh_factor=float(factors[mesh]),
            )
        )
    for co in MAX_CO:
        if co < max_courant:
            levels.append(
                level(f"maxCo-{co:g}", "maxCo", {"cfdDem/maxCo": co}, f"CFD step at Courant {co:g}")
            )
    levels.append(
        level(
            "demStep-guard",
            "demStep",
            dem_step_parameters(params, guard_step, write_interval),
            f"DEM step {guard_step:.3g} s, the time-step guard's proposed step",
        )
    )
    levels.append(
        level(
            "demStep-half",
            "demStep",
            dem_step_parameters(params, half_step, write_interval),
            f"DEM step {half_step:.3g} s, half the guard's",
        )
    )
    missing = None
    if not params.has(COUPLING_INTERVAL_PARAMETER):
        missing = (
            f"no {COUPLING_INTERVAL_PARAMETER} in {params.source}: this solver exchanges "
            "with the DEM every CFD step"
        )
    for n in COUPLING_INTERVALS:
        levels.append(
            level(
                f"couplingInterval-{n}",
                "couplingInterval",
                {} if missing else {COUPLING_INTERVAL_PARAMETER: n},
                f"exchange every {n} CFD steps",
                unavailable=missing,
            )
        )
    for k in SMOOTHING_DIAMETERS:
        length = float(f"{k * largest:.6g}")
        if math.isclose(length, smoothing, rel_tol=1e-6):
            continue
        levels.append(
            level(
                f"smoothing-{k:g}d",
                "smoothing",
                {"cfdDem/smoothingLength": length},
                f"smoothing length {length * 1e3:g} mm ({k:g} x the largest diameter)",
            )
        )
    for mode in MODES:
        if mode == params.word("cfdDem/mode"):
            continue
        levels.append(
            level(
                f"mode-{mode}",
                "mode",
                {"cfdDem/mode": mode},
                {
                    "oneWay": "one-way: the air ignores the particles",
                    "frozenAir": "frozen steady air (simpleFoam on the level's mesh)",
                    "twoWay": "two-way coupling",
                }[mode],
                prepare="steadyAir" if mode == "frozenAir" else None,
            )
        )
    if params.has(SEED_PARAMETER) and params.get(SEED_PARAMETER) != SCATTER_SEED:
        levels.append(
            level(
                "seed-2",
                "scatter",
                {SEED_PARAMETER: SCATTER_SEED},
                f"the base with insertion seed {SCATTER_SEED}: run-to-run scatter",
            )
        )
    finest = min([base_mesh, *mesh_levels], key=lambda m: float(factors[m]))
    reference = {
        "mesh/level": finest,
        "cfdDem/maxCo": min(1.0, params.scalar("cfdDem/maxCo")),
        "cfdDem/mode": "twoWay",
        **dem_step_parameters(params, half_step, write_interval),
    }
    levels.append(
        level(
            "reference",
            "reference",
            reference,
            f"finest: mesh {finest}, maxCo {reference['cfdDem/maxCo']:g}, DEM step "
            f"{half_step:.3g} s, two-way",
            mesh_factor=None,
        )
    )
    return levels
