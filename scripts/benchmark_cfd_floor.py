"""Benchmark: the air alone, by OpenFOAM's own pimpleFoam, from a coupled run's checkpoint.

What a coupled step cannot go below: the stock incompressible PISO solver on the same
decomposed mesh, with the same dictionaries (cases/common/air: k-epsilon, schemes,
tolerances, two pressure correctors), from the same air state, at the same CFD step.

The case is built next to nothing of the run (the run is only read): ``constant``,
``system`` and ``caseParameters``, and of each ``processor*`` its ``constant`` and the
checkpoint time ``T``. The fields are converted to ASCII (``foamFormatConvert``) and the
coupled inlet (``superficialVelocityInlet``, in ``U`` and ``U_0``) becomes a
``fixedValue`` at its own ``superficialVelocity`` (no particles, so the interstitial and
the superficial speed agree). ``controlDict``: ``pimpleFoam``, the step fixed at the
coupled run's mean step over the ``--steps`` steps before ``T`` (coupling.dat), ``--steps``
steps, no function objects, no writes.

Measured: wall seconds (``time.monotonic``), the master's ``ExecutionTime`` (CPU) over
the steps, pressure iterations per step, the largest Courant number, the machine's state
before and after (load averages and busiest processes, ``benchmark_dpmfoam.machine_state``);
beside it the coupled run's CFD parts (UEqn + pEqn + turbulence +
cfdOther, scripts/profile_coupling.py) over the steps before ``T``. Writes ``--out``
(JSON, atomically). Timings are never asserted.

Usage (through ``source scripts/env.sh``; $SHOTCRETE_ROOT the run's checkout):

    python scripts/benchmark_cfd_floor.py cases/shotcrete --work /tmp/floor \\
        --out docs/benchmarks/cfd_floor_pimplefoam_coarse_np2.json
"""

from __future__ import annotations

import argparse
import json
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

from benchmark_dpmfoam import machine_state
from profile_coupling import GROUPS, profile

from postprocessing.atomic import write_atomically
from postprocessing.coupling_log import TIME_TOLERANCE, read_coupling_log

COUPLED_INLET = re.compile(
    r"inlet\s*\{[^}]*?type\s+superficialVelocityInlet;.*?\n    \}", flags=re.S
)
SUPERFICIAL = re.compile(r"superficialVelocity\s+constant\s*(\([^)]*\))")


def _checkpoint_time(run: Path) -> str:
    """The newest time of ``processor0`` with a complete coupled checkpoint."""
    times = [
        d.name
        for d in (run / "processor0").iterdir()
        if d.is_dir() and (d / "uniform" / "couplingState").is_file()
    ]
    if not times:
        sys.exit(f"{run}: no checkpoint (processor0/<time>/uniform/couplingState)")
    return max(times, key=float)


def _fixed_inlet(path: Path) -> None:
    """Replace the coupled inlet of the velocity file ``path`` by its superficial value."""
    text = path.read_text()
    entry = COUPLED_INLET.search(text)
    if entry is None:
        return  # this rank holds no inlet face
    speed = SUPERFICIAL.search(entry.group(0))
    if speed is None:
        sys.exit(f"{path}: the inlet entry has no 'superficialVelocity constant (...)'")
    fixed = (
        f"inlet\n    {{\n        type fixedValue;\n        value uniform {speed.group(1)};\n    }}"
    )
    path.write_text(text[: entry.start()] + fixed + text[entry.end() :])


def _control(case: Path, t: str, delta_t: float, steps: int) -> None:
    path = case / "system" / "controlDict"
    text = path.read_text()
    entries = {
        "application": "pimpleFoam",
        "startFrom": "startTime",
        "startTime": t,
        "endTime": repr(float(t) + (steps + 0.5) * delta_t),
        "deltaT": repr(delta_t),
        "adjustTimeStep": "no",
        "writeControl": "timeStep",
        "writeInterval": "1000000000",
        "writeFormat": "ascii",
    }
    for key, value in entries.items():
        text, n = re.subn(rf"^{key}\s+[^;]*;", f"{key} {value};", text, count=1, flags=re.M)
        if n != 1:
            sys.exit(f"{path}: no '{key}' entry")
    text = text[: text.index("functions")] + "functions {}\n"
    path.write_text(text)


