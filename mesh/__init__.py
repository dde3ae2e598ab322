"""One parametric gmsh model of the shotcrete nozzle, jet domain and sprayed wall.

It feeds the CFD mesh (``constant/polyMesh`` through gmshToFoam) and the DEM walls
(``constant/geometry/*.stl``) of a case; see docs/mesh.md. Command line:
``python -m mesh CASE_DIR [--level quick|coarse|medium|fine] [--scene full|nozzle|freeJet]``.
"""

from casesetup.mesh_spec import LEVELS, SCENES, MeshSpec, nozzle_geometry, read_spec
from casesetup.nozzle import NozzleGeometry

from mesh.build import MeshResult, build_mesh
from mesh.errors import MeshError

__all__ = [
    "LEVELS",
    "SCENES",
    "MeshError",
    "MeshResult",
    "MeshSpec",
    "NozzleGeometry",
    "build_mesh",
    "nozzle_geometry",
    "read_spec",
]
