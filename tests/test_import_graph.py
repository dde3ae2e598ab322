"""The Python packages' import graph: layers without cycles, a bottom that imports nothing up.

The graph is read from the sources (``ast``, nothing is executed): every ``import`` and
``from ... import`` in a module, at any depth (an import inside a function is a
dependency too: it runs when the function does). ``from package import name`` is an edge
to the submodule ``package.name`` when that is a module, else to ``package`` itself; a
module's own parent packages are not edges (importing ``mesh.foam`` runs
``mesh/__init__.py``, but that is how packages work, not a dependency of ``mesh.foam``).

Checked:
- no cycle between packages (``mesh``, ``casesetup``, ``postprocessing``, ... as
  ``pyproject.toml`` packages them), and none between modules;
- the bottom layer (``BOTTOM``) imports only the standard library, third-party packages
  and other bottom modules: everything else may build on it, it builds on nothing;
- above it the packages are ordered (``LAYERS``): no module imports a higher layer's
  module. There are no exceptions: the run checks read the mesh *specification*
  (``casesetup.mesh_spec``, parameters only), not the gmsh model, and the slump
  measurement is post-processing (``postprocessing.slump``).
"""

from __future__ import annotations

import ast
from collections import defaultdict
from pathlib import Path

import pytest
from support import python_packages

# The modules every package builds on: the case parameters and their error, the nozzle
# geometry and the scene (jet axis, sprayed wall, near-wall rule), the atomic writer (and
# the post-processing's name for it). They import nothing of the project but each other.
BOTTOM = frozenset(
    {
        "casesetup",  # its __init__ re-exports CaseParameters, ParameterError, load_parameters
        "casesetup.errors",
        "casesetup.parameters",
        "casesetup.atomic",
        "casesetup.nozzle",
        "casesetup.scene",
        "mesh.errors",
        "postprocessing.atomic",
    }
)

# The layers above the bottom, lowest first: a module imports from its own layer and
# lower ones only. The case set-up (parameters, their checks, the mesh specification,
# the DEM variables) is what the mesh builds from; the run ledger is read by the report.
LAYERS = ("casesetup", "mesh", "runcontrol", "postprocessing", "studies")


def module_files(packages: dict[str, Path]) -> dict[str, Path]:
    """Dotted module name -> source file, for every module of ``packages``."""
    modules = {}
    for name, directory in packages.items():
        for path in sorted(directory.rglob("*.py")):
            parts = [name, *path.relative_to(directory).with_suffix("").parts]
            if parts[-1] == "__init__":
                parts.pop()
            modules[".".join(parts)] = path
    return modules


def _nearest_module(name: str, modules: dict[str, Path]) -> str | None:
    """``name`` or its nearest parent that is a project module (None: not the project's)."""
    parts = name.split(".")
    while parts and ".".join(parts) not in modules:
        parts.pop()
    return ".".join(parts) or None


