"""The collisions section: events by kind, near the wall, over time; peak forces."""

from __future__ import annotations

from pathlib import Path

from postprocessing import figures
from postprocessing.collisions import CONTACT_KINDS, collision_metrics
from postprocessing.rundata import RunData
from postprocessing.sections.common import (
    Row,
    Section,
    SkipSection,
    definition,
    fmt,
    need_events,
    paper_text,
    write_csv,
)


def collisions_section(run: RunData, out: Path) -> Section:
    """Collision events by kind, near the wall, over time; peak contact forces."""
    need_events(run)
    events = run.events
    missing = [k for k in CONTACT_KINDS if not events.declares(k)]
    if missing:
        raise SkipSection(f"{events.files[0]}: the stream declares no {', '.join(missing)} events")
    metrics = collision_metrics(
        events, run.scene.geometry, run.options.near_wall_distance, run.time_edges
    )
    window = run.window
    in_window = collision_metrics(
        window.events(events),
        run.scene.geometry,
        run.options.near_wall_distance,
        run.time_edges,
    )
    section = Section("collisions", "Collisions")
    section.metrics = {
        "nearWallDistance": run.options.near_wall_distance,
        "endTime": run.end_time,
        "counts": metrics.counts,
        "nearWallCounts": metrics.near_wall_counts,
        "openAtEnd": metrics.open_at_end,
        "wallToParticleRatio": metrics.wall_to_particle_ratio,
        "peakForce": {kind: vars(stats) for kind, stats in metrics.peak_force.items()},
        "coatOnlyCounts": metrics.coat_counts,
        "coatOnlyNearWallCounts": metrics.coat_near_wall_counts,
        "window": {
            **window.to_dict(),
            "counts": in_window.counts,
            "nearWallCounts": in_window.near_wall_counts,
            "nearWallRates": {
                kind: n / window.duration for kind, n in in_window.near_wall_counts.items()
            },
            "wallToParticleRatio": in_window.wall_to_particle_ratio,
        },
    }
    for kind in CONTACT_KINDS:
        section.rows.append(
            Row(
                f"{kind} events (whole run / within {run.options.near_wall_distance:g} m of wall)",
                f"{metrics.counts[kind]} / {metrics.near_wall_counts[kind]}",
            )
        )
        stats = metrics.peak_force[kind]
        section.rows.append(
            Row(
                f"{kind} peak force: median / p95 / max",
                f"{fmt(stats.median, 'N')} / {fmt(stats.p95, 'N')} / {fmt(stats.max, 'N')}",
            )
        )
    if metrics.coat_counts is None:
        section.notes.append(
            "The event stream has no coat-only encounters (kinds 11-13): written by a DEM "
            "before they were recorded; encounters in which only a bond or the paste acted "
            "are not counted."
        )
    else:
        for kind in metrics.coat_counts:
            section.rows.append(
                Row(
                    f"{kind} encounters, bond or paste acting without body contact (whole run"
                    f" / within {run.options.near_wall_distance:g} m of wall)",
                    f"{metrics.coat_counts[kind]} / {metrics.coat_near_wall_counts[kind]}",
                )
            )
    section.rows.append(
        Row(
            f"wall-to-particle collision ratio near the wall, 0-{run.end_time:g} s",
            fmt(metrics.wall_to_particle_ratio),
            paper_text("collisions.wallToParticleRatio"),
        )
    )
    near = in_window.near_wall_counts
    section.rows.append(
        Row(
            f"within {run.options.near_wall_distance:g} m of the wall in the analysis window "
            f"({window.describe()}): particle-particle / sprayed-wall events, ratio",
            f"{near['particleParticle']} / {near['particleSprayedWall']}, "
            f"{fmt(in_window.wall_to_particle_ratio)}",
        )
    )
    section.definitions = [
        ("collisions", definition(collision_metrics)),
        (
            "in the analysis window",
            "The same counts over the events whose onset time lies in the analysis window "
            "[T0, T1]; nearWallRates = near-wall count / (T1 - T0) [1/s].",
        ),
    ]
    write_csv(
        out / "collisions_vs_time.csv",
        [
            "time_low_s",
            "time_high_s",
            *[f"{k}_all" for k in CONTACT_KINDS],
            *[f"{k}_near_wall" for k in CONTACT_KINDS],
        ],
        metrics.time_edges[:-1],
        metrics.time_edges[1:],
        *[metrics.per_bin[k] for k in CONTACT_KINDS],
        *[metrics.near_wall_per_bin[k] for k in CONTACT_KINDS],
    )
    write_csv(
        out / "collision_peak_force.csv",
        ["force_low_N", "force_high_N", *CONTACT_KINDS],
        metrics.force_edges[:-1],
        metrics.force_edges[1:],
        *[metrics.force_histogram[k] for k in CONTACT_KINDS],
    )
    section.tables += ["collisions_vs_time.csv", "collision_peak_force.csv"]
    figures.collisions_over_time(metrics, out / "collisions_vs_time.png")
    figures.peak_forces(metrics, out / "collision_peak_force.png")
    section.figures += [
        ("collisions_vs_time.png", "Collision events per time bin, whole domain and near the wall"),
        ("collision_peak_force.png", "Distribution of peak normal force per collision"),
    ]
    if events.incomplete:
        section.notes.append(
            "Event files still named .part (run not ended cleanly): "
            + ", ".join(p.name for p in events.incomplete)
        )
    return section
