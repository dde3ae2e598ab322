"""Benchmark: OpenFOAM's own Euler-Lagrange solver (DPMFoam) against cfdDemFoam.

Both solvers run the shotcrete scene (cases/shotcrete, cloned) on the SAME polyMesh (the
clone's ``python -m mesh`` at ``--level``) for the same physical time, serially, one after
the other, at the same nice level:

- cfdDemFoam, the case as it is, with ``contacts/cohesionModel`` set to each of
  ``--models`` (off: plain Hertz-Mindlin with rolling friction; paste; bond), LIGGGHTS at
  the fixed ``dem/timeStep``;
- DPMFoam (the Debian build of OpenFOAM v1912), a case written by :func:`write_dpmfoam_case`
  from the clone's caseParameters (every number from there, none copied by hand): the
  same air model and dictionaries (cases/common/air: k-epsilon, schemes, tolerances,
  PIMPLE, the Courant-adjusted step with the case's maxCo/maxDeltaT), the same inlet
  (superficial air velocity, ``interstitialInletVelocity``), the five sizes injected
  through the inlet patch at their particle rates (``patchInjection``, one particle per
  parcel, at the insertion velocity of ``casesetup.insertion``), Wen-Yu drag and the
  pressure-gradient force (as ``cfdDem/forces``), ``pairCollision`` with
  ``pairSpringSliderDashpot``/``wallSpringSliderDashpot`` (Hertz, E = 2 G (1 + nu) of
  particles and steel, damping for the case's restitution, ``timestepGuard/stepsPerContact``
  sub-steps per contact), alpha_c >= ``cfdDem/minVoidFraction``; gravity off (DPMFoam's
  air would carry it against the open boundary). DPMFoam deposits each particle's volume
  in the cell of its centre, unsmoothed; if that run fails (on the quick mesh the inlet
  cells are smaller than the larger particles), it is recorded and DPMFoam runs again
  with alpha_c = 1 (dilute: momentum coupling only).

Measured per run: wall and CPU seconds of the solver process (``time.monotonic`` and
the children's rusage), CFD steps, particle counts, and particle-steps:

- cfdDemFoam: sum over CFD steps of ``nDemSteps x`` particles (coupling.dat), both over
  the particles in the fluid mesh (``nParticles - nOutsideFluid``) and over all DEM
  particles (LIGGGHTS also integrates those still in the insertion volume upstream of
  the inlet);
- DPMFoam: sum over CFD steps of ``move-collide subCycles x`` parcels (its log; one
  particle per parcel); the sub-cycle count is set each step by the fastest particle.

Writes ``--out`` (JSON, atomically) with the ratios DPMFoam / cfdDemFoam of the wall
(and CPU) time per simulated second and per particle-step, the load averages before and
after each run, the busiest processes, and the versions. Timings are never asserted.

Usage (through ``source scripts/env.sh``):
    python scripts/benchmark_dpmfoam.py [--level quick] [--end-time 0.1] [--models off paste]
    python scripts/benchmark_dpmfoam.py --write-case DIR   # only mesh + write the DPMFoam case
"""

from __future__ import annotations

import argparse
import datetime
import json
import math
import os
import platform
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT / "scripts") not in sys.path:
    sys.path[:0] = [str(ROOT), str(ROOT / "scripts")]

from casesetup.atomic import write_atomic  # noqa: E402
from casesetup.insertion import insertion_plan  # noqa: E402
from casesetup.parameters import CaseParameters, load_parameters, set_parameters  # noqa: E402

SCENE = ROOT / "cases" / "shotcrete"
COMMON_AIR = "$SHOTCRETE_ROOT/cases/common/air"
NICE = 10
PHASE = "air"  # DPMFoam's continuous phase: fields U.air, k.air, ...

BANNER = "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n"


# ---------------------------------------------------------------------------------------
# Contact damping