def _imports(module: str, modules: dict[str, Path]) -> set[str]:
    """The project modules that ``module`` imports."""
    path = modules[module]
    targets: set[str | None] = set()
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        if isinstance(node, ast.Import):
            targets.update(_nearest_module(alias.name, modules) for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:  # relative: from the module's package, one level up per dot
                base = module.split(".")
                base = base[: len(base) - node.level + (path.name == "__init__.py")]
                source = ".".join([*base, *([node.module] if node.module else [])])
            else:
                source = node.module or ""
            for alias in node.names:
                submodule = f"{source}.{alias.name}"
                targets.add(submodule if submodule in modules else _nearest_module(source, modules))
    return {t for t in targets if t and t != module and not module.startswith(f"{t}.")}


def import_edges(modules: dict[str, Path]) -> dict[str, set[str]]:
    """Module -> the project modules it imports (modules importing none are left out)."""
    return {m: targets for m in modules if (targets := _imports(m, modules))}


def cycles(edges: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components with more than one node (Tarjan), sorted."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []

    def visit(node: str) -> None:
        index[node] = low[node] = len(index)
        stack.append(node)
        on_stack.add(node)
        for succ in sorted(edges.get(node, ())):
            if succ not in index:
                visit(succ)
                low[node] = min(low[node], low[succ])
            elif succ in on_stack:
                low[node] = min(low[node], index[succ])
        if low[node] == index[node]:
            component = []
            while True:
                member = stack.pop()
                on_stack.discard(member)
                component.append(member)
                if member == node:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    nodes = set(edges) | {t for targets in edges.values() for t in targets}
    for node in sorted(nodes):
        if node not in index:
            visit(node)
    return sorted(found)


def package_edges(edges: dict[str, set[str]]) -> dict[str, set[str]]:
    """Top-level package -> the other top-level packages its modules import."""
    result: dict[str, set[str]] = defaultdict(set)
    for module, targets in edges.items():
        for target in targets:
            if target.split(".")[0] != module.split(".")[0]:
                result[module.split(".")[0]].add(target.split(".")[0])
    return result


def _describe(component: list[str], edges: dict[str, set[str]]) -> str:
    inside = set(component)
    pairs = [f"{a} -> {b}" for a in component for b in sorted(edges.get(a, ())) if b in inside]
    return "; ".join(pairs)


@pytest.fixture(scope="module")
def graph() -> dict[str, set[str]]:
    """Every import edge of the project's modules."""
    return import_edges(module_files(python_packages()))


def test_the_walker_sees_imports_and_cycles(tmp_path: Path) -> None:
    # A throw-away tree with one module cycle (a.x -> b.y -> a.z -> a.x), a `from a
    # import z` submodule import and a relative import, so the walker cannot pass by
    # seeing nothing.
    for package, files in {
        "a": {"x.py": "from b import y\n", "z.py": "from . import x\n"},
        "b": {"y.py": "def f():\n    from a import z\n"},
    }.items():
        (tmp_path / package).mkdir()
        (tmp_path / package / "__init__.py").write_text("")
        for name, text in files.items():
            (tmp_path / package / name).write_text(text)
    modules = module_files({"a": tmp_path / "a", "b": tmp_path / "b"})
    edges = import_edges(modules)
    assert edges == {"a.x": {"b.y"}, "b.y": {"a.z"}, "a.z": {"a.x"}}
    assert cycles(edges) == [["a.x", "a.z", "b.y"]]
    assert cycles(package_edges(edges)) == [["a", "b"]]


def test_the_walker_finds_the_project_imports(graph: dict[str, set[str]]) -> None:
    # Edges that exist today and are not cycles: the graph is read, not empty.
    assert "casesetup.mesh_spec" in graph["mesh.build"]
    assert "casesetup.dem_derived" in graph["casesetup.liggghts_variables"]
    assert "casesetup.atomic" in graph["casesetup.liggghts_variables"]


def test_no_package_cycle(graph: dict[str, set[str]]) -> None:
    found = cycles(package_edges(graph))
    crossing = [
        f"{module} -> {target}"
        for component in found
        for module, targets in sorted(graph.items())
        for target in sorted(targets)
        if {module.split(".")[0], target.split(".")[0]} <= set(component)
        and module.split(".")[0] != target.split(".")[0]
    ]
    assert not found, f"package cycles {found}, through: {'; '.join(crossing)}"


def test_no_module_cycle(graph: dict[str, set[str]]) -> None:
    found = cycles(graph)
    assert not found, "module cycles: " + " | ".join(_describe(c, graph) for c in found)


def test_bottom_layer_imports_nothing_above_it(graph: dict[str, set[str]]) -> None:
    modules = module_files(python_packages())
    assert modules.keys() >= BOTTOM, f"bottom modules missing: {sorted(BOTTOM - modules.keys())}"
    upward = {
        module: sorted(targets - BOTTOM)
        for module, targets in graph.items()
        if module in BOTTOM and targets - BOTTOM
    }
    assert not upward, f"bottom-layer modules importing higher ones: {upward}"


def _layer(module: str) -> int:
    return -1 if module in BOTTOM else LAYERS.index(module.split(".")[0])


def test_layers_are_ordered(graph: dict[str, set[str]]) -> None:
    assert set(LAYERS) == set(python_packages()), "every package needs its place in LAYERS"
    upward = [
        f"{module} -> {target}"
        for module, targets in sorted(graph.items())
        for target in sorted(targets)
        if _layer(target) > _layer(module)
    ]
    assert not upward, f"imports of a higher layer ({' < '.join(LAYERS)}): {upward}"
