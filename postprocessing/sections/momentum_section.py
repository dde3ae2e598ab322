"""The momentum section: air and particle momentum fluxes through planes across the jet."""

from __future__ import annotations

from pathlib import Path

from casesetup import ParameterError

from postprocessing import figures
from postprocessing.air.fields import solution_times
from postprocessing.momentum import (
    MOMENTUM_PLANES,
    SLAB_THICKNESS,
    air_plane_flux,
    momentum_budget,
    particle_plane_flux,
    window_air_times,
)
from postprocessing.rundata import RunData
from postprocessing.sections.common import (
    Row,
    Section,
    SkipSection,
    definition,
    fmt,
    need_particles,
    write_csv,
)


def momentum_section(run: RunData, out: Path) -> Section:
    """Momentum budget: J_a and J_p (and mass flows) at planes across the jet, over the window."""
    need_particles(run)
    if not solution_times(run.path):
        raise SkipSection(f"no OpenFOAM solution: no time directory after 0 with U in {run.path}")
    try:
        air_density = run.parameters.scalar("air/density", gt=0)
    except ParameterError as exc:
        raise SkipSection(f"air density missing: {exc}") from exc
    window = run.window
    air_times = window_air_times(run.path, window.start, window.end)
    if not air_times:
        raise SkipSection(
            f"no written air time in the analysis window ({window.describe()}); "
            f"written: {', '.join(solution_times(run.path))}"
        )
    scene = run.scene
    planes = [*MOMENTUM_PLANES, scene.geometry.near_wall_start(run.options.near_wall_distance)]
    planes = sorted(x for x in set(planes) if 0.0 < x < scene.wall_distance)
    snaps = window.snapshots(run.snapshots)
    budget = momentum_budget(
        run.path, planes, air_density, air_times, snaps, scene.particle_density, run.jet
    )

    section = Section("momentum", "Momentum budget")
    rows = []
    for k, x in enumerate(planes):
        j_air, m_air = budget.air_mean(k)
        p = budget.particles[k]
        ratio = p.momentum_flux / j_air if j_air else None
        rows.append(
            {
                "x": x,
                "airMomentumFlux": j_air,
                "airMassFlow": m_air,
                "particleMomentumFlux": p.momentum_flux,
                "particleMassFlow": p.mass_flow,
                "jetParticleMomentumFlux": p.jet_momentum_flux,
                "particleToAirMomentumFlux": ratio,
                "particleSamples": p.samples,
            }
        )
        section.rows.append(
            Row(
                f"x = {x:g} m: J_air / J_particles (jet part) / ratio",
                f"{fmt(j_air, 'N')} / {fmt(p.momentum_flux, 'N')} "
                f"({fmt(p.jet_momentum_flux, 'N')}) / {fmt(ratio)}",
            )
        )
    section.metrics = {
        "window": window.to_dict(),
        "airTimes": [float(t) for t in air_times],
        "snapshots": len(snaps),
        "slabThickness": SLAB_THICKNESS,
        "planes": rows,
    }
    section.rows.append(
        Row(
            "averaged over",
            f"{len(air_times)} written air times, {len(snaps)} snapshots ({window.describe()})",
        )
    )
    section.definitions = [
        ("air momentum flux", definition(air_plane_flux)),
        ("particle momentum flux", definition(particle_plane_flux)),
    ]
    columns = list(rows[0]) if rows else ["x"]
    write_csv(
        out / "momentum_budget.csv",
        [
            "x_m",
            "air_momentum_flux_N",
            "air_mass_flow_kg_s",
            "particle_momentum_flux_N",
            "particle_mass_flow_kg_s",
            "jet_particle_momentum_flux_N",
            "particle_to_air_momentum_flux",
            "particle_samples",
        ],
        *[[row[c] for row in rows] for c in columns],
    )
    section.tables.append("momentum_budget.csv")
    figures.momentum_budget(rows, out / "momentum_budget.png")
    section.figures.append(
        ("momentum_budget.png", "Axial momentum flux of the air and of the particles along x")
    )
    return section
