#!/usr/bin/env python3
"""The error of the incompressible air: a nozzleAir run against its compressible twin.

Compares a finished steady ``cases/nozzleAir`` run with a finished
``cases/nozzleAirCompressible`` run started from it (``./Allrun -from RUN``: the same
mesh and air mass flow, ideal gas): exit centre velocity, the centreline speed at the
stations of the mesh study, the decay U(x) / U_exit, the near-wall axis speed and the
largest Mach number (the compressible one with the local speed of sound
sqrt(gamma R T) at the cell of largest speed). Prints a Markdown table and with
``--doc`` writes it between ``<!-- compressible:begin/end -->`` markers.

Usage (after ``source scripts/env.sh``)::

    python scripts/compressible_air_error.py INCOMPRESSIBLE_RUN COMPRESSIBLE_RUN \\
        [--doc docs/air_verification.md]
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "scripts"))

from casesetup import load_parameters  # noqa: E402

from postprocessing.air import air_metrics  # noqa: E402
from postprocessing.atomic import write_atomically  # noqa: E402

STATIONS = (0.1, 0.2, 0.3, 0.4, 0.6, 0.8, 1.0, 1.1)  # [m] on the axis
GAMMA = 1.4  # dry air, for the local speed of sound
UNIVERSAL_GAS_CONSTANT = 8314.46  # [J/(kmol K)]
BEGIN, END = "<!-- compressible:begin -->", "<!-- compressible:end -->"


def local_max_mach(run: Path, time: str, location: tuple[float, float, float]) -> float | None:
    """|U| / sqrt(gamma R T) at the cell nearest ``location``, from the run's T (if any)."""
    from postprocessing.air import open_fields

    if not (run / time / "T").is_file():
        return None
    params = load_parameters(run)
    gas_constant = UNIVERSAL_GAS_CONSTANT / params.scalar("air/molWeight", gt=0)
    with open_fields(run, time) as fields:
        mesh = fields.mesh
        centres = np.asarray(mesh.cell_centers().points)
        i = int(np.argmin(np.linalg.norm(centres - np.asarray(location), axis=1)))
        speed = float(np.linalg.norm(np.asarray(mesh.cell_data["U"])[i]))
        temperature = float(np.asarray(mesh.cell_data["T"])[i])
    return speed / math.sqrt(GAMMA * gas_constant * temperature)


def exit_state(run: Path, time: str) -> tuple[float, float] | None:
    """Static temperature [K] and density p / (R T) [kg/m3] at the exit centre."""
    from postprocessing.air import EXIT_OFFSET, open_fields

    if not (run / time / "T").is_file():
        return None
    params = load_parameters(run)
    gas_constant = UNIVERSAL_GAS_CONSTANT / params.scalar("air/molWeight", gt=0)
    with open_fields(run, time) as fields:
        point = np.array([[-EXIT_OFFSET, 0.0, 0.0]])
        sample = fields.sample(point, ("T", "p"))
    temperature, pressure = float(sample["T"][0]), float(sample["p"][0])
    return temperature, pressure / (gas_constant * temperature)


def table(incompressible: Path, compressible: Path) -> str:
    """The comparison as Markdown."""
    runs = {"incompressible": incompressible, "compressible": compressible}
    metrics = {name: air_metrics(run) for name, run in runs.items()}
    u_exit = {k: m.exit_centre_velocity for k, m in metrics.items()}
    lines = [
        "| quantity | incompressible (simpleFoam) | compressible (rhoSimpleFoam) | difference |",
        "|---|---|---|---|",
    ]

    def row(name: str, a: float, b: float, diff: str) -> None:
        lines.append(f"| {name} | {a:.4g} | {b:.4g} | {diff} |")

    a, b = u_exit["incompressible"], u_exit["compressible"]
    row("exit centre velocity [m/s]", a, b, f"{100 * (b / a - 1):+.2f} %")
    for x in STATIONS:
        ua, ub = (
            float(np.interp(x, m.centreline["x"], m.centreline["speed"])) for m in metrics.values()
        )
        row(
            f"U(x={x:g} m) [m/s]; U / U_exit",
            ua,
            ub,
            f"{100 * (ub - ua) / a:+.2f} % of U_exit; decay {ua / a:.3f} -> {ub / b:.3f}",
        )
    na = metrics["incompressible"].near_wall_axis_velocity
    nb = metrics["compressible"].near_wall_axis_velocity
    if na is not None and nb is not None:
        row("near-wall axis velocity [m/s]", na, nb, f"{100 * (nb / na - 1):+.2f} %")
    ma, mb = (m.max_mach for m in metrics.values())
    row("max Mach, max\\|U\\| / air/speedOfSound", ma, mb, f"{100 * (mb / ma - 1):+.2f} %")
    mc = metrics["compressible"]
    local = local_max_mach(compressible, mc.time, mc.max_velocity_location)
    if local is not None:
        lines.append(f"| max Mach, local sqrt(gamma R T) | | {local:.4g} | |")
    state = exit_state(compressible, mc.time)
    if state is not None:
        params = load_parameters(compressible)
        t0, rho0 = params.scalar("air/ambientTemperature"), params.scalar("air/density")
        lines.append(
            f"| exit centre static temperature [K]; density [kg/m3] | {t0:.5g}; {rho0:.4g} | "
            f"{state[0]:.5g}; {state[1]:.4g} | density {100 * (state[1] / rho0 - 1):+.2f} % |"
        )
    flows = [m.inlet_mass_flow for m in metrics.values()]
    row("inlet air mass flow [kg/s]", *flows, f"{100 * (flows[1] / flows[0] - 1):+.3f} %")
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("incompressible", type=Path)
    parser.add_argument("compressible", type=Path)
    parser.add_argument("--doc", type=Path, help="Markdown file to write the table into")
    args = parser.parse_args(argv)
    text = table(args.incompressible.resolve(), args.compressible.resolve())
    print(text)
    if args.doc:
        content = args.doc.read_text()
        if BEGIN not in content or END not in content:
            raise SystemExit(f"{args.doc}: markers {BEGIN} / {END} not found")
        head, rest = content.split(BEGIN, 1)
        _, tail = rest.split(END, 1)
        write_atomically(args.doc, f"{head}{BEGIN}\n{text}{END}{tail}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
