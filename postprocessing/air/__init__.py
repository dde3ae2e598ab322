"""Air-jet metrics of a finished OpenFOAM run: axis, exit, near-wall zone, Mach, symmetry.

Reads the written fields of a run (air alone, ``cases/nozzleAir`` and ``cases/freeJet``,
or the coupled scene) with VTK's OpenFOAM reader (pyvista) and the boundary fluxes with
foamlib, and writes them as CSV and JSON under ``CASE/postProcessing/air/<time>/``.
Every metric is defined in the docstring of :class:`AirMetrics`; the coordinates are
those of SPEC section 1 (`casesetup.scene.Scene`: nozzle axis +x, exit plane x = 0,
sprayed wall x = L_w).

One module per job:

- `scene`: the geometry and air properties, and the check of the air/cfd parameters;
- `fields`: reading a run (written times, fields, probes);
- `flows`: patch mass flows, fluid fraction on the patches, the air supply;
- `metrics`: :class:`AirMetrics` and `air_metrics` (one written time);
- `history`: :class:`AirWindowMeans` and `air_window_means` (the probes and axis lines
  of a transient run averaged over the analysis window);
- `output`: the CSV/JSON files and the summary; `__main__`: the command line
  (``python -m postprocessing.air check|metrics|supply CASE``).
"""

from postprocessing.air.fields import FoamFields, open_fields, probe_history, solution_times
from postprocessing.air.flows import (
    SUPPLY_FILE,
    PatchFlow,
    patch_area,
    patch_flows,
    patch_fluid_fractions,
    patch_names,
    write_air_supply,
)
from postprocessing.air.history import AirWindowMeans, air_window_means
from postprocessing.air.metrics import EXIT_OFFSET, NEAR_WALL_DISTANCE, AirMetrics, air_metrics
from postprocessing.air.output import OUTPUT_DIR, csv_text, summary, write_air_metrics
from postprocessing.air.scene import AirScene, air_scene, check_parameters

__all__ = [
    "EXIT_OFFSET",
    "NEAR_WALL_DISTANCE",
    "OUTPUT_DIR",
    "SUPPLY_FILE",
    "AirMetrics",
    "AirScene",
    "AirWindowMeans",
    "FoamFields",
    "PatchFlow",
    "air_metrics",
    "air_scene",
    "air_window_means",
    "check_parameters",
    "csv_text",
    "open_fields",
    "patch_area",
    "patch_flows",
    "patch_fluid_fractions",
    "patch_names",
    "probe_history",
    "solution_times",
    "summary",
    "write_air_metrics",
    "write_air_supply",
]
