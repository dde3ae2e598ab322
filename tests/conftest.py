"""Shared fixtures: the project environment and throw-away copies of cases."""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import pytest
from casesetup import set_parameters as set_parameters  # the tests' import point
from support import CASES as CASES
from support import ROOT as ROOT
from support import TEST_CASES as TEST_CASES


def _require_env() -> None:
    # make test sources scripts/env.sh; a bare `pytest` would find no solver.
    if "SOLVER_PREFIX" not in os.environ:
        raise RuntimeError("run the tests through `make test` (it sources scripts/env.sh)")


def run(cmd: list[str] | str, cwd: Path, timeout: float = 1200) -> subprocess.CompletedProcess:
    """Run a command in ``cwd``; on failure, raise with the tail of its output."""
    _require_env()
    proc = subprocess.run(
        cmd,
        cwd=cwd,
        shell=isinstance(cmd, str),
        capture_output=True,
        text=True,
        timeout=timeout,
    )
    if proc.returncode != 0:
        tail = "\n".join((proc.stdout + proc.stderr).splitlines()[-40:])
        raise AssertionError(f"{cmd} failed in {cwd} (rc {proc.returncode}):\n{tail}")
    return proc


def copy_case(source: Path, dest_parent: Path, name: str | None = None) -> Path:
    """Copy a case directory without any results it may hold."""
    dest = dest_parent / (name or source.name)
    shutil.copytree(
        source,
        dest,
        ignore=shutil.ignore_patterns("processor*", "postProcessing", "log.*", "[1-9]*", "0.*"),
    )
    return dest


@pytest.fixture
def case_copy(tmp_path: Path):
    """Factory: ``case_copy("freeFall")`` -> a fresh copy of ``cases/freeFall``."""

    def make(name: str, where: Path = CASES, as_name: str | None = None) -> Path:
        return copy_case(where / name, tmp_path, as_name)

    return make
