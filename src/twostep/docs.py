"""Reference tables of the README, generated from the code so that they cannot drift.

``python -m twostep.docs README.md`` rewrites the blocks between ``<!-- BEGIN name -->`` and
``<!-- END name -->``: ``config`` (every key of the JSON Schema with type, default, bounds and
meaning) and ``outputs`` (every output file of :data:`twostep.io.TABLES` with its columns).
``tests/test_docs.py`` fails when the README is not up to date.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

import yaml

from twostep import io
from twostep.packaged import schema_path

SCHEMA = schema_path()


def _bounds(spec: dict) -> str:
    parts = []
    for key, sym in (("minimum", ">="), ("exclusiveMinimum", ">"), ("maximum", "<="), ("exclusiveMaximum", "<")):
        if key in spec:
            parts.append(f"{sym} {spec[key]}")
    if "enum" in spec:
        parts.append(" \\| ".join(f"`{v}`" for v in spec["enum"]))
    items = spec.get("items", {})
    if items:
        parts.append("each " + _bounds(items))
    return ", ".join(p for p in parts if p)


def _type(spec: dict) -> str:
    t = spec.get("type", "enum" if "enum" in spec else "")
    return "/".join(t) if isinstance(t, list) else t


def config_markdown(schema_path: Path = SCHEMA) -> str:
    """Markdown table of every config key: key, type, default, allowed values, meaning."""
    schema = yaml.safe_load(Path(schema_path).read_text())
    lines = ["| key | type | default | allowed | meaning |", "|---|---|---|---|---|"]
    for section, sec in schema["properties"].items():
        keys = sec.get("properties", {})
        prefix = section
        if "properties" in sec.get("items", {}):  # a list of mappings (the sea states): the list, then its keys
            lines.append(f"| `{section}` | list | `{sec.get('default')}` | | {sec.get('description', '')} |")
            keys, prefix = sec["items"]["properties"], f"{section}[]"
        required = set(sec.get("items", {}).get("required", ()))
        for key, spec in keys.items():
            default = spec.get("default")
            default = ("required" if key in required else "null") if default is None else f"`{default}`"
            lines.append(
                f"| `{prefix}.{key}` | {_type(spec)} | {default} | {_bounds(spec)} | {spec.get('description', '')} |"
            )
    return "\n".join(lines)


def outputs_markdown() -> str:
    """Markdown: every output file with its columns and their meanings."""
    out = []
    for table in io.TABLES.values():
        out.append(f"#### `{table.path}`\n\n{table.description}\n")
        out.append("| column | meaning |\n|---|---|")
        out.extend(f"| `{c}` | {m} |" for c, m in table.columns.items())
        out.append("")
    return "\n".join(out).rstrip() + "\n"


BLOCKS = {"config": config_markdown, "outputs": outputs_markdown}


def render(text: str) -> str:
    """``text`` with every generated block replaced by its current content."""
    for name, make in BLOCKS.items():
        pattern = re.compile(rf"(<!-- BEGIN {name} -->\n).*?(<!-- END {name} -->)", re.S)
        if not pattern.search(text):
            raise ValueError(f"README has no block <!-- BEGIN {name} --> ... <!-- END {name} -->")
        body = make().rstrip()
        text = pattern.sub(lambda m, body=body: m.group(1) + body + "\n" + m.group(2), text)
    return text


def main(argv: list[str]) -> int:
    path = Path(argv[1] if len(argv) > 1 else "README.md")
    path.write_text(render(path.read_text()))
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv))
