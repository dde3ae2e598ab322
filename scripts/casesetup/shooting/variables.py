"""The scene's derived LIGGGHTS variables (``python -m casesetup dem-variables``).

``shooting_minDiameter`` (the smallest particle), ``shooting_velocity``,
``shooting_segments``, ``shooting_segmentSteps``, ``shooting_settleSteps``,
``shooting_endTime``, ``shooting_massRate``,
``shooting_targetHalfWidth``, ``shooting_targetX`` (the wall balls' centre plane),
``shooting_backingX``, ``shooting_zoneX`` (the start of the arrival zone,
``report/arrivalZone`` in front of the target surface), ``shooting_outputSteps``
(the level's ``outputInterval`` in steps), ``demDomain_xlo ... demDomain_zhi`` (the box),
``gravity_magnitude`` is written by the common part.
"""

from __future__ import annotations

from casesetup.parameters import CaseParameters
from casesetup.shooting.mix import mix_from_parameters
from casesetup.shooting.plan import level_value, shooting_plan


def derived_variables(params: CaseParameters) -> dict[str, float]:
    plan = shooting_plan(params)
    dt = params.scalar("dem/timeStep", gt=0)
    zone = params.scalar("report/arrivalZone", gt=0)
    mix = mix_from_parameters(params)
    out: dict[str, float] = {
        "shooting_minDiameter": min(mix.mortar.diameters[0], mix.aggregate.diameters[0]),
        "shooting_velocity": plan.velocity,
        "shooting_segments": plan.segments,
        "shooting_segmentSteps": plan.segment_steps,
        "shooting_settleSteps": plan.settle_steps,
        "shooting_endTime": plan.end_time,
        "shooting_massRate": plan.mass_rate,
        "shooting_targetHalfWidth": plan.target_half_width,
        "shooting_targetX": plan.distance + plan.target_ball_diameter / 2,
        "shooting_backingX": plan.distance + plan.target_ball_diameter,
        "shooting_zoneX": plan.distance - zone,
        "shooting_outputSteps": max(1, round(level_value(params, "outputInterval") / dt)),
    }
    for name, value in zip(("xlo", "xhi", "ylo", "yhi", "zlo", "zhi"), plan.box, strict=True):
        out[f"demDomain_{name}"] = value
    return out
