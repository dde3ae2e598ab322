"""``python -m casesetup check CASE --run KIND``: refuse bad input before any compute.

Every ``Allrun`` calls this first, before it writes anything into the case. The check
reads the case's ``caseParameters`` and validates every parameter the run of that kind
will use, then the relations between them, and raises :class:`ParameterError` with the
parameter, its value and the limit on the first problem. It writes nothing.

What is checked, in this order:

1. the case directory is writable (a run writes logs, meshes and results into it);
2. every number in the file is finite: ``nan``, ``inf`` and overflowing literals
   (``1e400`` reads as inf) are refused wherever they are, since comparisons with NaN
   are false and would pass any bound;
3. every entry the run kind needs is present (:data:`REQUIRED`), and every known entry
   that is present satisfies its rule (:data:`RULES`: type, range, known words);
4. relations: ``writeInterval <= endTime``, mass fractions summing to 1, particles that
   fit through the nozzle and start inside the domain, the mesh specification
   (:func:`mesh.read_spec`), the insertion (:func:`casesetup.insertion.insertion_plan`),
   the slump geometry, the coupling settings (:func:`casesetup.coupling_checks.check_coupling`),
   a given ``timestepGuard/maxImpactSpeed`` not below the insertion speed, and the DEM
   time-step guard itself (:func:`casesetup.timestep_guard.timestep_limits`, owned by the
   guard, not repeated here);
5. the exit Mach number of the air (:func:`exit_mach`) against the incompressible
   model: a warning above :data:`MACH_WARNING`, a refusal above ``air/maxExitMach``
   (default :data:`MAX_EXIT_MACH`);
6. the number of MPI ranks against the cores of the machine (or of the SLURM job),
   unless oversubscription is asked for.

Entries this module does not know are checked only for finiteness: new model sections
(other issues' parameters) pass until a rule is added here.
"""

from __future__ import annotations

import fnmatch
import hashlib
import json
import math
import os
import tempfile
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from casesetup.errors import ParameterError
from casesetup.nozzle import nozzle_geometry
from casesetup.parameters import CaseParameters, Value, load_parameters

# Above this exit Mach number the incompressible air model's density error,
# about M^2/2, exceeds 4.5 %: warn (SPEC section 2 asks to report the Mach number).
MACH_WARNING = 0.3
# Refused above this unless air/maxExitMach says otherwise: the stagnation density ratio
# (1 + 0.2 M^2)^2.5 - 1 is 19 % at M = 0.6, an incompressible answer is no longer an
# estimate of the real jet. A converging nozzle chokes at M = 1, so no limit may reach 1.
MAX_EXIT_MACH = 0.6
CHOKED_MACH = 1.0

# Volume fraction of random close packing of equal spheres (Scott & Kilgour 1969).
RANDOM_CLOSE_PACKING = 0.64

RUN_KINDS = ("coupled", "smoke", "demOnly", "slump", "air")

# Run-control entries: how long a run goes and how often it writes. A change of these
# does not make earlier set-up steps stale and lets a run resume (scripts/RunFunctions).
RUN_CONTROL = (
    "run/endTime",
    "run/writeInterval",
    "run/checkpointWallInterval",
    "run/checkpointStopGrace",
    "cfd/endTime",
    "cfd/writeInterval",
    "cfd/checkpointStopGrace",
)

# Environment variable that allows more MPI ranks than cores (Open MPI oversubscribes).
OVERSUBSCRIBE_ENV = "SHOTCRETE_OVERSUBSCRIBE"


@dataclass(frozen=True)
class Rule:
    """What a parameter must be.

    Attributes
    ----------
    pattern : str
        ``section/key`` with ``*`` wildcards (``contacts/*/restitution``).
    kind : str
        ``scalar`` (a number), ``integer`` (a whole number), ``prime`` (a prime
        number, as LIGGGHTS's random seeds must be), ``list`` (numbers, each
        checked against the bounds), ``vector`` (3 numbers, any values), ``word`` (one
        of ``choices``), ``words`` (a list, possibly empty, of ``choices``), ``switch``
        (on/off, yes/no, true/false), ``scalarOrWord`` (a number within the bounds, or one
        of ``choices``).
    gt, ge, lt, le : float, optional
        Bounds (for lists: of every entry).
    choices : tuple of str
    why : str
        The reason of the limit, quoted in the refusal.
    """

    pattern: str
    kind: str = "scalar"
    gt: float | None = None
    ge: float | None = None
    lt: float | None = None
    le: float | None = None
    choices: tuple[str, ...] = ()
    why: str = ""


