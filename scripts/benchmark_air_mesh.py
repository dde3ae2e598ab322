#!/usr/bin/env python3
"""Mesh independence of the air jet: error against run time, level by level.

Runs a copy of ``cases/nozzleAir`` (full scene) or ``cases/freeJet`` (wedge) at each
requested mesh level through its own ``Allrun`` (serial: one core), then compares:

- nozzleAir: the centreline speed |U| at fixed stations (inside the nozzle, the exit,
  the jet, the near-wall zone), the exit centre and near-wall axis velocities and the
  maximum Mach number;
- freeJet: the fitted decay constant B and spreading rate S (30-60 D).

Each level's difference is taken against the finest level run and, where three levels
refine by one constant ratio (quick/coarse/medium: factors 4/2/1), against the
Richardson extrapolation of the three finest such levels. Wall times come from the
Allrun step timings, CPU times from the solver log. Finished runs can be adopted
(``--adopt``) instead of run again. Results: ``OUT/<case>.json`` and a Markdown table (printed, and
with ``--doc`` written between ``<!-- air-benchmark:<case>:begin/end -->`` markers).

Usage (from anywhere, after ``source scripts/env.sh``)::

    python scripts/benchmark_air_mesh.py --case nozzleAir --levels quick coarse medium \\
        --out /tmp/air-benchmark --doc docs/air_verification.md
"""

from __future__ import annotations

import argparse
import json
import math
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "scripts"))

from casesetup import load_parameters, set_parameters  # noqa: E402

from postprocessing.air import air_metrics  # noqa: E402
from postprocessing.atomic import write_atomically  # noqa: E402
from postprocessing.jet_verification import jet_verification  # noqa: E402

LEVEL_ORDER = ("quick", "coarse", "medium", "fine")
# Centreline stations of the full scene [m]: in the acceleration section, at the exit,
# in the jet, and where the axis enters the 0.1 m near-wall zone (wall at 1.2 m).
STATIONS = (-0.075, 0.0, 0.1, 0.2, 0.4, 0.6, 0.8, 1.0, 1.1)
# The table: exit centre, centreline stations, near-wall axis speed, max Mach.
REPORTED = ("exitCentreVelocity", "U(x=0.2)", "U(x=0.4)", "U(x=0.8)", "U(x=1.1)")
REPORTED += ("nearWallAxisVelocity", "maxMach")
# The default coupled level (docs/air_verification.md): the cheapest whose centreline
# stays within RULE_BOUND x U_exit of the Richardson estimate from the exit to RULE_END.
RULE_BOUND = 0.10
RULE_END = 0.8  # [m]
_STEP = re.compile(r"^Running (.+?) \(log: log\.(\S+)\)$")
_DONE = re.compile(r"^\s+done in (\d+) s$")


def source_state() -> dict[str, str]:
    """Commit of the tree and whether the mesh and air sources differ from it."""

    def git(*args: str) -> subprocess.CompletedProcess:
        return subprocess.run(["git", "-C", str(ROOT), *args], capture_output=True, text=True)

    paths = ["mesh", "cases/common/air", "postprocessing/air"]
    dirty = git("status", "--porcelain", "--", *paths).stdout.rstrip("\n")
    return {
        "commit": git("rev-parse", "--short", "HEAD").stdout.strip(),
        "uncommittedChanges": "yes: " + ", ".join(sorted({ln[3:] for ln in dirty.splitlines()}))
        if dirty
        else "no",
    }


def run_level(
    case_name: str, level: str, out: Path, iterations: int | None, extra: dict[str, object]
) -> dict:
    """Run one level through Allrun (stdout kept in ``benchmark.out``); return its record."""
    case = out / f"{case_name}-{level}"
    if case.exists():
        shutil.rmtree(case)
    shutil.copytree(
        ROOT / "cases" / case_name,
        case,
        ignore=shutil.ignore_patterns("processor*", "postProcessing", "log.*", "[1-9]*"),
    )
    entries: dict[str, object] = {"mesh/level": level}
    if iterations is not None:
        entries["cfd/steady/iterations"] = iterations
    set_parameters(case, {**entries, **extra})
    start = time.perf_counter()
    proc = subprocess.run(["./Allrun"], cwd=case, capture_output=True, text=True)
    total = time.perf_counter() - start
    (case / "benchmark.out").write_text(proc.stdout + proc.stderr)
    if proc.returncode != 0:
        raise RuntimeError(f"{case}: Allrun failed:\n{proc.stdout[-2000:]}{proc.stderr[-2000:]}")
    return collect_level(case, proc.stdout, total)


