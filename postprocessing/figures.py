"""Matplotlib figures of the report; the papers' values are drawn beside ours, labelled.

Each function writes one PNG and returns nothing; the caller names the file.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from postprocessing.reference import PAPER, PAPER_REBOUND_VS_DISTANCE

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from postprocessing.collisions import CollisionMetrics
    from postprocessing.deposit import DepositHistory
    from postprocessing.mass import MassBalance
    from postprocessing.particles import (
        CentroidLine,
        DiffusionAngle,
        SpeedHistory,
        SpeedProfile,
        SteadyJet,
    )
    from postprocessing.rebound import ArrivalsRebounds, FirstImpacts, ReboundMetrics

PAPER_STYLE = {"color": "black", "marker": "*", "markersize": 11, "linestyle": "none"}


def _figure(ncols: int = 1) -> tuple[Figure, list[Axes]]:
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib import pyplot as plt

    fig, axes = plt.subplots(1, ncols, figsize=(6.4 * ncols, 4.2), squeeze=False)
    return fig, list(axes[0])


def _save(fig: Figure, path: Path) -> None:
    from matplotlib import pyplot as plt

    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _legend(ax: Axes, size: int) -> None:
    if ax.get_legend_handles_labels()[1]:
        ax.legend(fontsize=size)


def _mm(d: float) -> str:
    return f"{d * 1e3:g} mm"


def centreline(
    x: Sequence[float],
    speed: Sequence[float],
    pressure: Sequence[float] | None,
    wall_distance: float | None,
    path: Path,
) -> None:
    """Air speed and static gauge pressure along the nozzle axis, with seed 001's values."""
    fig, axes = _figure(2 if pressure is not None else 1)
    ax = axes[0]
    ax.plot(x, speed, label="this run")
    ref = PAPER["air.exitCentreVelocity"]
    ax.plot([0.0], [ref.value], label=f"paper: {ref.value:g} m/s {ref.note}", **PAPER_STYLE)
    after = PAPER["air.velocityAfterExit"]
    # "Just after the exit": the paper gives no distance, so a short bar from the exit.
    ax.hlines(
        after.value,
        0.0,
        0.1,
        color="black",
        lw=2,
        label=f"paper: ~{after.value:g} m/s {after.note}",
    )
    if wall_distance is not None:
        wall = PAPER["air.velocityAtWall"]
        ax.plot(
            [wall_distance],
            [wall.value],
            label=f"paper: ~{wall.value:g} m/s {wall.note}",
            **{**PAPER_STYLE, "marker": "v"},
        )
        ax.axvline(wall_distance, color="grey", lw=1)
    ax.set(
        xlabel="x [m] (exit plane x = 0)",
        ylabel="|U| on the axis [m/s]",
        title="Air centreline velocity",
    )
    _legend(ax, 8)
    if pressure is not None:
        axes[1].plot(x, pressure)
        axes[1].set(
            xlabel="x [m]", ylabel="static gauge pressure [Pa]", title="Air centreline pressure"
        )
    _save(fig, path)


def exit_profile(profile: Mapping[str, Sequence[float]], path: Path) -> None:
    """Air speed across the nozzle exit, along y (z = 0) and along z (y = 0)."""
    fig, axes = _figure()
    ax = axes[0]
    r_mm = np.asarray(profile["r"], dtype=float) * 1e3
    ax.plot(r_mm, np.asarray(profile["speedAlongY"], dtype=float), label="along y (z = 0)")
    along_z = np.asarray(profile["speedAlongZ"], dtype=float)
    if np.any(np.isfinite(along_z)):
        ax.plot(r_mm, along_z, "--", label="along z (y = 0)")
    ref = PAPER["air.exitCentreVelocity"]
    ax.plot([0.0], [ref.value], label=f"paper: {ref.value:g} m/s {ref.note}", **PAPER_STYLE)
    ax.set(xlabel="r [mm]", ylabel="|U| [m/s]", title="Air speed across the nozzle exit")
    _legend(ax, 8)
    _save(fig, path)


def speed_history(history: SpeedHistory, classes: Sequence[float], path: Path) -> None:
    """Mean and peak speed of each size class against time."""
    fig, axes = _figure(2)
    for k, d in enumerate(classes):
        (line,) = axes[0].plot(history.times, history.mean[k], label=_mm(d))
        axes[1].plot(history.times, history.peak[k], color=line.get_color(), label=_mm(d))
    axes[0].set(xlabel="t [s]", ylabel="mean |v| [m/s]", title="Mean particle speed")
    axes[1].set(xlabel="t [s]", ylabel="max |v| [m/s]", title="Peak particle speed")
    _legend(axes[0], 8)
    _save(fig, path)


