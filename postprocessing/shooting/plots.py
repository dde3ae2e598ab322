"""Figures of the shooting section and of the seed-000 sweep (matplotlib, Agg)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from postprocessing.figures import _figure, _save

KIND_STYLE = {
    None: ("total", "k", "-"),
    "mortar": ("mortar", "tab:blue", "--"),
    "aggregate": ("aggregate", "tab:red", "-."),
}
PAPER_STYLE = {"color": "black", "marker": "*", "markersize": 12, "linestyle": "none"}


def rebound_history(
    times: NDArray[np.float64],
    cumulative: dict[str | None, NDArray[np.float64]],
    edges: NDArray[np.float64],
    by_arrival: dict[str | None, NDArray[np.float64]],
    path: Path,
) -> None:
    """Cumulative rebound ratio over time, and by arrival time, per kind."""
    fig, (left, right) = _figure(2)
    for kind, values in cumulative.items():
        label, color, style = KIND_STYLE[kind]
        left.plot(times, values, color=color, linestyle=style, label=label)
    left.set_xlabel("time [s]")
    left.set_ylabel("rebounded / arrived mass, cumulative")
    left.set_ylim(0, 1.05)
    left.legend(fontsize=8)
    mid = 0.5 * (edges[1:] + edges[:-1])
    for kind, values in by_arrival.items():
        label, color, style = KIND_STYLE[kind]
        right.plot(mid, values, color=color, linestyle=style, marker="o", label=label)
    right.set_xlabel("arrival time [s]")
    right.set_ylabel("rebound ratio of the mass arriving then")
    right.set_ylim(0, 1.05)
    right.legend(fontsize=8)
    _save(fig, path)


def deposit_history(
    times: NDArray[np.float64],
    mass: NDArray[np.float64],
    thickness: NDArray[np.float64],
    blocks: Sequence[tuple[float, float]],
    path: Path,
) -> None:
    """Deposit mass and build-up thickness over time; falling blocks marked."""
    fig, (left, right) = _figure(2)
    left.plot(times, mass * 1e3, color="k")
    for t, m in blocks:
        left.axvline(t, color="tab:red", linestyle=":")
        left.annotate(f"block {m * 1e3:.3g} g", (t, 0), rotation=90, fontsize=7, color="tab:red")
    left.set_xlabel("time [s]")
    left.set_ylabel("deposit mass [g]")
    right.plot(times, thickness * 1e3, color="k")
    right.set_xlabel("time [s]")
    right.set_ylabel("build-up thickness at the centre [mm]")
    _save(fig, path)


def sweep(
    distance: Sequence[tuple[float, dict]],
    pressure: Sequence[tuple[float, dict]],
    paper_distance: Sequence[tuple[float, float, str]],
    path: Path,
    note: str = "",
) -> None:
    """Rebound ratio against shooting distance and against pressure (points with
    ``rebound`` and ``reboundError`` by kind), seed 000's values beside."""
    fig, (left, right) = _figure(2)
    for ax, points, scale, xlabel in (
        (left, distance, 1.0, "shooting distance [m]"),
        (right, pressure, 1e-6, "shooting pressure [MPa]"),
    ):
        xs = [x * scale for x, _ in points]
        for kind in (None, "mortar", "aggregate"):
            label, color, style = KIND_STYLE[kind]
            key = label
            ax.errorbar(
                xs,
                [p["rebound"][key] for _, p in points],
                yerr=[p["reboundError"][key] for _, p in points],
                color=color,
                linestyle=style,
                marker="o",
                capsize=3,
                label=f"ours, {label}",
            )
        ax.set_xlabel(xlabel)
        ax.set_ylabel("rebound ratio by mass")
        ax.set_ylim(0, 1.05)
    for d, r, _ in paper_distance:
        left.plot([d], [r], **PAPER_STYLE)
    left.plot([], [], **PAPER_STYLE, label="seed 000 (Figs. 7-8); 2.5 m: 'higher again'")
    left.set_title("0.35 MPa" + (f"; {note}" if note else ""), fontsize=9)
    right.set_title("1.5 m; seed 000 Fig. 11: rebound grows with pressure", fontsize=9)
    left.legend(fontsize=7)
    right.legend(fontsize=7)
    _save(fig, path)
