"""Case set-up: the one parameter file of a case, and what is derived from it.

Every case directory has a ``caseParameters`` file (OpenFOAM dictionary syntax).
OpenFOAM dictionaries read it directly (``#include "$FOAM_CASE/caseParameters"``);
this package validates it and writes the LIGGGHTS variable file and the mesh from it.
"""

from casesetup.errors import ParameterError
from casesetup.parameters import CaseParameters, load_parameters, set_parameters

__all__ = ["CaseParameters", "ParameterError", "load_parameters", "set_parameters"]
