"""The coupling.dat reader (postprocessing.coupling_log): columns by their header name."""

from __future__ import annotations

from pathlib import Path

import pytest

from postprocessing.coupling_log import LOG_FILE, read_coupling_log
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


def test_bad_logs_refused(tmp_path: Path) -> None:
    with pytest.raises(MissingInputError):
        read_coupling_log(tmp_path)
    _write(tmp_path, "# time n\n0.1 1 2\n")
    with pytest.raises(CorruptInputError, match="3 columns but the header names 2"):
        read_coupling_log(tmp_path)
    with pytest.raises(CorruptInputError, match="header"):
        read_coupling_log(_write(tmp_path / "b", "0.1 1\n"))