def hertz_restitution(alpha: float) -> float:
    """Restitution of OpenFOAM's Hertzian spring-dashpot at damping coefficient ``alpha``.

    ``PairSpringSliderDashpot`` (and the wall model) use F = k d^1.5 + alpha sqrt(M k)
    d^0.25 dd/dt (Tsuji, Tanaka & Ishida, Powder Technol. 71 (1992) 239); in the units
    M = k = v0 = 1 the restitution depends on alpha alone. The contact ends when the
    overlap returns to zero (the model has no force clipping).
    """
    from scipy.integrate import solve_ivp

    def rhs(_t: float, y: np.ndarray) -> list[float]:
        d = max(y[0], 0.0)
        return [y[1], -(d**1.5) - alpha * d**0.25 * y[1]]

    def separated(_t: float, y: np.ndarray) -> float:
        return y[0]

    separated.terminal = True  # type: ignore[attr-defined]
    separated.direction = -1  # type: ignore[attr-defined]
    sol = solve_ivp(rhs, (0.0, 100.0), [1e-12, 1.0], events=separated, rtol=1e-10, atol=1e-12)
    if len(sol.y_events[0]) == 0:
        return 0.0  # over-damped: the overlap never returns to zero
    return -float(sol.y_events[0][0][1])


def tsuji_alpha(restitution: float) -> float:
    """The damping coefficient alpha that gives ``restitution`` (0 < e < 1)."""
    from scipy.optimize import brentq

    return float(brentq(lambda a: hertz_restitution(a) - restitution, 1e-6, 5.0, xtol=1e-8))


def youngs_modulus(params: CaseParameters, material: str) -> float:
    """E = 2 G (1 + nu) of ``material`` (a caseParameters section)."""
    g = params.scalar(f"{material}/shearModulus", gt=0)
    nu = params.scalar(f"{material}/poissonsRatio", gt=-1, lt=0.5)
    return 2 * g * (1 + nu)


# ---------------------------------------------------------------------------------------
# The DPMFoam case


def _foam_file(path: Path, cls: str, body: str, include_parameters: bool = True) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    head = (
        "/*--------------------------------*- C++ -*----------------------------------*\\\n"
        "  shotcrete-cfd-dem: DPMFoam twin of the shotcrete scene, written by\n"
        "  scripts/benchmark_dpmfoam.py from ./caseParameters (do not edit).\n"
        "\\*---------------------------------------------------------------------------*/\n"
        f"FoamFile\n{{\n    version     2.0;\n    format      ascii;\n    class       {cls};\n"
        f'    location    "{path.parent.name}";\n    object      {path.name};\n}}\n'
    )
    include = '#include "$FOAM_CASE/caseParameters"\n' if include_parameters else ""
    path.write_text(head + include + body + "\n" + BANNER)


def _injection(
    k: int, diameter: float, rate: float, params: CaseParameters, velocity: float
) -> str:
    rho = params.scalar("particles/density", gt=0)
    duration = params.scalar("run/endTime", gt=0)
    mass = rate * duration * rho * math.pi * diameter**3 / 6  # informative: basis is fixed
    return f"""        size{k}
        {{
            type            patchInjection;
            patch           inlet;
            SOI             0;
            duration        $/run/endTime;
            massTotal       {mass:.6g};      // not used with parcelBasisType fixed
            parcelBasisType fixed;
            nParticle       1;
            parcelsPerSecond {rate:.10g};   // particles/massRate x fraction / particle mass
            U0              ({velocity:.10g} 0 0);  // casesetup.insertion: v_in
            flowRateProfile constant 1;
            sizeDistribution
            {{
                type        fixedValue;
                fixedValueDistribution {{ value {diameter:.10g}; }}
            }}
        }}"""


