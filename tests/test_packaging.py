"""`pip install .` gives working packages and the three commands, outside the tree.

The tree is copied (the packaged directories, pyproject.toml, README.md, LICENSE) and
installed with `pip install --no-deps --no-build-isolation --no-index` into a fresh venv:
no network, the build backend is the lock's setuptools. The fresh venv sees the project
venv's packages (numpy, gmsh, pyvista, pip, setuptools) through a ``.pth`` file;
``--system-site-packages`` would show the base interpreter's packages instead, not the
project venv's. Every command then runs with no PYTHONPATH, from outside the tree, so
what it imports is what was installed.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

import pytest
from support import ROOT, python_packages

COMMANDS = {
    "shotcrete-mesh": "python -m mesh",
    "shotcrete-casesetup": "python -m casesetup",
    "shotcrete-report": "python -m postprocessing",
}


def _packaged_sources(dest: Path) -> list[Path]:
    """Copy what the build reads to ``dest``; return the package directories copied."""
    for name in ("pyproject.toml", "README.md", "LICENSE"):
        shutil.copy2(ROOT / name, dest / name)
    packages = list(python_packages().values())
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc")
    for source in packages:
        shutil.copytree(source, dest / source.relative_to(ROOT), ignore=ignore)
    return packages


def _clean_env(venv: Path) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    env["PATH"] = f"{venv / 'bin'}{os.pathsep}{env['PATH']}"
    return env


def _check(cmd: list[str], cwd: Path, env: dict[str, str]) -> str:
    proc = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, f"{cmd} (rc {proc.returncode}):\n{proc.stdout}{proc.stderr}"
    return proc.stdout


@pytest.fixture(scope="module")
def installed(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, list[Path]]:
    """A fresh venv with the tree installed into it, and the tree's package directories."""
    work = tmp_path_factory.mktemp("packaging")
    source = work / "src"
    source.mkdir()
    packages = _packaged_sources(source)
    venv = work / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True)
    python = venv / "bin" / "python"
    site = subprocess.run(
        [str(python), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
        check=True,
        capture_output=True,
        text=True,
    ).stdout.strip()
    project_site = {sysconfig.get_paths()["purelib"], sysconfig.get_paths()["platlib"]}
    (Path(site) / "project_venv.pth").write_text("\n".join(sorted(project_site)) + "\n")
    env = _clean_env(venv)
    pip = [str(python), "-m", "pip", "install", "-q", "--disable-pip-version-check"]
    _check([*pip, "--no-deps", "--no-build-isolation", "--no-index", str(source)], work, env)
    return venv, packages


def test_every_package_module_is_installed(installed: tuple[Path, list[Path]]) -> None:
    venv, packages = installed
    python = venv / "bin" / "python"
    env = _clean_env(venv)
    for package in packages:
        where = _check(
            [str(python), "-c", f"import {package.name}; print({package.name}.__file__)"],
            venv.parent,
            env,
        )
        installed_dir = Path(where.strip()).parent
        assert installed_dir.is_relative_to(venv), f"{package.name} imported from {where}"
        # the modules and the data files they read (the metrics schema)
        tree = {p.relative_to(package) for ext in ("py", "json") for p in package.rglob(f"*.{ext}")}
        copied = {
            p.relative_to(installed_dir)
            for ext in ("py", "json")
            for p in installed_dir.rglob(f"*.{ext}")
        }
        assert tree <= copied, f"{package.name}: not installed: {sorted(tree - copied)}"


@pytest.mark.parametrize("package", ["runcontrol", "studies", "casesetup.shooting"])
def test_module_help_from_the_install(installed: tuple[Path, list[Path]], package: str) -> None:
    # The tools without a command of their own run as `python -m` from the install too.
    venv, _ = installed
    out = _check(
        [str(venv / "bin" / "python"), "-m", package, "--help"], venv.parent, _clean_env(venv)
    )
    assert out.startswith(f"usage: python -m {package}"), out


@pytest.mark.parametrize("command", sorted(COMMANDS))
def test_console_script_help(installed: tuple[Path, list[Path]], command: str) -> None:
    venv, _ = installed
    script = venv / "bin" / command
    assert script.is_file(), f"{command} not installed"
    out = _check([str(script), "--help"], venv.parent, _clean_env(venv))
    assert out.startswith(f"usage: {COMMANDS[command]}"), out


def test_every_tree_package_is_packaged() -> None:
    # A package on the tree's PYTHONPATH (the root and scripts/, scripts/env.sh) that
    # pyproject.toml does not include would import in the tree and fail once installed.
    in_tree = {
        init.parent.name
        for where in (ROOT, ROOT / "scripts")
        for init in where.glob("*/__init__.py")
    }
    assert in_tree == set(python_packages()), f"tree {sorted(in_tree)} != pyproject"
