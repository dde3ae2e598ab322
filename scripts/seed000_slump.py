"""Slump calibration of seed 000's contact bonds: the slump curve over the bond strength.

Seed 000 prints no DEM parameter; of its fresh concrete it gives the measured slump,
12 cm (Table 1), a material property and the one legitimate target (the developers'
guide: calibrate only on the slump test). The parameters that set a slump are the bond
strengths: the final shape of a material with a yield stress depends on
tau_y / (rho g H) (Roussel & Coussot 2005, J. Rheol. 49, 705), and in seed 000's contact
family the only stresses that bound the assembly's strength are the bonds' normal and
shear strengths S_n, S_t (ball stiffnesses set deformations, not a yield; damping sets
how fast it stops; friction mu, assumed as in the scene, adds a frictional strength
under pressure, and sets the spread once bonds are broken). One measured slump fixes
one number, so the sweep varies S = S_n = S_t (``--strength``); ``--ratio`` runs pairs
at one S with S_n or S_t alone halved, to show which of them the slump feels.

Each run is a copy of ``cases/mortarAggregateSlump`` under ``--work`` with
``contactBond`` set in its own file (it overrides the scene's) and ``concrete/scene``
made absolute (``cases/mortarAggregateShooting``). The fill does not
depend on the bonds (it is unbonded): the first run fills the cone and every later one
starts from its ``DEM/slumpFill.data`` (``SLUMP_FILL`` of the slump case's Allrun), or
all from the fill of ``--fill-from DIR``.

Calibration rule: at a level with cone height H_l, the strength S_l at which the
relative slump (slump / H_l) equals the seed's 12 cm / 30 cm = 0.40, by linear
interpolation in log S between the two runs that bracket it; the full-size strength is
S_l x H_full / H_l (a yield-stress material's slump depends on S / (rho g H)). Written
beside "not printed by the seed" in the scene's caseParameters and docs/seed000.md
section 3.

    python scripts/seed000_slump.py --level quick --strength 300 1000 3000 10000 \\
        --out docs/benchmarks/seed000_slump_quick.json

Writes ``--out`` (JSON: every run's slumpResult.json, the strengths, wall and CPU time,
load, and the calibration), a CSV and a PNG of the curve beside it. A run whose
``calibrationRun.json`` exists in ``--work`` is read, not run again (``--force`` reruns).
"""

from __future__ import annotations

import argparse
import csv
import io
import itertools
import json
import math
import os
import resource
import shutil
import subprocess
import sys
import time
from pathlib import Path

from casesetup import load_parameters, set_parameters
from casesetup.atomic import atomic_path
from casesetup.shooting.slump import scene_case

from postprocessing.atomic import write_atomically
from postprocessing.slump import RESULT_FILE

ROOT = Path(__file__).resolve().parents[1]
CASE = ROOT / "cases" / "mortarAggregateSlump"
SEED_SLUMP = 0.12  # seed 000 Table 1 [m]
STANDARD_CONE_HEIGHT = 0.30  # [m] (JIS A 1101 / ASTM C143)
TARGET_RELATIVE_SLUMP = SEED_SLUMP / STANDARD_CONE_HEIGHT
SUMMARY = "calibrationRun.json"


def _copy_case(case: Path, directory: Path, level: str, entries: dict[str, object]) -> None:
    if directory.exists():
        shutil.rmtree(directory)
    shutil.copytree(
        case,
        directory,
        ignore=shutil.ignore_patterns("log.*", "DEM", "constant", RESULT_FILE, "sweeps"),
    )
    scene = scene_case(load_parameters(case))  # absolute: the copy lives elsewhere
    set_parameters(directory, {"concrete/scene": str(scene), "slumpTest/level": level, **entries})


def _with_bond_section(directory: Path, normal: float, shear: float) -> None:
    """Add ``contactBond`` to the copy's own caseParameters (it overrides the scene's)."""
    path = directory / "caseParameters"
    text = path.read_text()
    section = (
        f"contactBond\n{{\n    normalStrength  {normal!r};\n    shearStrength   {shear!r};\n}}\n"
    )
    marker = "// ****"
    head, _, tail = text.rpartition(marker)
    path.write_text(f"{head}{section}\n{marker}{tail}" if head else text + section)


