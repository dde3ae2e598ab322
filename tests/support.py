"""Helpers shared by several test modules (no test module imports another one).

Fixtures stay in ``conftest.py``; plain functions and constants used by more than one
test file live here.
"""

from __future__ import annotations

import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def python_packages() -> dict[str, Path]:
    """The project's top-level Python packages, as ``pyproject.toml`` packages them.

    Name -> directory, from ``[tool.setuptools.packages.find]`` (``where`` x ``include``):
    the packages ``pip install .`` installs, which are the ones the tests walk.
    """
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())
    find = config["tool"]["setuptools"]["packages"]["find"]
    names = sorted(pattern.rstrip("*") for pattern in find["include"])
    packages = {}
    for where in find["where"]:
        for name in names:
            directory = ROOT / where / name
            if (directory / "__init__.py").is_file():
                packages[name] = directory
    missing = set(names) - set(packages)
    assert not missing, f"pyproject.toml includes packages not found: {sorted(missing)}"
    return packages
