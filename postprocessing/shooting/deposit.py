"""The deposit on the target: composition, porosity, build-up thickness, falling blocks.

The deposit at an output step is the set of concrete particles joined to the target
wall through intact contact bonds (:func:`postprocessing.shooting.outcome.deposit_ids`).
The target surface is the plane x = L (the wall balls' fronts); particles sit in front of
it (x < L), gravity pulls along ``dem/gravity``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.spatial import cKDTree

from postprocessing.shooting.outcome import clusters, deposit_ids
from postprocessing.shooting.outputs import AGGREGATE, Frame

POROSITY_SAMPLES = 200_000
POROSITY_SEED = 20_000_003
NEAREST = 16


def deposit_state(frame: Frame, target_balls: int) -> Frame:
    """The deposit of ``frame``: its particles (in the zone dump) and their bonds."""
    ids = deposit_ids(frame, target_balls)
    keep = np.isin(frame.ids, ids)
    return Frame(
        frame.time,
        frame.ids[keep],
        frame.types[keep],
        frame.mass[keep],
        frame.radius[keep],
        frame.position[keep],
        frame.velocity[keep],
        frame.bonds[np.isin(frame.bonds, ids).all(axis=1)],
    )


def aggregate_fraction(deposit: Frame) -> float:
    """In-place composition: aggregate mass / deposit mass (NaN for an empty deposit);
    the mix's is G / (C + W + S + G) (Table 1)."""
    total = float(deposit.mass.sum())
    if total <= 0:
        return float("nan")
    return float(deposit.mass[deposit.types == AGGREGATE].sum() / total)


def centre(deposit: Frame) -> NDArray[np.float64]:
    """Mass-weighted centre (y, z) of the deposit [m] (where the thickness is taken)."""
    return np.average(deposit.position[:, 1:], axis=0, weights=deposit.mass)


def thickness(deposit: Frame, surface_x: float, radius: float, at: NDArray[np.float64]) -> float:
    """Build-up thickness: the largest L - (x - r) of the deposit's particles whose centre
    lies within ``radius`` of the line through (y, z) = ``at`` normal to the target,
    i.e. how far the deposit stands out from the target surface there [m] (0 if none)."""
    near = np.hypot(*(deposit.position[:, 1:] - at).T) <= radius
    if not near.any():
        return 0.0
    return float(max(0.0, (surface_x - (deposit.position[near, 0] - deposit.radius[near])).max()))


def porosity(
    deposit: Frame,
    surface_x: float,
    radius: float,
    at: NDArray[np.float64],
    depth: float,
    samples: int = POROSITY_SAMPLES,
) -> float:
    """Porosity of the deposit in the cylinder of ``radius`` about the line through
    (y, z) = ``at``, from the target surface x = L to L - depth: the fraction of
    ``samples`` points, uniform in it (fixed seed), that lie in no deposit particle
    (overlapping particles count once). Its standard error is sqrt(n (1 - n) / samples),
    below 0.0012 at the default 200 000 samples. NaN if depth <= 0."""
    if depth <= 0 or not len(deposit.ids):
        return float("nan")
    rng = np.random.default_rng(POROSITY_SEED)
    rho = radius * np.sqrt(rng.uniform(size=samples))
    phi = rng.uniform(0, 2 * np.pi, samples)
    points = np.column_stack(
        [
            surface_x - depth * rng.uniform(size=samples),
            at[0] + rho * np.cos(phi),
            at[1] + rho * np.sin(phi),
        ]
    )
    # a point in a sphere lies within r_max of its centre; among the NEAREST centres
    # within r_max (missing a containing sphere would need NEAREST closer, smaller ones)
    n = len(deposit.ids)
    distance, index = cKDTree(deposit.position).query(
        points, k=min(NEAREST, n), distance_upper_bound=float(deposit.radius.max())
    )
    distance, index = distance.reshape(samples, -1), index.reshape(samples, -1)
    radii = np.append(deposit.radius, -1.0)  # index n: no neighbour
    solid = (distance <= radii[index]).any(axis=1)
    return float(1.0 - solid.mean())


@dataclass(frozen=True)
class FallingBlock:
    """A group of bonded particles that came off the deposit together.

    Attributes
    ----------
    time : float
        First output step at which it is no longer joined to the wall [s].
    particles : int
    mass : float
        [kg].
    speed : float
        Its mass-weighted mean velocity's magnitude then [m/s] (inf if none of it is in
        the zone dump any more: it left within one output interval).
    under_weight : bool
        It came off from rest (speed <= the rest speed): a block falling under the
        deposit's weight, not one knocked off by an impact.
    ids : tuple of int
    """

    time: float
    particles: int
    mass: float
    speed: float
    under_weight: bool
    ids: tuple[int, ...]


def falling_blocks(
    frames: list[Frame],
    target_balls: int,
    min_particles: int,
    masses: dict[int, float],
    rest_speed: float,
) -> tuple[list[FallingBlock], float]:
    """Detached groups and falling blocks, and the mass detached otherwise.

    Between consecutive output steps k-1 and k, the particles that were in the deposit at
    k-1 and are not at k have come off. They are grouped by the intact bonds at step k
    (the contact dump covers the whole domain, so a group that has left the zone is still
    seen): each group of at least ``min_particles`` is a detached group, at the time of
    step k, with its mass (``masses``: id -> mass) and mean speed; it is a *falling
    block* when it came off from rest, its speed at most ``rest_speed`` (gravity alone
    gives 0.01 m/s in 1 ms; an impact knocks a group off at ~1 m/s). Smaller groups
    and single particles are detached mass.
    """
    blocks: list[FallingBlock] = []
    detached = 0.0
    previous: set[int] = set()
    for frame in frames:
        current = set(map(int, deposit_ids(frame, target_balls)))
        off = np.array(sorted(previous - current), dtype=np.int64)
        previous = current
        if not len(off):
            continue
        bonds = frame.bonds[np.isin(frame.bonds, off).all(axis=1)]
        n = int(max(off.max(), bonds.max() if len(bonds) else 0)) + 1
        label = clusters(bonds, n)[off]
        for group in np.unique(label):
            members = off[label == group]
            mass = sum(masses.get(int(p), 0.0) for p in members)
            if len(members) >= min_particles:
                seen = np.isin(frame.ids, members)
                speed = float("inf")
                if seen.any():
                    mean = np.average(frame.velocity[seen], axis=0, weights=frame.mass[seen])
                    speed = float(np.linalg.norm(mean))
                blocks.append(
                    FallingBlock(
                        frame.time,
                        len(members),
                        mass,
                        speed,
                        speed <= rest_speed,
                        tuple(map(int, members)),
                    )
                )
            else:
                detached += mass
    return blocks, detached
