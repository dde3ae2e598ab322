"""The fidelity section: error against run time of a study's levels (``python -m studies``).

Present when a study result is found: ``--fidelity FIDELITY_JSON``, else the newest
``RUN_DIR/studies/*/fidelity.json``. It shows the study's Pareto plot and its table (one
row per level: wall time, worst error over the headline metrics and which metric), and
copies ``fidelity.json`` and ``fidelity.csv`` beside ``index.html``.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path
from typing import Any

from postprocessing.errors import CorruptInputError
from postprocessing.rundata import RunData
from postprocessing.sections.common import Row, Section, SkipSection, fmt

FIDELITY_FORMAT = "shotcrete-fidelity"


def find_fidelity(run: RunData) -> Path | None:
    """The study result the section shows, or None."""
    if run.options.fidelity is not None:
        return Path(run.options.fidelity)
    found = sorted((run.path / "studies").glob("*/fidelity.json"), key=lambda p: p.stat().st_mtime)
    return found[-1] if found else None


def fidelity_section(run: RunData, out: Path) -> Section:
    """Pareto plot and table of a study's levels: wall time against worst error."""
    path = find_fidelity(run)
    if path is None:
        raise SkipSection(f"no study result {run.path / 'studies/*/fidelity.json'}")
    try:
        data: dict[str, Any] = json.loads(path.read_text())
    except (OSError, ValueError) as exc:
        raise CorruptInputError(path, f"cannot read the study result: {exc}") from exc
    if data.get("format") != FIDELITY_FORMAT:
        raise CorruptInputError(path, f"not a {FIDELITY_FORMAT} file")
    section = Section("fidelity", "Fidelity: error against run time")
    levels = [
        {
            "name": r["name"],
            "axis": r["axis"],
            "status": r["status"],
            "wallTime": r.get("wallTime"),
            "worstError": r.get("worstError"),
            "worstMetric": r.get("worstMetric"),
        }
        for r in data["levels"]
    ]
    section.metrics = {
        "source": str(path),
        "reference": data["reference"],
        "window": data.get("window"),
        "levels": levels,
        "recommendation": data.get("recommendation"),
    }
    window = data.get("window")
    section.rows.append(
        Row(
            "study",
            f"{data['study']}: reference {data['reference']}, window "
            + (f"t = {window[0]:g}-{window[1]:g} s" if window else "n/a"),
        )
    )
    for r in data["levels"]:
        if r.get("worstError") is None:
            value = f"{r['status']}" + (f": {r['message']}" if r.get("message") else "")
        else:
            value = (
                f"{fmt(r.get('wallTime'), 's')}, worst error {fmt(r['worstError'], '%', 100)}"
                f" ({r.get('worstMetric')})"
            )
        section.rows.append(Row(f"{r['name']}: {r.get('description', '')}", value))
    for rec in data.get("recommendation") or []:
        section.rows.append(
            Row(
                f"cheapest level within {rec['tolerance'] * 100:g} % (worst error)",
                "none" if rec["level"] is None else f"{rec['level']} ({fmt(rec['wallTime'], 's')})",
            )
        )
    if data.get("definition"):
        section.definitions.append(("error against run time", data["definition"]))
    files = data.get("files") or {}
    plot = path.parent / files.get("plot", "fidelity_pareto.png")
    if plot.is_file():
        shutil.copyfile(plot, out / "fidelity_pareto.png")
        section.figures.append(
            ("fidelity_pareto.png", "Worst headline error against wall time, per level")
        )
    for name in ("fidelity.json", files.get("table", "fidelity.csv")):
        if (path.parent / name).is_file():
            shutil.copyfile(path.parent / name, out / name)
            section.tables.append(name)
    return section
