"""Seed 000's linear contact family for the scene: tables per atom type, time-step check.

Atom types: 1 mortar, 2 aggregate, 3 target-wall balls, 4 the rigid backing (a plane
behind the wall balls). The target wall is "treated like aggregate" (seed 000 section
2.2(3)): its balls take the aggregate's ball modulus and Poisson's ratio, and every pair
property of the wall is the aggregate's (``mortarWall`` and ``aggregateWall`` are the
kinds' contacts with the wall; wall-wall entries repeat ``aggregateAggregate`` to complete
the tables: frozen wall balls never interact). The backing is rigid (contact stiffness =
the particle's ball stiffness) and never bonds.

Per kind (``mortar``, ``aggregate``): ``ballModulus`` E [Pa] and ``poissonsRatio`` nu;
ball stiffnesses k_n = pi E r / 2 and k_s = k_n / (2 (1 + nu)) (a 1-D bar of length 2r and
section pi r^2 in tension and in shear, G = E / (2 (1 + nu))). Per pair of kinds
(``contacts/<pair>``): ``dampingRatio`` and ``shearDampingRatio`` beta_n, beta_s,
``friction`` mu and ``bond`` (on: the pair forms contact bonds). Bonds: ``contactBond``
{normalStrength, shearStrength} [Pa] over pi min(R)^2; accelerator: ``accelerator``
{stiffnessGain, strengthGain, time}.

Time step: every pair of classes (and each class against the wall balls and the rigid
backing) must have at least ``dem/stepsPerContact`` steps in the undamped contact time
pi sqrt(m_eff / (K f_k(T))) with the accelerator's stiffening f_k at the end of the run
T; each dashpot must stay at half its explicit stability limit, omega dt <=
sqrt(1 + zeta^2) - zeta (central differences damp stably for omega dt <= 2 (sqrt(1 +
zeta^2) - zeta)): the normal mode (omega0, zeta = beta_n) and the tangential mode of a
rolling sphere, whose contact point moves with the mass m_t = (2/7) m_eff (omega_t =
sqrt(K_s / m_t), zeta = beta_s sqrt(m_eff / m_t), the dashpot being 2 beta_s
sqrt(m_eff K_s)); the overlap of a head-on impact at the highest speed, v sqrt(m_eff /
K), must stay below ``dem/maxOverlapFraction`` of the smaller radius. A ball held by Z
bonded contacts (no tension cut-off) is one oscillator of stiffness Z K and damping Z
eta: omega_Z = sqrt(Z) omega0, zeta_Z = sqrt(Z) beta_n, and the step must stay below
its explicit limit, omega_Z dt <= 2 (sqrt(1 + zeta_Z^2) - zeta_Z), with Z =
``dem/bondedCoordination`` for every pair that bonds (found in the slump test: the
settled fill, Z ~ 6, gained 1.9 J of kinetic energy in 0.02 s from its overdamped
beta_n = 3 bonds at a step the single contact allowed; unbonded contacts are bounded by
the no-tension cut-off).
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

from casesetup.errors import ParameterError
from casesetup.parameters import CaseParameters
from casesetup.shooting.mix import KINDS, mix_from_parameters
from casesetup.shooting.plan import shooting_plan

TYPES = {"mortar": 1, "aggregate": 2, "wall": 3, "backing": 4}
N_TYPES = len(TYPES)
# kind whose material a type uses (wall balls and backing are "like aggregate")
MATERIAL = {1: "mortar", 2: "aggregate", 3: "aggregate", 4: "aggregate"}
KIND_OF_TYPE = {1: "mortar", 2: "aggregate", 3: "wall", 4: "wall"}
ROLLING_MASS = 2.0 / 7.0  # m_t / m of a solid sphere's contact point (rolling on a fixed body)
PAIRS = ("mortarMortar", "mortarAggregate", "mortarWall", "aggregateAggregate", "aggregateWall")


def pair_key(kind_a: str, kind_b: str) -> str:
    """``contacts`` entry of two kinds (wall-wall is aggregate-aggregate)."""
    order = ("mortar", "aggregate", "wall")
    a, b = sorted((kind_a, kind_b), key=order.index)
    if (a, b) == ("wall", "wall"):
        a, b = "aggregate", "aggregate"
    return a + b[0].upper() + b[1:]


def ball_stiffness(modulus: float, radius: float) -> float:
    """k_n = pi E r / 2 [N/m] (series_contact_params.h)."""
    return 0.5 * math.pi * modulus * radius


def series(ka: float, kb: float | None) -> float:
    """K = ka kb / (ka + kb); a rigid wall (kb None) leaves ka."""
    return ka if kb is None else ka * kb / (ka + kb)


def accelerator(gain: float, time: float, age: float) -> float:
    """f(t) = 1 + a t / (t + t_c) for age t >= 0 (SPEC section 4, assumed form)."""
    return 1.0 + gain * age / (age + time) if age > 0 else 1.0


@dataclass(frozen=True)
class ContactTables:
    """The fix property/global tables of the scene, indexed by atom type (1-based)."""

    ball_modulus: tuple[float, ...]
    ball_shear_ratio: tuple[float, ...]
    damping: tuple[tuple[float, ...], ...]
    shear_damping: tuple[tuple[float, ...], ...]
    friction: tuple[tuple[float, ...], ...]
    bond_formation: tuple[tuple[int, ...], ...]
    normal_strength: float
    shear_strength: float
    stiffness_gain: float
    strength_gain: float
    accelerator_time: float

    def lammps(self) -> str:
        """The ``fix property/global`` commands (DEM/contactTables.lmp)."""

        def vector(values: tuple[float, ...]) -> str:
            return " ".join(f"{v!r}" for v in values)

        def matrix(rows: tuple[tuple[float, ...], ...]) -> str:
            return " &\n    ".join(vector(tuple(map(float, row))) for row in rows)

        strength_n = tuple(
            tuple(self.normal_strength if f else 0.0 for f in row) for row in self.bond_formation
        )
        strength_s = tuple(
            tuple(self.shear_strength if f else 0.0 for f in row) for row in self.bond_formation
        )
        n = N_TYPES
        lines = [
            f"fix ballModulus all property/global ballModulus peratomtype "
            f"{vector(self.ball_modulus)}",
            f"fix ballShearRatio all property/global ballShearRatio peratomtype "
            f"{vector(self.ball_shear_ratio)}",
            f"fix normalDamping all property/global normalDampingRatio peratomtypepair {n} &\n"
            f"    {matrix(self.damping)}",
            f"fix shearDamping all property/global shearDampingRatio peratomtypepair {n} &\n"
            f"    {matrix(self.shear_damping)}",
            f"fix friction all property/global coefficientFriction peratomtypepair {n} &\n"
            f"    {matrix(self.friction)}",
            f"fix bondFormation all property/global contactBondFormation peratomtypepair {n} &\n"
            f"    {matrix(self.bond_formation)}",
            f"fix bondNormalStrength all property/global contactBondNormalStrength "
            f"peratomtypepair {n} &\n    {matrix(strength_n)}",
            f"fix bondShearStrength all property/global contactBondShearStrength "
            f"peratomtypepair {n} &\n    {matrix(strength_s)}",
            f"fix acceleratorStiffness all property/global acceleratorStiffnessGain scalar "
            f"{self.stiffness_gain!r}",
            f"fix acceleratorStrength all property/global acceleratorStrengthGain scalar "
            f"{self.strength_gain!r}",
            f"fix acceleratorTime all property/global acceleratorTime scalar "
            f"{self.accelerator_time!r}",
        ]
        return "\n".join(lines) + "\n"


def _pair(params: CaseParameters, key: str, name: str, **bounds: float) -> float:
    return params.scalar(f"contacts/{key}/{name}", **bounds)


def contact_tables(params: CaseParameters) -> ContactTables:
    """The tables of the case's ``mortar``, ``aggregate``, ``contacts``, ``contactBond``
    and ``accelerator`` sections, checked."""
    for key in PAIRS:
        if not params.has(f"contacts/{key}"):
            raise ParameterError(f"{params.source}: parameter contacts/{key} is missing")
    modulus = {k: params.scalar(f"{k}/ballModulus", gt=0) for k in KINDS}
    nu = {k: params.scalar(f"{k}/poissonsRatio", ge=0, lt=0.5) for k in KINDS}
    types = range(1, N_TYPES + 1)

    def table(name: str, **bounds: float) -> tuple[tuple[float, ...], ...]:
        return tuple(
            tuple(
                _pair(params, pair_key(KIND_OF_TYPE[a], KIND_OF_TYPE[b]), name, **bounds)
                for b in types
            )
            for a in types
        )

    def bonds(a: int, b: int) -> int:
        if TYPES["backing"] in (a, b):
            return 0
        value = params.get(f"contacts/{pair_key(KIND_OF_TYPE[a], KIND_OF_TYPE[b])}/bond")
        if not isinstance(value, bool):
            raise ParameterError(
                f"{params.source}: parameter contacts/"
                f"{pair_key(KIND_OF_TYPE[a], KIND_OF_TYPE[b])}/bond = {value!r} must be on or off"
            )
        # frozen wall balls never touch each other
        return int(value and not (a >= TYPES["wall"] and b >= TYPES["wall"]))

    return ContactTables(
        ball_modulus=tuple(modulus[MATERIAL[t]] for t in types),
        ball_shear_ratio=tuple(1.0 / (2.0 * (1.0 + nu[MATERIAL[t]])) for t in types),
        damping=table("dampingRatio", ge=0, le=100),
        shear_damping=table("shearDampingRatio", ge=0, le=100),
        friction=table("friction", ge=0),
        bond_formation=tuple(tuple(bonds(a, b) for b in types) for a in types),
        normal_strength=params.scalar("contactBond/normalStrength", ge=0),
        shear_strength=params.scalar("contactBond/shearStrength", ge=0),
        stiffness_gain=params.scalar("accelerator/stiffnessGain", ge=0),
        strength_gain=params.scalar("accelerator/strengthGain", ge=0),
        accelerator_time=params.scalar("accelerator/time", gt=0),
    )


@dataclass(frozen=True)
class ContactLimit:
    """The tightest contact of the time-step check: its contact time, impact overlap
    (of the smaller radius) and the largest step its dashpot allows."""

    pair: str
    contact_time: float
    overlap_fraction: float
    damping_step: float = math.inf


@dataclass(frozen=True)
class StepCheck:
    time_step: float
    safe_step: float
    damped: ContactLimit
    steps_per_contact: float
    shortest: ContactLimit
    largest_overlap: ContactLimit
    max_overlap_fraction: float
    required_steps: float

    @property
    def ok(self) -> bool:
        return (
            self.steps_per_contact >= self.required_steps
            and self.time_step <= self.damped.damping_step
            and self.largest_overlap.overlap_fraction <= self.max_overlap_fraction
        )

    def report(self) -> str:
        return (
            f"time step {self.time_step:.4g} s: {self.steps_per_contact:.1f} steps in the shortest "
            f"contact ({self.shortest.pair}, {self.shortest.contact_time:.4g} s; "
            f"required {self.required_steps:g}); dashpot limit {self.damped.damping_step:.4g} s "
            f"({self.damped.pair}); safe step {self.safe_step:.4g} s; largest "
            f"impact overlap {self.largest_overlap.overlap_fraction:.3g} of the radius "
            f"({self.largest_overlap.pair}; limit {self.max_overlap_fraction:g})"
        )

    def refusal(self) -> str:
        if self.time_step > self.damped.damping_step:
            return (
                f"dem/timeStep = {self.time_step:g} s exceeds half the explicit stability "
                f"limit of the dashpot of {self.damped.pair}: use dem/timeStep <= "
                f"{self.damped.damping_step:.3g} s"
            )
        if self.steps_per_contact < self.required_steps:
            return (
                f"dem/timeStep = {self.time_step:g} s gives {self.steps_per_contact:.3g} steps "
                f"per contact ({self.shortest.pair}) < dem/stepsPerContact = "
                f"{self.required_steps:g}: use dem/timeStep <= {self.safe_step:.3g} s"
            )
        return (
            f"the impact overlap {self.largest_overlap.overlap_fraction:.3g} of the radius "
            f"({self.largest_overlap.pair}) exceeds dem/maxOverlapFraction = "
            f"{self.max_overlap_fraction:g}: stiffen the balls (ballModulus)"
        )


def check_time_step(params: CaseParameters) -> StepCheck:
    """Contact times and impact overlaps of every pair of size classes (docstring above)."""
    plan = shooting_plan(params)
    g = math.hypot(*params.vector("dem/gravity"))
    v_max = plan.velocity + g * plan.flight_time  # speed plus what gravity adds on the way
    return check_contacts(params, v_max, plan.end_time, plan.target_ball_diameter / 2)


def check_contacts(
    params: CaseParameters,
    v_max: float,
    end_time: float,
    wall_ball_radius: float | None,
    rigid_wall: str = "backing",
) -> StepCheck:
    """The time-step check (docstring above) for impacts up to ``v_max``, the
    accelerator's stiffening at ``end_time``, against rigid walls (type 4; the backing,
    or the slump test's cone and floor) and, unless ``wall_ball_radius`` is None, the
    target wall's balls (type 3); ``rigid_wall`` names the rigid walls in the report."""
    mix = mix_from_parameters(params)
    tables = contact_tables(params)
    dt = params.scalar("dem/timeStep", gt=0)
    required = params.scalar("dem/stepsPerContact", ge=1)
    max_overlap = params.scalar("dem/maxOverlapFraction", gt=0, lt=1)
    coordination = params.scalar("dem/bondedCoordination", ge=1)
    f_k = accelerator(tables.stiffness_gain, tables.accelerator_time, end_time)

    balls: list[tuple[str, int, float, float]] = []  # (label, type, radius, mass or inf)
    for kind in KINDS:
        grading = mix.grading(kind)
        for d, m in zip(grading.diameters, grading.masses(), strict=True):
            balls.append((f"{kind} {d * 1e3:g} mm", TYPES[kind], d / 2, m))

    shortest = ContactLimit("", math.inf, 0.0)
    largest = ContactLimit("", math.inf, 0.0)
    damped = ContactLimit("", math.inf, 0.0)

    def consider(
        label: str, ta: int, tb: int, k: float, ks: float, meff: float, r_min: float
    ) -> None:
        nonlocal shortest, largest, damped
        omega = math.sqrt(k * f_k / meff)
        beta = tables.damping[ta - 1][tb - 1]
        omega_t = math.sqrt(ks * f_k / (ROLLING_MASS * meff))
        zeta_t = tables.shear_damping[ta - 1][tb - 1] / math.sqrt(ROLLING_MASS)
        steps = [
            (math.sqrt(1 + beta**2) - beta) / omega,
            (math.sqrt(1 + zeta_t**2) - zeta_t) / omega_t,
        ]
        if tables.bond_formation[ta - 1][tb - 1]:
            zeta_z = math.sqrt(coordination) * beta
            steps.append(
                2 * (math.sqrt(1 + zeta_z**2) - zeta_z) / (math.sqrt(coordination) * omega)
            )
        limit = ContactLimit(
            label, math.pi / omega, v_max * math.sqrt(meff / k) / r_min, min(steps)
        )
        if limit.contact_time < shortest.contact_time:
            shortest = limit
        if limit.overlap_fraction > largest.overlap_fraction:
            largest = limit
        if limit.damping_step < damped.damping_step:
            damped = limit

    def kn(t: int, r: float) -> float:
        return ball_stiffness(tables.ball_modulus[t - 1], r)

    def ks(t: int, r: float) -> float:
        return tables.ball_shear_ratio[t - 1] * kn(t, r)

    for (la, ta, ra, ma), (lb, tb, rb, mb) in itertools.combinations_with_replacement(balls, 2):
        k, k_s = series(kn(ta, ra), kn(tb, rb)), series(ks(ta, ra), ks(tb, rb))
        consider(f"{la} - {lb}", ta, tb, k, k_s, ma * mb / (ma + mb), min(ra, rb))
    for la, ta, ra, ma in balls:
        if wall_ball_radius is not None:
            rw = wall_ball_radius
            k, k_s = series(kn(ta, ra), kn(3, rw)), series(ks(ta, ra), ks(3, rw))
            consider(f"{la} - wall ball {2e3 * rw:g} mm", ta, 3, k, k_s, ma, min(ra, rw))
        k, k_s = series(kn(ta, ra), None), series(ks(ta, ra), None)
        consider(f"{la} - {rigid_wall}", ta, 4, k, k_s, ma, ra)
    steps = shortest.contact_time / dt
    return StepCheck(
        time_step=dt,
        safe_step=min(shortest.contact_time / required, damped.damping_step),
        damped=damped,
        steps_per_contact=steps,
        shortest=shortest,
        largest_overlap=largest,
        max_overlap_fraction=max_overlap,
        required_steps=required,
    )
