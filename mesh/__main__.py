"""Command line: ``python -m mesh CASE_DIR [--level LEVEL] [--scene SCENE]``.

Writes ``CASE_DIR/constant/polyMesh``, the DEM wall STL files in
``CASE_DIR/constant/geometry`` and ``CASE_DIR/log.mesh``, and prints the log. Exit
status 2 on bad input (one ``error: ...`` line naming the parameter, value and limit),
1 when meshing or checkMesh failed; in both cases the case is left untouched.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from casesetup import ParameterError
from casesetup.mesh_spec import LEVELS, SCENES

from mesh.build import build_mesh
from mesh.errors import MeshError


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m mesh", description=__doc__.splitlines()[0])
    parser.add_argument("case", type=Path, help="case directory with a caseParameters file")
    parser.add_argument("--level", choices=LEVELS, help="default: mesh/level")
    parser.add_argument("--scene", choices=SCENES, help="default: scene/type")
    args = parser.parse_args(argv)
    try:
        result = build_mesh(args.case, level=args.level, scene=args.scene)
    except (ParameterError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except MeshError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    print(result.log, end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
