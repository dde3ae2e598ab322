"""Run gmsh for one scene: build the model, mesh it, write the .msh and the STL facets."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import gmsh
import numpy as np
from casesetup.mesh_spec import MeshSpec

from mesh.errors import MeshError
from mesh.model import SceneModel
from mesh.scene_box import build_full, build_nozzle
from mesh.scene_wedge import build_free_jet
from mesh.split import triangulate_surfaces
from mesh.stl import surface_triangles

BUILDERS: dict[str, Callable[[MeshSpec], SceneModel]] = {
    "full": build_full,
    "nozzle": build_nozzle,
    "freeJet": build_free_jet,
}

OPTIONS = {
    "General.Terminal": 0,
    "General.NumThreads": 1,  # the machine is shared; Delaunay 3-D is serial anyway
    # Sizes come from the scene's fields and transfinite counts only.
    "Mesh.MeshSizeExtendFromBoundary": 0,
    "Mesh.MeshSizeFromPoints": 0,
    "Mesh.MeshSizeFromCurvature": 0,
    # Netgen's optimiser after gmsh's: max non-orthogonality of the tetrahedra drops
    # from ~69 to ~54 deg (coarse level) for 3x the 3-D meshing time.
    "Mesh.OptimizeNetgen": 1,
    "Mesh.MshFileVersion": 2.2,  # what gmshToFoam reads best
    "Mesh.Binary": 0,
}


@dataclass
class GmshOutput:
    """What one gmsh run produced."""

    model: SceneModel
    elements: dict[str, int]  # gmsh element name -> count (3-D elements)
    stl: dict[str, np.ndarray]  # STL stem -> facets (n, 3, 3)
    seconds: float
    warnings: list[str]


def run_gmsh(spec: MeshSpec, msh: Path) -> GmshOutput:
    """Build and mesh ``spec``'s scene and write it to ``msh`` (format 2.2).

    Raises
    ------
    MeshError
        When gmsh fails or produces no volume elements.
    """
    start = time.perf_counter()
    gmsh.initialize(readConfigFiles=False, interruptible=False)
    try:
        for name, value in OPTIONS.items():
            gmsh.option.setNumber(name, value)
        gmsh.logger.start()
        gmsh.model.add(f"{spec.scene}-{spec.level}")
        model = BUILDERS[spec.scene](spec)
        for name, surfaces in model.patches.items():
            gmsh.model.addPhysicalGroup(2, surfaces, name=name)
        for name, volumes in model.zones.items():
            gmsh.model.addPhysicalGroup(3, volumes, name=name)
        try:
            gmsh.model.mesh.generate(2)
            triangulate_surfaces(model.triangulate)
            gmsh.model.mesh.generate(3)
        except Exception as exc:  # gmsh raises plain Exception with its last error
            raise MeshError(f"gmsh failed to mesh scene {spec.scene}: {exc}") from exc
        elements = {}
        for element_type, tags in zip(*gmsh.model.mesh.getElements(3)[:2], strict=True):
            elements[gmsh.model.mesh.getElementProperties(element_type)[0]] = len(tags)
        if not elements:
            raise MeshError(f"gmsh made no volume elements for scene {spec.scene}")
        stl = {name: surface_triangles(surfaces) for name, surfaces in model.stl.items()}
        gmsh.write(str(msh))
        warnings = [line for line in gmsh.logger.get() if line.startswith("Warning")]
    finally:
        gmsh.logger.stop()
        gmsh.finalize()
    return GmshOutput(model, elements, stl, time.perf_counter() - start, warnings)
