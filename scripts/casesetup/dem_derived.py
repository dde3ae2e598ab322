"""Quantities the DEM input needs that are computed from the parameters, not given.

``python -m casesetup dem-variables`` writes them beside the plain parameters, so the
input scripts use ``${insertion_velocity}`` and never recompute or copy a number. Each
group is written only when the case has the sections it is computed from:

materials (``particles``, ``steel``)
    ``materials_particleYoungsModulus``, ``materials_steelYoungsModulus``: E = 2 G (1 + nu).
gravity (``dem/gravity`` a vector)
    ``gravity_magnitude``: |g| (LIGGGHTS takes magnitude and direction apart).
insertion (``particles/massRate``, ``geometry``), see :mod:`casesetup.insertion`
    ``insertion_velocity``, ``insertion_pumpingVelocity``, ``insertion_solidFraction``,
    ``insertion_extrudeLength``, ``insertion_inletX``, ``insertion_particleRate``;
    ``demDomain_xlo ... demDomain_zhi``: the DEM box, the jet domain of the geometry
    extended upstream over the insertion volume, and by one largest diameter all round.
slump test (``slump``), see :mod:`casesetup.slump`
    ``slumpCone_*`` (the cone at the case's level, lift speed and steps) and the DEM box
    ``demDomain_*`` around the floor and the lifted cone.
seed 000's shooting scene (``shooting``), see :mod:`casesetup.shooting.variables`
    ``shooting_*`` (velocity, segments, steps, target) and the DEM box ``demDomain_*``.
time-step guard (``timestepGuard``), see :mod:`casesetup.timestep_guard`
    ``timestepGuard_safeStep``, ``timestepGuard_impactSpeed`` (the speed used).
cohesion (``contacts/cohesionModel``: paste, bond or off)
    ``cohesion_paste``, ``cohesion_bond``: 1 for the chosen model, else 0 (LIGGGHTS's
    ``if`` compares numbers only). The ``paste`` section is checked
    (:func:`casesetup.paste.paste_law`) before any run.
"""

from __future__ import annotations

import math

from casesetup import contact_theory as ct
from casesetup import slump
from casesetup.insertion import insertion_plan
from casesetup.parameters import CaseParameters
from casesetup.paste import paste_law
from casesetup.shooting.variables import derived_variables as shooting_variables
from casesetup.timestep_guard import timestep_limits


def _materials(params: CaseParameters) -> dict[str, float]:
    out = {}
    for section, name in (("particles", "particle"), ("steel", "steel")):
        g = params.scalar(f"{section}/shearModulus", gt=0)
        nu = params.scalar(f"{section}/poissonsRatio", ge=0, lt=0.5)
        out[f"materials_{name}YoungsModulus"] = ct.youngs_modulus(g, nu)
    return out


def _insertion(params: CaseParameters) -> dict[str, float]:
    plan = insertion_plan(params)
    margin = max(params.vector("particles/diameters", 5))
    half = params.scalar("geometry/domainHalfWidth", gt=0)
    behind = params.scalar("geometry/domainBehindExit", ge=0)
    wall = params.scalar("geometry/wallDistance", gt=0)
    return {
        "insertion_velocity": plan.velocity,
        "insertion_pumpingVelocity": plan.pumping_velocity,
        "insertion_solidFraction": plan.solid_fraction,
        "insertion_extrudeLength": plan.extrude_length,
        "insertion_inletX": plan.inlet_x,
        "insertion_particleRate": sum(plan.particle_rates),
        "demDomain_xlo": min(plan.inlet_x - plan.extrude_length, -behind) - margin,
        "demDomain_xhi": wall + margin,
        "demDomain_ylo": -half - margin,
        "demDomain_yhi": half + margin,
        "demDomain_zlo": -half - margin,
        "demDomain_zhi": half + margin,
    }


# LIGGGHTS bins the box for its neighbour lists and its atom sorting in bins of half
# the neighbour cutoff; for particles 10x smaller than the aggregate in the shotcrete
# box that is ~2e9 bins, above LIGGGHTS's limits ("Too many neighbor bins", "Too many
# atom sorting bins"). Such a box gets wider bins, at most this many; any other keeps
# LIGGGHTS's own (and so its results bit for bit).
MAX_BINS = 1e7


def _bins(params: CaseParameters, box: dict[str, float]) -> dict[str, float]:
    """``demDomain_widenBins`` (1 or 0) and ``demDomain_binSize`` [m] for domain.lmp."""
    diameters = [float(d) for d in params.get("particles/diameters")]
    coat = (
        params.scalar("particles/contactRadiusOffset")
        if params.has("particles/contactRadiusOffset")
        else 0.0
    )
    cutoff = max(diameters) + 2 * coat + 0.5 * min(diameters)  # + skin (domain.lmp)
    volume = math.prod(box[f"demDomain_{a}hi"] - box[f"demDomain_{a}lo"] for a in "xyz")
    widest = (volume / MAX_BINS) ** (1 / 3)
    return {
        "demDomain_widenBins": float(widest > 0.5 * cutoff),
        "demDomain_binSize": max(0.5 * cutoff, widest),
    }


COHESION_MODELS = ("paste", "bond", "off")


def _cohesion(params: CaseParameters) -> dict[str, float]:
    model = params.word("contacts/cohesionModel", COHESION_MODELS)
    if model == "paste" or params.has("paste"):
        paste_law(params)
    return {"cohesion_paste": float(model == "paste"), "cohesion_bond": float(model == "bond")}


def derived_variables(params: CaseParameters) -> dict[str, float]:
    """The derived DEM variables of the case, by LIGGGHTS name."""
    out: dict[str, float] = {}
    if params.has("particles") and params.has("steel"):
        out.update(_materials(params))
    if params.has("dem/gravity") and not isinstance(params.get("dem/gravity"), (int, float)):
        out["gravity_magnitude"] = math.hypot(*params.vector("dem/gravity"))
    if params.has("particles/massRate") and params.has("geometry"):
        out.update(_insertion(params))
    if params.has("slump"):
        out.update(slump.derived_variables(params))
    if params.has("contacts/cohesionModel"):
        out.update(_cohesion(params))
    if params.has("shooting"):
        out.update(shooting_variables(params))
    if params.has("particles/diameters") and all(
        f"demDomain_{a}{end}" in out for a in "xyz" for end in ("lo", "hi")
    ):
        out.update(_bins(params, out))
    if params.has("timestepGuard"):
        check = timestep_limits(params)
        out["timestepGuard_safeStep"] = check.safe_step
        out["timestepGuard_impactSpeed"] = check.max_impact_speed
    return out