def build_case(run: Path, work: Path, t: str, delta_t: float, steps: int) -> int:
    """Write the pimpleFoam case into ``work``; returns the number of ranks."""
    if work.exists():
        shutil.rmtree(work)
    work.mkdir(parents=True)
    for name in ("constant", "system"):
        shutil.copytree(run / name, work / name)
    shutil.copy(run / "caseParameters", work / "caseParameters")
    ranks = sorted(run.glob("processor[0-9]*"))
    for proc in ranks:
        shutil.copytree(proc / "constant", work / proc.name / "constant")
        shutil.copytree(proc / t, work / proc.name / t, ignore=shutil.ignore_patterns("uniform"))
    _control(work, t, delta_t, steps)
    _mpirun(work, len(ranks), ["foamFormatConvert", "-time", t], "log.foamFormatConvert")
    for proc in ranks:
        for field in ("U", "U_0"):
            if (work / proc.name / t / field).is_file():
                _fixed_inlet(work / proc.name / t / field)
    return len(ranks)


def _mpirun(case: Path, ranks: int, command: list[str], log: str) -> float:
    """Run ``command`` on ``ranks`` ranks in ``case``; returns its wall seconds."""
    args = ["mpirun", "-np", str(ranks), *command, "-parallel"]
    args += ["-decomposeParDict", "system/decomposeParDict.np"]
    start = time.monotonic()
    with (case / log).open("w") as out:
        done = subprocess.run(args, cwd=case, stdout=out, stderr=subprocess.STDOUT)
    if done.returncode != 0:
        sys.exit(f"{case / log}: {command[0]} failed ({done.returncode})")
    return time.monotonic() - start


def _log_figures(log: Path) -> dict:
    text = log.read_text()
    cpu = [float(v) for v in re.findall(r"^ExecutionTime = (\S+) s", text, flags=re.M)]
    p_iter = [int(v) for v in re.findall(r"Solving for p,.*No Iterations (\d+)", text)]
    courant = [float(v) for v in re.findall(r"^Courant Number mean: \S+ max: (\S+)", text, re.M)]
    steps = len(cpu)
    return {
        "steps": steps,
        "cpuPerStepMs": 1e3 * (cpu[-1] - cpu[0]) / (steps - 1),
        "pIterationsPerStep": sum(p_iter) / steps,
        "courantMax": max(courant),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run", type=Path, help="a decomposed coupled run with a checkpoint")
    parser.add_argument("--time", help="the checkpoint to start from (default: the newest)")
    parser.add_argument("--steps", type=int, default=201)
    parser.add_argument("--work", type=Path, required=True, help="where the case is built")
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args(argv)
    if args.steps < 2:
        sys.exit(f"--steps {args.steps} must be >= 2")

    run = args.run.resolve()
    t = args.time or _checkpoint_time(run)
    times = read_coupling_log(run)["time"]
    times = times[times <= float(t) + TIME_TOLERANCE]
    if times.size < args.steps:
        sys.exit(
            f"{run}: {times.size} coupled steps up to t = {t}, fewer than --steps {args.steps}"
        )
    # the last --steps steps up to the checkpoint: those ending after the one before them
    t_from = float(times[-args.steps - 1]) if times.size > args.steps else 0.0
    coupled = profile(run, t_from, float(t))
    delta_t = coupled["meanDeltaT"]
    ranks = build_case(run, args.work.resolve(), t, delta_t, args.steps)

    machine_before = machine_state()
    wall = _mpirun(args.work.resolve(), ranks, ["pimpleFoam"], "log.pimpleFoam")
    figures = _log_figures(args.work / "log.pimpleFoam")
    cfd_parts = GROUPS["CFD"]
    result = {
        "what": __doc__.splitlines()[0],
        "run": str(run),
        "checkpoint": t,
        "ranks": ranks,
        "deltaT": delta_t,
        "pimpleFoam": {
            **figures,
            "wallSeconds": wall,
            "wallPerStepMs": 1e3 * wall / figures["steps"],
            "machineBefore": machine_before,
            "machineAfter": machine_state(),
        },
        "coupledRunBeforeCheckpoint": {
            "window": coupled["window"],
            "steps": coupled["steps"],
            "meanParticles": coupled["meanParticles"],
            "cfdWallPerStepMs": 1e3 * sum(coupled["wallPerStep"][p] for p in cfd_parts),
            "stepWallMs": 1e3 * coupled["wallTotal"] / coupled["steps"],
            "pIterationsPerStep": coupled["iterationsPerStep"]["p"],
            "loadAverage": coupled["loadAverage"],
        },
    }
    write_atomically(args.out, json.dumps(result, indent=2) + "\n")
    print(json.dumps(result, indent=2))
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
