"""The report's sections: each computes what the run supports, or says why it cannot.

A section function takes the `RunData` and the output directory, writes its CSV tables
and PNG figures there, and returns a `Section`; when the run lacks what it needs it
raises `SkipSection` with the reason (naming the missing file or parameter).
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from postprocessing.rundata import RunData
from postprocessing.sections.air_section import air_section
from postprocessing.sections.collisions_section import collisions_section
from postprocessing.sections.common import Row, Section, SkipSection, definition, write_csv
from postprocessing.sections.deposit_section import deposit_section
from postprocessing.sections.fidelity_section import fidelity_section
from postprocessing.sections.momentum_section import momentum_section
from postprocessing.sections.particles_section import particles_section
from postprocessing.sections.rebound_section import rebound_section
from postprocessing.sections.run_section import run_section
from postprocessing.sections.shooting_section import shooting_section

__all__ = [
    "SECTIONS",
    "Row",
    "Section",
    "SkipSection",
    "definition",
    "run_section",
    "write_csv",
]

SECTIONS: tuple[tuple[str, Callable[[RunData, Path], Section]], ...] = (
    ("air", air_section),
    ("particles", particles_section),
    ("collisions", collisions_section),
    ("rebound", rebound_section),
    ("deposit", deposit_section),
    ("momentum", momentum_section),
    ("fidelity", fidelity_section),
    ("shooting", shooting_section),
)
