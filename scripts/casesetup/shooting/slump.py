"""The slump test of seed 000's concrete (Table 1: slump 12 cm), with the scene's contacts.

Seed 000 prints no DEM parameter ("obtained from many try-and-error calculations"); of
its fresh concrete it gives one measured property, the slump, 12 cm (Table 1). The
slump case (``cases/mortarAggregateSlump``) runs the project's slump test
(:mod:`casesetup.slump`: Abrams cone on a floor, filled in passes, struck off, lifted;
slump and spread measured) on the scene's concrete: its parameter file names the scene
(``concrete/scene``, a case directory, relative to the slump case) and takes from that
case's ``caseParameters`` the sections ``SCENE_SECTIONS`` (mix, gradings, ball moduli,
contacts, bond strengths, and the time-step check's rules in ``dem``), so the
concrete's numbers live in one place, the scene's. Any
of those sections in the slump case's own file overrides the scene's entry by entry (the
calibration sweep sets ``contactBond`` there).

Differences from the scene, each for a reason:

- no accelerator (gains 0): it is added at the nozzle; the slump is of the plain mix;
- the cone and the floor are rigid mesh walls (types 3 and 4) with the contacts of the
  target wall (``contacts/mortarWall``, ``aggregateWall``) and no bonds (contact_bond is
  pair-only; seed 001's slump test has no bonds to the cone either);
- bonds: the fill settles unbonded (``cohesion off``); after the strike-off the pair
  style becomes the scene's (``cohesion contact_bond``), so every contact of the settled
  fill bonds on the next step (the mortar's paste joins all its neighbours), and every
  contact made in the flow bonds on its first step, the scene's rule;
- the level's ``ballModulusScale`` (s_E) multiplies both kinds' ball moduli, with the
  level's own ``timeStep``. The case uses 1 (the scene's moduli): a bond breaks at a
  force, but which contacts bond depends on the stiffness (the settled fill's contacts
  bond when the bonds switch on, and softer balls overlap more and touch more
  neighbours), and s_E = 0.04 moved the slump's threshold strength by a factor 2-4
  (docs/seed000.md section 3). Other values serve tests and studies.

The LIGGGHTS inputs are ``liggghts_inputs/mortarAggregate/in.slumpFill`` (fill, settle,
strike off: ``DEM/slumpFill.data``) and ``in.slump`` (bonds, settle, lift, flow); the
fill does not depend on the bonds, so a strength sweep fills once.
"""

from __future__ import annotations

import copy
from collections.abc import Mapping
from pathlib import Path

from casesetup import slump
from casesetup.errors import ParameterError
from casesetup.liggghts_variables import variable_lines, write_atomic
from casesetup.parameters import CaseParameters, Value, load_parameters
from casesetup.shooting.contacts import StepCheck, check_contacts, contact_tables
from casesetup.shooting.mix import KINDS, mix_from_parameters

SCENE_SECTIONS = ("mix", "mortar", "aggregate", "contacts", "contactBond", "accelerator", "dem")
SECTION = "slumpTest"
TYPES = {"mortar": 1, "aggregate": 2, "cone": 3, "floor": 4}
TEMPLATE_SEEDS = (15485863, 15485867, 32452843, 32452867, 49979687, 49979693, 67867979)
DISTRIBUTION_SEED = 67867967


