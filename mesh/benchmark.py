"""Benchmark: cells, meshing time and quality of every scene at every level.

``python -m mesh.benchmark [--scenes ...] [--levels ...] [--doc docs/mesh.md]`` meshes
cases/shotcrete's parameters in throw-away copies, prints one row per run and puts the
rows into the table between the ``benchmark`` markers of the doc (atomically; rows of
runs not redone stay). Times are wall times on the machine it runs on; they are
measured here, never asserted in tests.
"""

from __future__ import annotations

import argparse
import os
import platform
import shutil
import tempfile
from datetime import date
from pathlib import Path

from casesetup.atomic import write_atomic
from casesetup.mesh_spec import LEVELS, SCENES

from mesh.build import MeshResult, build_mesh

ROOT = Path(__file__).resolve().parents[1]
BEGIN, END = "<!-- benchmark:begin -->", "<!-- benchmark:end -->"
HEADER = (
    "| scene | level | cells | cell shapes | gmsh [s] | gmshToFoam + checkMesh [s] | "
    "total [s] | checkMesh | max non-ortho [deg] | max skewness | min cell volume [m3] | "
    "min h_Co, x > 0 [mm] (x, r [m]) | min h_x, x > 0 [mm] (x, r [m]) | "
    "modelled-jet Courant length L [mm] (x, r [m]), / nozzle's |\n"
    "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
)


def row(result: MeshResult) -> str:
    """One Markdown table row for a mesh run."""
    q = result.check.quality
    shapes = ", ".join(f"{n} {t}" for t, n in result.check.cell_types.items())
    courant = ["-", "-", "-"]
    if result.courant is not None and result.hot_spots is not None:
        courant = [f"{1e3 * m.length:.3g} ({m.x:.3f}, {m.r:.3f})" for m in result.courant]
        (cell, *_), reference = result.hot_spots
        courant.append(
            f"{1e3 * cell.length:.3g} ({cell.x:.3f}, {cell.r:.3f}), {cell.length / reference:.2f}"
        )
    return (
        f"| {result.spec.scene} | {result.spec.level} | {result.cells} | {shapes} | "
        f"{result.gmsh_seconds:.1f} | {result.foam_seconds:.1f} | {result.total_seconds:.1f} | "
        f"{result.check.verdict} | {q['maxNonOrthogonality']:.1f} | {q['maxSkewness']:.2f} | "
        f"{q['minVolume']:.3g} | {courant[0]} | {courant[1]} | {courant[2]} |"
    )


def run(scenes: list[str], levels: list[str], parameters: Path) -> list[str]:
    """Mesh each scene at each level in a temporary case; return the table rows."""
    rows = []
    for scene in scenes:
        for level in levels:
            with tempfile.TemporaryDirectory(prefix="mesh-benchmark-") as tmp:
                case = Path(tmp)
                shutil.copy(parameters, case / "caseParameters")
                rows.append(row(build_mesh(case, level=level, scene=scene)))
            print(rows[-1], flush=True)
    return rows


def _key(line: str) -> tuple[int, int]:
    """Sort key of a table row: scene, then level, in their usual order."""
    scene, level = (cell.strip() for cell in line.split("|")[1:3])
    return SCENES.index(scene), LEVELS.index(level)


def update_doc(doc: Path, rows: list[str], parameters: Path) -> None:
    """Put ``rows`` into the benchmark table of ``doc``, keeping rows of runs not redone."""
    text = doc.read_text()
    if BEGIN not in text or END not in text:
        raise SystemExit(f"{doc} has no {BEGIN} ... {END} block")
    head, rest = text.split(BEGIN, 1)
    block, tail = rest.split(END, 1)
    table = {}
    for line in [*block.splitlines(), *rows]:
        if line.startswith("| ") and line.split("|")[1].strip() in SCENES:
            table[_key(line)] = line
    source = os.path.relpath(parameters, ROOT)
    note = (
        f"Last updated {date.today().isoformat()} by `python -m mesh.benchmark` on {source}, "
        f"{platform.machine()}, {os.cpu_count()} cores shared with other work while it ran "
        "(times are wall times, gmsh single-threaded)."
    )
    lines = [BEGIN, note, "", HEADER, *(table[k] for k in sorted(table)), END]
    write_atomic(doc, head + "\n".join(lines) + tail)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m mesh.benchmark")
    parser.add_argument("--scenes", nargs="+", choices=SCENES, default=list(SCENES))
    parser.add_argument("--levels", nargs="+", choices=LEVELS, default=list(LEVELS))
    parser.add_argument(
        "--parameters", type=Path, default=ROOT / "cases" / "shotcrete" / "caseParameters"
    )
    parser.add_argument("--doc", type=Path, help="Markdown file whose table to rewrite")
    args = parser.parse_args(argv)
    print(HEADER, flush=True)
    rows = run(args.scenes, args.levels, args.parameters.resolve())
    if args.doc is not None:
        update_doc(args.doc, rows, args.parameters.resolve())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