def speed_profile(profile: SpeedProfile, classes: Sequence[float], path: Path) -> None:
    """Mean and peak speed of each size class along x, with seed 001's peak speeds."""
    fig, axes = _figure(2)
    for k, d in enumerate(classes):
        (line,) = axes[0].plot(profile.centres, profile.mean[k], marker="o", ms=3, label=_mm(d))
        axes[1].plot(profile.centres, profile.peak[k], marker="o", ms=3, color=line.get_color())
        ref = PAPER.get(f"particles.peakSpeed.{d:g}")
        if ref is not None:
            axes[0].axhline(
                ref.value,
                color=line.get_color(),
                ls="--",
                lw=1,
                label=f"paper: {_mm(d)} peak {ref.value:g} m/s",
            )
    axes[0].set(xlabel="x [m]", ylabel="mean |v| [m/s]", title="Mean speed along the jet (v_x > 0)")
    axes[1].set(xlabel="x [m]", ylabel="max |v| [m/s]", title="Peak speed along the jet (v_x > 0)")
    _legend(axes[0], 7)
    _save(fig, path)


def steady_jet(steady: SteadyJet, path: Path) -> None:
    """Free-jet particle count and mean speed against time, with the steady time."""
    fig, axes = _figure(2)
    axes[0].plot(steady.times, steady.count, marker="o", ms=3)
    axes[1].plot(steady.times, steady.mean_speed, marker="o", ms=3)
    ref = PAPER["particles.timeToSteadyJet"]
    for ax in axes:
        ax.axvline(ref.value, color="black", ls=":", label=f"paper: steady after ~{ref.value:g} s")
        if steady.time is not None:
            ax.axvline(steady.time, color="C3", label=f"this run: steady from {steady.time:g} s")
        ax.set_xlabel("t [s]")
    axes[0].set(ylabel="particles in the free jet", title="Free-jet particle count N(t)")
    axes[1].set(ylabel="mean |v| [m/s]", title="Free-jet mean speed U(t)")
    _legend(axes[0], 8)
    _save(fig, path)


def centroid_line(line: CentroidLine, wall_distance: float, path: Path) -> None:
    """Jet centroid y against x, its parabola fit and seed 001's deflection at the wall."""
    fig, axes = _figure()
    ax = axes[0]
    ax.plot(line.centres, line.y, "o", ms=4, label="centroid of free-jet particles")
    if line.fit is not None:
        xs = np.linspace(0.0, wall_distance, 100)
        ax.plot(
            xs,
            np.polyval(line.fit, xs),
            label=f"parabola fit: {line.deflection:.3f} m drop at wall",
        )
    ref = PAPER["particles.jetDeflection"]
    ax.plot(
        [wall_distance],
        [-ref.value],
        label=f"paper: {ref.value:g} m drop {ref.note}",
        **PAPER_STYLE,
    )
    ax.axhline(0.0, color="grey", lw=1)
    ax.set(xlabel="x [m]", ylabel="y [m]", title="Jet centroid line (gravity along -y)")
    _legend(ax, 8)
    _save(fig, path)


def diffusion_cdf(angles: Mapping[str, DiffusionAngle], path: Path) -> None:
    """CDFs of velocity-direction angles (3-D and on XY), with 95 % and seed 001's angles."""
    fig, axes = _figure(2)
    for ax, projected in zip(axes, (False, True), strict=True):
        for i, (name, result) in enumerate(angles.items()):
            values = result.angles_xy if projected else result.angles
            half = result.half_angle_xy if projected else result.half_angle
            if values.size == 0 or half is None:
                continue
            theta = np.sort(np.degrees(values))
            cdf = np.arange(1, theta.size + 1) / theta.size
            (curve,) = ax.plot(theta, cdf, label=f"{name}: half-angle {np.degrees(half):.1f} deg")
            ref = PAPER[f"particles.diffusionAngle.{name}"]
            ax.axvline(
                np.degrees(ref.value),
                color=curve.get_color(),
                ls=":",
                label=f"paper: {name} {np.degrees(ref.value):g} deg (half or full?)",
            )
            ax.plot([np.degrees(half)], [0.95], "o", color=f"C{i}")
        ax.axhline(0.95, color="grey", lw=1)
        population = next(iter(angles.values())).population if angles else ""
        ax.set(
            xlabel="angle to the nozzle axis [deg]",
            ylabel=f"fraction of directions ({population})",
            title="Projected on XY" if projected else "3-D",
        )
        _legend(ax, 8)
    _save(fig, path)