def _positive(pattern: str, why: str = "") -> Rule:
    return Rule(pattern, gt=0, why=why)


POISSON = {"gt": -1.0, "lt": 0.5, "why": "the thermodynamic range of Poisson's ratio"}

RULES: tuple[Rule, ...] = (
    Rule("scene/type", "word", choices=("full", "nozzle", "freeJet")),
    *(
        _positive(f"geometry/{k}", "a length")
        for k in (
            "mixingDiameter",
            "mixingLength",
            "contractionLength",
            "outletDiameter",
            "accelerationLength",
            "wallThickness",
            "domainBehindExit",
            "domainHalfWidth",
            "wallDistance",
            "freeJetLength",
            "freeJetRadius",
        )
    ),
    Rule("mesh/level", "word", choices=("quick", "coarse", "medium", "fine")),
    *(
        _positive(f"mesh/{k}", "a cell size or length")
        for k in (
            "nozzleCellSize",
            "jetCellSize",
            "transitionLength",
            "farFieldCellSize",
            "freeJetSizeSlope",
            "freeJetConeSlope",
        )
    ),
    Rule("mesh/jetCoreSlope", ge=0),
    Rule("mesh/cellGrowthRate", gt=0, le=1, why="cell size added per metre of distance"),
    Rule("mesh/wedgeAngle", gt=0, le=10, why="OpenFOAM's wedge is a small-angle approximation"),
    Rule("mesh/circumferentialCells", "integer", ge=8, why="cells around the nozzle"),
    _positive("mesh/levelFactors/*", "a cell-size factor"),
    _positive("air/density"),
    _positive("air/viscosity"),
    _positive("air/inletVelocity"),
    Rule("air/inletTurbulenceIntensity", gt=0, le=0.5),
    Rule("air/mixingLengthFactor", gt=0, le=1),
    _positive("air/speedOfSound"),
    _positive("air/ambientTurbulentKE"),
    _positive("air/ambientDissipationRate"),
    Rule("air/kEpsilonConstants", "word", choices=("standard", "roundJet")),
    Rule("air/maxExitMach", gt=0, lt=CHOKED_MACH, why="a converging nozzle chokes at Mach 1"),
    Rule("particles/diameters", "list", gt=0, why="a particle size"),
    Rule("particles/massFractions", "list", gt=0, le=1),
    _positive("particles/density"),
    Rule("particles/poissonsRatio", **POISSON),
    _positive("particles/shearModulus"),
    Rule(
        "particles/contactRadiusOffset",
        ge=0,
        lt=1,
        why="the paste coat in metres, the limit of the LIGGGHTS contactRadiusOffset table",
    ),
    _positive("particles/massRate"),
    Rule(
        "particles/insertionSeed",
        "prime",
        gt=10000,
        why="LIGGGHTS's fix insert/stream takes a prime seed above 10000",
    ),
    Rule(
        "particles/maxInletSolidFraction",
        gt=0,
        le=RANDOM_CLOSE_PACKING,
        why="random close packing (Scott & Kilgour 1969)",
    ),
    _positive("steel/density"),
    Rule("steel/poissonsRatio", **POISSON),
    _positive("steel/shearModulus"),
    Rule("contacts/*/restitution", gt=0, le=1, why="a coefficient of restitution"),
    Rule("contacts/*/friction", ge=0, why="a Coulomb friction coefficient"),
    Rule("contacts/*/rollingFriction", ge=0, why="a rolling friction coefficient"),
    _positive("bonds/normalStiffness", "bond stiffness per area"),
    _positive("bonds/shearStiffness", "bond stiffness per area"),
    _positive("bonds/normalStrength", "bond strength"),
    _positive("bonds/shearStrength", "bond strength"),
    Rule("bonds/radiusMultiplier", gt=0, le=1, why="R_B = lambda min(R_i, R_j)"),
    _positive("bonds/bondingZone", "the width of the bonding region"),
    Rule("bonds/bondToWall", "switch"),
    _positive("dem/timeStep"),
    Rule("dem/gravity", "vector"),
    _positive("dem/diameter", "a particle size"),
    _positive("dem/density"),
    _positive("dem/youngsModulus"),
    Rule("dem/poissonsRatio", **POISSON),
    Rule("dem/restitution", gt=0, le=1, why="a coefficient of restitution"),
    Rule("dem/friction", ge=0, why="a Coulomb friction coefficient"),
    Rule("dem/particle*/position", "vector"),
    Rule("dem/particle*/velocity", "vector"),
    Rule("timestepGuard/rayleighFraction", gt=0, le=1),
    Rule("timestepGuard/stepsPerContact", ge=1),
    Rule("timestepGuard/maxImpactSpeed", "scalarOrWord", gt=0, choices=("auto",)),
    _positive("run/endTime", "the simulated time"),
    _positive("run/writeInterval", "the output interval"),
    Rule("run/checkpointWallInterval", ge=0, why="wall-clock seconds, 0: off"),
    Rule("run/checkpointStopGrace", ge=0, why="wall-clock seconds"),
    Rule("cfd/mode", "word", choices=("steady", "transient")),
    Rule("cfd/nProcs", "integer", ge=1, why="MPI ranks of a parallel run"),
    _positive("cfd/deltaT"),
    _positive("cfd/endTime", "the simulated time"),
    _positive("cfd/writeInterval", "the output interval"),
    Rule("cfd/checkpointStopGrace", ge=0, why="wall-clock seconds"),
    Rule("cfd/steady/iterations", "integer", ge=1),
    Rule("cfd/steady/residual*", gt=0, lt=1),
    Rule("cfd/steady/relaxation*", gt=0, le=1),
    _positive("cfd/transient/endTime", "the simulated time"),
    _positive("cfd/transient/deltaT"),
    Rule("cfd/transient/maxCourant", gt=0, le=10),
    _positive("cfd/transient/maxDeltaT"),
    _positive("cfd/transient/writeInterval", "the output interval"),
    _positive("domain/halfWidth"),
    Rule("domain/cells", "integer", ge=1, why="CFD cells per side"),
    Rule("cfdDem/mode", "word", choices=("twoWay", "oneWay", "frozenAir")),
    # The run-time selectable drag models of coupling/src/dragModels.
    Rule("cfdDem/dragModel", "word", choices=("WenYuA", "WenYuB", "SchillerNaumann", "none")),
    # The run-time selectable coupling families of coupling/src (docs/coupling.md).
    Rule("cfdDem/forces", "words", choices=("pressureGradient",)),
    Rule("cfdDem/locate", "word", choices=("walk", "search")),
    Rule("cfdDem/routing", "word", choices=("rankBoxes", "allRanks")),
    Rule("cfdDem/voidFraction", "word", choices=("centre",)),
    Rule(
        "cfdDem/smoothingTolerance",
        gt=0,
        lt=1,
        why="relative to the spread field (docs/coupling.md)",
    ),
    Rule("cfdDem/particleDrag", "word", choices=("semiImplicit", "explicit")),
    Rule("cfdDem/smoothingLength", ge=0),
    Rule("cfdDem/minVoidFraction", gt=0, lt=1),
    _positive("cfdDem/deltaT"),
    _positive("cfdDem/maxCo"),
    _positive("cfdDem/maxDeltaT"),
    _positive("cfdDem/maxCourant"),
    Rule("slump/level", "word", choices=("quick", "full")),
    *(
        _positive(f"slump/{k}", "a length")
        for k in ("topDiameter", "bottomDiameter", "height", "floorHalfWidth")
    ),
    _positive("slump/levels/*/scale"),
    _positive("slump/levels/*/liftSpeed"),
    Rule("slump/overfill", ge=0),
    Rule("slump/fillFractions", "list", gt=0, le=RANDOM_CLOSE_PACKING, why="random close packing"),
    _positive("slump/passTime"),
    Rule("slump/settleTime", ge=0),
    _positive("slump/flowTime"),
    Rule("slump/bonded", "switch"),
)

