"""Where the time of a coupled run goes: the per-step profile of ``cfdDemFoam``.

Reads ``postProcessing/cfdDemCoupling/<start>/coupling.dat`` of a run (one line per CFD
step, written by the solver's ``couplingLog``; columns named in its header; the attempts
of a resumed run joined) and prints, over the steps of a time window:

- per part of a step (``UEqn pEqn turbulence cfdOther DEM locate voidFraction drag
  smoothing communication write``, as defined in ``couplingProfile.H``) the mean wall
  and CPU milliseconds per step on the master rank and the share of the step's wall time;
- the groups: CFD (``UEqn + pEqn + turbulence + cfdOther``), DEM, exchange (``locate +
  voidFraction + drag + smoothing + communication``) and output (``write``); the
  *coupling overhead* is exchange / total wall time;
- linear-solver iterations per step (sum over the step's solves and vector components)
  of U, p, the turbulence fields and the smoothing;
- the CFD step (mean deltaT, DEM steps per CFD step), the Courant number and the cells
  that set it most often (their centres, rounded to 1 mm), the machine load (1-minute
  load average) while the run went, and the wall time per simulated second.

Wall times include waiting for a shared machine's cores; the CPU times do not, so on a
loaded machine compare CPU times (or wall-time ratios within one run).

Usage: python scripts/profile_coupling.py RUN [--from T0] [--to T1] [--json OUT]
(through `source scripts/env.sh`)
"""

from __future__ import annotations

import argparse
import collections
import json
import sys
from pathlib import Path

import numpy as np

from postprocessing.atomic import write_atomically
from postprocessing.coupling_log import read_coupling_log

PARTS = (
    "UEqn",
    "pEqn",
    "turbulence",
    "cfdOther",
    "DEM",
    "locate",
    "voidFraction",
    "drag",
    "smoothing",
    "communication",
    "write",
)
GROUPS = {
    "CFD": ("UEqn", "pEqn", "turbulence", "cfdOther"),
    "DEM": ("DEM",),
    "exchange": ("locate", "voidFraction", "drag", "smoothing", "communication"),
    "output": ("write",),
}
SOLVES = ("U", "P", "Turbulence", "Smoothing")


def _capitalised(name: str) -> str:
    return name[0].upper() + name[1:]


def profile(run: Path, t_from: float = 0.0, t_to: float = float("inf")) -> dict:
    """The profile of the steps with ``t_from < time <= t_to`` (see the module doc)."""
    log = read_coupling_log(run)
    sel = (log["time"] > t_from) & (log["time"] <= t_to)
    if not sel.any():
        raise ValueError(f"{run}: no step in ({t_from}, {t_to}]")
    n = int(sel.sum())
    wall = {p: float(log["wall" + _capitalised(p)][sel].sum()) for p in PARTS}
    cpu = {p: float(log["cpu" + _capitalised(p)][sel].sum()) for p in PARTS}
    total_wall = sum(wall.values())
    total_cpu = sum(cpu.values())
    simulated = float(log["deltaT"][sel].sum())

    where = collections.Counter(
        tuple(round(1e3 * float(log[c][k])) for c in ("CoX", "CoY", "CoZ"))
        for k in np.flatnonzero(sel)
    )
    return {
        "run": str(run),
        "window": [float(log["time"][sel][0] - log["deltaT"][sel][0]), float(log["time"][sel][-1])],
        "steps": n,
        "simulatedTime": simulated,
        "meanParticles": float(log["nParticles"][sel].mean()),
        "maxParticles": int(log["nParticles"][sel].max()),
        "meanDeltaT": simulated / n,
        "meanDemSteps": float(log["nDemSteps"][sel].mean()),
        "meanCourant": float(log["CoNum"][sel].mean()),
        "courantCells": [{"centreMm": list(c), "steps": k} for c, k in where.most_common(3)],
        "loadAverage": [float(log["loadAverage"][sel].min()), float(log["loadAverage"][sel].max())],
        "wallPerStep": {p: wall[p] / n for p in PARTS},
        "cpuPerStep": {p: cpu[p] / n for p in PARTS},
        "wallTotal": total_wall,
        "cpuTotal": total_cpu,
        "groupsWall": {g: sum(wall[p] for p in ps) / total_wall for g, ps in GROUPS.items()},
        "groupsCpu": {g: sum(cpu[p] for p in ps) / total_cpu for g, ps in GROUPS.items()},
        "couplingOverheadWall": sum(wall[p] for p in GROUPS["exchange"]) / total_wall,
        "couplingOverheadCpu": sum(cpu[p] for p in GROUPS["exchange"]) / total_cpu,
        "iterationsPerStep": {
            s.lower() if s != "P" else "p": float(log["iter" + s][sel].mean()) for s in SOLVES
        },
        "wallPerSimulatedSecond": total_wall / simulated,
        "cpuPerSimulatedSecond": total_cpu / simulated,
    }