def collisions_over_time(metrics: CollisionMetrics, path: Path) -> None:
    """Collision events per time bin by kind, overall and within d_w of the wall."""
    fig, axes = _figure(2)
    centres = 0.5 * (metrics.time_edges[1:] + metrics.time_edges[:-1])
    for kind in metrics.per_bin:
        axes[0].plot(centres, metrics.per_bin[kind], marker="o", ms=3, label=kind)
        axes[1].plot(centres, metrics.near_wall_per_bin[kind], marker="o", ms=3, label=kind)
    axes[0].set(xlabel="onset time [s]", ylabel="events per bin", title="Collisions, whole domain")
    axes[1].set(
        xlabel="onset time [s]", ylabel="events per bin", title="Collisions near the sprayed wall"
    )
    _legend(axes[0], 8)
    _save(fig, path)


def peak_forces(metrics: CollisionMetrics, path: Path) -> None:
    """Histogram of peak normal contact force per event, by kind (log bins)."""
    fig, axes = _figure()
    ax = axes[0]
    for kind, counts in metrics.force_histogram.items():
        if counts.sum():
            ax.stairs(counts, metrics.force_edges, label=kind)
    ax.set_xscale("log")
    ax.set(
        xlabel="peak normal force [N]", ylabel="events", title="Peak contact force per collision"
    )
    _legend(ax, 8)
    _save(fig, path)


def rebound_ratio(metrics: ReboundMetrics, classes: Sequence[float], path: Path) -> None:
    """Cumulative rebound ratio against time, and by size class."""
    fig, axes = _figure(2)
    axes[0].plot(metrics.time_edges[1:], metrics.cumulative_ratio, marker="o", ms=3)
    axes[0].set(
        xlabel="t [s]", ylabel="rebounded / arrived mass", title="Rebound ratio R(t), cumulative"
    )
    ratios = [np.nan if r is None else r for r in metrics.class_ratio]
    axes[1].bar([_mm(d) for d in classes], ratios)
    axes[1].set(
        xlabel="size class", ylabel="rebounded / arrived mass", title="Rebound ratio by size"
    )
    _save(fig, path)


def rebound_speeds(record: ArrivalsRebounds, path: Path) -> None:
    """Speed of rebounding particles crossing the rebound planes (the event file's header)."""
    fig, axes = _figure()
    ax = axes[0]
    for i, crossing in enumerate(record.crossings):
        if crossing.speed.size:
            ax.hist(
                crossing.speed,
                bins=20,
                histtype="step",
                color=f"C{i}",
                label=f"{crossing.distance:g} m from wall",
            )
        ref = PAPER.get(f"rebound.speed.{crossing.distance:g}")
        if ref is not None:
            low = ref.low if ref.low is not None else ref.value
            ax.axvspan(low, ref.value, color=f"C{i}", alpha=0.2, lw=2, label=f"paper: {ref.note}")
    ax.set(xlabel="|v| [m/s]", ylabel="particles", title="Rebound speeds")
    _legend(ax, 8)
    _save(fig, path)


def deposit(history: DepositHistory, path: Path) -> None:
    """Deposit thickness and mass against time."""
    fig, axes = _figure(2)
    axes[0].plot(history.times, history.thickness * 1e3, marker="o", ms=3)
    axes[0].set(xlabel="t [s]", ylabel="thickness [mm]", title="Deposit thickness (95 % quantile)")
    axes[1].plot(history.times, history.mass, marker="o", ms=3)
    axes[1].set(xlabel="t [s]", ylabel="mass [kg]", title="Deposited mass")
    _save(fig, path)


def mass_balance(balance: MassBalance, path: Path) -> None:
    """Inserted, in-domain, deposited, left and unaccounted mass against time."""
    fig, axes = _figure()
    ax = axes[0]
    ax.plot(balance.times, balance.in_domain, label="in domain")
    ax.plot(balance.times, balance.deposited, label="deposited")
    if balance.left is not None:
        ax.plot(balance.times, balance.left, label="left the domain")
        ax.plot(balance.times, balance.inserted, label="inserted = in domain + left")
        ax.plot(balance.times, balance.unaccounted, label="unaccounted")
    ax.plot(balance.times, balance.nominal, "k:", label="nominal: massRate t")
    ax.set(xlabel="t [s]", ylabel="mass [kg]", title="Particle mass bookkeeping")
    _legend(ax, 8)
    _save(fig, path)


