"""Documentation generated from the config models, so it cannot drift from the code.

Owns: rendering the commented default ``config.yaml`` and the table of every key in
``docs/configuration.md``.
Must not: define settings (that is ``config.py``).

``python -m gesture_daemon.configdoc yaml`` prints the commented default file;
``python -m gesture_daemon.configdoc markdown`` prints the table.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import yaml
from pydantic import BaseModel

from gesture_daemon.config import Settings, iter_fields


def _scalar(value: Any) -> str:
    text = yaml.safe_dump(value, default_flow_style=True, width=1000).strip()
    if text.endswith("\n..."):
        text = text[: -len("\n...")]
    return text.removesuffix("...").strip()


def _render_model(model: BaseModel, indent: int, lines: list[str]) -> None:
    pad = "  " * indent
    for name, field in type(model).model_fields.items():
        value = getattr(model, name)
        desc = field.description or ""
        if isinstance(value, BaseModel):
            lines.append(f"{pad}# {desc}")
            lines.append(f"{pad}{name}:")
            _render_model(value, indent + 1, lines)
            continue
        dumped = yaml.safe_load(yaml.safe_dump(model.model_dump(mode="json")[name]))
        default_text = _scalar(dumped) if not isinstance(dumped, dict) else "see below"
        lines.append(f"{pad}# {desc} Default: {default_text}.")
        if isinstance(dumped, dict):
            block = yaml.safe_dump({name: dumped}, sort_keys=False, default_flow_style=False)
            lines.extend(pad + line for line in block.rstrip("\n").split("\n"))
        else:
            lines.append(f"{pad}{name}: {_scalar(dumped)}")


def render_yaml(settings: Settings | None = None) -> str:
    """The commented config file for ``settings`` (the defaults when omitted)."""
    settings = settings or Settings()
    lines = [
        "# gesture-daemon configuration. Every key is optional; shown here with its default.",
        "# Check a file with: gesture-daemon check-config FILE",
        "",
    ]
    for name, field in Settings.model_fields.items():
        lines.append(f"# {field.description}")
        lines.append(f"{name}:")
        _render_model(getattr(settings, name), 1, lines)
        lines.append("")
    return "\n".join(lines)


def render_markdown() -> str:
    """A Markdown table of every leaf key: dotted name, type, default, meaning."""
    rows = ["| key | type | default | meaning |", "|---|---|---|---|"]
    for key, type_name, default, desc in iter_fields():
        rows.append(f"| `{key}` | {type_name} | `{default}` | {desc.replace('|', '/')} |")
    return "\n".join(rows) + "\n"


README_START = (
    "<!-- config-table:start (generated: python -m gesture_daemon.configdoc readme docs/configuration.md) -->"
)
README_END = "<!-- config-table:end -->"


def refresh_readme(text: str) -> str:
    """``text`` with the config table between the README markers replaced by the current one."""
    head, sep, rest = text.partition(README_START)
    if not sep:
        raise ValueError("README has no config-table start marker")
    _, sep2, tail = rest.partition(README_END)
    if not sep2:
        raise ValueError("README has no config-table end marker")
    return f"{head}{README_START}\n{render_markdown()}{README_END}{tail}"


def main(argv: list[str]) -> int:
    """CLI for the generators (used to refresh config.yaml and docs/configuration.md)."""
    what = argv[0] if argv else "yaml"
    if what == "yaml":
        sys.stdout.write(render_yaml())
    elif what == "markdown":
        sys.stdout.write(render_markdown())
    elif what == "write-yaml" and len(argv) == 2:
        Path(argv[1]).write_text(render_yaml(), encoding="utf-8")
    elif what == "readme" and len(argv) == 2:
        path = Path(argv[1])
        path.write_text(refresh_readme(path.read_text(encoding="utf-8")), encoding="utf-8")
    else:
        print(
            "usage: python -m gesture_daemon.configdoc yaml|markdown|write-yaml FILE|readme FILE",
            file=sys.stderr,
        )
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