def _run(directory: Path, fill_from: Path | None) -> tuple[float, float, float]:
    """Allrun of a prepared copy (taking the fill of ``fill_from`` if given); (wall, CPU
    of the children, load before)."""
    load = os.getloadavg()[0]
    cpu0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    env = dict(os.environ)
    if fill_from is not None:
        env["SLUMP_FILL"] = str(fill_from)
    proc = subprocess.run(
        [str(directory / "Allrun")], cwd=directory, capture_output=True, text=True, env=env
    )
    wall = time.perf_counter() - t0
    cpu1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    (directory / "log.calibration").write_text(proc.stdout + proc.stderr)
    if proc.returncode != 0:
        raise RuntimeError(
            f"{directory}: Allrun failed (rc {proc.returncode}); see log.calibration"
        )
    cpu = (cpu1.ru_utime + cpu1.ru_stime) - (cpu0.ru_utime + cpu0.ru_stime)
    return wall, cpu, load


def run_one(
    case: Path,
    work: Path,
    level: str,
    normal: float,
    shear: float,
    entries: dict[str, object],
    fill_from: Path | None,
    force: bool,
) -> dict:
    """One strength pair: its slumpResult.json plus what was set. The copy fills the cone
    itself unless ``fill_from`` (a slump case of the same level and concrete) is given."""
    directory = work / f"{level}_Sn{normal:g}_St{shear:g}"
    summary = directory / SUMMARY
    if not force and summary.is_file():
        return json.loads(summary.read_text())
    _copy_case(case, directory, level, entries)
    _with_bond_section(directory, normal, shear)
    wall, cpu, load = _run(directory, fill_from)
    result = json.loads((directory / RESULT_FILE).read_text())
    params = load_parameters(directory)
    level_key = f"slumpTest/levels/{level}"
    row = {
        **result,
        "normalStrength": normal,
        "shearStrength": shear,
        "coneScale": params.scalar(f"{level_key}/scale"),
        "ballModulusScale": params.scalar(f"{level_key}/ballModulusScale"),
        "timeStep": params.scalar(f"{level_key}/timeStep"),
        "wallTime": wall,
        "cpuTime": cpu,
        "loadAverage": load,
        "filledHere": fill_from is None,
        "case": str(directory),
    }
    write_atomically(summary, json.dumps(row, indent=2) + "\n")
    return row


def calibrate(rows: list[dict], target: float = TARGET_RELATIVE_SLUMP) -> dict | None:
    """The strength S (S_n = S_t) at which relative slump = ``target``: linear in log S
    between the two runs that bracket it (slump falls as S grows); None if none do."""
    equal = sorted(
        (r for r in rows if r["normalStrength"] == r["shearStrength"]),
        key=lambda r: r["normalStrength"],
    )
    for lo, hi in itertools.pairwise(equal):
        a, b = lo["relativeSlump"], hi["relativeSlump"]
        if (a - target) * (b - target) <= 0 and a != b:
            w = (a - target) / (a - b)
            s_lo, s_hi = math.log(lo["normalStrength"]), math.log(hi["normalStrength"])
            strength = math.exp(s_lo + w * (s_hi - s_lo))
            height = lo["coneHeight"]
            full = strength * STANDARD_CONE_HEIGHT / height
            return {
                "targetRelativeSlump": target,
                "bracket": [lo["normalStrength"], hi["normalStrength"]],
                "strengthAtLevel": strength,
                "coneHeight": height,
                "strengthFullSize": full,
            }
    return None


