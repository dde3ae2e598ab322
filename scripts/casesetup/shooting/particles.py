"""The scene's particles as LIGGGHTS data files: the target wall and the segments.

Target wall (seed 000 section 2.2(3)): balls of ``targetWall/ballDiameter`` on a square
lattice of that spacing over the target square (half-width H, :mod:`.plan`), centres at
x = L + r_w, so that the wall's surface (the balls' fronts) is at x = L; type 3, frozen
in the run (a rock face), with the rigid backing (type 4) at x = L + 2 r_w behind them.
A ball of radius below (sqrt(2) - 1) r_w could pass between four wall balls; the
backing stops any that would.

Segments: segment k (k = 0, 1, ...) is generated at step k N_s. Its particles are drawn
so that the cumulative mass of each kind follows its share of the mass rate: after
segment k, kind K has w_K Q rho_c (k + 1) dt_s to within half a particle (a class is
added while the kind's deficit is at least half a particle of it, the class furthest
below its own mass fraction first), so the mass rate over n segments is exact to
(m_max,mortar + m_max,aggregate) / (2 n M_s). Positions: uniform in the nozzle cylinder
(x in [-L_s, 0]), each ball wholly inside it and not overlapping the others of its
segment (the previous segment has moved on by at least L_s); velocity v in a direction
uniform in solid angle within theta of +x; no spin. Tags are consecutive over the run
(target wall first), so a particle keeps one id.
"""

from __future__ import annotations

import json
import math
import shutil
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from casesetup.errors import ParameterError
from casesetup.parameters import CaseParameters
from casesetup.shooting.contacts import N_TYPES, TYPES
from casesetup.shooting.mix import KINDS, Mix, mix_from_parameters
from casesetup.shooting.plan import ShootingPlan, shooting_plan

DATA_DIR = Path("DEM") / "shooting"
MANIFEST = "segments.json"
MAX_PLACEMENT_TRIES = 200_000


@dataclass
class Balls:
    """Particles of one data file (SI units)."""

    kind: list[str]
    diameter: list[float]
    density: list[float]
    position: list[tuple[float, float, float]]
    velocity: list[tuple[float, float, float]]

    @classmethod
    def empty(cls) -> Balls:
        return cls([], [], [], [], [])

    def __len__(self) -> int:
        return len(self.kind)


def target_wall(plan: ShootingPlan, mix: Mix) -> Balls:
    """The frozen balls of the target wall (docstring above)."""
    d = plan.target_ball_diameter
    n = math.floor(2 * plan.target_half_width / d) + 1
    offsets = (np.arange(n) - (n - 1) / 2) * d
    balls = Balls.empty()
    x = plan.distance + d / 2
    for y in offsets:
        for z in offsets:
            balls.kind.append("wall")
            balls.diameter.append(d)
            balls.density.append(mix.aggregate.density)
            balls.position.append((x, float(y), float(z)))
            balls.velocity.append((0.0, 0.0, 0.0))
    return balls


class SegmentGenerator:
    """Draws the segments one after another, keeping the cumulative mass exact."""

    def __init__(self, plan: ShootingPlan, mix: Mix, seed: int) -> None:
        self.plan = plan
        self.mix = mix
        self.rng = np.random.default_rng(seed)
        self.share = {
            "mortar": 1.0 - mix.aggregate_mass_fraction,
            "aggregate": mix.aggregate_mass_fraction,
        }
        self.class_mass = {k: np.zeros(len(mix.grading(k).diameters)) for k in KINDS}
        self.generated = 0

    def _classes(self, kind: str, target: float) -> list[int]:
        grading = self.mix.grading(kind)
        masses = np.array(grading.masses())
        fractions = np.array(grading.mass_fractions)
        chosen = []
        inserted = self.class_mass[kind].sum()
        while True:
            fits = target - inserted >= 0.5 * masses
            if not fits.any():
                return chosen
            deficit = np.where(fits, fractions * target - self.class_mass[kind], -np.inf)
            i = int(np.argmax(deficit))
            chosen.append(i)
            self.class_mass[kind][i] += masses[i]
            inserted += masses[i]

    def next(self) -> Balls:
        """The next segment's balls."""
        plan = self.plan
        total = plan.mass_rate * plan.segment_period * (self.generated + 1)
        drawn: list[tuple[str, int]] = []
        for kind in KINDS:
            drawn += [(kind, i) for i in self._classes(kind, self.share[kind] * total)]
        # place the large ones first: random sequential addition fails for them last
        drawn.sort(key=lambda item: -self.mix.grading(item[0]).diameters[item[1]])
        balls = Balls.empty()
        centres = np.empty((0, 3))
        radii = np.empty(0)
        for kind, i in drawn:
            grading = self.mix.grading(kind)
            d = grading.diameters[i]
            r = d / 2
            for _ in range(MAX_PLACEMENT_TRIES):
                rho = (plan.nozzle_radius - r) * math.sqrt(self.rng.uniform())
                phi = self.rng.uniform(0, 2 * math.pi)
                p = np.array(
                    [
                        self.rng.uniform(-plan.segment_length + r, -r),
                        rho * math.cos(phi),
                        rho * math.sin(phi),
                    ]
                )
                if not len(radii) or (np.linalg.norm(centres - p, axis=1) >= radii + r).all():
                    break
            else:
                raise ParameterError(
                    f"segment {self.generated}: no room for a {d:g} m ball in the nozzle "
                    "(shooting/nozzleDiameter or segmentLength too small for the flow)"
                )
            centres = np.vstack([centres, p])
            radii = np.append(radii, r)
            cos_a = self.rng.uniform(math.cos(plan.spread), 1.0)
            sin_a = math.sqrt(max(0.0, 1.0 - cos_a**2))
            psi = self.rng.uniform(0, 2 * math.pi)
            v = plan.velocity
            balls.kind.append(kind)
            balls.diameter.append(d)
            balls.density.append(grading.density)
            balls.position.append(tuple(float(c) for c in p))
            balls.velocity.append((v * cos_a, v * sin_a * math.cos(psi), v * sin_a * math.sin(psi)))
        self.generated += 1
        return balls