def rebound_vs_distance(
    distance: Sequence[float], ratio: Sequence[float | None], path: Path
) -> None:
    """Rebound ratio of several runs against wall distance, with seed 000's values."""
    fig, axes = _figure()
    ax = axes[0]
    y = [np.nan if r is None else r for r in ratio]
    ax.plot(distance, y, "o-", label="these runs")
    for d, r, source in PAPER_REBOUND_VS_DISTANCE:
        ax.plot([d], [r], label=f"paper: {r:.0%} at {d:g} m, {source}", **PAPER_STYLE)
    ax.set(
        xlabel="wall distance L_w [m]",
        ylabel="rebounded / arrived mass",
        title="Rebound ratio vs distance",
    )
    _legend(ax, 8)
    _save(fig, path)


def speed_vs_size(
    runs: Sequence[str],
    classes: Sequence[float],
    speeds: Sequence[Sequence[float | None]],
    path: Path,
) -> None:
    """Peak mean speed along x of each size class, one line per run, with seed 001's values."""
    fig, axes = _figure()
    ax = axes[0]
    mm = [d * 1e3 for d in classes]
    for name, row in zip(runs, speeds, strict=True):
        ax.plot(mm, [np.nan if v is None else v for v in row], "o-", label=name)
    for d in classes:
        ref = PAPER.get(f"particles.peakSpeed.{d:g}")
        if ref is not None:
            ax.plot(
                [d * 1e3], [ref.value], label=f"paper: {_mm(d)} {ref.value:g} m/s", **PAPER_STYLE
            )
    ax.set(
        xlabel="diameter [mm]",
        ylabel="peak of mean |v| along x [m/s]",
        title="Particle speed vs size",
    )
    _legend(ax, 8)
    _save(fig, path)


def momentum_budget(rows: Sequence[Mapping[str, float | None]], path: Path) -> None:
    """Axial momentum flux of air, particles (and their incoming part), and the sum, along x."""
    fig, axes = _figure()
    ax = axes[0]
    x = [r["x"] for r in rows]

    def series(key: str) -> list[float]:
        return [np.nan if r[key] is None else r[key] for r in rows]

    air, part = np.array(series("airMomentumFlux")), np.array(series("particleMomentumFlux"))
    ax.plot(x, air, "o-", label="air J_a")
    ax.plot(x, part, "s-", label="particles J_p")
    ax.plot(x, series("jetParticleMomentumFlux"), "s:", label="particles, incoming part")
    ax.plot(x, air + part, "k--", label="J_a + J_p")
    ax.set(xlabel="x [m]", ylabel="axial momentum flux [N]", title="Momentum budget of the jet")
    _legend(ax, 8)
    _save(fig, path)


def impact_speed_vs_size(
    impacts: FirstImpacts,
    capture: tuple[Sequence[float], Sequence[float]] | None,
    path: Path,
) -> None:
    """First sprayed-wall impacts: normal speed at contact against diameter, stuck or
    rebounded, with the contact law's capture curve (the speed below which it stays)."""
    fig, axes = _figure()
    ax = axes[0]
    rng = np.random.default_rng(0)  # spread the five size columns a little, for legibility
    jitter = impacts.diameter * 1e3 + rng.uniform(-0.25, 0.25, impacts.diameter.size)
    stuck = ~impacts.rebounded
    ax.scatter(jitter[stuck], impacts.normal_speed[stuck], s=8, c="tab:green",
               label=f"stuck ({int(stuck.sum())})")  # fmt: skip
    ax.scatter(jitter[~stuck], impacts.normal_speed[~stuck], s=8, c="tab:red", marker="x",
               label=f"rebounded ({int((~stuck).sum())})")  # fmt: skip
    if capture is not None:
        diameters, speeds = capture
        ax.plot(np.asarray(diameters) * 1e3, speeds, "k-", label="capture speed of the law")
    ax.set(
        xlabel="particle diameter [mm]",
        ylabel="normal speed at contact [m/s]",
        title="First impacts on the sprayed wall",
    )
    _legend(ax, 8)
    _save(fig, path)