def plot(rows: list[dict], calibration: dict | None, path: Path) -> None:
    """Relative slump and spread against S (S_n = S_t), the target and the pairs."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    equal = sorted(
        (r for r in rows if r["normalStrength"] == r["shearStrength"]),
        key=lambda r: r["normalStrength"],
    )
    fig, ax = plt.subplots(figsize=(6, 4))
    s = [r["normalStrength"] for r in equal]
    ax.semilogx(s, [r["relativeSlump"] for r in equal], "o-", label="slump / H (S_n = S_t = S)")
    ax.semilogx(s, [r["relativeSpread"] - 1 for r in equal], "s--", label="spread / D - 1")
    for r in rows:
        if r["normalStrength"] != r["shearStrength"]:
            weak = "S_n" if r["normalStrength"] < r["shearStrength"] else "S_t"
            strong = max(r["normalStrength"], r["shearStrength"])
            ax.semilogx([strong], [r["relativeSlump"]], "x", ms=9, label=f"{weak} halved")
    ax.axhline(TARGET_RELATIVE_SLUMP, color="k", lw=0.8, ls=":", label="seed 000: 12 / 30 cm")
    if calibration:
        ax.axvline(calibration["strengthAtLevel"], color="r", lw=0.8, ls=":")
    ax.set_xlabel("bond strength S [Pa]")
    ax.set_ylabel("relative to the cone")
    level = equal[0]["level"] if equal else ""
    ax.set_title(f"slump of seed 000's concrete, {level} level")
    ax.legend(fontsize=8)
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=110)
    plt.close(fig)


COLUMNS = (
    "normalStrength",
    "shearStrength",
    "slump",
    "relativeSlump",
    "spread",
    "relativeSpread",
    "filledPackingFraction",
    "particles",
    "particlesLost",
    "speed99",
    "wallTime",
    "cpuTime",
    "loadAverage",
)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--level", choices=("quick", "full"), default="quick")
    parser.add_argument("--strength", type=float, nargs="+", required=True, help="S [Pa]")
    parser.add_argument(
        "--ratio", type=float, nargs="*", default=[], help="S [Pa] at which S_n, S_t are halved"
    )
    parser.add_argument(
        "--set",
        nargs=2,
        action="append",
        default=[],
        metavar=("KEY", "VALUE"),
        help="another slump-case entry, e.g. slumpTest/levels/quick/ballModulusScale 1",
    )
    parser.add_argument("--case", type=Path, default=CASE, help="the slump case to copy")
    parser.add_argument("--work", type=Path, default=CASE / "sweeps")
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument(
        "--fill-from", type=Path, help="a slump case (same level, concrete) whose fill to use"
    )
    parser.add_argument("--force", action="store_true")
    args = parser.parse_args(argv)
    entries: dict[str, object] = {k: float(v) for k, v in args.set}
    work = args.work.resolve()
    work.mkdir(parents=True, exist_ok=True)
    tag = "_".join(f"{k.rsplit('/', 1)[-1]}{v:g}" for k, v in entries.items())
    level_work = work / tag if tag else work
    level_work.mkdir(parents=True, exist_ok=True)
    case = args.case.resolve()
    fill_from = args.fill_from.resolve() if args.fill_from else None
    pairs = [(s, s) for s in args.strength]
    pairs += [p for s in args.ratio for p in ((s / 2, s), (s, s / 2))]
    rows = []
    for normal, shear in pairs:
        row = run_one(case, level_work, args.level, normal, shear, entries, fill_from, args.force)
        rows.append(row)
        fill_from = fill_from or Path(row["case"])
        print(
            f"S_n {normal:g} Pa, S_t {shear:g} Pa: slump {row['slump'] * 1e3:.1f} mm "
            f"({row['relativeSlump']:.3f} H), spread {row['spread'] * 1e3:.1f} mm, "
            f"{row['wallTime']:.0f} s wall, {row['cpuTime']:.0f} s CPU",
            flush=True,
        )
    calibration = calibrate(rows)
    out = args.out.resolve()
    document = {
        "level": args.level,
        "set": entries,
        "target": {"seedSlump": SEED_SLUMP, "relativeSlump": TARGET_RELATIVE_SLUMP},
        "fillFrom": str(fill_from),
        "runs": rows,
        "calibration": calibration,
    }
    write_atomically(out, json.dumps(document, indent=1) + "\n")
    csv_path = out.with_suffix(".csv")
    table = io.StringIO(newline="")
    writer = csv.writer(table)
    writer.writerow(COLUMNS)
    for r in rows:
        writer.writerow([r[c] for c in COLUMNS])
    write_atomically(csv_path, table.getvalue())
    plot(rows, calibration, out.with_suffix(".png"))
    if calibration:
        print(
            f"calibrated: S = {calibration['strengthAtLevel']:.4g} Pa at the "
            f"{args.level} level (cone {calibration['coneHeight'] * 1e3:g} mm), "
            f"{calibration['strengthFullSize']:.4g} Pa full size"
        )
    else:
        print("no two runs bracket the target relative slump: extend --strength")
    print(f"wrote {out}, {csv_path.name}, {out.with_suffix('.png').name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