# What each kind of run reads (single entries); a missing one is refused.
_DEM_MATERIALS = """
    particles/diameters particles/massFractions particles/density particles/poissonsRatio
    particles/shearModulus particles/contactRadiusOffset steel/density steel/poissonsRatio
    steel/shearModulus contacts/particleParticle/restitution contacts/particleParticle/friction
    contacts/particleParticle/rollingFriction contacts/particleSteel/restitution
    contacts/particleSteel/friction contacts/particleSteel/rollingFriction
    bonds/normalStiffness bonds/shearStiffness bonds/normalStrength bonds/shearStrength
    bonds/radiusMultiplier bonds/bondToWall dem/timeStep dem/gravity
    timestepGuard/rayleighFraction timestepGuard/stepsPerContact timestepGuard/maxImpactSpeed
"""
_SPRAY = """
    scene/type mesh/level particles/massRate particles/insertionSeed
    particles/maxInletSolidFraction bonds/bondingZone
    run/endTime run/writeInterval
"""
_AIR = """
    air/density air/viscosity air/inletVelocity air/inletTurbulenceIntensity
    air/mixingLengthFactor air/speedOfSound air/ambientTurbulentKE air/ambientDissipationRate
    air/kEpsilonConstants cfd/mode cfd/nProcs
"""
_COUPLING = """
    cfdDem/mode cfdDem/dragModel cfdDem/forces cfdDem/locate cfdDem/routing
    cfdDem/voidFraction cfdDem/particleDrag cfdDem/smoothingLength
    cfdDem/smoothingTolerance cfdDem/minVoidFraction cfdDem/deltaT cfdDem/maxCo cfdDem/maxDeltaT
    cfdDem/maxCourant
"""
_SLUMP = """
    slump/level slump/topDiameter slump/bottomDiameter slump/height slump/floorHalfWidth
    slump/overfill slump/fillFractions slump/passTime slump/settleTime slump/flowTime
    slump/bonded
"""
_SMOKE = """
    domain/halfWidth domain/cells cfd/deltaT cfd/endTime cfd/writeInterval air/density
    air/viscosity dem/timeStep dem/gravity dem/diameter dem/density dem/youngsModulus
    dem/poissonsRatio dem/restitution dem/friction
"""
REQUIRED: dict[str, tuple[str, ...]] = {
    "coupled": tuple((_DEM_MATERIALS + _SPRAY + _AIR + _COUPLING).split()),
    "demOnly": tuple((_DEM_MATERIALS + _SPRAY).split()),
    "slump": tuple((_DEM_MATERIALS + _SLUMP).split()),
    "air": ("scene/type", "mesh/level", *_AIR.split()),
    "smoke": tuple(_SMOKE.split()),
}


