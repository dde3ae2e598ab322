"""The rebound section: rebound ratio by mass, rebound speeds, first wall impacts against
the contact law's capture speed."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from casesetup.errors import ParameterError
from casesetup.paste import PasteLaw, paste_law

from postprocessing import figures
from postprocessing.rebound import (
    first_wall_impacts,
    from_events,
    rebound_metrics,
)
from postprocessing.reference import PAPER
from postprocessing.rundata import RunData
from postprocessing.sections.common import (
    Row,
    Section,
    definition,
    fmt,
    need_events,
    paper_text,
    to_float,
    write_csv,
)


def rebound_section(run: RunData, out: Path) -> Section:
    """Rebound ratio by mass (total, by size, over time) and rebound speeds."""
    need_events(run)
    record = run.arrivals
    scene = run.scene
    metrics = rebound_metrics(record, scene.diameters, scene.particle_density, run.time_edges)
    window = run.window
    in_window = rebound_metrics(
        window.arrivals(record), scene.diameters, scene.particle_density, run.time_edges
    )
    section = Section("rebound", "Rebound")
    crossings = []
    for c in record.crossings:
        crossings.append(
            {
                "distance": c.distance,
                "count": int(c.speed.size),
                "meanSpeed": to_float(c.speed.mean()) if c.speed.size else None,
                "medianSpeed": to_float(np.median(c.speed)) if c.speed.size else None,
                "maxSpeed": to_float(c.speed.max()) if c.speed.size else None,
            }
        )
    section.metrics = {
        "source": "events",  # the DEM's kinds 7, 8, 10 (there is no other source now)
        "arrivedMass": metrics.arrived_mass,
        "reboundedMass": metrics.rebounded_mass,
        "arrivedCount": int(record.arrived_id.size),
        "reboundedCount": int(record.rebounded_id.size),
        "ratio": metrics.ratio,
        "byClass": [
            {"diameter": d, "arrivedMass": float(a), "reboundedMass": float(r), "ratio": q}
            for d, a, r, q in zip(
                scene.diameters,
                metrics.class_arrived_mass,
                metrics.class_rebounded_mass,
                metrics.class_ratio,
                strict=True,
            )
        ],
        "speedAtPlanes": crossings,
        "window": {
            **window.to_dict(),
            "arrivedMass": in_window.arrived_mass,
            "reboundedMass": in_window.rebounded_mass,
            "ratio": in_window.ratio,
        },
    }
    section.rows.append(Row("source of arrivals and rebounds", "DEM events (kinds 7, 8, 10)"))
    section.rows.append(
        Row(
            "rebound ratio by mass, total",
            f"{fmt(metrics.ratio)} "
            f"({record.rebounded_id.size} of {record.arrived_id.size} particles)",
        )
    )
    section.rows.append(
        Row(
            f"rebound ratio in the analysis window ({window.describe()})",
            fmt(in_window.ratio),
        )
    )
    for entry in section.metrics["byClass"]:
        section.rows.append(
            Row(f"rebound ratio, {entry['diameter'] * 1e3:g} mm", fmt(entry["ratio"]))
        )
    for c in crossings:
        key = f"rebound.speed.{c['distance']:g}"
        section.rows.append(
            Row(
                f"rebound speed {c['distance']:g} m from the wall: mean / max ({c['count']})",
                f"{fmt(c['meanSpeed'], 'm/s')} / {fmt(c['maxSpeed'], 'm/s')}",
                paper_text(key, "m/s") if key in PAPER else "",
            )
        )
    section.definitions = [
        ("rebound ratio", definition(rebound_metrics)),
        (
            "rebound ratio in the analysis window",
            "R_W = M_rebounded(rebound time in [T0, T1]) / M_arrived(arrival time in "
            "[T0, T1]): rebound and arrival mass flows over the window, equal to R in a "
            "steady window and free of the end-of-run bias of late arrivals.",
        ),
        ("arrived, rebounded, rebound speed", definition(from_events)),
    ]
    section.notes.append(
        "R near the end of the run is biased low: the last arrivals have had "
        "little time to rebound."
    )
    write_csv(
        out / "rebound_vs_time.csv",
        ["time_s", "cumulative_ratio"],
        metrics.time_edges[1:],
        metrics.cumulative_ratio,
    )
    rows = [
        (c.distance, pid, t, s, d)
        for c in record.crossings
        for pid, t, s, d in zip(c.ids, c.time, c.speed, c.diameter, strict=True)
    ]
    write_csv(
        out / "rebound_speed.csv",
        ["plane_distance_m", "id", "time_s", "speed_m_s", "diameter_m"],
        *(zip(*rows, strict=True) if rows else ([], [], [], [], [])),
    )
    section.tables += ["rebound_vs_time.csv", "rebound_speed.csv"]
    figures.rebound_ratio(metrics, scene.diameters, out / "rebound_ratio.png")
    figures.rebound_speeds(record, out / "rebound_speed.png")
    section.figures += [
        ("rebound_ratio.png", "Rebound ratio by mass: cumulative over time, and by size class"),
        (
            "rebound_speed.png",
            "Speeds of rebounding particles at "
            f"{', '.join(f'{c.distance:g}' for c in record.crossings)} m from the wall",
        ),
    ]
    _first_impacts(run, section, out)
    return section


def _capture_law(run: RunData) -> tuple[PasteLaw | None, str]:
    """The paste law of the run (casesetup.paste), or the reason there is none."""
    params = run.parameters
    if params is None or not params.has("contacts/cohesionModel"):
        return None, "the run's parameters name no contacts/cohesionModel"
    model = params.get("contacts/cohesionModel")
    if model != "paste":
        return None, f"contacts/cohesionModel is {model}: no closed-form capture speed"
    try:
        return paste_law(params), ""
    except ParameterError as exc:
        return None, str(exc)


def _first_impacts(run: RunData, section: Section, out: Path) -> None:
    """First sprayed-wall impacts against the contact law's capture speed."""
    impacts = first_wall_impacts(run.events)
    scene = run.scene
    law, why = _capture_law(run)
    capture = None
    if law is not None:
        sizes = np.linspace(min(scene.diameters), max(scene.diameters), 41)
        capture = (sizes, [law.contact_capture_speed("wall", d) for d in sizes])
    by_size = []
    for d in scene.diameters:
        pick = np.isclose(impacts.diameter, d, rtol=1e-3)
        n = int(pick.sum())
        speeds = impacts.normal_speed[pick]
        by_size.append(
            {
                "diameter": d,
                "firstImpacts": n,
                "stuck": int((~impacts.rebounded[pick]).sum()),
                "medianNormalSpeed": to_float(np.median(speeds)) if n else None,
                "captureSpeedAtContact": law.contact_capture_speed("wall", d) if law else None,
                "belowCaptureSpeed": int((speeds <= law.contact_capture_speed("wall", d)).sum())
                if law
                else None,
            }
        )
    section.metrics["firstWallImpacts"] = {
        "count": int(impacts.ids.size),
        "stuck": int((~impacts.rebounded).sum()),
        "bySize": by_size,
    }
    for entry in by_size:
        section.rows.append(
            Row(
                f"first wall impacts, {entry['diameter'] * 1e3:g} mm: stuck / all, median "
                "normal speed at contact (law's capture speed)",
                f"{entry['stuck']} / {entry['firstImpacts']}, "
                f"{fmt(entry['medianNormalSpeed'], 'm/s')} "
                f"({fmt(entry['captureSpeedAtContact'], 'm/s')})",
            )
        )
    write_csv(
        out / "first_wall_impacts.csv",
        ["id", "time_s", "diameter_m", "normal_speed_m_s", "rebounded"],
        impacts.ids,
        impacts.time,
        impacts.diameter,
        impacts.normal_speed,
        impacts.rebounded.astype(int),
    )
    section.tables.append("first_wall_impacts.csv")
    figures.impact_speed_vs_size(impacts, capture, out / "impact_speed_vs_size.png")
    section.figures.append(
        (
            "impact_speed_vs_size.png",
            "First impacts on the sprayed wall: normal speed at contact against size, stuck "
            "or rebounded, with the paste's capture speed at contact (v*/e: docs/dem_models.md)",
        )
    )
    section.definitions.append(("first wall impacts", definition(first_wall_impacts)))
    if law is None:
        section.notes.append(f"No capture curve: {why}.")
