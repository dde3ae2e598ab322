"""Seed 000's sweeps: rebound against shooting distance and against shooting pressure.

Seed 000 Table 2 / Figs. 9 and 11: distance 1.0, 1.5, 2.5 m at 0.35 MPa, and pressure
0.25, 0.35, 0.45 MPa at 1.5 m (five distinct points). Each point is a copy of
``cases/mortarAggregateShooting`` with ``shooting/distance``, ``shooting/pressure`` and
``run/level`` set, run by its ``Allrun`` (DEM variables, preparation, LIGGGHTS, report),
one after another. Then ``sweep.json``, ``sweep.csv`` and ``sweep.png`` (rebound against
distance and against pressure, total / mortar / aggregate, seed 000's values beside ours:
comparison only) are written to the runs directory, and a Markdown table to stdout.

    python scripts/seed000_sweep.py [--level quick|full] [--seeds N] [--runs DIR] [--force]
        [--sweep both|distance|pressure]

With ``--seeds N`` each point runs N times with different random seeds of the segments
(``shooting/randomSeed``); the table and the plot give the mean and its standard error
over the seeds, the honest spread of a DEM run of this length.

Default runs directory: ``cases/mortarAggregateShooting/sweeps/<level>`` (ignored by git).
A point whose ``report/metrics.json`` exists is not run again (``--force`` reruns it).
Wall and CPU time of each point and the machine's load are recorded: the machine may be
shared, so compare times within one sweep.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
from casesetup import load_parameters, set_parameters

from postprocessing.atomic import write_atomically
from postprocessing.reference import PAPER_REBOUND_VS_DISTANCE
from postprocessing.shooting import plots

ROOT = Path(__file__).resolve().parents[1]
CASE = ROOT / "cases" / "mortarAggregateShooting"
REFERENCE_PRESSURE = 0.35e6
REFERENCE_DISTANCE = 1.5
DISTANCES = (1.0, 1.5, 2.5)
PRESSURES = (0.25e6, 0.35e6, 0.45e6)
GENERATED = (
    "log.*",
    "report",
    "DEM/post",
    "DEM/shooting",
    "DEM/shooting.tmp",
    "DEM/capture",
    "DEM/caseParameters.lmp",
    "DEM/contactTables.lmp",
    "sweeps",
)


def points(sweeps: str = "both") -> list[tuple[float, float]]:
    """(distance, pressure) of the two sweeps (or of one: ``distance``, ``pressure``),
    each point once."""
    out = [(d, REFERENCE_PRESSURE) for d in DISTANCES] if sweeps != "pressure" else []
    if sweeps != "distance":
        out += [
            (REFERENCE_DISTANCE, p)
            for p in PRESSURES
            if p != REFERENCE_PRESSURE or sweeps == "pressure"
        ]
    return out


def name(distance: float, pressure: float) -> str:
    return f"d{distance:g}m_p{pressure * 1e-6:g}MPa"


SEED_STRIDE = 1_000_003


def run_point(directory: Path, distance: float, pressure: float, level: str, seed: int) -> dict:
    """Copy the case, set the point, run its Allrun; return the times and the load."""
    shutil.rmtree(directory, ignore_errors=True)
    shutil.copytree(CASE, directory, ignore=shutil.ignore_patterns("log.*", "sweeps"))
    for generated in GENERATED:
        path = directory / generated
        if path.is_dir():
            shutil.rmtree(path)
        path.unlink(missing_ok=True)
    set_parameters(
        directory,
        {
            "shooting/distance": distance,
            "shooting/pressure": pressure,
            "run/level": level,
            "shooting/randomSeed": seed,
        },
    )
    load_before = os.getloadavg()
    cpu_before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    proc = subprocess.run(
        [str(directory / "Allrun")], cwd=directory, capture_output=True, text=True
    )
    wall = time.perf_counter() - start
    cpu_after = resource.getrusage(resource.RUSAGE_CHILDREN)
    (directory / "log.sweep").write_text(proc.stdout + proc.stderr)
    if proc.returncode != 0:
        raise RuntimeError(f"{directory}: Allrun failed (rc {proc.returncode}); see log.sweep")
    return {
        "wallTime": wall,
        "cpuTime": (cpu_after.ru_utime + cpu_after.ru_stime)
        - (cpu_before.ru_utime + cpu_before.ru_stime),
        "loadBefore": load_before[0],
        "loadAfter": os.getloadavg()[0],
    }


def summary(directory: Path) -> dict:
    """The point's numbers from its report."""
    metrics = json.loads((directory / "report" / "metrics.json").read_text())["shooting"]
    return {
        "distance": metrics["plan"]["distance"],
        "pressure": metrics["plan"]["pressure"],
        "velocity": metrics["plan"]["velocity"],
        "rebound": metrics["reboundRatio"],
        "reboundError": {k: v["reboundRatioError"] for k, v in metrics["final"].items()},
        "arrivedMass": metrics["final"]["total"]["arrived"],
        "undecidedMass": metrics["final"]["total"]["undecided"],
        "thickness": metrics["thickness"],
        "depositMass": metrics["depositMass"],
        "aggregateFraction": metrics["aggregateFraction"],
        "fallingBlocks": len(metrics["fallingBlocks"]),
    }


