"""The coupled solver's per-step log, ``coupling.dat``, read by column name.

``cfdDemFoam`` writes ``postProcessing/cfdDemCoupling/<startTime>/coupling.dat``
(``coupling/src/cfdDemCoupling/couplingLog.H``): one line per CFD step, a header line
``# name name ...`` naming every column (``time nParticles ... momentumError ...
deltaT nDemSteps ... wall<Part> cpu<Part> iter<Solve>``). Reading it by name keeps a
reader right when the solver adds a column.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from postprocessing.errors import CorruptInputError, MissingInputError

LOG_FILE = Path("postProcessing") / "cfdDemCoupling" / "0" / "coupling.dat"


def read_coupling_log(path: str | Path) -> dict[str, np.ndarray]:
    """The columns of a ``coupling.dat`` by name, one float array per column.

    Parameters
    ----------
    path : str or Path
        The file, or a run directory (its `LOG_FILE`).

    Raises
    ------
    MissingInputError
        No such file.
    CorruptInputError
        No ``#`` header, or rows whose column count differs from the header's.
    """
    path = Path(path)
    if path.is_dir():
        path = path / LOG_FILE
    if not path.is_file():
        raise MissingInputError(path, "no coupling log (cfdDemFoam writes one per run)")
    with path.open() as f:
        header = f.readline()
    if not header.startswith("#"):
        raise CorruptInputError(path, "the first line is not the '# name ...' header")
    names = header.lstrip("#").split()
    data = np.loadtxt(path, ndmin=2)
    if data.size and data.shape[1] != len(names):
        raise CorruptInputError(path, f"{data.shape[1]} columns but the header names {len(names)}")
    data = data.reshape(-1, len(names))
    return {name: data[:, k] for k, name in enumerate(names)}
