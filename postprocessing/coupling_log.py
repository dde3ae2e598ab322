"""The coupled solver's per-step log, ``coupling.dat``, read by column name.

``cfdDemFoam`` writes ``postProcessing/cfdDemCoupling/<startTime>/coupling.dat``
(``coupling/src/cfdDemCoupling/couplingLog.H``), one file per attempt of a run (a resumed
run starts a new one at its checkpoint's time): one line per CFD step, a header line
``# name name ...`` naming every column (``time nParticles ... momentumError ...
deltaT nDemSteps ... wall<Part> cpu<Part> iter<Solve>``). Reading it by name keeps a
reader right when the solver adds a column.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from postprocessing.errors import CorruptInputError, MissingInputError

LOG_DIR = Path("postProcessing") / "cfdDemCoupling"
LOG_FILE = LOG_DIR / "0" / "coupling.dat"  # the first attempt's
# A row at most this far past a restart's start time was written before the checkpoint
TIME_TOLERANCE = 1e-12


def read_coupling_log(path: str | Path) -> dict[str, np.ndarray]:
    """The columns of a ``coupling.dat`` by name, one float array per column.

    Parameters
    ----------
    path : str or Path
        One file, or a run directory: then every attempt's file under `LOG_DIR`, in the
        order of their start times, joined. A restart from t_r supersedes what earlier
        attempts logged after t_r (the steps a stopped attempt made past its last
        checkpoint, made again by the resumed one): those rows are left out, so each
        step of the run appears once, in time order.

    Raises
    ------
    MissingInputError
        No such file.
    CorruptInputError
        No ``#`` header, rows whose column count differs from the header's, or attempts
        whose headers differ.
    """
    path = Path(path)
    if not path.is_dir():
        return _read_one(path)
    files = sorted(path.glob(f"{LOG_DIR}/*/coupling.dat"), key=lambda f: float(f.parent.name))
    if not files:
        raise MissingInputError(path / LOG_FILE, "no coupling log (cfdDemFoam writes one per run)")
    log = _read_one(files[0])
    for later in files[1:]:
        more = _read_one(later)
        if list(more) != list(log):
            raise CorruptInputError(later, f"its columns differ from those of {files[0]}")
        kept = log["time"] <= float(later.parent.name) + TIME_TOLERANCE
        log = {name: np.concatenate([column[kept], more[name]]) for name, column in log.items()}
    return log


def _read_one(path: Path) -> dict[str, np.ndarray]:
    """The columns of one ``coupling.dat`` file (see `read_coupling_log`)."""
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