@dataclass
class CheckReport:
    """What the check looked at, and what the user should know."""

    run: str
    n_parameters: int = 0
    n_ranks: int = 1
    exit_mach: float | None = None
    notes: list[str] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)

    def text(self) -> str:
        """Lines for the terminal."""
        lines = [
            f"check ({self.run} run, {self.n_ranks} rank{'s' if self.n_ranks > 1 else ''}): "
            f"{self.n_parameters} parameters ok"
        ]
        lines += [f"  {note}" for note in self.notes]
        lines += [f"warning: {w}" for w in self.warnings]
        return "\n".join(lines)


def _refuse(params: CaseParameters, name: str, value: object, rule: str) -> ParameterError:
    shown = f"{value:g}" if isinstance(value, float) else str(value)
    return ParameterError(f"{params.source}: parameter {name} = {shown} must be {rule}")


def _bounds_text(rule: Rule) -> list[tuple[float, Callable[[float, float], bool], str]]:
    return [
        (b, ok, op)
        for b, ok, op in (
            (rule.gt, lambda v, b: v > b, ">"),
            (rule.ge, lambda v, b: v >= b, ">="),
            (rule.lt, lambda v, b: v < b, "<"),
            (rule.le, lambda v, b: v <= b, "<="),
        )
        if b is not None
    ]


def _is_prime(n: int) -> bool:
    return n > 1 and all(n % k for k in range(2, math.isqrt(n) + 1))


