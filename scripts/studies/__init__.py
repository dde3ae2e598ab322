"""Studies over many runs of one case: the fidelity ladder and the stiff and extreme suite.

``python -m studies ladder CASE`` clones the case once per level of the fidelity ladder
(mesh level, CFD step control, DEM step, coupling interval, smoothing length, coupling
mode; SPEC section 8), runs the levels with a back-end, and writes the error of each
level in the headline metrics against the reference run, with its wall time, as a table
and a Pareto plot (docs/studies.md). ``python -m studies stiff CASE`` runs the stiff and
extreme suite of SPEC section 7: each case runs stably or is refused before compute.

Layers: this package sits above ``postprocessing`` (each level's metrics are its
report's ``metrics.json``) and ``casesetup`` (parameters are set through
`casesetup.set_parameters`, checks are ``python -m casesetup`` verbs).
"""

from studies.backends import LocalBackend
from studies.fidelity import collect
from studies.plan import Level, Study, plan_study
from studies.runner import run_level

__all__ = ["Level", "LocalBackend", "Study", "collect", "plan_study", "run_level"]
