"""Which parameters changed between two copies of a case's ``caseParameters``."""

from __future__ import annotations

from pathlib import Path

from casesetup import load_parameters


def _shown(value: object) -> str:
    return "(absent)" if value is _ABSENT else str(value)


_ABSENT = object()


def parameter_changes(old: Path, new: Path, sections: list[str] | None = None) -> list[str]:
    """``section/key: old -> new`` for every entry that differs, in file order.

    Parameters
    ----------
    old, new : Path
        Two parameter files (e.g. the copy a step recorded and the case's current one).
    sections : list of str, optional
        Only entries of these top-level sections.
    """
    before = dict(load_parameters(old).flat())
    after = dict(load_parameters(new).flat())
    names = list(after) + [k for k in before if k not in after]
    out = []
    for name in names:
        if sections is not None and name.split("/", 1)[0] not in sections:
            continue
        a, b = before.get(name, _ABSENT), after.get(name, _ABSENT)
        if a != b:
            out.append(f"{name}: {_shown(a)} -> {_shown(b)}")
    return out