def print_profile(prof: dict) -> None:
    """The profile as a plain-text table."""
    t0, t1 = prof["window"]
    print(
        f"{prof['run']}: {prof['steps']} steps, t = {t0:.4g} .. {t1:.4g} s, "
        f"particles mean {prof['meanParticles']:.0f} / max {prof['maxParticles']}, "
        f"load {prof['loadAverage'][0]:.1f}-{prof['loadAverage'][1]:.1f}"
    )
    print(
        f"CFD step {1e6 * prof['meanDeltaT']:.1f} us ({prof['meanDemSteps']:.1f} DEM steps), "
        f"Courant {prof['meanCourant']:.3f}; set by cells at [mm] "
        + ", ".join(f"{tuple(c['centreMm'])} ({c['steps']})" for c in prof["courantCells"])
    )
    print(f"{'part':14s} {'wall ms/step':>12s} {'cpu ms/step':>12s} {'wall %':>7s} {'cpu %':>6s}")
    for p in PARTS:
        w, c = prof["wallPerStep"][p], prof["cpuPerStep"][p]
        print(
            f"{p:14s} {1e3 * w:12.2f} {1e3 * c:12.2f} "
            f"{100 * w * prof['steps'] / prof['wallTotal']:7.1f} "
            f"{100 * c * prof['steps'] / prof['cpuTotal']:6.1f}"
        )
    steps = prof["steps"]
    print(
        f"{'step':14s} {1e3 * prof['wallTotal'] / steps:12.2f} "
        f"{1e3 * prof['cpuTotal'] / steps:12.2f}"
    )
    print(
        "groups (wall / cpu %): "
        + ", ".join(
            f"{g} {100 * prof['groupsWall'][g]:.1f} / {100 * prof['groupsCpu'][g]:.1f}"
            for g in GROUPS
        )
    )
    print(
        f"coupling overhead (exchange / step): {100 * prof['couplingOverheadWall']:.1f} % wall, "
        f"{100 * prof['couplingOverheadCpu']:.1f} % cpu"
    )
    print(
        "iterations per step: "
        + ", ".join(f"{k} {v:.1f}" for k, v in prof["iterationsPerStep"].items())
    )
    print(
        f"per simulated second: {prof['wallPerSimulatedSecond']:.0f} s wall, "
        f"{prof['cpuPerSimulatedSecond']:.0f} s cpu (master rank)"
    )


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run", type=Path)
    parser.add_argument("--from", dest="t_from", type=float, default=0.0)
    parser.add_argument("--to", dest="t_to", type=float, default=float("inf"))
    parser.add_argument("--json", type=Path, help="write the profile to this file")
    args = parser.parse_args(argv)

    prof = profile(args.run, args.t_from, args.t_to)
    print_profile(prof)
    if args.json:
        write_atomically(args.json, json.dumps(prof, indent=2) + "\n")
        print(f"wrote {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