def _is_number(value: Value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _check_bounds(params: CaseParameters, name: str, value: float, rule: Rule) -> None:
    why = f" ({rule.why})" if rule.why else ""
    for bound, ok, op in _bounds_text(rule):
        if not ok(value, bound):
            raise _refuse(params, name, float(value), f"{op} {bound:g}{why}")


def _apply(params: CaseParameters, name: str, value: Value, rule: Rule) -> None:
    kind = rule.kind
    if kind in ("scalar", "integer", "prime") or (
        kind == "scalarOrWord" and not isinstance(value, str)
    ):
        if not _is_number(value):
            raise ParameterError(f"{params.source}: parameter {name} = {value!r} is not a number")
        if kind in ("integer", "prime") and not isinstance(value, int):
            raise _refuse(params, name, float(value), "a whole number")
        _check_bounds(params, name, value, rule)
        if kind == "prime" and not _is_prime(int(value)):
            why = f" ({rule.why})" if rule.why else ""
            raise _refuse(params, name, value, f"a prime number{why}")
    elif kind == "list":
        items = [value] if _is_number(value) else value
        if isinstance(items, str) or not all(_is_number(v) for v in items) or not items:
            raise ParameterError(
                f"{params.source}: parameter {name} = {value!r} is not a list of numbers"
            )
        for k, v in enumerate(items):
            _check_bounds(params, f"{name}[{k}]", v, rule)
    elif kind == "vector":
        # dem/gravity of the smoke case is a magnitude along -y
        scalar_gravity = name == "dem/gravity" and _is_number(value)
        if not scalar_gravity and (
            isinstance(value, str)
            or _is_number(value)
            or len(value) != 3
            or not all(_is_number(v) for v in value)
        ):
            raise ParameterError(
                f"{params.source}: parameter {name} = {value!r} is not a vector of 3 numbers"
            )
    elif kind in ("word", "scalarOrWord"):
        if not isinstance(value, str) or value not in rule.choices:
            choices = ", ".join(rule.choices)
            what = "a number or " if kind == "scalarOrWord" else ""
            raise ParameterError(
                f"{params.source}: parameter {name} = {value} must be {what}one of {choices}"
            )
    elif kind == "words":
        items = [value] if isinstance(value, str) else value
        if not isinstance(items, list) or not all(
            isinstance(v, str) and v in rule.choices for v in items
        ):
            choices = ", ".join(rule.choices)
            raise ParameterError(
                f"{params.source}: parameter {name} = {value} must be a list of {choices}"
            )
    elif kind == "switch":
        if not isinstance(value, bool):
            raise ParameterError(
                f"{params.source}: parameter {name} = {value} must be a switch (on or off)"
            )
    else:  # pragma: no cover - a rule table error
        raise ValueError(f"unknown rule kind {kind}")


def _numbers(value: Value) -> list[float]:
    if _is_number(value):
        return [value]
    if isinstance(value, (list, tuple)):
        return [v for item in value for v in _numbers(item)]
    return []


def _check_finite(params: CaseParameters) -> int:
    count = 0
    for name, value in params.flat():
        count += 1
        for v in _numbers(value):
            if not math.isfinite(v):
                raise ParameterError(
                    f"{params.source}: parameter {name} = {value} must be a finite number "
                    "(nan, inf and literals beyond the float range are refused)"
                )
    return count


def _check_rules(params: CaseParameters, run: str) -> None:
    for name in REQUIRED[run]:
        params.get(name)  # raises "parameter ... is missing"
    for name, value in params.flat():
        for rule in RULES:
            if fnmatch.fnmatchcase(name, rule.pattern):
                _apply(params, name, value, rule)
                break


def _check_interval(params: CaseParameters, interval: str, end: str) -> None:
    if params.has(interval) and params.has(end):
        limit = params.scalar(end)
        if params.scalar(interval) > limit:
            raise _refuse(
                params, interval, params.scalar(interval), f"<= {end} = {limit:g} (no output)"
            )


def exit_mach(params: CaseParameters) -> float:
    """Mean exit Mach number of the nozzle air, by continuity of incompressible flow.

    ``M = air/inletVelocity (D1/D3)^2 / air/speedOfSound`` with D1 =
    ``geometry/mixingDiameter`` and D3 = ``geometry/outletDiameter``: the mean velocity
    in the exit plane (the centreline is a few per cent faster).
    """
    return (
        params.scalar("air/inletVelocity", gt=0)
        * nozzle_geometry(params, need_wall=False).area_ratio
        / params.scalar("air/speedOfSound", gt=0)
    )


def check_exit_mach(params: CaseParameters, report: CheckReport) -> None:
    """Warn above :data:`MACH_WARNING`, refuse above ``air/maxExitMach``."""
    mach = exit_mach(params)
    report.exit_mach = mach
    name = "air/maxExitMach"
    limit = params.scalar(name) if params.has(name) else MAX_EXIT_MACH
    source = name if params.has(name) else f"the default limit {name}"
    if mach > limit:
        raise ParameterError(
            f"{params.source}: parameter air/inletVelocity = "
            f"{params.scalar('air/inletVelocity'):g} m/s gives an exit Mach number of "
            f"{mach:.3g} (mean exit speed {mach * params.scalar('air/speedOfSound'):.4g} m/s), "
            f"above {source} = {limit:g}: the incompressible air model does not hold there "
            "(SPEC section 2)"
        )
    if mach > MACH_WARNING:
        report.warnings.append(
            f"exit Mach number {mach:.2f} (air/inletVelocity (D1/D3)^2 / air/speedOfSound) "
            f"exceeds {MACH_WARNING}: the incompressible model's density error is about "
            f"M^2/2 = {100 * mach**2 / 2:.0f} % there (SPEC section 2)"
        )
    report.notes.append(f"exit Mach number {mach:.3f} (refused above {limit:g})")


def _check_smoke_particles(params: CaseParameters) -> None:
    """Each sphere of the smoke case starts inside the box, by its radius."""
    half = params.scalar("domain/halfWidth")
    radius = params.scalar("dem/diameter") / 2
    if radius >= half:
        raise _refuse(params, "dem/diameter", 2 * radius, f"< 2 domain/halfWidth = {2 * half:g}")
    for name, value in params.flat():
        if fnmatch.fnmatchcase(name, "dem/particle*/position"):
            for axis, x in zip("xyz", value, strict=True):
                if abs(x) > half - radius:
                    raise _refuse(
                        params,
                        f"{name} ({axis})",
                        float(x),
                        f"within +-(domain/halfWidth - dem/diameter/2) = +-{half - radius:g} "
                        "(the particle must start inside the box)",
                    )


def _check_impact_speed(params: CaseParameters, insertion_speed: float) -> None:
    name = "timestepGuard/maxImpactSpeed"
    value = params.get(name)
    if _is_number(value) and value < insertion_speed:
        raise _refuse(
            params,
            name,
            float(value),
            f">= the insertion velocity {insertion_speed:.4g} m/s "
            "(particles hit the walls at least that fast)",
        )


def _check_guard(params: CaseParameters, report: CheckReport) -> None:
    from casesetup.timestep_guard import TimestepError, timestep_limits

    guard = timestep_limits(params)
    if not guard.ok:
        raise TimestepError(f"{params.source}: {guard.refusal()}")
    report.notes.append(
        f"DEM step {guard.time_step:g} s <= safe step {guard.safe_step:.4g} s "
        f"({guard.binding.criterion}, impact speed {guard.max_impact_speed:.4g} m/s)"
    )


def _check_spray(params: CaseParameters, report: CheckReport) -> None:
    """The nozzle, the insertion and the mesh of a spray scene (coupled or DEM-only)."""
    from casesetup.insertion import PARTICLES_INPUT, insertion_plan, template_seeds
    from casesetup.mesh_spec import read_spec

    seed = params.get("particles/insertionSeed")
    taken = template_seeds()
    if seed in taken:
        raise _refuse(
            params,
            "particles/insertionSeed",
            seed,
            f"different from the seeds of the particle templates and size distribution "
            f"({', '.join(map(str, taken))}, {PARTICLES_INPUT}): LIGGGHTS needs distinct seeds",
        )
    spec = read_spec(params)
    plan = insertion_plan(params)
    _check_impact_speed(params, plan.velocity)
    report.notes.append(
        f"mesh {spec.scene}/{spec.level}; insertion v_in {plan.velocity:.4g} m/s, "
        f"solid fraction {plan.solid_fraction:.3f}"
    )


def _check_ranks(params: CaseParameters, n_ranks: int, report: CheckReport) -> None:
    report.n_ranks = n_ranks
    if n_ranks < 1:
        raise ParameterError(f"{params.source}: -np {n_ranks} must be >= 1 (MPI ranks)")
    slurm = os.environ.get("SLURM_NTASKS")
    if slurm and slurm.isdigit():
        available, where = int(slurm), "SLURM_NTASKS of this job"
    else:
        available, where = len(os.sched_getaffinity(0)), "cores of this machine"
    if n_ranks > available and os.environ.get(OVERSUBSCRIBE_ENV) != "1":
        raise ParameterError(
            f"{params.source}: -np {n_ranks} must be <= {available} ({where}); set "
            f"{OVERSUBSCRIBE_ENV}=1 to run more ranks than that"
        )


def _check_writable(case: Path) -> None:
    if not case.is_dir():
        raise FileNotFoundError(f"case directory {case} not found")
    try:
        with tempfile.TemporaryFile(dir=case):
            pass
    except OSError as exc:
        raise ParameterError(
            f"case directory {case} is not writable ({exc.strerror}): a run writes its "
            "logs, mesh and results there"
        ) from exc


def section_hashes(params: CaseParameters) -> dict[str, str]:
    """A short content hash of each top-level section, without the :data:`RUN_CONTROL`
    entries: what the Allrun's steps record as the parameters they were made from."""
    out = {}
    for section, value in params.entries.items():
        if isinstance(value, dict):
            value = {k: v for k, v in value.items() if f"{section}/{k}" not in RUN_CONTROL}
        text = json.dumps(value, sort_keys=True, default=str)
        out[str(section)] = hashlib.sha256(text.encode()).hexdigest()[:16]
    return out


def run_control_hash(params: CaseParameters) -> str:
    """A short hash of the :data:`RUN_CONTROL` entries the file has."""
    values = {name: params.get(name) for name in RUN_CONTROL if params.has(name)}
    return hashlib.sha256(json.dumps(values, sort_keys=True).encode()).hexdigest()[:16]


def check_case(case: str | Path, run: str, n_ranks: int = 1) -> CheckReport:
    """Check everything a run of kind ``run`` will use; raise on the first problem.

    Parameters
    ----------
    case : str or Path
        The case directory.
    run : str
        One of :data:`RUN_KINDS`: ``coupled`` (cases/shotcrete), ``smoke``
        (cases/freeFall), ``demOnly`` (cases/demSpray), ``slump``, ``air``
        (cases/nozzleAir, cases/freeJet).
    n_ranks : int
        MPI ranks the run will use.

    Raises
    ------
    casesetup.ParameterError
        The message names the parameter, its value and the limit.
    FileNotFoundError
        No case directory or no ``caseParameters``.
    """
    if run not in RUN_KINDS:
        raise ValueError(f"run kind {run} is not one of {', '.join(RUN_KINDS)}")
    case = Path(case)
    _check_writable(case)
    params = load_parameters(case)
    report = CheckReport(run=run)
    report.n_parameters = _check_finite(params)
    _check_rules(params, run)
    for interval, end in (
        ("run/writeInterval", "run/endTime"),
        ("cfd/writeInterval", "cfd/endTime"),
        ("cfd/transient/writeInterval", "cfd/transient/endTime"),
        ("cfd/deltaT", "cfd/endTime"),
        ("cfd/transient/deltaT", "cfd/transient/endTime"),
    ):
        _check_interval(params, interval, end)
    if params.has("particles/massFractions"):
        from casesetup.insertion import size_distribution

        size_distribution(params)
    if run in ("coupled", "demOnly"):
        _check_spray(params, report)
    if run == "slump":
        from casesetup import slump

        slump.slump_scene(params)
    if run == "smoke":
        from casesetup.coupling_checks import whole_dem_steps

        _check_smoke_particles(params)
        whole_dem_steps(params, "cfd/deltaT", params.scalar("dem/timeStep"))
    if run == "air":
        from casesetup.mesh_spec import read_spec

        read_spec(params)
    if run == "coupled":
        from casesetup.coupling_checks import check_coupling

        report.notes.append(check_coupling(params).report())
    if run in ("coupled", "air"):
        check_exit_mach(params, report)
    if run in ("coupled", "demOnly", "slump"):
        _check_guard(params, report)
    _check_ranks(params, n_ranks, report)
    return report
