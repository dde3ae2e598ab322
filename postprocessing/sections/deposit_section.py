"""The deposit section: deposit thickness and mass, and the particle mass bookkeeping."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from postprocessing import figures
from postprocessing.deposit import DepositHistory, deposit_history
from postprocessing.mass import mass_balance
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


def deposit_section(run: RunData, out: Path) -> Section:
    """Deposit thickness and mass over time; particle mass bookkeeping."""
    need_particles(run)
    snaps = run.snapshots
    if any(s.n_bonds is None for s in snaps):
        raise SkipSection(
            f"snapshots carry no nBonds array (e.g. {snaps[0].path.name}): no deposit"
        )
    scene = run.scene
    history = deposit_history(snaps, scene.geometry, scene.bonding_zone, scene.particle_density)
    balance = mass_balance(snaps, history.mass, run.events, scene.particle_density, scene.mass_rate)
    window = run.window
    inside = window.contains(history.times)
    section = Section("deposit", "Deposit and mass bookkeeping")
    last = -1
    section.metrics = {
        "thickness": float(history.thickness[last]),
        "maxThickness": float(history.thickness.max()),
        "depositedMass": float(history.mass[last]),
        "depositedCount": int(history.count[last]),
        "mass": {
            "time": float(balance.times[last]),
            "inDomain": float(balance.in_domain[last]),
            "deposited": float(balance.deposited[last]),
            "left": None if balance.left is None else float(balance.left[last]),
            "inserted": None if balance.inserted is None else float(balance.inserted[last]),
            "unaccounted": None
            if balance.unaccounted is None
            else float(balance.unaccounted[last]),
            "maxUnaccounted": None
            if balance.unaccounted is None
            else float(balance.unaccounted.max()),
            "nominalInserted": float(balance.nominal[last]),
        },
        "window": {**window.to_dict(), **_window_deposit(history, inside)},
    }
    mass = section.metrics["mass"]
    section.rows += [
        Row(
            f"deposit thickness at t = {balance.times[last]:g} s",
            fmt(history.thickness[last], "mm", 1e3),
        ),
        Row(
            "deposited mass / particles",
            f"{fmt(history.mass[last], 'kg')} / {history.count[last]}",
        ),
        Row("mass in domain", fmt(mass["inDomain"], "kg")),
        Row("mass left the domain", fmt(mass["left"], "kg")),
        Row(
            "mass inserted (in domain + left) / nominal massRate t",
            f"{fmt(mass['inserted'], 'kg')} / {fmt(mass['nominalInserted'], 'kg')}",
        ),
        Row("mass unaccounted (largest over the run)", fmt(mass["maxUnaccounted"], "kg")),
    ]
    section.rows.append(
        Row(
            f"deposited mass at the end of the analysis window ({window.describe()}) / "
            "deposition rate over it",
            f"{fmt(section.metrics['window']['depositedMass'], 'kg')} / "
            f"{fmt(section.metrics['window']['depositionRate'], 'kg/s')}",
        )
    )
    section.definitions = [
        ("deposited", definition(deposit_history)),
        (
            "deposit in the analysis window",
            "depositedMass = deposited mass of the last snapshot in [T0, T1]; "
            "depositionRate = (its deposited mass - that of the first snapshot in "
            "[T0, T1]) / (their time difference) [kg/s].",
        ),
        ("mass bookkeeping", definition(mass_balance)),
    ]
    if balance.left is None:
        section.notes.append(
            "No leftDomain events: inserted and unaccounted mass cannot be computed."
        )
    write_csv(
        out / "deposit_vs_time.csv",
        ["time_s", "thickness_m", "mass_kg", "count"],
        history.times,
        history.thickness,
        history.mass,
        history.count,
    )
    none = [None] * len(balance.times)
    write_csv(
        out / "mass_balance.csv",
        [
            "time_s",
            "in_domain_kg",
            "deposited_kg",
            "left_kg",
            "inserted_kg",
            "unaccounted_kg",
            "nominal_kg",
        ],
        balance.times,
        balance.in_domain,
        balance.deposited,
        none if balance.left is None else balance.left,
        none if balance.inserted is None else balance.inserted,
        none if balance.unaccounted is None else balance.unaccounted,
        balance.nominal,
    )
    section.tables += ["deposit_vs_time.csv", "mass_balance.csv"]
    figures.deposit(history, out / "deposit.png")
    figures.mass_balance(balance, out / "mass_balance.png")
    section.figures += [
        ("deposit.png", "Deposit thickness and mass against time"),
        ("mass_balance.png", "Particle mass bookkeeping against time"),
    ]
    return section


def _window_deposit(history: DepositHistory, inside: np.ndarray) -> dict[str, float | None]:
    idx = np.flatnonzero(inside)
    if idx.size == 0:
        return {"depositedMass": None, "depositionRate": None, "snapshots": 0}
    first, last = idx[0], idx[-1]
    span = history.times[last] - history.times[first]
    rate = (history.mass[last] - history.mass[first]) / span if span > 0 else None
    return {
        "depositedMass": float(history.mass[last]),
        "depositionRate": None if rate is None else float(rate),
        "snapshots": int(idx.size),
    }