def write_dpmfoam_case(
    meshed: Path, case: Path, void_fraction: bool = True, cloud: bool = True
) -> dict:
    """Write a DPMFoam case of the scene of ``meshed`` (a meshed cfdDemFoam clone) to ``case``.

    ``void_fraction`` False keeps the air's volume fraction at 1 (``alphaMax 0``, so
    DPMFoam's alpha_c = max(1 - theta, 1 - alphaMax) = 1): the particles still exchange
    momentum with the air, the continuity and drag see no particle volume. DPMFoam
    deposits each particle's volume in the one cell that holds its centre; on meshes
    whose cells are not much larger than the particles, a particle entering a cell
    jumps alpha_c by up to 1 - minVoidFraction in one step and the pressure solve fails.

    ``cloud`` False deactivates the cloud (``solution/active false``): the air alone, for
    the CFD share of DPMFoam's cost.

    Returns the derived numbers (insertion velocity, particle rates, Young's moduli,
    damping coefficients) for the benchmark record.
    """
    params = load_parameters(meshed)
    plan = insertion_plan(params)
    diameters = params.vector("particles/diameters", 5)
    e_particle = youngs_modulus(params, "particles")
    e_steel = youngs_modulus(params, "steel")
    pp = params.get("contacts/particleParticle")
    ps = params.get("contacts/particleSteel")
    alpha_pp = tsuji_alpha(float(pp["restitution"]))
    alpha_ps = tsuji_alpha(float(ps["restitution"]))
    steps_per_contact = params.scalar("timestepGuard/stepsPerContact", gt=0)
    forces = params.get("cfdDem/forces")
    pressure_gradient = "pressureGradient" in (forces or [])
    drag = params.word("cfdDem/dragModel")
    if not drag.startswith("WenYu"):
        raise ValueError(f"cfdDem/dragModel {drag}: the DPMFoam twin has only Wen-Yu drag")

    alpha_max = (
        "    alphaMax        #eval{ 1 - $[/cfdDem/minVoidFraction] };  // alpha_c >= it"
        if void_fraction
        else "    alphaMax        0;  // alpha_c = 1: no particle volume in the air (dilute)"
    )
    if case.exists():
        shutil.rmtree(case)
    for sub in ("constant", "system"):
        (case / sub).mkdir(parents=True)
    shutil.copytree(meshed / "constant" / "polyMesh", case / "constant" / "polyMesh")
    shutil.copy(meshed / "caseParameters", case / "caseParameters")
    # The cfdDemFoam case's own solution and schemes, included and renamed to the phase
    for name in ("fvSolution", "fvSchemes"):
        shutil.copy(meshed / "system" / name, case / "system" / f"{name}.cfdDemFoam")
    (case / "case.foam").touch()

    # --- constant
    _foam_file(
        case / "constant" / "transportProperties",
        "dictionary",
        f'#include "{COMMON_AIR}/constant/transportProperties"\n'
        f"continuousPhase {PHASE};\nrho.{PHASE}         $/air/density;\n",
    )
    _foam_file(
        case / "constant" / f"turbulenceProperties.{PHASE}",
        "dictionary",
        f'#include "{COMMON_AIR}/constant/turbulenceProperties"\n',
    )
    # DPMFoam puts g into the air's momentum (p, not p_rgh): against the open
    # `atmosphere` boundary at p = 0 all round, gravity would make the air fall through
    # the domain. Off for the particles too (a 0.05 s fall is ~1 cm; cost nil).
    _foam_file(
        case / "constant" / "g",
        "uniformDimensionedVectorField",
        "dimensions      [0 1 -2 0 0 0 0];\nvalue           (0 0 0);\n",
        include_parameters=False,
    )
    pgrad = f"        pressureGradient {{ U U.{PHASE}; }}\n" if pressure_gradient else ""
    injections = "\n".join(
        _injection(k, d, rate, params, plan.velocity)
        for k, (d, rate) in enumerate(zip(diameters, plan.particle_rates, strict=True))
    )
    _foam_file(
        case / "constant" / "kinematicCloudProperties",
        "dictionary",
        f"""
solution
{{
    active          {"true" if cloud else "false"};
    coupled         true;
    transient       yes;
    cellValueSourceCorrection off;
    interpolationSchemes
    {{
        rho.{PHASE}         cell;
        U.{PHASE}           cellPoint;     // as cfdDemFoam (docs/coupling.md)
        mu.{PHASE}          cell;
        DUcDt           cell;
    }}
    integrationSchemes {{ U Euler; }}
    sourceTerms {{ schemes {{ U semiImplicit 1; }} }}
}}

constantProperties
{{
    parcelTypeId    1;
    rhoMin          1e-15;
    minParcelMass   1e-15;
    rho0            $/particles/density;
    youngsModulus   {e_particle:.10g};   // 2 G (1 + nu) of particles
    poissonsRatio   $/particles/poissonsRatio;
    constantVolume  false;
{alpha_max}
}}

subModels
{{
    particleForces
    {{
        WenYuDrag {{ alphac alpha.{PHASE}; }}
{pgrad}        gravity;
    }}

    injectionModels
    {{
{injections}
    }}

    dispersionModel none;
    patchInteractionModel localInteraction;
    localInteractionCoeffs
    {{
        patches
        (
            "(inlet|nozzleWall|sprayedWall)"
            {{
                type rebound;
                e    $/contacts/particleSteel/restitution;
                mu   $/contacts/particleSteel/friction;
            }}
            atmosphere {{ type escape; }}
        );
    }}
    heatTransferModel none;
    surfaceFilmModel none;
    stochasticCollisionModel none;
    radiation off;

    collisionModel pairCollision;
    pairCollisionCoeffs
    {{
        maxInteractionDistance {max(diameters):.10g};  // the largest diameter
        writeReferredParticleCloud no;
        pairModel pairSpringSliderDashpot;
        pairSpringSliderDashpotCoeffs
        {{
            useEquivalentSize no;
            alpha           {alpha_pp:.6g};   // Tsuji damping for e = particleParticle/restitution
            b               1.5;              // Hertz
            mu              $/contacts/particleParticle/friction;
            cohesionEnergyDensity 0;
            collisionResolutionSteps $/timestepGuard/stepsPerContact;
        }}
        wallModel wallSpringSliderDashpot;
        wallSpringSliderDashpotCoeffs
        {{
            useEquivalentSize no;
            collisionResolutionSteps $/timestepGuard/stepsPerContact;
            youngsModulus   {e_steel:.10g};   // 2 G (1 + nu) of steel
            poissonsRatio   $/steel/poissonsRatio;
            alpha           {alpha_ps:.6g};   // Tsuji damping for e = particleSteel/restitution
            b               1.5;
            mu              $/contacts/particleSteel/friction;
            cohesionEnergyDensity 0;
        }}
        U U.{PHASE};
    }}
}}

cloudFunctions {{}}
""",
    )

    # --- 0: the shared air fields, renamed to the phase, with DPMFoam's field names
    p = PHASE
    fields = {
        f"U.{p}": (
            "volVectorField",
            "U",
            f"""boundaryField
{{
    // The superficial velocity alpha U = air/inletVelocity, as cfdDemFoam's inlet
    inlet
    {{
        type            interstitialInletVelocity;
        inletVelocity   uniform ($/air/inletVelocity 0 0);
        alpha           alpha.{p};
        phi             phi.{p};
    }}
    atmosphere {{ phi phi.{p}; }}
}}
""",
        ),
        "p": (
            "volScalarField",
            "p",
            f"""boundaryField
{{
    // DPMFoam adds the particle forces to the face flux: fixedFluxPressure keeps the
    // walls and the inlet at the flux their velocity gives
    "(inlet|nozzleWall|sprayedWall)" {{ type fixedFluxPressure; value uniform 0; }}
    atmosphere {{ U U.{p}; phi phi.{p}; }}
}}
""",
        ),
        f"k.{p}": (
            "volScalarField",
            "k",
            f"boundaryField\n{{\n    inlet {{ U U.{p}; phi phi.{p}; }}\n"
            f"    atmosphere {{ phi phi.{p}; }}\n}}\n",
        ),
        f"epsilon.{p}": (
            "volScalarField",
            "epsilon",
            f"boundaryField\n{{\n    inlet {{ k k.{p}; phi phi.{p}; }}\n"
            f"    atmosphere {{ phi phi.{p}; }}\n}}\n",
        ),
        f"nut.{p}": ("volScalarField", "nut", ""),
    }
    for name, (cls, common, override) in fields.items():
        _foam_file(case / "0" / name, cls, f'#include "{COMMON_AIR}/0/{common}"\n{override}')

    # --- system
    _foam_file(
        case / "system" / "controlDict",
        "dictionary",
        """
application     DPMFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         $/run/endTime;
deltaT          $/cfdDem/deltaT;
writeControl    adjustableRunTime;
writeInterval   $/run/writeInterval;
purgeWrite      0;
writeFormat     binary;
writePrecision  8;
writeCompression off;
timeFormat      general;
timePrecision   8;
runTimeModifiable false;
adjustTimeStep  yes;
maxCo           $/cfdDem/maxCo;
maxDeltaT       $/cfdDem/maxDeltaT;
""",
    )
    _foam_file(
        case / "system" / "fvSolution",
        "dictionary",
        f"""#include "fvSolution.cfdDemFoam"
solvers
{{
    "(U|k|epsilon)\\.{p}"      {{ ${{/solvers/U}}; }}
    "(U|k|epsilon)\\.{p}Final" {{ ${{/solvers/UFinal}}; }}
}}
cache {{ grad(U.{p}); grad(p); }}
""",
    )
    _foam_file(
        case / "system" / "fvSchemes",
        "dictionary",
        f"""#include "fvSchemes.cfdDemFoam"
gradSchemes
{{
    grad(U.{p})     $/gradSchemes/grad(U);
}}
divSchemes
{{
    div(alphaPhi.{p},U.{p})          ${{/divSchemes/div(alphaPhi,U)}};
    div(alphaPhi.{p},k.{p})          ${{/divSchemes/div(alphaPhi,k)}};
    div(alphaPhi.{p},epsilon.{p})    ${{/divSchemes/div(alphaPhi,epsilon)}};
    div(((alpha.{p}*nuEff.{p})*dev2(T(grad(U.{p}))))) Gauss linear;
}}
""",
    )
    _foam_file(
        case / "system" / "decomposeParDict",
        "dictionary",
        "numberOfSubdomains $/cfd/nProcs;\nmethod simple;\ncoeffs { n ($/cfd/nProcs 1 1); }\n",
    )
    return {
        "insertionVelocity": plan.velocity,
        "particleRates": list(plan.particle_rates),
        "youngsModulusParticles": e_particle,
        "youngsModulusSteel": e_steel,
        "tsujiAlphaParticleParticle": alpha_pp,
        "tsujiAlphaParticleSteel": alpha_ps,
        "stepsPerContact": steps_per_contact,
        "pressureGradient": pressure_gradient,
        "voidFraction": "cell (alpha_c >= cfdDem/minVoidFraction)" if void_fraction else "none",
        "cloud": cloud,
    }


