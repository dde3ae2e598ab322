"""The shooting section (seed 000's scene): rebound by kind, deposit, build-up, blocks."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from postprocessing.reference import PAPER_REBOUND_VS_DISTANCE
from postprocessing.rundata import RunData
from postprocessing.sections.common import Row, Section, SkipSection, definition, fmt, write_csv
from postprocessing.shooting import deposit as dep
from postprocessing.shooting import plots
from postprocessing.shooting.outcome import Outcome, particle_outcome
from postprocessing.shooting.outputs import MANIFEST, ShootingOutputs

KINDS = (None, "mortar", "aggregate")
ARRIVAL_BINS = 10


def _label(kind: str | None) -> str:
    return kind or "total"


def shooting_metrics(run: ShootingOutputs, outcome: Outcome) -> dict:
    """Every number of the section (SI units), the sweep's input too."""
    params = run.params
    plan = run.plan
    surface = plan.distance
    radius = params.scalar("report/buildUpRadius", gt=0)
    min_particles = int(params.scalar("report/blockMinParticles", ge=1))
    rest_speed = params.scalar("report/blockRestSpeed", gt=0)
    frames = run.frames
    states = [dep.deposit_state(f, run.target_balls) for f in frames]
    final_state = states[-1]
    deposit_mass = float(final_state.mass.sum())
    at = dep.centre(final_state) if deposit_mass > 0 else np.zeros(2)
    thickness = np.array([dep.thickness(s, surface, radius, at) for s in states])
    d_max = max(max(run.mix.mortar.diameters), max(run.mix.aggregate.diameters))
    depth = 0.8 * thickness[-1]
    masses = dict(zip(outcome.ids.tolist(), outcome.mass.tolist(), strict=True))
    groups, detached = dep.falling_blocks(
        frames, run.target_balls, min_particles, masses, rest_speed
    )
    end = frames[-1].time
    inserted = run.inserted_mass(end)
    balance = run.mass_balance()
    in_domain = float(balance[-1, 1]) if balance is not None else float("nan")
    return {
        "plan": {
            "pressure": params.scalar("shooting/pressure"),
            "distance": plan.distance,
            "velocity": plan.velocity,
            "massRate": plan.mass_rate,
            "segments": plan.segments,
            "segmentPeriod": plan.segment_period,
            "segmentMass": plan.segment_mass,
            "endTime": plan.end_time,
        },
        "finished": run.finished,
        "insertedMass": inserted,
        "massInDomain": in_domain,
        "massLeft": sum(inserted.values()) - in_domain,
        "final": {_label(k): outcome.final(k) for k in KINDS},
        "reboundRatio": {_label(k): outcome.final(k)["reboundRatio"] for k in KINDS},
        "depositMass": deposit_mass,
        "aggregateFraction": dep.aggregate_fraction(final_state),
        "mixAggregateFraction": run.mix.aggregate_mass_fraction,
        "thickness": float(thickness[-1]),
        "thicknessCentre": at.tolist(),
        "porosity": dep.porosity(final_state, surface, radius, at, depth)
        if thickness[-1] >= d_max
        else float("nan"),
        "porosityDepth": depth,
        "airContent": params.scalar("mix/airContent"),
        "fallingBlocks": [
            {"time": b.time, "particles": b.particles, "mass": b.mass, "speed": b.speed}
            for b in groups
            if b.under_weight
        ],
        "knockedOffGroups": [
            {"time": b.time, "particles": b.particles, "mass": b.mass, "speed": b.speed}
            for b in groups
            if not b.under_weight
        ],
        "detachedMass": detached,
        "_thicknessHistory": thickness,
    }