def collect_level(case: Path, stdout: str, total: float | None = None) -> dict:
    """Record of a finished run: level, cells, iterations, step wall and solver CPU times.

    ``stdout`` is the Allrun output (its "done in N s" lines time each step); ``total``
    defaults to the sum of the steps.
    """
    steps: dict[str, int] = {}
    current = None
    for line in stdout.splitlines():
        if m := _STEP.match(line):
            current = m.group(2)
        elif (m := _DONE.match(line)) and current:
            steps[current] = int(m.group(1))
    params = load_parameters(case)
    level = params.word("mesh/level")
    cells = int(re.search(r"^\s+cells:\s+(\d+)", (case / "log.mesh").read_text(), re.M).group(1))
    solver_log = next(case.glob("log.*Foam")).read_text()
    cpu = re.findall(r"^ExecutionTime = ([0-9.eE+-]+) s", solver_log, re.M)
    return {
        "level": level,
        "case": str(case),
        "cells": cells,
        "factor": params.scalar(f"mesh/levelFactors/{level}"),
        "iterations": len(re.findall(r"^Time = ", solver_log, re.M)),
        "solverCpuTime": float(cpu[-1]) if cpu else math.nan,
        "wallTimeTotal": float(sum(steps.values())) if total is None else total,
        "wallTimeSteps": steps,
    }


def level_values(case_name: str, record: dict) -> dict[str, float]:
    """The compared quantities of one finished level."""
    case = Path(record["case"])
    if case_name == "freeJet":
        fit = jet_verification(case)
        return {
            "decayConstant": fit.decay_constant,
            "spreadingRate": fit.spreading_rate,
            "exitCentreVelocity": fit.exit_velocity,
        }
    m = air_metrics(case)
    x = np.asarray(m.centreline["x"])
    speed = np.asarray(m.centreline["speed"])
    record["centreline"] = {"x": x.tolist(), "speed": speed.tolist()}
    values = {f"U(x={s:g})": float(np.interp(s, x, speed)) for s in STATIONS}
    values.update(
        exitCentreVelocity=m.exit_centre_velocity,
        nearWallAxisVelocity=m.near_wall_axis_velocity,
        maxMach=m.max_mach,
        massImbalance=m.mass_imbalance,
    )
    return values


def richardson(levels: list[dict]) -> tuple[dict[str, float], dict[str, float], list[str]]:
    """Richardson extrapolation from the three finest levels of one refinement ratio.

    Returns the extrapolated values, the observed orders p (NaN where the three values
    are not monotone) and the levels used ([] if no such triple exists).
    """
    by_factor = sorted(levels, key=lambda r: r["factor"])
    for i in range(len(by_factor) - 2):
        f1, f2, f3 = by_factor[i : i + 3]
        r21, r32 = f2["factor"] / f1["factor"], f3["factor"] / f2["factor"]
        if math.isclose(r21, r32, rel_tol=1e-6):
            break
    else:
        return {}, {}, []
    extrapolated, order = {}, {}
    for key, v1 in f1["values"].items():
        v2, v3 = f2["values"][key], f3["values"][key]
        e21, e32 = v2 - v1, v3 - v2
        if e21 == 0 or e32 == 0 or e21 * e32 < 0:
            order[key], extrapolated[key] = math.nan, math.nan
            continue
        p = math.log(e32 / e21) / math.log(r21)
        order[key] = p
        extrapolated[key] = v1 + (v1 - v2) / (r21**p - 1) if p > 0 else math.nan
    return extrapolated, order, [f1["level"], f2["level"], f3["level"]]


def _difference(
    case_name: str, values: dict, reference: dict, stations: list[str], u_ref: float
) -> str:
    """nozzleAir: max centreline |U| difference in % of U_exit; freeJet: B, S in %."""
    if case_name == "nozzleAir":
        d = max(abs(values[k] - reference[k]) for k in stations)
        return f"{100 * d / u_ref:.2f}"
    return ", ".join(
        f"{100 * (values[k] / reference[k] - 1):+.1f}" for k in ("decayConstant", "spreadingRate")
    )


