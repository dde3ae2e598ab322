"""The paste of a case (``paste`` section, cohesion model ``paste``): checked parameters,
the film coefficients of each contact and the capture (sticking) speed by size.

The law and its closed forms are in :mod:`casesetup.contact_theory` (docs/dem_models.md):
for a contact of effective radius R*, paste layer h_L (the two coats,
``particles/contactRadiusOffset`` each; the steel wall has none) and film range h_f,

- film dashpot c = 6 pi mu_p R*^2 ln(h_L / h_a) / h_f (``paste/plasticViscosity`` mu_p,
  ``paste/roughness`` h_a, ``paste/filmRange`` h_f),
- adhesion F_a = 2 pi sigma_y R* h_L (``paste/yieldStress`` sigma_y),

and a particle arriving at normal speed v (at the edge of the film) stays iff
v <= the sticking speed :func:`capture_speed`, with the plain contact's restitution
(``contacts/particleSteel/restitution`` on the wall, ``particleParticle`` on a particle).
"""

from __future__ import annotations

from dataclasses import dataclass

from casesetup import contact_theory as ct
from casesetup.errors import ParameterError
from casesetup.parameters import CaseParameters

TARGETS = ("wall", "deposit")


@dataclass(frozen=True)
class PasteLaw:
    """The paste parameters of a case, SI units (see the module docstring)."""

    plastic_viscosity: float
    yield_stress: float
    roughness: float
    film_range: float
    coat: float
    density: float
    restitution_wall: float
    restitution_particle: float

    def contact(
        self, target: str, diameter: float, other: float | None = None
    ) -> tuple[float, float, float]:
        """(m*, c, F_a) of a particle of ``diameter`` on the sprayed wall, or on a resting
        deposited particle of diameter ``other`` (default: the same) held by the deposit
        (it does not move: m* is the arriving particle's mass)."""
        radius = diameter / 2
        if target == "wall":
            r_eff, layer = radius, self.coat
        elif target == "deposit":
            r_other = (other if other is not None else diameter) / 2
            r_eff, layer = radius * r_other / (radius + r_other), 2 * self.coat
        else:
            raise ValueError(f"target {target!r} is not one of {TARGETS}")
        mass = ct.sphere_mass(diameter, self.density)
        damping = ct.film_damping(
            self.plastic_viscosity, r_eff, layer, self.roughness, self.film_range
        )
        return mass, damping, ct.paste_adhesion(self.yield_stress, r_eff, layer)

    def restitution(self, target: str) -> float:
        """The plain contact's restitution on the target."""
        return self.restitution_wall if target == "wall" else self.restitution_particle

    def capture_speed(self, target: str, diameter: float, other: float | None = None) -> float:
        """Largest normal arrival speed (at the film's edge) at which it stays [m/s]."""
        mass, damping, adhesion = self.contact(target, diameter, other)
        e = self.restitution(target)
        return ct.paste_sticking_speed(mass, damping, adhesion, self.film_range, e)

    def contact_capture_speed(
        self, target: str, diameter: float, other: float | None = None
    ) -> float:
        """Largest normal speed at the onset of body contact at which it stays [m/s]:
        v* / e, v* the escape speed of the film (what a collision event records as its
        normal impact speed is this contact speed, after the film's approach)."""
        mass, damping, adhesion = self.contact(target, diameter, other)
        escape = ct.paste_escape_speed(mass, damping, adhesion, self.film_range)
        return escape / self.restitution(target)


def paste_law(params: CaseParameters) -> PasteLaw:
    """The case's paste, every parameter checked (parameter, value and limit named)."""
    coat = params.scalar("particles/contactRadiusOffset", ge=0)
    roughness = params.scalar("paste/roughness", gt=0)
    if roughness >= coat:
        raise ParameterError(
            f"{params.source}: parameter paste/roughness = {roughness:g} must be below the "
            f"paste layer particles/contactRadiusOffset = {coat:g} (the film is squeezed "
            "from the coat down to the roughness)"
        )
    return PasteLaw(
        plastic_viscosity=params.scalar("paste/plasticViscosity", ge=0),
        yield_stress=params.scalar("paste/yieldStress", ge=0),
        roughness=roughness,
        film_range=params.scalar("paste/filmRange", gt=0, lt=coat),
        coat=coat,
        density=params.scalar("particles/density", gt=0),
        restitution_wall=params.scalar("contacts/particleSteel/restitution", gt=0, le=1),
        restitution_particle=params.scalar("contacts/particleParticle/restitution", gt=0, le=1),
    )
