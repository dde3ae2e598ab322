"""Build-up on the sprayed wall: deposit thickness and deposited mass over time."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from casesetup.scene import Scene
from numpy.typing import NDArray

from postprocessing.sizes import particle_mass
from postprocessing.snapshots import ParticleSnapshot

# The thickness is this quantile of the deposited particles' distances from the wall.
THICKNESS_QUANTILE = 0.95


@dataclass(frozen=True)
class DepositHistory:
    """Deposit at each snapshot time.

    Attributes
    ----------
    times : ndarray
        [s].
    thickness : ndarray
        [m]; 0 while nothing is deposited.
    mass : ndarray
        Deposited mass [kg].
    count : ndarray
        Deposited particles.
    """

    times: NDArray[np.float64]
    thickness: NDArray[np.float64]
    mass: NDArray[np.float64]
    count: NDArray[np.int64]


def deposited(snapshot: ParticleSnapshot, scene: Scene, bonding_zone: float) -> NDArray[np.bool_]:
    """Deposited particles: bonded (``nBonds`` > 0) and within the bonding zone of the wall.

    Bonds form only within the bonding zone (SPEC section 4), so a bonded particle there
    belongs to the layer on the wall; a bonded cluster that detached and flies back
    leaves the zone and stops counting.
    """
    if snapshot.n_bonds is None:
        return np.zeros(snapshot.count, dtype=bool)
    near = scene.near_wall(snapshot.position[:, 0], bonding_zone)
    return near & (snapshot.n_bonds > 0)


def deposit_history(
    snapshots: Sequence[ParticleSnapshot],
    scene: Scene,
    bonding_zone: float,
    density: float,
) -> DepositHistory:
    """Deposit thickness, mass and particle count versus time.

    The deposited particles of a snapshot are given by `deposited`. The thickness h(t)
    is the 0.95 quantile over them of s_i = L_w - x_i + d_i / 2, the distance of each
    particle's far side from the wall plane x = L_w: the depth that 95 % of the layer
    stays within, robust to a few particles bonded on top. The deposited mass is
    sum density * pi d_i^3 / 6.

    Parameters
    ----------
    snapshots : sequence of ParticleSnapshot
    scene : casesetup.scene.Scene
        The sprayed wall x = L_w and the near-wall rule.
    bonding_zone : float
        [m].
    density : float
        [kg/m3].

    Returns
    -------
    DepositHistory
    """
    n = len(snapshots)
    thickness = np.zeros(n)
    mass = np.zeros(n)
    count = np.zeros(n, dtype=np.int64)
    for j, snap in enumerate(snapshots):
        sel = deposited(snap, scene, bonding_zone)
        count[j] = int(sel.sum())
        if count[j]:
            depth = scene.distance_to_wall(snap.position[sel, 0]) + 0.5 * snap.diameter[sel]
            thickness[j] = float(np.quantile(depth, THICKNESS_QUANTILE))
            mass[j] = float(particle_mass(snap.diameter[sel], density).sum())
    times = np.array([s.time for s in snapshots], dtype=np.float64)
    return DepositHistory(times=times, thickness=thickness, mass=mass, count=count)
