"""Reading and writing the ASCII files of an OpenFOAM ``constant/polyMesh``.

Only what the mesh generator needs: points, faces (as sizes and one flat label array),
owner, neighbour, and the boundary file's patches. Files are written under a temporary
name and renamed, so a killed run leaves no half-written mesh file.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from casesetup.atomic import write_atomic

from mesh.errors import MeshError

_BANNER = (
    "/*--------------------------------*- C++ -*----------------------------------*\\\n"
    "  shotcrete-cfd-dem mesh generator (python -m mesh)\n"
    "\\*---------------------------------------------------------------------------*/\n"
)


def _body(path: Path) -> str:
    """The text between the outer parentheses of an ASCII OpenFOAM list file."""
    text = path.read_text()
    if re.search(r"^\s*format\s+binary\s*;", text, re.M):
        raise MeshError(f"{path} is binary; only ASCII polyMesh files are read")
    header_end = text.index("//", text.index("FoamFile"))
    match = re.search(r"^\d+\s*\(", text[header_end:], re.M)
    if match is None:
        raise MeshError(f"{path} holds no list")
    start = header_end + match.end()
    return text[start : text.rindex(")")]


def read_labels(path: Path) -> np.ndarray:
    """A labelList file (owner, neighbour)."""
    return np.array(_body(path).split(), dtype=np.int64)


def read_points(path: Path) -> np.ndarray:
    """The points file, shape (n, 3) [m]."""
    flat = _body(path).replace("(", " ").replace(")", " ").split()
    return np.array(flat, dtype=float).reshape(-1, 3)


def read_faces(path: Path) -> tuple[np.ndarray, np.ndarray]:
    """The faces file as (vertex count of each face, all vertex labels in one array)."""
    body = _body(path)
    sizes = np.array(re.findall(r"(\d+)\(", body), dtype=np.int64)
    if sizes.size == 0:
        raise MeshError(f"{path} holds no faces")
    tokens = np.array(body.replace("(", " ").replace(")", " ").split(), dtype=np.int64)
    starts = np.cumsum(np.concatenate([[0], sizes[:-1] + 1]))
    keep = np.ones(len(tokens), dtype=bool)
    keep[starts] = False  # the count in front of each face
    return sizes, tokens[keep]


@dataclass
class Patch:
    """One entry of the boundary file: its name, faces and the rest of its text."""

    name: str
    n_faces: int
    start_face: int
    body: str  # the entries other than nFaces and startFace, one per line


def read_boundary(path: Path) -> list[Patch]:
    """The patches of a boundary file, in order."""
    text = path.read_text()
    text = text[text.index("//", text.index("FoamFile")) :]
    patches = []
    for match in re.finditer(r"^\s*(\w+)\s*\{([^}]*)\}", text, re.M):
        body = match.group(2)
        n = re.search(r"nFaces\s+(\d+)\s*;", body)
        start = re.search(r"startFace\s+(\d+)\s*;", body)
        if n is None or start is None:
            raise MeshError(f"{path}: patch {match.group(1)} has no nFaces/startFace")
        rest = [
            line.strip()
            for line in body.strip().splitlines()
            if line.strip() and not re.match(r"\s*(nFaces|startFace)\b", line)
        ]
        patches.append(Patch(match.group(1), int(n.group(1)), int(start.group(1)), "\n".join(rest)))
    return patches


def _write(path: Path, cls: str, text: str, note: str | None = None) -> None:
    header = (
        f"{_BANNER}FoamFile\n{{\n    version     2.0;\n    format      ascii;\n"
        f"    class       {cls};\n"
        + (f'    note        "{note}";\n' if note else "")
        + f'    location    "constant/polyMesh";\n    object      {path.name};\n}}\n'
        "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n"
    )
    write_atomic(path, header + text)


def write_faces(path: Path, sizes: np.ndarray, flat: np.ndarray) -> None:
    """Write a faces file, ``n(a b c ...)`` a line, from vertex counts and labels."""
    offsets = np.concatenate([[0], np.cumsum(sizes)])
    lines = np.empty(len(sizes), dtype=object)
    for n in np.unique(sizes):
        which = np.flatnonzero(sizes == n)
        labels = flat[offsets[which][:, None] + np.arange(n)]
        # One C-level format of the whole group, one line per face.
        template = f"{n}(" + " ".join(["%d"] * n) + ")"
        lines[which] = ("\n".join([template] * len(which)) % tuple(labels.ravel())).split("\n")
    _write(path, "faceList", f"{len(sizes)}\n(\n" + "\n".join(lines) + "\n)\n")


def write_labels(path: Path, labels: np.ndarray, note: str) -> None:
    """Write a labelList file (owner, neighbour) with OpenFOAM's size note."""
    _write(
        path,
        "labelList",
        f"{len(labels)}\n(\n" + "\n".join(labels.astype(str)) + "\n)\n",
        note=note,
    )


def write_boundary(path: Path, patches: list[Patch]) -> None:
    """Write the boundary file of ``patches``."""
    entries = []
    for p in patches:
        lines = [*p.body.splitlines(), f"nFaces {p.n_faces};", f"startFace {p.start_face};"]
        entries.append(
            f"    {p.name}\n    {{\n" + "".join(f"        {x}\n" for x in lines) + "    }"
        )
    _write(path, "polyBoundaryMesh", f"{len(patches)}\n(\n" + "\n".join(entries) + "\n)\n")
