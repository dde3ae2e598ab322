"""The particles section: speeds by size, steady jet, diffusion angles, deflection."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from postprocessing import figures, renders
from postprocessing.particles import (
    FirstFlight,
    FreeJet,
    diffusion_angle,
    jet_centroid,
    speed_history,
    speed_profile,
    time_to_steady_jet,
)
from postprocessing.reference import PAPER
from postprocessing.rundata import RunData
from postprocessing.sections.common import (
    Row,
    Section,
    definition,
    fmt,
    need_particles,
    paper_text,
    to_float,
    write_csv,
)
from postprocessing.sizes import LARGE_PARTICLES, SMALL_PARTICLES, classify

_DEG = np.degrees(1.0)


def particles_section(run: RunData, out: Path) -> Section:
    """Particle speeds by size, time to steady jet, diffusion angles, jet deflection."""
    need_particles(run)
    scene = run.scene
    snaps = run.snapshots
    classes = scene.diameters
    jet = run.jet
    steady = run.steady_jet
    window = run.window
    section = Section("particles", "Particles")

    history = speed_history(snaps, classes)
    analysed = window.snapshots(snaps)
    profile = speed_profile(analysed, classes, jet, run.options.x_bin_width)
    angles = {
        "small": diffusion_angle(analysed, SMALL_PARTICLES, jet),
        "large": diffusion_angle(analysed, LARGE_PARTICLES, jet),
    }
    line = jet_centroid(analysed, jet, run.options.centroid_bin_width)
    unclassified = sum(int(np.sum(classify(s.diameter, classes) < 0)) for s in snaps)
    impact = run.arrivals
    impact_deflection = (
        float(-impact.arrived_y.mean()) if impact is not None and impact.arrived_y.size else None
    )

    by_class = []
    for k, d in enumerate(classes):
        peak_bin = None
        if np.any(np.isfinite(profile.mean[k])):
            peak_bin = int(np.nanargmax(profile.mean[k]))
        extreme = np.nanmax(history.peak[k], initial=-np.inf)
        by_class.append(
            {
                "diameter": d,
                "peakMeanSpeedAlongX": None
                if peak_bin is None
                else to_float(profile.mean[k, peak_bin]),
                "xOfPeakMeanSpeed": None if peak_bin is None else float(profile.centres[peak_bin]),
                "peakMeanSpeedOverTime": to_float(np.nanmax(history.mean[k], initial=-np.inf)),
                "meanSpeedAtEnd": to_float(history.mean[k, -1]),
                "maxSingleParticleSpeed": to_float(extreme),
            }
        )
    section.metrics = {
        "snapshots": len(snaps),
        "timeRange": [snaps[0].time, snaps[-1].time],
        "sizeClasses": list(classes),
        "unclassifiedParticleSamples": unclassified,
        "population": _population(jet),
        "freeJet": {"start": 0.0, "end": jet.end},
        "timeToSteadyJet": steady.time,
        "window": window.to_dict(),
        "analysisWindow": {
            "start": window.start,
            "end": window.end,
            "snapshots": len(analysed),
            "steady": steady.time is not None,
            "source": window.source,
        },
        "byClass": by_class,
        "diffusion": {
            name: {
                "diameters": list(group),
                "halfAngle": a.half_angle,
                "fullAngle": a.full_angle,
                "halfAngleXY": a.half_angle_xy,
                "fullAngleXY": a.full_angle_xy,
                "count": a.count,
                "countXY": a.count_xy,
                "backward": a.backward,
                "population": a.population,
            }
            for (name, a), group in zip(
                angles.items(), (SMALL_PARTICLES, LARGE_PARTICLES), strict=True
            )
        },
        "jet": {
            "deflection": line.deflection,
            "centroidFit": None if line.fit is None else line.fit.tolist(),
            "impactDeflection": impact_deflection,
        },
    }

    section.rows.append(
        Row(
            "time to steady jet",
            fmt(steady.time, "s") if steady.time is not None else "not steady by the criterion",
            paper_text("particles.timeToSteadyJet", "s"),
        )
    )
    section.rows.append(
        Row(
            "analysis window (speed profile, diffusion, centroid)",
            f"{window.describe()}; {len(analysed)} snapshots",
        )
    )
    section.rows.append(Row("jet population", _population_text(jet)))
    for entry in by_class:
        d = entry["diameter"]
        key = f"particles.peakSpeed.{d:g}"
        section.rows.append(
            Row(
                f"{d * 1e3:g} mm: peak of the mean speed along x (headline)",
                fmt(entry["peakMeanSpeedAlongX"], "m/s"),
                paper_text(key, "m/s") if key in PAPER else "",
            )
        )
        section.rows.append(
            Row(
                f"{d * 1e3:g} mm: extreme speed of a single particle (not the headline)",
                fmt(entry["maxSingleParticleSpeed"], "m/s"),
            )
        )
    for name, a in angles.items():
        paper = paper_text(f"particles.diffusionAngle.{name}", "deg", _DEG)
        section.rows.append(
            Row(
                f"diffusion half-angle / full angle, {name}, 3-D ({a.count} directions)",
                f"{fmt(a.half_angle, 'deg', _DEG)} / {fmt(a.full_angle, 'deg', _DEG)}",
                paper,
            )
        )
        section.rows.append(
            Row(
                f"diffusion half-angle / full angle, {name}, projected on XY "
                f"({a.count_xy} directions)",
                f"{fmt(a.half_angle_xy, 'deg', _DEG)} / {fmt(a.full_angle_xy, 'deg', _DEG)}",
                paper,
            )
        )
    section.rows.append(
        Row(
            "jet deflection at the wall (centroid-line fit)",
            fmt(line.deflection, "m"),
            paper_text("particles.jetDeflection", "m"),
        )
    )
    section.rows.append(
        Row("jet deflection at the wall (mean -y of arrivals)", fmt(impact_deflection, "m"))
    )
    section.definitions = [
        ("jet population", definition(type(jet))),
        ("speed vs time", definition(speed_history)),
        ("speed vs distance, headline speed", definition(speed_profile)),
        ("time to steady jet", definition(time_to_steady_jet)),
        ("diffusion angle", definition(diffusion_angle)),
        ("jet deflection", definition(jet_centroid)),
        (
            "jet deflection from arrivals",
            "Mean of -y over the first contact points of the "
            "particles that arrived (event kind 7, or 6 in the fallback): where the jet hits.",
        ),
    ]
    if isinstance(jet, FreeJet):
        section.notes.append(
            "No arrival events (kinds 7 or 6): rebounding particles cannot be told from the "
            "jet, so the diffusion angles, speed profile and centroid use the free jet "
            "(v_x > 0), rebounders turned back by the air included."
        )
    if steady.time is None and window.source != "option":
        section.notes.append(
            "The jet did not become steady by the criterion; diffusion, "
            "speed profile and centroid pool all snapshots, the transient included."
        )
    if unclassified:
        section.notes.append(
            f"{unclassified} particle samples fit no size class within 5 % and are "
            "left out of the per-class figures."
        )

    names = [f"{d * 1e3:g}mm" for d in classes]
    write_csv(
        out / "particle_speed_vs_time.csv",
        [
            "time_s",
            *[f"mean_{n}_m_s" for n in names],
            *[f"peak_{n}_m_s" for n in names],
            *[f"count_{n}" for n in names],
        ],
        history.times,
        *history.mean,
        *history.peak,
        *history.count,
    )
    write_csv(
        out / "particle_speed_vs_x.csv",
        [
            "x_low_m",
            "x_high_m",
            *[f"mean_{n}_m_s" for n in names],
            *[f"peak_{n}_m_s" for n in names],
            *[f"count_{n}" for n in names],
        ],
        profile.edges[:-1],
        profile.edges[1:],
        *profile.mean,
        *profile.peak,
        *profile.count,
    )
    write_csv(
        out / "free_jet_vs_time.csv",
        ["time_s", "count", "mean_speed_m_s"],
        steady.times,
        steady.count,
        steady.mean_speed,
    )
    write_csv(
        out / "jet_centroid.csv",
        ["x_low_m", "x_high_m", "y_m", "z_m", "count"],
        line.edges[:-1],
        line.edges[1:],
        line.y,
        line.z,
        line.count,
    )
    section.tables += [
        "particle_speed_vs_time.csv",
        "particle_speed_vs_x.csv",
        "free_jet_vs_time.csv",
        "jet_centroid.csv",
    ]

    figures.speed_history(history, classes, out / "particle_speed_vs_time.png")
    figures.speed_profile(profile, classes, out / "particle_speed_vs_x.png")
    figures.steady_jet(steady, out / "steady_jet.png")
    figures.centroid_line(line, scene.wall_distance, out / "jet_centroid.png")
    figures.diffusion_cdf(angles, out / "diffusion_angles.png")
    section.figures += [
        ("particle_speed_vs_time.png", "Mean and peak speed by size class against time"),
        (
            "particle_speed_vs_x.png",
            f"Mean and peak speed by size class along x ({_population_text(jet)})",
        ),
        ("steady_jet.png", "Jet particle count and mean speed: steady-jet criterion"),
        ("jet_centroid.png", "Jet centroid line and its deflection at the wall"),
        (
            "diffusion_angles.png",
            "Angles of velocity directions to the nozzle axis, 3-D and projected on XY",
        ),
    ]
    if run.options.renders:
        section.figures += _particle_renders(run, out)
    return section


def _population(jet: FirstFlight | FreeJet) -> dict[str, str | None]:
    if isinstance(jet, FirstFlight):
        return {"name": jet.name, "arrivalEvents": jet.source}
    return {"name": jet.name, "arrivalEvents": None}


def _population_text(jet: FirstFlight | FreeJet) -> str:
    if isinstance(jet, FirstFlight):
        return f"first flight: not yet arrived (events {jet.source})"
    return "free jet v_x > 0 (no arrival events: rebounders included)"


def _particle_renders(run: RunData, out: Path) -> list[tuple[str, str]]:
    snaps = [s for s in run.snapshots if s.count]
    if not snaps:
        return []
    if run.options.render_times is None:
        picks = sorted({len(snaps) // 3, (2 * len(snaps)) // 3, len(snaps) - 1})
        chosen = [snaps[i] for i in picks]
    else:
        times = np.array([s.time for s in snaps])
        chosen = [snaps[int(np.argmin(np.abs(times - t)))] for t in run.options.render_times]
    bounds = _domain_bounds(run, snaps)
    result = []
    for snap in chosen:
        name = f"particles_{snap.step:010d}.png"
        renders.render_particles(snap, bounds, run.scene.wall_distance, out / name)
        result.append((name, f"Particles coloured by diameter at t = {snap.time:g} s"))
    return result


def _domain_bounds(run: RunData, snaps: Sequence) -> list[float]:
    low = np.min([s.position.min(axis=0) for s in snaps], axis=0)
    high = np.max([s.position.max(axis=0) for s in snaps], axis=0)
    params = run.parameters
    if params.has("geometry/domainHalfWidth") and params.has("geometry/domainBehindExit"):
        half = params.scalar("geometry/domainHalfWidth", gt=0)
        behind = params.scalar("geometry/domainBehindExit", ge=0)
        low = np.minimum(low, [-behind, -half, -half])
        high = np.maximum(high, [run.scene.wall_distance, half, half])
    return [low[0], high[0], low[1], high[1], low[2], high[2]]