def shooting_section(run: RunData, out: Path) -> Section:
    """Rebound ratio by mass (total, mortar, aggregate), deposit composition, porosity,
    build-up thickness and falling blocks of seed 000's shooting scene."""
    if not (run.path / MANIFEST).is_file():
        raise SkipSection(f"not a shooting run: no {run.path / MANIFEST}")
    if run.parameters is None:
        raise SkipSection(f"no caseParameters: {run.parameter_problem}")
    shooting = ShootingOutputs(run.path, run.parameters)
    outcome = particle_outcome(shooting)
    m = shooting_metrics(shooting, outcome)
    history = m.pop("_thicknessHistory")
    section = Section("shooting", "Shooting onto the particle wall (seed 000)")
    section.metrics = m
    plan = m["plan"]
    section.rows += [
        Row(
            "shooting",
            f"{plan['pressure'] * 1e-6:g} MPa -> {plan['velocity']:.3g} m/s, "
            f"{plan['distance']:g} m, {plan['segments']} segments of "
            f"{plan['segmentMass'] * 1e3:.3g} g every {plan['segmentPeriod'] * 1e3:.3g} ms",
        ),
        Row(
            "mass inserted / in domain / left",
            f"{sum(m['insertedMass'].values()):.4g} / {m['massInDomain']:.4g} / "
            f"{m['massLeft']:.4g} kg",
        ),
    ]
    paper = {d: (r, src) for d, r, src in PAPER_REBOUND_VS_DISTANCE}
    for kind in KINDS:
        f = m["final"][_label(kind)]
        ref = ""
        if kind is None and plan["distance"] in paper and abs(plan["pressure"] - 0.35e6) < 1:
            r, src = paper[plan["distance"]]
            ref = f"{r:g} ({src}; comparison only)"
        section.rows.append(
            Row(
                f"rebound ratio by mass, {_label(kind)}",
                f"{fmt(f['reboundRatio'])} +/- {fmt(f['reboundRatioError'], digits=2)} "
                f"({f['rebounded'] * 1e3:.3g} of "
                f"{f['arrived'] * 1e3:.3g} g; undecided {f['undecided'] * 1e3:.3g} g)",
                ref,
            )
        )
    section.rows += [
        Row(
            "deposit: mass, aggregate fraction (mix)",
            f"{m['depositMass'] * 1e3:.3g} g, {fmt(m['aggregateFraction'])} "
            f"({m['mixAggregateFraction']:.3g})",
        ),
        Row("build-up thickness at the centre", fmt(m["thickness"], "mm", 1e3)),
        Row(
            f"deposit porosity (over {m['porosityDepth'] * 1e3:.3g} mm; concrete's air "
            f"{m['airContent']:g})",
            fmt(m["porosity"]),
        ),
        Row(
            "falling blocks (under weight)",
            "; ".join(
                f"{b['mass'] * 1e3:.3g} g ({b['particles']} particles) at {b['time']:.3g} s"
                for b in m["fallingBlocks"]
            )
            or "none",
        ),
        Row(
            "groups knocked off by impacts; other detached mass",
            f"{len(m['knockedOffGroups'])} groups, "
            f"{sum(b['mass'] for b in m['knockedOffGroups']) * 1e3:.3g} g; "
            f"{m['detachedMass'] * 1e3:.3g} g",
        ),
    ]
    section.definitions = [
        ("arrived, deposit, rebounded, fell, rebound ratio", definition(particle_outcome)),
        ("in-place composition", definition(dep.aggregate_fraction)),
        ("build-up thickness", definition(dep.thickness)),
        ("deposit porosity", definition(dep.porosity)),
        ("falling block, knocked-off group", definition(dep.falling_blocks)),
    ]
    if not m["finished"]:
        section.notes.append("The run has not finished (no final.dump): figures so far.")
    if np.isnan(m["porosity"]):
        section.notes.append("Porosity not measured: the deposit is thinner than a particle.")
    section.notes.append(
        "Seed 000's rebound ratios are drawn beside ours for comparison only; "
        "nothing here is fitted to them (docs/seed000.md)."
    )

    times = outcome.times
    cumulative = {k: outcome.rebound_ratio(k) for k in KINDS}
    shoot = plan["segments"] * plan["segmentPeriod"] + plan["distance"] / plan["velocity"]
    edges = np.linspace(0.0, shoot, ARRIVAL_BINS + 1)
    by_arrival = {k: outcome.ratio_by_arrival(edges, k) for k in KINDS}
    write_csv(
        out / "shooting_vs_time.csv",
        [
            "time_s",
            "rebound_total",
            "rebound_mortar",
            "rebound_aggregate",
            "deposit_kg",
            "thickness_m",
        ],
        times,
        cumulative[None],
        cumulative["mortar"],
        cumulative["aggregate"],
        outcome.deposit_mass,
        history,
    )
    write_csv(
        out / "shooting_by_arrival.csv",
        ["arrival_from_s", "arrival_to_s", "rebound_total", "rebound_mortar", "rebound_aggregate"],
        edges[:-1],
        edges[1:],
        by_arrival[None],
        by_arrival["mortar"],
        by_arrival["aggregate"],
    )
    section.tables += ["shooting_vs_time.csv", "shooting_by_arrival.csv"]
    plots.rebound_history(times, cumulative, edges, by_arrival, out / "shooting_rebound.png")
    plots.deposit_history(
        times,
        outcome.deposit_mass,
        history,
        [(b["time"], b["mass"]) for b in m["fallingBlocks"]],
        out / "shooting_deposit.png",
    )
    section.figures += [
        (
            "shooting_rebound.png",
            "Rebound ratio by mass over time (cumulative) and by arrival "
            "time, total, mortar and aggregate",
        ),
        ("shooting_deposit.png", "Deposit mass and build-up thickness over time"),
    ]
    return section
