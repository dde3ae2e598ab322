"""Momentum budget of the jet: axial momentum flux of the air and of the particles.

The question it answers: how much of the jet's momentum do the particles carry, and how
much do they take from the air (compare a one-way with a two-way run of one scene)? At
planes x = X across the jet (SPEC section 1 coordinates), over the analysis window:

- air (`air_plane_flux`): J_a(X) = integral over the plane of rho alpha u_x^2 dA and
  m_a(X) = integral of rho alpha u_x dA, with u the interstitial air velocity and alpha
  the void fraction (1 where the run writes none, e.g. air alone or one-way);
- particles (`particle_plane_flux`): J_p(X) = (1/D) sum m_i v_x,i^2 and
  m_p(X) = (1/D) sum m_i v_x,i over the particles in the slab |x_i - X| < D/2.

J is the flux of x-momentum through the plane (N), the same quantity for both phases
(the particle sum is the slab average of the particle phase's rho_p alpha_p v_x^2).
The ratio J_p / J_a says how much of the jet's momentum the particles carry; along x,
J_a + J_p changes by the pressure and wall forces and by gravity only, so the air's
loss to the particles between two planes shows as a fall of J_a that J_p takes up.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from postprocessing.air.fields import open_fields, solution_times
from postprocessing.particles import JetPopulation
from postprocessing.sizes import particle_mass
from postprocessing.snapshots import ParticleSnapshot
from postprocessing.window import in_interval

# Planes [m]: just downstream of the exit, the ladder's centreline stations; the report
# adds the entry of the near-wall zone, L_w - d_w.
MOMENTUM_PLANES = (0.01, 0.4, 0.8)
# Thickness D of the particle slab around each plane [m]: a few particle diameters and
# about one jet-core cell at the quick mesh level.
SLAB_THICKNESS = 0.05
# Written air times averaged at most (evenly spaced over the window): each read is a
# whole-mesh read.
MAX_AIR_TIMES = 20


@dataclass(frozen=True)
class AirPlaneFlux:
    """Air through one plane at one written time: J_a [N], m_a [kg/s], plane area [m2]."""

    x: float
    momentum_flux: float
    mass_flow: float
    area: float


def air_plane_flux(
    mesh: object, x: float, density: float, wedge_fraction: float = 1.0
) -> AirPlaneFlux:
    """Axial momentum flux and mass flow of the air through the plane x = X.

    The plane cuts the mesh into polygons, one per cell it crosses, carrying that cell's
    values (cell data: the finite-volume field is constant per cell):
    J_a = sum_c rho alpha_c u_x,c^2 A_c and m_a = sum_c rho alpha_c u_x,c A_c over the cut
    polygons of area A_c; alpha = ``voidFraction`` where written, else 1. A wedge mesh
    (axisymmetric scene) counts for the full circle (divided by its fraction of it).

    Parameters
    ----------
    mesh : pyvista.UnstructuredGrid
        The internal mesh with cell data ``U`` (and ``voidFraction``).
    x : float
        X [m].
    density : float
        rho [kg/m3].
    wedge_fraction : float, default: 1
        Fraction of the full circle the mesh covers.

    Returns
    -------
    AirPlaneFlux
    """
    cut = mesh.slice(normal="x", origin=(x, 0.0, 0.0))
    if cut.n_cells == 0:
        return AirPlaneFlux(x=x, momentum_flux=0.0, mass_flow=0.0, area=0.0)
    area = np.asarray(cut.compute_cell_sizes(length=False, volume=False)["Area"])
    ux = np.asarray(cut.cell_data["U"])[:, 0]
    alpha = (
        np.asarray(cut.cell_data["voidFraction"])
        if "voidFraction" in cut.cell_data
        else np.ones_like(ux)
    )
    scale = density / wedge_fraction
    return AirPlaneFlux(
        x=x,
        momentum_flux=float(scale * np.sum(alpha * ux**2 * area)),
        mass_flow=float(scale * np.sum(alpha * ux * area)),
        area=float(area.sum() / wedge_fraction),
    )


@dataclass(frozen=True)
class ParticlePlaneFlux:
    """Particles through one plane, averaged over snapshots: J_p [N], m_p [kg/s]."""

    x: float
    momentum_flux: float
    mass_flow: float
    jet_momentum_flux: float | None
    samples: int


def particle_plane_flux(
    snapshots: Sequence[ParticleSnapshot],
    x: float,
    density: float,
    slab: float = SLAB_THICKNESS,
    population: JetPopulation | None = None,
) -> ParticlePlaneFlux:
    """Axial momentum flux and mass flow of the particles through the plane x = X.

    For each snapshot, J_p = (1/D) sum m_i v_x,i^2 and m_p = (1/D) sum m_i v_x,i over
    the particles with |x_i - X| < D/2 (slab of thickness D), m_i = density pi d_i^3 / 6;
    both are averaged over the snapshots. Every particle counts: a rebounding particle
    flying back carries its (negative) momentum backwards and adds to J_p like an
    incoming one. ``jet_momentum_flux`` is the part of J_p carried by the incoming
    particles of ``population`` (`particles.FirstFlight.incoming`), None without one.

    Parameters
    ----------
    snapshots : sequence of ParticleSnapshot
    x : float
        X [m].
    density : float
        Particle density [kg/m3].
    slab : float, default: 0.05
        D [m].
    population : FirstFlight or FreeJet, optional

    Returns
    -------
    ParticlePlaneFlux
    """
    if not snapshots:
        return ParticlePlaneFlux(x, float("nan"), float("nan"), None, 0)
    j, m, j_jet, samples = 0.0, 0.0, 0.0, 0
    for snap in snapshots:
        inside = np.abs(snap.position[:, 0] - x) < 0.5 * slab
        vx = snap.velocity[inside, 0].astype(np.float64)
        mass = particle_mass(snap.diameter[inside], density)
        j += float(np.sum(mass * vx**2)) / slab
        m += float(np.sum(mass * vx)) / slab
        if population is not None:
            jet = population.incoming(snap)[inside]
            j_jet += float(np.sum(mass[jet] * vx[jet] ** 2)) / slab
        samples += int(inside.sum())
    n = len(snapshots)
    return ParticlePlaneFlux(
        x=x,
        momentum_flux=j / n,
        mass_flow=m / n,
        jet_momentum_flux=None if population is None else j_jet / n,
        samples=samples,
    )


@dataclass(frozen=True)
class MomentumBudget:
    """Air and particle momentum fluxes at each plane over the window.

    Attributes
    ----------
    planes : list of float
        X [m].
    air_times : list of str
        The written air times averaged.
    air : list of (list of AirPlaneFlux)
        air[k][j]: plane k, air time j.
    particles : list of ParticlePlaneFlux
        One per plane.
    """

    planes: list[float]
    air_times: list[str]
    air: list[list[AirPlaneFlux]]
    particles: list[ParticlePlaneFlux]

    def air_mean(self, k: int) -> tuple[float | None, float | None]:
        """Time-mean J_a and m_a of plane k (None without air times)."""
        if not self.air_times:
            return None, None
        flux = self.air[k]
        return (
            float(np.mean([f.momentum_flux for f in flux])),
            float(np.mean([f.mass_flow for f in flux])),
        )


def window_air_times(case_dir: Path, start: float, end: float) -> list[str]:
    """Written air times in [start, end], at most `MAX_AIR_TIMES` evenly spaced ones."""
    written = solution_times(case_dir)
    inside = in_interval([float(t) for t in written], start, end)
    times = [t for t, keep in zip(written, inside, strict=True) if keep]
    if len(times) > MAX_AIR_TIMES:
        pick = np.unique(np.round(np.linspace(0, len(times) - 1, MAX_AIR_TIMES)).astype(int))
        times = [times[i] for i in pick]
    return times


def momentum_budget(
    case_dir: Path,
    planes: Sequence[float],
    air_density: float,
    air_times: Sequence[str],
    snapshots: Sequence[ParticleSnapshot],
    particle_density: float,
    population: JetPopulation | None = None,
    slab: float = SLAB_THICKNESS,
) -> MomentumBudget:
    """J_a and m_a at every plane for each of ``air_times``; J_p and m_p over ``snapshots``.

    Raises
    ------
    postprocessing.PostprocessingError
        A written time cannot be read (see `postprocessing.air.open_fields`).
    """
    air: list[list[AirPlaneFlux]] = [[] for _ in planes]
    for time_name in air_times:
        with open_fields(case_dir, time_name) as fields:
            for k, x in enumerate(planes):
                air[k].append(air_plane_flux(fields.mesh, x, air_density, fields.wedge_fraction))
    particles = [
        particle_plane_flux(snapshots, x, particle_density, slab, population) for x in planes
    ]
    return MomentumBudget(
        planes=list(planes), air_times=list(air_times), air=air, particles=particles
    )
