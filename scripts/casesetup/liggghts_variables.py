"""The LIGGGHTS side of a case's parameters: a file of ``variable`` commands.

Every numeric leaf ``section/key`` of ``caseParameters`` becomes
``variable section_key equal <value>``; a list of numbers becomes one variable per
component, suffixed ``_x _y _z`` for 3-vectors and ``_0 _1 ...`` otherwise; a word
becomes an ``index`` variable. DEM input scripts ``include`` the file and refer to
``${section_key}``, so no number is copied by hand into an input script. Quantities
computed from the parameters (:mod:`casesetup.dem_derived`, e.g. ``insertion_velocity``)
follow under their own names.
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

from casesetup.atomic import write_atomic
from casesetup.dem_derived import derived_variables
from casesetup.errors import ParameterError
from casesetup.parameters import CaseParameters, Value

_XYZ = ("x", "y", "z")


# Entries whose value is a word that may be on/off: LIGGGHTS takes the word
# (`cohesion off`), not the number a switch becomes.
WORD_SWITCHES = frozenset({"contacts/cohesionModel"})


def _lammps_name(name: str) -> str:
    return name.replace("/", "_")


def variable_lines(params: CaseParameters) -> list[str]:
    """The ``variable`` commands for all entries of ``params`` and the derived quantities."""
    lines: list[str] = []
    for name, value in params.flat():
        if name in WORD_SWITCHES and isinstance(value, bool):
            value = "on" if value else "off"  # foamlib reads the word off as a switch
        lines.extend(_lines_for(_lammps_name(name), value))
    defined = {line.split()[1] for line in lines}
    derived = derived_variables(params)
    for name, value in derived.items():
        if name in defined:
            raise ParameterError(
                f"{params.source}: parameter {name.replace('_', '/', 1)} clashes with the "
                f"derived DEM variable {name}; rename it"
            )
        lines.append(f"variable {name} equal {value!r}")
    return lines


def _lines_for(name: str, value: Value) -> Iterable[str]:
    if isinstance(value, bool):
        yield f"variable {name} equal {int(value)}"
    elif isinstance(value, (int, float)):
        yield f"variable {name} equal {value!r}"
    elif isinstance(value, str):
        yield f"variable {name} index {value}"
    else:
        items = list(value)
        if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in items):
            suffixes = _XYZ if len(items) == 3 else tuple(str(i) for i in range(len(items)))
            for suffix, v in zip(suffixes, items, strict=True):
                yield f"variable {name}_{suffix} equal {v!r}"
        # Lists of words or nested lists are for Python-side tools only.


def write_variables(params: CaseParameters, path: Path) -> None:
    """Write the LIGGGHTS variable file for ``params`` to ``path``."""
    header = f"# Generated from {params.source.name} by casesetup; do not edit.\n"
    write_atomic(path, header + "\n".join(variable_lines(params)) + "\n")