KINDS = ("total", "mortar", "aggregate")


def combine(runs: list[dict]) -> dict:
    """One point over its seeds: means, standard errors of the means, times."""
    n = len(runs)
    out = {k: runs[0][k] for k in ("distance", "pressure", "velocity")}
    out["seeds"] = n
    for key in ("thickness", "aggregateFraction", "wallTime", "cpuTime"):
        # aggregateFraction is None for a run without deposit
        values = [r[key] for r in runs if r[key] is not None]
        out[key] = float(np.mean(values)) if values else None
    out["loadBefore"] = min(r["loadBefore"] for r in runs)
    out["loadAfter"] = max(r["loadAfter"] for r in runs)
    out["rebound"], out["reboundError"] = {}, {}
    for kind in KINDS:
        values = np.array([r["rebound"][kind] for r in runs])
        out["rebound"][kind] = float(values.mean())
        # over seeds when there are several, else the run's own (independent trials)
        out["reboundError"][kind] = (
            float(values.std(ddof=1) / np.sqrt(n)) if n > 1 else runs[0]["reboundError"][kind]
        )
    return out


def _fraction(value: float | None) -> str:
    return "no deposit" if value is None else f"{value:.3f}"


def table(points_: list[dict]) -> str:
    lines = [
        "| distance [m] | pressure [MPa] | v [m/s] | rebound total | mortar | aggregate | "
        "deposit thickness [mm] | aggregate in deposit | wall time [s] | CPU [s] | load |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for p in points_:
        reb, err = p["rebound"], p["reboundError"]
        cells = " | ".join(f"{reb[k]:.3f} +/- {err[k]:.3f}" for k in KINDS)
        lines.append(
            f"| {p['distance']:g} | {p['pressure'] * 1e-6:g} | {p['velocity']:.3g} | {cells} | "
            f"{p['thickness'] * 1e3:.1f} | {_fraction(p['aggregateFraction'])} | "
            f"{p['wallTime']:.0f} | {p['cpuTime']:.0f} | "
            f"{p['loadBefore']:.1f}-{p['loadAfter']:.1f} |"
        )
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--level", choices=("quick", "full"), default="quick")
    parser.add_argument("--seeds", type=int, default=1)
    parser.add_argument("--runs", type=Path)
    parser.add_argument("--force", action="store_true")
    parser.add_argument("--sweep", choices=("both", "distance", "pressure"), default="both")
    args = parser.parse_args(argv)
    runs = (args.runs or CASE / "sweeps" / args.level).resolve()
    runs.mkdir(parents=True, exist_ok=True)
    base_seed = int(load_parameters(CASE).scalar("shooting/randomSeed"))
    combined = []
    every_run = []
    for distance, pressure in points(args.sweep):
        rows = []
        for k in range(args.seeds):
            directory = runs / f"{name(distance, pressure)}_s{k}"
            timing_file = directory / "sweepTiming.json"
            if args.force or not (directory / "report" / "metrics.json").is_file():
                print(f"running {directory.name} ...", flush=True)
                seed = base_seed + k * SEED_STRIDE
                timing = run_point(directory, distance, pressure, args.level, seed)
                write_atomically(timing_file, json.dumps(timing, indent=1))
            timing = json.loads(timing_file.read_text())
            row = {**summary(directory), **timing, "run": directory.name}
            rows.append(row)
            print(
                f"{directory.name}: rebound {row['rebound']['total']:.3f} (mortar "
                f"{row['rebound']['mortar']:.3f}, aggregate {row['rebound']['aggregate']:.3f}),"
                f" {row['wallTime']:.0f} s",
                flush=True,
            )
        every_run += rows
        combined.append(combine(rows))
    write_atomically(
        runs / "sweep.json", json.dumps({"points": combined, "runs": every_run}, indent=1)
    )
    header = "distance_m,pressure_Pa,velocity_m_s,seeds"
    for kind in KINDS:
        header += f",rebound_{kind},rebound_{kind}_error"
    header += ",thickness_m,aggregate_fraction,wall_s,cpu_s,load_min,load_max\n"
    body = ""
    for p in combined:
        body += f"{p['distance']},{p['pressure']},{p['velocity']},{p['seeds']}"
        for kind in KINDS:
            body += f",{p['rebound'][kind]},{p['reboundError'][kind]}"
        body += (
            f",{p['thickness']},{p['aggregateFraction']},{p['wallTime']},{p['cpuTime']},"
            f"{p['loadBefore']},{p['loadAfter']}\n"
        )
    write_atomically(runs / "sweep.csv", header + body)
    dist = sorted(
        (p for p in combined if p["pressure"] == REFERENCE_PRESSURE), key=lambda p: p["distance"]
    )
    pres = sorted(
        (p for p in combined if p["distance"] == REFERENCE_DISTANCE), key=lambda p: p["pressure"]
    )
    plots.sweep(
        [(p["distance"], p) for p in dist],
        [(p["pressure"], p) for p in pres],
        PAPER_REBOUND_VS_DISTANCE,
        runs / "sweep.png",
        note=f"{args.level} level, {args.seeds} seed(s) per point",
    )
    print(table(combined))
    print(f"wrote {runs / 'sweep.json'}, sweep.csv, sweep.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
