"""LIGGGHTS text dumps of the shooting scene (``DEM/post/shooting/``, docs/seed000.md).

- ``zone_<step>.dump`` (``dump custom``): the particles in the arrival zone, columns
  ``id type radius mass x y z vx vy vz``;
- ``contacts_<step>.dump`` (``dump local``): every contact of the pair style, columns
  ``c_contacts[1] c_contacts[2] c_contacts[7]`` = ids and bond state (1 intact);
- ``final.dump`` (``write_dump``): every particle at the end.

LIGGGHTS writes a dump file at once when its step comes, so only the last file of a killed
run can be cut short; a file whose row count disagrees with its header is refused
(:class:`CorruptInputError`), and :func:`find_dumps` leaves such a last file out and
reports it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from postprocessing.errors import CorruptInputError

INTACT = 1.0  # bond state of an intact contact bond


@dataclass(frozen=True)
class Dump:
    """One dump file.

    Attributes
    ----------
    path : Path
    step : int
        DEM step of the dump.
    columns : dict of str to ndarray
        Column name (as in the file's ITEM line) -> values, one per row.
    """

    path: Path
    step: int
    columns: dict[str, NDArray[np.float64]]

    def __len__(self) -> int:
        return len(next(iter(self.columns.values()))) if self.columns else 0

    def __getitem__(self, name: str) -> NDArray[np.float64]:
        return self.columns[name]


def read_dump(path: Path) -> Dump:
    """Read a ``dump custom`` or ``dump local`` text file (checked against its header)."""
    with path.open() as handle:
        head = [handle.readline().rstrip("\n") for _ in range(9)]
        try:
            if head[0] != "ITEM: TIMESTEP" or not head[2].startswith("ITEM: NUMBER OF"):
                raise ValueError(head[0])
            step, count = int(head[1]), int(head[3])
            if not (head[8].startswith("ITEM: ATOMS") or head[8].startswith("ITEM: ENTRIES")):
                raise ValueError(head[8])
        except (ValueError, IndexError) as exc:
            raise CorruptInputError(
                path, "not a LIGGGHTS dump (TIMESTEP, NUMBER OF, BOX, ATOMS)"
            ) from exc
        names = head[8].split()[2:]
        try:
            rest = handle.read()
            data = (
                np.loadtxt(rest.splitlines(), dtype=float, ndmin=2)
                if rest.strip()
                else np.empty((0, len(names)))
            )
        except ValueError as exc:
            raise CorruptInputError(path, f"unreadable rows: {exc}") from exc
    if data.shape != (count, len(names)):
        raise CorruptInputError(
            path, f"header says {count} rows of {len(names)} columns, file has {data.shape}"
        )
    return Dump(path, step, {name: data[:, k] for k, name in enumerate(names)})


def find_dumps(directory: Path, prefix: str) -> tuple[list[Path], list[Path]]:
    """``<prefix>_<step>.dump`` files of ``directory`` in step order, and the unreadable
    last one (a killed run), if any."""
    pattern = re.compile(rf"^{re.escape(prefix)}_(\d+)\.dump$")
    found = sorted(
        (int(m.group(1)), p)
        for p in directory.glob(f"{prefix}_*.dump")
        if (m := pattern.match(p.name))
    )
    paths = [p for _, p in found]
    bad: list[Path] = []
    if paths:
        try:
            read_dump(paths[-1])
        except CorruptInputError:
            bad.append(paths.pop())
    return paths, bad