def table(case_name: str, levels: list[dict], extrapolated: dict, used: list[str]) -> str:
    """Markdown: one row per level, its cost and its differences."""
    finest = min(levels, key=lambda r: r["factor"])
    keys = list(finest["values"])
    scale_key = "exitCentreVelocity"
    u_ref = finest["values"][scale_key]
    head = ["level", "size factor", "cells", "iterations", "solver CPU time [s]"]
    head += ["solver wall time [s]"]
    head += ["total wall time [s]"]
    head += keys
    if case_name == "nozzleAir":
        head += [f"max centreline diff. vs {finest['level']} [% of U_exit]"]
        if extrapolated:
            head += ["max centreline diff. vs Richardson [% of U_exit]"]
    else:
        head += [f"B, S diff. vs {finest['level']} [%]"]
        if extrapolated:
            head += ["B, S diff. vs Richardson [%]"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    stations = [k for k in keys if k.startswith("U(x=")]
    for rec in sorted(levels, key=lambda r: -r["factor"]):
        solver = sum(t for s, t in rec["wallTimeSteps"].items() if s.endswith("Foam"))
        row = [rec["level"], f"{rec['factor']:.4g}", str(rec["cells"]), str(rec["iterations"])]
        row += [f"{rec['solverCpuTime']:.0f}", str(solver), f"{rec['wallTimeTotal']:.0f}"]
        row += [f"{rec['values'][k]:.4g}" for k in keys]

        row.append(_difference(case_name, rec["values"], finest["values"], stations, u_ref))
        if extrapolated:
            ok = all(math.isfinite(extrapolated.get(k, math.nan)) for k in stations or keys)
            text = _difference(case_name, rec["values"], extrapolated, stations, u_ref)
            row.append(text if ok else "n/a (not monotone)")
        lines.append("| " + " | ".join(row) + " |")
    if extrapolated:
        ext = ", ".join(f"{k} {v:.4g}" for k, v in extrapolated.items() if math.isfinite(v))
        lines.append("")
        lines.append(f"Richardson extrapolation from {', '.join(used)}: {ext or 'none monotone'}.")
    return "\n".join(lines) + "\n"


def centreline_richardson(used: list[dict]) -> tuple[np.ndarray, np.ndarray, float]:
    """Richardson estimate of the centreline |U| from the exit to RULE_END.

    One observed order p for the whole segment, from the RMS differences of the three
    levels (fine f1, f2, f3, one refinement ratio r): p = ln(|u3 - u2| / |u2 - u1|) /
    ln r; then u_R(x) = u1 + (u1 - u2) / (r^p - 1) at every x (a pointwise p is
    meaningless where the levels cross). Returns x, u_R(x) and p.
    """
    f1, f2, _ = used
    x = np.linspace(0.0, RULE_END, 161)
    u1, u2, u3 = (np.interp(x, r["centreline"]["x"], r["centreline"]["speed"]) for r in used)
    ratio = f2["factor"] / f1["factor"]
    e21 = np.sqrt(np.mean((u2 - u1) ** 2))
    e32 = np.sqrt(np.mean((u3 - u2) ** 2))
    order = math.log(e32 / e21) / math.log(ratio) if e21 > 0 and e32 > 0 else math.nan
    if not order > 0:
        return x, np.full_like(x, np.nan), order
    return x, u1 + (u1 - u2) / (ratio**order - 1), order


def centreline_error(rec: dict, x: np.ndarray, reference: np.ndarray, u_ref: float) -> float:
    """Largest |u(x) - reference(x)| over x, in % of u_ref."""
    u = np.interp(x, rec["centreline"]["x"], rec["centreline"]["speed"])
    return float(100 * np.nanmax(np.abs(u - reference)) / u_ref)


def free_jet_centreline(run_dir: Path) -> tuple[np.ndarray, np.ndarray]:
    """Centreline x, |U| of a finished cases/freeJet run (the wedge's verification)."""
    m = air_metrics(run_dir)
    return np.asarray(m.centreline["x"]), np.asarray(m.centreline["speed"])


def error_table(levels: list[dict], used: list[str], free_jet: Path | None) -> str:
    """nozzleAir: each level's error against the Richardson estimate, and the default rule."""
    by_name = {r["level"]: r for r in levels}
    triple = [by_name[n] for n in used] if used else []
    extrapolated = richardson(levels)[0] if triple else {}
    lines = []
    if not triple:
        return "No three levels of one refinement ratio: no Richardson estimate.\n"
    x, u_rich, order = centreline_richardson(triple)
    u_ref = extrapolated.get("exitCentreVelocity", triple[0]["values"]["exitCentreVelocity"])
    head = ["level", "cells"]
    head += [
        f"{k} [% of U_exit]" if k.startswith("U(") or "Velocity" in k else f"{k} [%]"
        for k in REPORTED
    ]
    head += [f"max centreline error, exit to {RULE_END:g} m [% of U_exit]"]
    fj = free_jet_centreline(free_jet) if free_jet else None
    if fj is not None:
        head += [f"max centreline diff. vs free-jet wedge, exit to {RULE_END:g} m [% of U_exit]"]
    lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    passing = []
    for rec in sorted(levels, key=lambda r: -r["factor"]):
        row = [rec["level"], str(rec["cells"])]
        for k in REPORTED:
            v, e = rec["values"][k], extrapolated.get(k, math.nan)
            if k == "maxMach":
                row.append(f"{100 * (v / e - 1):+.1f}" if math.isfinite(e) else "n/a")
            else:
                row.append(f"{100 * (v - e) / u_ref:+.1f}" if math.isfinite(e) else "n/a")
        err = centreline_error(rec, x, u_rich, u_ref)
        row.append(f"{err:.1f}" if math.isfinite(err) else "n/a")
        if math.isfinite(err) and err <= 100 * RULE_BOUND:
            passing.append(rec)
        if fj is not None:
            row.append(f"{centreline_error(rec, x, np.interp(x, *fj), u_ref):.1f}")
        lines.append("| " + " | ".join(row) + " |")
    lines.append("")
    lines.append(
        f"Richardson estimate from {', '.join(used)}: "
        + ", ".join(
            f"{k} {extrapolated[k]:.4g}"
            for k in REPORTED
            if math.isfinite(extrapolated.get(k, math.nan))
        )
        + f"; centreline exit to {RULE_END:g} m with one observed order p = {order:.2f}."
    )
    if passing:
        cheapest = min(passing, key=lambda r: r["cells"])
        lines.append(
            f"Rule (cheapest level within {100 * RULE_BOUND:g} % of U_exit of the Richardson "
            f"centreline up to x = {RULE_END:g} m): {cheapest['level']} "
            f"({cheapest['cells']} cells)."
        )
    else:
        lines.append(f"Rule: no level within {100 * RULE_BOUND:g} % of U_exit.")
    return "\n".join(lines) + "\n"


def write_doc(doc: Path, case_name: str, text: str) -> None:
    """Replace the text between this case's markers in ``doc``."""
    begin, end = (
        f"<!-- air-benchmark:{case_name}:begin -->",
        f"<!-- air-benchmark:{case_name}:end -->",
    )
    content = doc.read_text()
    if begin not in content or end not in content:
        raise SystemExit(f"{doc}: markers {begin} / {end} not found")
    head, rest = content.split(begin, 1)
    _, tail = rest.split(end, 1)
    write_atomically(doc, f"{head}{begin}\n{text}{end}{tail}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--case", choices=("nozzleAir", "freeJet"), default="nozzleAir")
    parser.add_argument("--levels", nargs="+", choices=LEVEL_ORDER, default=list(LEVEL_ORDER[:3]))
    parser.add_argument("--out", type=Path, default=Path("/tmp/air-benchmark"))
    parser.add_argument("--iterations", type=int, help="override cfd/steady/iterations")
    parser.add_argument(
        "--set",
        nargs="+",
        default=[],
        metavar="KEY=VALUE",
        help="caseParameters entries for every level run, e.g. cfd/steady/relaxationU=0.5",
    )
    parser.add_argument("--reuse", action="store_true", help="reuse finished level runs in OUT")
    parser.add_argument(
        "--adopt",
        type=Path,
        nargs="+",
        default=[],
        metavar="RUN",
        help="finished runs of the case (Allrun output in RUN/allrun.out) to use as levels",
    )
    parser.add_argument("--doc", type=Path, help="Markdown file to write the table into")
    parser.add_argument(
        "--free-jet",
        type=Path,
        metavar="RUN",
        help="nozzleAir: a finished cases/freeJet run whose centreline each level is compared with",
    )
    args = parser.parse_args(argv)
    extra = {}
    for item in args.set:
        key, _, value = item.partition("=")
        try:
            extra[key] = float(value)
        except ValueError:
            extra[key] = value
    args.out.mkdir(parents=True, exist_ok=True)
    record_file = args.out / f"{args.case}.json"
    done = json.loads(record_file.read_text())["levels"] if record_file.is_file() else []
    levels = [r for r in done if args.reuse and r["level"] in args.levels]
    for run_dir in args.adopt:
        rec = collect_level(run_dir.resolve(), (run_dir / "allrun.out").read_text())
        rec["values"] = level_values(args.case, rec)
        levels = [r for r in levels if r["level"] != rec["level"]] + [rec]
    for level in args.levels:
        if any(r["level"] == level for r in levels):
            continue
        print(f"==> {args.case} {level}", flush=True)
        rec = run_level(args.case, level, args.out, args.iterations, extra)
        rec["set"] = args.set
        rec["values"] = level_values(args.case, rec)
        print(f"<== {level}: {rec['cells']} cells, {rec['wallTimeTotal']:.0f} s", flush=True)
        levels.append(rec)
        write_atomically(record_file, json.dumps({"case": args.case, "levels": levels}, indent=2))
    extrapolated, order, used = richardson(levels)
    result = {
        "case": args.case,
        "source": source_state(),
        "levels": levels,
        "richardson": {"levels": used, "values": extrapolated, "order": order},
    }
    write_atomically(record_file, json.dumps(result, indent=2, allow_nan=True))
    text = table(args.case, levels, extrapolated, used)
    if args.case == "nozzleAir":
        text += "\n" + error_table(levels, used, args.free_jet)
    state = result["source"]
    text += (
        f"\nSource: commit {state['commit']}, uncommitted mesh/air changes: "
        f"{state['uncommittedChanges']}.\n"
    )
    print(text)
    if args.doc:
        write_doc(args.doc, args.case, text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
