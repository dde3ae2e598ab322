"""Reading a case's ``caseParameters`` file with typed, checked access."""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from casesetup.errors import ParameterError

PARAMETER_FILE = "caseParameters"

Value = Any


@dataclass(frozen=True)
class CaseParameters:
    """The nested entries of a parameter file, addressed as ``"section/key"``."""

    entries: Mapping[str, Value]
    source: Path

    def get(self, name: str) -> Value:
        """Return the raw entry ``name`` (``"a/b/c"``); raise if it is missing."""
        node: Value = self.entries
        for part in name.split("/"):
            if not isinstance(node, Mapping) or part not in node:
                raise ParameterError(f"{self.source}: parameter {name} is missing")
            node = node[part]
        return node

    def has(self, name: str) -> bool:
        """Whether the entry ``name`` exists."""
        try:
            self.get(name)
        except ParameterError:
            return False
        return True

    def scalar(
        self,
        name: str,
        *,
        gt: float | None = None,
        ge: float | None = None,
        le: float | None = None,
        lt: float | None = None,
    ) -> float:
        """Return ``name`` as a float, checked against the given bounds."""
        value = self.get(name)
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ParameterError(f"{self.source}: parameter {name} = {value!r} is not a number")
        value = float(value)
        checks = (
            (gt, lambda v, b: v > b, ">"),
            (ge, lambda v, b: v >= b, ">="),
            (le, lambda v, b: v <= b, "<="),
            (lt, lambda v, b: v < b, "<"),
        )
        for bound, ok, op in checks:
            if bound is not None and not ok(value, bound):
                raise ParameterError(
                    f"{self.source}: parameter {name} = {value:g} must be {op} {bound:g}"
                )
        return value

    def vector(self, name: str, size: int = 3) -> tuple[float, ...]:
        """Return ``name`` as a tuple of ``size`` floats."""
        value = self.get(name)
        try:
            items = tuple(float(v) for v in value)
        except TypeError as exc:
            raise ParameterError(
                f"{self.source}: parameter {name} = {value!r} is not a list of numbers"
            ) from exc
        if len(items) != size:
            raise ParameterError(
                f"{self.source}: parameter {name} has {len(items)} components, expected {size}"
            )
        return items

    def word(self, name: str, choices: tuple[str, ...] | None = None) -> str:
        """Return ``name`` as a string, optionally one of ``choices``."""
        value = self.get(name)
        if isinstance(value, bool) and choices is not None:
            # foamlib reads the words on/off (yes/no, true/false) as switches
            switch = "on" if value else "off"
            value = switch if switch in choices else value
        if not isinstance(value, str):
            raise ParameterError(f"{self.source}: parameter {name} = {value!r} is not a word")
        if choices is not None and value not in choices:
            raise ParameterError(
                f"{self.source}: parameter {name} = {value} is not one of {', '.join(choices)}"
            )
        return value

    def flat(self) -> Iterator[tuple[str, Value]]:
        """All leaf entries as ``("section/key", value)``, in file order."""

        def walk(prefix: str, node: Mapping[str, Value]) -> Iterator[tuple[str, Value]]:
            for key, value in node.items():
                name = f"{prefix}/{key}" if prefix else str(key)
                if isinstance(value, Mapping):
                    yield from walk(name, value)
                else:
                    yield name, value

        yield from walk("", self.entries)


def load_parameters(path: str | Path) -> CaseParameters:
    """Read a parameter file, or the ``caseParameters`` file of a case directory."""
    from foamlib import FoamFile

    path = Path(path)
    if path.is_dir():
        path = path / PARAMETER_FILE
    if not path.is_file():
        raise FileNotFoundError(f"parameter file {path} not found")
    try:
        entries = FoamFile(path).as_dict()
    except Exception as exc:  # foamlib raises several parse error types
        raise ParameterError(f"{path}: cannot parse parameter file: {exc}") from exc
    entries.pop("FoamFile", None)
    return CaseParameters(entries=entries, source=path)


def set_parameters(case: str | Path, entries: Mapping[str, object]) -> None:
    """Set ``section/key`` entries of a case's ``caseParameters`` in place (studies, tests).

    Each name is a path of dictionary keys below the file's top level, e.g.
    ``"mesh/level"``; the sections must exist.
    """
    from foamlib import FoamFile

    with FoamFile(Path(case) / PARAMETER_FILE) as params:
        for name, value in entries.items():
            *sections, key = name.split("/")
            node = params
            for section in sections:
                node = node[section]
            node[key] = value
