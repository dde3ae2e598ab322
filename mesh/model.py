"""What a scene builder hands back: which gmsh entities become which patch, zone and STL."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from casesetup.mesh_spec import MeshSizes

# OpenFOAM patch type of each patch name; every other patch is a plain `patch`.
PATCH_TYPES = {"nozzleWall": "wall", "sprayedWall": "wall", "front": "wedge", "back": "wedge"}

# How the facets of an STL surface are turned: their normals point into the fluid.
# "inward"/"outward" are radial (towards / away from the nozzle axis), "+x"/"-x" axial.
ORIENTATIONS = ("inward", "outward", "+x", "-x")


@dataclass
class SceneModel:
    """Entities of a built gmsh model (geo kernel, synchronised) by role.

    Attributes
    ----------
    patches : dict
        OpenFOAM patch name -> gmsh surface tags.
    zones : dict
        OpenFOAM cellZone name -> gmsh volume tags.
    stl : dict
        STL file stem -> list of (gmsh surface tag, orientation), orientation one of
        ``ORIENTATIONS``: the direction the facet normals must point (into the fluid).
    triangulate : list of int
        Surfaces between structured prisms and unstructured tetrahedra: their
        quadrilaterals are cut into triangles before the volumes are meshed, so the
        tetrahedra meet them without pyramids (``mesh.split``), and the prisms are
        joined to those triangles after gmshToFoam (``mesh.stitch``).
    """

    patches: dict[str, list[int]]
    zones: dict[str, list[int]]
    stl: dict[str, list[tuple[int, str]]] = field(default_factory=dict)
    triangulate: list[int] = field(default_factory=list)

    def patch_type(self, name: str) -> str:
        """The OpenFOAM type of patch ``name``."""
        return PATCH_TYPES.get(name, "patch")


def near_body_threshold(distance: int, sizes: MeshSizes) -> int:
    """A gmsh Threshold size field on the field ``distance``: the nozzle cell size at
    distance 0, growing linearly to the jet size at ``sizes.transition_length``."""
    import gmsh

    field = gmsh.model.mesh.field
    threshold = field.add("Threshold")
    field.setNumber(threshold, "InField", distance)
    field.setNumber(threshold, "SizeMin", sizes.nozzle)
    field.setNumber(threshold, "SizeMax", sizes.jet)
    field.setNumber(threshold, "DistMin", 0.0)
    field.setNumber(threshold, "DistMax", sizes.transition_length)
    return threshold
