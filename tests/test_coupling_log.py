"""The coupling.dat reader (postprocessing.coupling_log): columns by their header name."""

from __future__ import annotations

from pathlib import Path

import pytest

from postprocessing.coupling_log import LOG_DIR, LOG_FILE, read_coupling_log
from postprocessing.errors import CorruptInputError, MissingInputError


def _write(run: Path, text: str) -> Path:
    path = run / LOG_FILE
    path.parent.mkdir(parents=True)
    path.write_text(text)
    return path


def test_columns_by_name(tmp_path: Path) -> None:
    _write(tmp_path, "# time nParticles momentumError\n0.001 10 1e-15\n0.002 12 2e-15\n")
    log = read_coupling_log(tmp_path)
    assert log["time"].tolist() == [0.001, 0.002]
    assert log["nParticles"].tolist() == [10, 12]
    one = read_coupling_log(_write(tmp_path / "one", "# time n\n0.5 3\n"))
    assert one["n"].tolist() == [3.0], "a one-step log is one row, not a flat vector"


def test_resumed_run_joined(tmp_path: Path) -> None:
    """A run stopped after t = 0.3 (its last checkpoint 0.2) and resumed from 0.2: the
    steps the first attempt made past 0.2 were made again and appear once."""
    _write(tmp_path, "# time n\n0.1 1\n0.2 2\n0.3 3\n")
    resumed = tmp_path / LOG_DIR / "0.2" / "coupling.dat"
    resumed.parent.mkdir(parents=True)
    resumed.write_text("# time n\n0.3 30\n0.4 40\n")
    log = read_coupling_log(tmp_path)
    assert log["time"].tolist() == [0.1, 0.2, 0.3, 0.4]
    assert log["n"].tolist() == [1, 2, 30, 40]
    resumed.write_text("# time m\n0.3 30\n")
    with pytest.raises(CorruptInputError, match="columns differ"):
        read_coupling_log(tmp_path)


def test_bad_logs_refused(tmp_path: Path) -> None:
    with pytest.raises(MissingInputError):
        read_coupling_log(tmp_path)
    _write(tmp_path, "# time n\n0.1 1 2\n")
    with pytest.raises(CorruptInputError, match="3 columns but the header names 2"):
        read_coupling_log(tmp_path)
    with pytest.raises(CorruptInputError, match="header"):
        read_coupling_log(_write(tmp_path / "b", "0.1 1\n"))