def _merge(base: Mapping[str, Value], over: Mapping[str, Value]) -> dict[str, Value]:
    out = copy.deepcopy(dict(base))
    for key, value in over.items():
        if isinstance(value, Mapping) and isinstance(out.get(key), Mapping):
            out[key] = _merge(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out


def scene_case(params: CaseParameters) -> Path:
    """The scene case named by ``concrete/scene`` (relative to the slump case)."""
    scene = Path(params.word("concrete/scene"))
    if not scene.is_absolute():
        scene = params.source.parent / scene
    if not (scene / "caseParameters").is_file():
        raise ParameterError(
            f"{params.source}: concrete/scene = {params.get('concrete/scene')} is not a case "
            f"directory with a caseParameters ({scene})"
        )
    return scene.resolve()


def slump_parameters(params: CaseParameters) -> CaseParameters:
    """The slump case's parameters with the scene's concrete merged in (module docstring):
    the level's ball moduli, no accelerator, the level's ``dem/timeStep``."""
    scene = load_parameters(scene_case(params))
    entries = {k: scene.get(k) for k in SCENE_SECTIONS if scene.has(k)}
    entries = _merge(entries, params.entries)
    merged = CaseParameters(entries=entries, source=params.source)
    level = merged.word(f"{SECTION}/level", slump.LEVELS)
    scale = merged.scalar(f"{SECTION}/levels/{level}/ballModulusScale", gt=0, le=1)
    for kind in KINDS:
        entries[kind]["ballModulus"] = scale * merged.scalar(f"{kind}/ballModulus", gt=0)
    entries["accelerator"]["stiffnessGain"] = 0.0
    entries["accelerator"]["strengthGain"] = 0.0
    entries["dem"]["timeStep"] = merged.scalar(f"{SECTION}/levels/{level}/timeStep", gt=0)
    return CaseParameters(entries=entries, source=params.source)


def cone_view(merged: CaseParameters) -> CaseParameters:
    """The parameters in the layout :mod:`casesetup.slump` reads: ``slump`` (this case's
    ``slumpTest``), ``dem`` and ``particles/diameters``. casesetup.slump takes the
    largest particle from a five-class ``particles/diameters`` (seed 001's grading); the
    seed-000 mix has 3 + 3 classes, so the view gives it the largest diameter five times
    (it is used only as the largest)."""
    mix = mix_from_parameters(merged)
    d_max = max(mix.mortar.diameters + mix.aggregate.diameters)
    entries = {
        "slump": merged.get(SECTION),
        "dem": merged.get("dem"),
        "particles": {"diameters": [d_max] * 5},
    }
    return CaseParameters(entries=entries, source=merged.source)


def check_time_step(merged: CaseParameters) -> StepCheck:
    """The scene's time-step check (:func:`casesetup.shooting.contacts.check_contacts`)
    for impacts up to ``dem/maxImpactSpeed`` (the free fall of the fill) against the
    cone and the floor, without the accelerator."""
    v_max = merged.scalar("dem/maxImpactSpeed", gt=0)
    return check_contacts(merged, v_max, 0.0, None, rigid_wall="cone or floor")


def particle_templates(merged: CaseParameters) -> str:
    """LIGGGHTS templates of the mix's classes and their mass-based distribution
    (``fix mixDistribution``): kind K's class i has the mass fraction w_K f_i."""
    mix = mix_from_parameters(merged)
    lines, weights = [], []
    n = 0
    for kind in KINDS:
        grading = mix.grading(kind)
        share = (
            mix.aggregate_mass_fraction if kind == "aggregate" else 1 - mix.aggregate_mass_fraction
        )
        for d, f in zip(grading.diameters, grading.mass_fractions, strict=True):
            if f == 0:
                continue
            if n >= len(TEMPLATE_SEEDS):
                raise ParameterError(
                    f"{merged.source}: the mix has more than {len(TEMPLATE_SEEDS)} classes"
                )
            lines.append(
                f"fix mixClass{n} all particletemplate/sphere {TEMPLATE_SEEDS[n]} atom_type "
                f"{TYPES[kind]} density constant {grading.density!r} radius constant {d / 2!r}"
            )
            weights.append(f"mixClass{n} {share * f!r}")
            n += 1
    lines.append(
        f"fix mixDistribution all particledistribution/discrete/massbased {DISTRIBUTION_SEED} "
        f"{n} " + " ".join(weights)
    )
    return "\n".join(lines) + "\n"


def derived_variables(merged: CaseParameters) -> dict[str, float]:
    """``slumpCone_*`` and ``demDomain_*`` of :func:`casesetup.slump.derived_variables`
    plus ``slump_minDiameter`` (``gravity_magnitude`` comes with the plain parameters)."""
    mix = mix_from_parameters(merged)
    out = slump.derived_variables(cone_view(merged))
    out["slump_minDiameter"] = min(mix.mortar.diameters + mix.aggregate.diameters)
    return out


def prepare(params: CaseParameters, case: Path) -> tuple[StepCheck, list[Path]]:
    """Check the step, then write ``DEM/caseParameters.lmp``, ``DEM/contactTables.lmp``,
    ``DEM/slumpParticles.lmp`` and the cone and floor STL; returns the check and the files.
    Nothing is written if the step is unsafe."""
    merged = slump_parameters(params)
    check = check_time_step(merged)
    if not check.ok:
        return check, []
    header = f"# Generated from {params.source} by casesetup.shooting slump-prepare; do not edit.\n"
    lines = variable_lines(merged)
    lines += [f"variable {k} equal {v!r}" for k, v in derived_variables(merged).items()]
    files = [
        case / "DEM" / n for n in ("caseParameters.lmp", "contactTables.lmp", "slumpParticles.lmp")
    ]
    write_atomic(files[0], header + "\n".join(lines) + "\n")
    write_atomic(files[1], header + contact_tables(merged).lammps())
    write_atomic(files[2], header + particle_templates(merged))
    files += slump.write_geometry(cone_view(merged), case)
    return check, files