def data_file(balls: Balls, first_tag: int, box: tuple[float, ...], title: str) -> str:
    """A LIGGGHTS data file (atom_style granular) of ``balls``, tags from ``first_tag``."""
    lines = [
        f"LIGGGHTS data file: {title}",
        "",
        f"{len(balls)} atoms",
        f"{N_TYPES} atom types",
        "",
        f"{box[0]!r} {box[1]!r} xlo xhi",
        f"{box[2]!r} {box[3]!r} ylo yhi",
        f"{box[4]!r} {box[5]!r} zlo zhi",
        "",
        "Atoms",
        "",
    ]
    for k in range(len(balls)):
        x, y, z = map(float, balls.position[k])
        lines.append(
            f"{first_tag + k} {TYPES[balls.kind[k]]} {float(balls.diameter[k])!r} "
            f"{float(balls.density[k])!r} "
            f"{x!r} {y!r} {z!r}"
        )
    lines += ["", "Velocities", ""]
    for k in range(len(balls)):
        vx, vy, vz = map(float, balls.velocity[k])
        lines.append(f"{first_tag + k} {vx!r} {vy!r} {vz!r} 0 0 0")
    return "\n".join(lines) + "\n"


def _masses(balls: Balls) -> dict[str, float]:
    out = dict.fromkeys(KINDS, 0.0)
    for kind, d, rho in zip(balls.kind, balls.diameter, balls.density, strict=True):
        out[kind] += rho * math.pi / 6 * d**3
    return out


def write_particles(params: CaseParameters, case: Path) -> dict:
    """Write ``DEM/shooting/{target,segment_<k>}.data`` and ``segments.json``.

    The directory is built under a temporary name and renamed when complete. Returns the
    manifest: per segment its insertion step, particle count, first tag and mass per kind.
    """
    mix = mix_from_parameters(params)
    plan = shooting_plan(params)
    seed = int(params.scalar("shooting/randomSeed", ge=1))
    final = case / DATA_DIR
    scratch = final.with_name(final.name + ".tmp")
    shutil.rmtree(scratch, ignore_errors=True)
    scratch.mkdir(parents=True)
    wall = target_wall(plan, mix)
    (scratch / "target.data").write_text(
        data_file(wall, 1, plan.box, "target wall (casesetup.shooting)")
    )
    generator = SegmentGenerator(plan, mix, seed)
    tag = len(wall) + 1
    segments = []
    width = len(str(plan.segments))
    for k in range(plan.segments):
        balls = generator.next()
        name = f"segment_{k + 1:0{width}d}.data"
        (scratch / name).write_text(
            data_file(balls, tag, plan.box, f"shooting segment {k + 1} of {plan.segments}")
        )
        segments.append(
            {
                "file": name,
                "step": k * plan.segment_steps,
                "particles": len(balls),
                "firstTag": tag,
                "mass": _masses(balls),
            }
        )
        tag += len(balls)
    manifest = {
        "targetBalls": len(wall),
        "segmentSteps": plan.segment_steps,
        "segmentPeriod": plan.segment_period,
        "segmentMass": plan.segment_mass,
        "massRate": plan.mass_rate,
        "segments": segments,
    }
    (scratch / MANIFEST).write_text(json.dumps(manifest, indent=1) + "\n")
    shutil.rmtree(final, ignore_errors=True)
    scratch.rename(final)
    return manifest