# ---------------------------------------------------------------------------------------
# Running and measuring


def clone_scene(dest: Path, level: str, end_time: float, cohesion: str) -> Path:
    """Copy cases/shotcrete to ``dest`` with the mesh level, end time and cohesion model."""
    if dest.exists():
        shutil.rmtree(dest)
    shutil.copytree(SCENE, dest, ignore=shutil.ignore_patterns("log.*", "postProcessing"))
    set_parameters(
        dest,
        {
            "mesh/level": level,
            "run/endTime": end_time,
            "run/writeInterval": end_time,
        },
    )
    # In the text: foamlib would write the word `off` as the switch `false`
    path = dest / "caseParameters"
    text, n = re.subn(r"(\bcohesionModel\s+)\w+;", rf"\g<1>{cohesion};", path.read_text())
    if n != 1:
        raise ValueError(f"{path}: expected one contacts/cohesionModel entry, found {n}")
    path.write_text(text)
    return dest


def _run(cmd: list[str], cwd: Path, log: str, timeout: float | None = None) -> dict:
    """Run ``cmd`` (niced) in ``cwd`` with its output in ``log``: wall and CPU seconds."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    with (cwd / log).open("w") as out:
        proc = subprocess.run(
            ["nice", "-n", str(NICE), *cmd],
            cwd=cwd,
            stdout=out,
            stderr=subprocess.STDOUT,
            env={**os.environ, "PWD": str(cwd)},
            timeout=timeout,
        )
    wall = time.monotonic() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if proc.returncode != 0:
        tail = "\n".join((cwd / log).read_text(errors="replace").splitlines()[-40:])
        raise RuntimeError(f"{' '.join(cmd)} failed in {cwd} (exit {proc.returncode}):\n{tail}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return {"wallTime": wall, "cpuTime": cpu}


def machine_state() -> dict:
    """Load averages and the busiest processes now."""
    ps = subprocess.run(
        ["ps", "-eo", "pcpu,etime,args", "--sort=-pcpu"], capture_output=True, text=True
    ).stdout.splitlines()
    return {
        "time": datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
        "loadAverage": list(os.getloadavg()),
        "uptime": subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip(),
        "ps": [line[:160] for line in ps[:8]],
    }


def prepare_scene(case: Path) -> None:
    """Mesh the clone and write its DEM variables (as cases/shotcrete/Allrun does)."""
    _run([sys.executable, "-m", "mesh", "."], case, "log.mesh")
    _run([sys.executable, "-m", "casesetup", "dem-variables", "."], case, "log.casesetup")


def run_cfddemfoam(case: Path, end_time: float) -> dict:
    """Run cfdDemFoam on the prepared clone; its cost and particle-steps."""
    state = {"before": machine_state()}
    timing = _run(["cfdDemFoam"], case, "log.cfdDemFoam")
    state["after"] = machine_state()
    from profile_coupling import read_coupling_log

    log = read_coupling_log(case)
    steps = log["nDemSteps"]
    in_fluid = log["nParticles"] - log["nOutsideFluid"]
    summary = json.loads((case / "postProcessing/cfdDemCoupling/summary.json").read_text())
    return {
        "solver": "cfdDemFoam",
        "cohesionModel": load_parameters(case).word(
            "contacts/cohesionModel", ("off", "paste", "bond")
        ),
        "endTime": float(log["time"][-1]),
        "cfdSteps": len(steps),
        "demSteps": int(steps.sum()),
        "particlesEnd": int(log["nParticles"][-1]),
        "particlesInFluidEnd": int(in_fluid[-1]),
        "particleStepsInFluid": float((steps * in_fluid).sum()),
        "particleStepsAll": float((steps * log["nParticles"]).sum()),
        "particleStepsCounting": "sum over CFD steps of nDemSteps x particles (coupling.dat)",
        "solverSplitWall": summary["wallTime"],
        "solverSplitCpu": summary["cpuTime"],
        **timing,
        "machine": state,
    }


_TIME = re.compile(r"^Time = (\S+)", re.M)


def parse_dpmfoam_log(text: str) -> dict:
    """CFD steps, sub-cycles and parcel counts of a DPMFoam log."""
    blocks = _TIME.split(text)[1:]  # name, body, name, body, ...
    times, subcycles, parcels = [], [], []
    for name, body in zip(blocks[0::2], blocks[1::2], strict=True):
        if "ExecutionTime" not in body:
            continue  # a step cut off by the end of the log
        m = re.search(r"Current number of parcels\s*=\s*(\d+)", body)  # none: no cloud
        s = re.search(r"(\d+) move-collide subCycles", body)
        times.append(float(name))
        subcycles.append(int(s.group(1)) if s else 1)
        parcels.append(int(m.group(1)) if m else 0)
    added = 0
    if blocks:
        added = sum(int(a) for a in re.findall(r"parcels added\s*=\s*(\d+)", blocks[-1]))
    sub = np.array(subcycles, dtype=float)
    n = np.array(parcels, dtype=float)
    return {
        "endTime": times[-1] if times else 0.0,
        "cfdSteps": len(times),
        "collisionSubSteps": int(sub.sum()),
        "maxSubCycles": int(sub.max()) if len(sub) else 0,
        "particlesEnd": int(n[-1]) if len(n) else 0,
        "particleSteps": float((sub * n).sum()),
        "parcelsInjected": added,  # the last step's injector totals
    }


def _last_courant(log: Path, n: int = 5) -> list[float]:
    found = re.findall(r"Courant Number mean: \S+ max: (\S+)", log.read_text(errors="replace"))
    return [float(c) for c in found[-n:]]


def _last_solves(log: Path, field: str, n: int = 4) -> list[str]:
    pattern = (
        rf"Solving for {field}, (Initial residual = \S+, Final residual = \S+, No Iterations \d+)"
    )
    return re.findall(pattern, log.read_text(errors="replace"))[-n:]


def run_dpmfoam(case: Path, timeout: float | None = None) -> dict:
    """Run DPMFoam on the case :func:`write_dpmfoam_case` wrote; its cost and particle-steps."""
    state = {"before": machine_state()}
    timing = _run(["DPMFoam"], case, "log.DPMFoam", timeout)
    state["after"] = machine_state()
    counts = parse_dpmfoam_log((case / "log.DPMFoam").read_text(errors="replace"))
    return {
        "solver": "DPMFoam",
        **counts,
        "particleStepsCounting": (
            "sum over CFD steps of move-collide subCycles x parcels (log; 1 particle/parcel)"
        ),
        **timing,
        "machine": state,
    }


def versions() -> dict:
    """Versions of the two solvers and of this checkout."""

    def out(cmd: list[str]) -> str:
        try:
            return subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT).stdout.strip()
        except OSError:
            return ""

    dpkg = out(["dpkg-query", "-W", "-f", "${Version}", "openfoam"])
    return {
        "DPMFoam": f"{shutil.which('DPMFoam')} (Debian openfoam {dpkg})",
        "cfdDemFoam": shutil.which("cfdDemFoam") or "",
        "revision": out(["git", "rev-parse", "--short=12", "HEAD"]),
        "dirty": bool(out(["git", "status", "--porcelain", "--untracked-files=no"])),
    }


def ratios(dpm: dict, ours: dict) -> dict:
    """DPMFoam / cfdDemFoam cost ratios per simulated second and per particle-step."""
    out = {}
    for kind in ("wallTime", "cpuTime"):
        out[f"{kind}PerSimulatedSecond"] = (dpm[kind] / dpm["endTime"]) / (
            ours[kind] / ours["endTime"]
        )
        for which in ("InFluid", "All"):
            ps_ours = ours[f"particleSteps{which}"]
            if dpm["particleSteps"] > 0 and ps_ours > 0:
                out[f"{kind}PerParticleStep{which}"] = (dpm[kind] / dpm["particleSteps"]) / (
                    ours[kind] / ps_ours
                )
    return out


def particle_side(dpm: dict, air: dict, runs: list[dict]) -> dict:
    """CPU seconds of the particle side: DPMFoam less its air alone; cfdDemFoam's split.

    DPMFoam's particle side is its run's CPU time less that of the same run with the
    cloud inactive (the air alone, same steps to within a few per cent); cfdDemFoam's is
    DEM + locate + void fraction + drag + smoothing + communication of its own split.
    """
    exchange = ("DEM", "locate", "voidFraction", "drag", "smoothing", "communication")
    dpm_particles = dpm["cpuTime"] * 1.0 - air["cpuTime"] * dpm["cfdSteps"] / max(
        air["cfdSteps"], 1
    )
    out: dict = {
        "DPMFoamCpu": dpm_particles,
        "DPMFoamAirCpuPerStep": air["cpuTime"] / max(air["cfdSteps"], 1),
    }
    for r in runs:
        ours = sum(r["solverSplitCpu"][k] for k in exchange)
        out[r["cohesionModel"]] = {
            "cfdDemFoamCpu": ours,
            "ratioPerSimulatedSecond": (dpm_particles / dpm["endTime"]) / (ours / r["endTime"]),
            "ratioPerParticleStepInFluid": (dpm_particles / dpm["particleSteps"])
            / (ours / r["particleStepsInFluid"]),
        }
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--level", default="quick", help="mesh/level of both runs")
    parser.add_argument("--end-time", type=float, default=0.1, help="simulated time [s]")
    parser.add_argument(
        "--dpm-end-time",
        type=float,
        default=None,
        help="a shorter simulated time for DPMFoam only (if it is too slow); default --end-time",
    )
    parser.add_argument(
        "--models", nargs="+", default=["off", "paste"], choices=["off", "paste", "bond"]
    )
    parser.add_argument(
        "--dpm-timeout",
        type=float,
        default=3600,
        help="wall seconds before a DPMFoam run is given up",
    )
    parser.add_argument(
        "--no-air-only",
        dest="air_only",
        action="store_false",
        help="skip the DPMFoam run of the air alone (its CFD share)",
    )
    parser.add_argument("--work", type=Path, default=None, help="keep the cases here")
    parser.add_argument(
        "--out", type=Path, default=ROOT / "docs/benchmarks/dpmfoam_vs_cfddemfoam.json"
    )
    parser.add_argument(
        "--write-case", type=Path, default=None, help="only mesh a clone and write the DPMFoam case"
    )
    args = parser.parse_args()
    if "SHOTCRETE_ROOT" not in os.environ or shutil.which("DPMFoam") is None:
        parser.error("run through `source scripts/env.sh` (needs SHOTCRETE_ROOT, DPMFoam)")

    if args.write_case is not None:
        meshed = clone_scene(args.write_case / "cfdDemFoam", args.level, args.end_time, "off")
        prepare_scene(meshed)
        derived = write_dpmfoam_case(meshed, args.write_case / "DPMFoam")
        print(json.dumps(derived, indent=2))
        return 0

    dpm_end = args.dpm_end_time or args.end_time
    result: dict = {
        "what": __doc__.splitlines()[0],
        "date": datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
        "host": platform.node(),
        "processor": platform.processor() or platform.machine(),
        "cpus": os.cpu_count(),
        "meshLevel": args.level,
        "endTime": args.end_time,
        "dpmEndTime": dpm_end,
        "ranks": 1,
        "nice": NICE,
        "order": "DPMFoam (with the void fraction, then dilute if that fails), then cfdDemFoam "
        "per cohesion model; the JSON is rewritten after each run",
        "versions": versions(),
        "complete": False,
    }

    def save() -> None:
        write_atomic(args.out, json.dumps(result, indent=2) + "\n")

    with tempfile.TemporaryDirectory(prefix="dpmbench.") as tmp:
        work = args.work or Path(tmp)
        work.mkdir(parents=True, exist_ok=True)
        # The mesh once, for every run: the first cfdDemFoam clone's
        first = clone_scene(
            work / f"cfdDemFoam_{args.models[0]}", args.level, args.end_time, args.models[0]
        )
        prepare_scene(first)
        dpm_meshed = clone_scene(work / "cfdDemFoam_dpmsource", args.level, dpm_end, "off")
        shutil.copytree(first / "constant" / "polyMesh", dpm_meshed / "constant" / "polyMesh")

        # DPMFoam first as cfdDemFoam (particle volume in the air); if that fails, dilute
        attempts: list[dict] = []
        dpm = None
        for void_fraction in (True, False):
            case = work / ("DPMFoam" if void_fraction else "DPMFoam_dilute")
            derived = write_dpmfoam_case(dpm_meshed, case, void_fraction)
            print(f"DPMFoam ({derived['voidFraction']}) to t = {dpm_end} s ...", flush=True)
            try:
                dpm = run_dpmfoam(case, timeout=args.dpm_timeout)
            except (RuntimeError, subprocess.TimeoutExpired) as exc:
                counts = parse_dpmfoam_log((case / "log.DPMFoam").read_text(errors="replace"))
                failure = {
                    "voidFraction": derived["voidFraction"],
                    "error": str(exc).splitlines()[0][:300],
                    **counts,
                    "lastCourantNumbers": _last_courant(case / "log.DPMFoam"),
                    "lastPressureSolves": _last_solves(case / "log.DPMFoam", "p"),
                }
                attempts.append(failure)
                print(f"  failed at t = {counts['endTime']:.6g} s: {failure['error']}", flush=True)
                continue
            dpm["voidFraction"] = derived["voidFraction"]
            break
        result["dpmfoamSetup"] = derived
        result["DPMFoamFailedAttempts"] = attempts
        if dpm is None:
            save()
            raise SystemExit(f"DPMFoam failed with and without the void fraction: {attempts}")
        result["DPMFoam"] = dpm
        save()
        print(
            f"  {dpm['wallTime']:.1f} s wall, {dpm['cfdSteps']} CFD steps, "
            f"{dpm['particlesEnd']} parcels at the end, max {dpm['maxSubCycles']} "
            "collision sub-cycles per step",
            flush=True,
        )

        runs: list[dict] = []
        result["cfdDemFoam"] = runs
        result["ratios"] = {}
        for model in args.models:
            case = work / f"cfdDemFoam_{model}"
            if case != first:
                clone_scene(case, args.level, args.end_time, model)
                prepare_scene(case)
            print(f"cfdDemFoam ({model}) to t = {args.end_time} s ...", flush=True)
            r = run_cfddemfoam(case, args.end_time)
            runs.append(r)
            ratio = ratios(dpm, r)
            result["ratios"][model] = ratio
            save()
            print(
                f"  {r['wallTime']:.1f} s wall, {r['cfdSteps']} CFD steps, "
                f"{r['particlesInFluidEnd']} particles in the fluid at the end; DPMFoam / "
                f"cfdDemFoam wall per simulated second {ratio['wallTimePerSimulatedSecond']:.2f}, "
                f"per particle-step (in fluid) "
                f"{ratio.get('wallTimePerParticleStepInFluid', float('nan')):.3g}",
                flush=True,
            )
        # The air alone in DPMFoam (cloud inactive): its CFD share, so that the particle
        # sides compare too (cfdDemFoam's split is in its summary)
        if args.air_only:
            case = work / "DPMFoam_airOnly"
            write_dpmfoam_case(dpm_meshed, case, void_fraction=False, cloud=False)
            print(f"DPMFoam (air alone) to t = {dpm_end} s ...", flush=True)
            air = run_dpmfoam(case, timeout=args.dpm_timeout)
            result["DPMFoamAirOnly"] = air
            result["particleSide"] = particle_side(dpm, air, runs)
            save()
            print(f"  {air['wallTime']:.1f} s wall, {air['cfdSteps']} CFD steps", flush=True)
    result["complete"] = True
    save()
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
