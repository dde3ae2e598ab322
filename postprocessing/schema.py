"""``metrics.json`` against its JSON Schema (``postprocessing/metrics.schema.json``).

The report validates its metrics before writing them and refuses a file that fails
(`check_metrics`); `compare` takes its columns from the schema's ``x-column`` entries
(`metric_columns`). The environment has no ``jsonschema`` package, so this module
validates the subset of JSON Schema the file uses: ``type`` (one name or a list),
``properties``, ``required``, ``items``, ``minimum``, ``maximum``, ``exclusiveMinimum``,
``const`` and ``enum``. A keyword outside that subset in the schema is refused, so the
file cannot silently ask for more than is checked.
"""

from __future__ import annotations

import json
import math
from functools import cache
from pathlib import Path
from typing import Any

from postprocessing.errors import PostprocessingError

SCHEMA_FILE = Path(__file__).with_name("metrics.schema.json")
SUPPORTED = frozenset(
    {
        "type",
        "properties",
        "required",
        "items",
        "minimum",
        "maximum",
        "exclusiveMinimum",
        "const",
        "enum",
        # annotations, not checks
        "$schema",
        "$id",
        "title",
        "description",
        "x-column",
    }
)
_TYPES = {
    "object": lambda v: isinstance(v, dict),
    "array": lambda v: isinstance(v, list),
    "string": lambda v: isinstance(v, str),
    "boolean": lambda v: isinstance(v, bool),
    "null": lambda v: v is None,
    "integer": lambda v: isinstance(v, int) and not isinstance(v, bool),
    "number": lambda v: isinstance(v, (int, float)) and not isinstance(v, bool),
}


class MetricsSchemaError(PostprocessingError):
    """A metric of ``metrics.json`` fails the schema (the message names the metric)."""


@cache
def load_schema() -> dict[str, Any]:
    """The schema, checked to use only the keywords `validate` implements."""
    schema = json.loads(SCHEMA_FILE.read_text())
    unsupported = sorted(_keywords(schema) - SUPPORTED)
    if unsupported:
        raise ValueError(f"{SCHEMA_FILE}: keywords not implemented here: {unsupported}")
    return schema


def _keywords(node: dict[str, Any]) -> set[str]:
    found = set(node)
    for child in node.get("properties", {}).values():
        found |= _keywords(child)
    if isinstance(node.get("items"), dict):
        found |= _keywords(node["items"])
    return found


def validate(value: Any, schema: dict[str, Any], path: str = "") -> list[str]:
    """Every way ``value`` fails ``schema``, one message each, naming the metric's path
    (``rebound.ratio``, ``particles.byClass.0.diameter``)."""
    name = path or "(the whole file)"
    problems: list[str] = []
    if "const" in schema and value != schema["const"]:
        return [f"{name} = {value!r} must be {schema['const']!r}"]
    if "enum" in schema and value not in schema["enum"]:
        return [f"{name} = {value!r} must be one of {schema['enum']}"]
    if "type" in schema:
        types = schema["type"] if isinstance(schema["type"], list) else [schema["type"]]
        if not any(_TYPES[t](value) for t in types):
            return [f"{name} = {value!r} is not of type {' or '.join(types)}"]
    if _TYPES["number"](value):
        if isinstance(value, float) and not math.isfinite(value):
            problems.append(f"{name} = {value!r} is not finite")
        if "minimum" in schema and value < schema["minimum"]:
            problems.append(f"{name} = {value!r} must be >= {schema['minimum']}")
        if "exclusiveMinimum" in schema and value <= schema["exclusiveMinimum"]:
            problems.append(f"{name} = {value!r} must be > {schema['exclusiveMinimum']}")
        if "maximum" in schema and value > schema["maximum"]:
            problems.append(f"{name} = {value!r} must be <= {schema['maximum']}")
    if isinstance(value, dict):
        for key in schema.get("required", []):
            if key not in value:
                problems.append(f"{_join(path, key)} is missing")
        for key, sub in schema.get("properties", {}).items():
            if key in value:
                problems += validate(value[key], sub, _join(path, key))
    if isinstance(value, list) and isinstance(schema.get("items"), dict):
        for i, item in enumerate(value):
            problems += validate(item, schema["items"], _join(path, str(i)))
    return problems


def _join(path: str, key: str) -> str:
    return f"{path}.{key}" if path else key


def check_metrics(metrics: dict[str, Any], path: Path) -> None:
    """Raise `MetricsSchemaError` for ``path`` (the file about to be written) if
    ``metrics`` fails the schema; the message lists each failing metric."""
    problems = validate(metrics, load_schema())
    if problems:
        raise MetricsSchemaError(
            path, f"not written: fails {SCHEMA_FILE.name}: " + "; ".join(problems)
        )


def metric_columns(schema: dict[str, Any] | None = None) -> dict[str, tuple[str, ...]]:
    """Comparison column -> the metric's path of keys, from the schema's ``x-column``."""
    columns: dict[str, tuple[str, ...]] = {}

    def walk(node: dict[str, Any], keys: tuple[str, ...]) -> None:
        if "x-column" in node:
            columns[node["x-column"]] = keys
        for key, child in node.get("properties", {}).items():
            walk(child, (*keys, key))

    walk(schema or load_schema(), ())
    return columns
