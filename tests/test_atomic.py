"""The one atomic writer (casesetup.atomic): whole files, no temporaries left, usual mode."""

from __future__ import annotations

import os
import stat
from pathlib import Path

import pytest
from casesetup.atomic import write_atomic


def test_whole_file_and_no_temporary_left(tmp_path: Path) -> None:
    target = tmp_path / "sub" / "out.txt"
    write_atomic(target, "one\n")
    write_atomic(target, "two\n")
    assert target.read_text() == "two\n"
    assert [p.name for p in target.parent.iterdir()] == ["out.txt"]


def test_mode_is_a_plain_open_s(tmp_path: Path) -> None:
    # mkstemp's 0600 would make generated case files unreadable to a cluster group.
    umask = os.umask(0o022)
    try:
        target = tmp_path / "new.txt"
        write_atomic(target, "x")
        assert stat.S_IMODE(target.stat().st_mode) == 0o644
        target.chmod(0o640)
        write_atomic(target, "y")
        assert stat.S_IMODE(target.stat().st_mode) == 0o640
    finally:
        os.umask(umask)


def test_failed_write_keeps_the_old_file(tmp_path: Path) -> None:
    target = tmp_path / "keep.txt"
    write_atomic(target, "old")
    with pytest.raises(TypeError):
        write_atomic(target, 42)  # type: ignore[arg-type]
    assert target.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["keep.txt"]
