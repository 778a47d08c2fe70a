"""Nothing above ``link/`` knows which drone flies: an import check over the package's source (ast).

Every module outside ``link/``, ``ardrone/``, ``tello/`` and ``sim/`` may import ``link.drone`` (the
one drone interface) but no drone's protocol (``ardrone``, ``tello``) and no drone-specific link
module, at the top of the file or inside a function. The few modules that legitimately speak a
protocol are listed in ``SPEAKS_A_PROTOCOL`` with their reason; an entry that no longer imports
anything forbidden fails too, so the list cannot go stale.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "gesture_daemon"

DRIVER_PACKAGES = ("link", "ardrone", "tello", "sim")
"""Where the drones' protocols and drivers live (and the simulated drones, which speak them)."""

FORBIDDEN = (
    "gesture_daemon.ardrone",
    "gesture_daemon.tello",
    "gesture_daemon.link.ardrone_driver",
    "gesture_daemon.link.tello_driver",
    "gesture_daemon.link.tello_link",
    "gesture_daemon.link.tello_status",
    "gesture_daemon.link.navdata_link",
    "gesture_daemon.link.video_link",
    "gesture_daemon.link.command_loop",
    "gesture_daemon.link.h264",
    "gesture_daemon.link.decoding",
)
"""A module name equal to one of these, or inside one, is a drone's own."""

SPEAKS_A_PROTOCOL: dict[str, str] = {
    "commands/ctl.py": "the panic button talks straight to the drone (AT and navdata), not via a daemon",
    "commands/ctl_tello.py": "the Tello's panic button talks straight to the drone (SDK text and state\n"
    "lines), not via a daemon",
    "commands/inspect.py": "reads captured navdata and PaVE files byte by byte",
    "recorder/writer.py": "records the video as received (PaVE frames) into the flight's files",
    "recorder/replay.py": "plays a recorded flight's navdata bytes back",
    "review/flight_data.py": "draws a recorded flight from its navdata bytes",
}
"""Modules above ``link/`` allowed to import a protocol, each with why."""


def _modules() -> list[Path]:
    out = []
    for path in sorted(PACKAGE.rglob("*.py")):
        rel = path.relative_to(PACKAGE)
        if rel.parts[0] in DRIVER_PACKAGES:
            continue
        out.append(path)
    return out


def _imports(path: Path) -> set[str]:
    """Every module ``path`` imports, absolute names, anywhere in the file."""
    package = ".".join(("gesture_daemon", *path.relative_to(PACKAGE).parent.parts))
    return _imports_of(path.read_text(), package, str(path))


def _imports_of(text: str, package: str, filename: str = "<text>") -> set[str]:
    names: set[str] = set()
    for node in ast.walk(ast.parse(text, filename)):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                parts = package.split(".")
                parts = parts[: len(parts) - (node.level - 1)]
                module = ".".join(parts + ([node.module] if node.module else []))
            else:
                module = node.module or ""
            names.add(module)
            names.update(f"{module}.{alias.name}" for alias in node.names)  # from pkg import module
    return names


def _forbidden(names: set[str]) -> list[str]:
    return sorted(n for n in names if any(n == f or n.startswith(f + ".") for f in FORBIDDEN))


def test_the_check_finds_modules_and_catches_each_way_of_importing_a_protocol() -> None:
    modules = {str(p.relative_to(PACKAGE)) for p in _modules()}
    assert {"daemon.py", "control/pilot.py", "frame_path.py", "commands/ctl.py"} <= modules
    assert not any(m.startswith(tuple(f"{d}/" for d in DRIVER_PACKAGES)) for m in modules)
    for text, package in (
        ("from gesture_daemon.ardrone import at", "gesture_daemon"),
        ("import gesture_daemon.tello.state", "gesture_daemon"),
        ("from gesture_daemon.link.navdata_link import NavdataLink", "gesture_daemon"),
        ("from gesture_daemon.link import tello_link", "gesture_daemon"),
        ("from ..ardrone.pave import PaveFrame", "gesture_daemon.console"),
        ("def f():\n    from gesture_daemon.ardrone.at import AtEncoder\n", "gesture_daemon"),
    ):
        assert _forbidden(_imports_of(text, package)), text
    assert not _forbidden(_imports_of("from gesture_daemon.link.drone import open_drone", "gesture_daemon"))
    assert not _forbidden(_imports_of("from gesture_daemon.link import drone", "gesture_daemon"))


@pytest.mark.parametrize("path", _modules(), ids=lambda p: str(p.relative_to(PACKAGE)))
def test_nothing_above_link_imports_a_drone_protocol(path: Path) -> None:
    rel = str(path.relative_to(PACKAGE))
    bad = _forbidden(_imports(path))
    if rel in SPEAKS_A_PROTOCOL:
        assert bad, f"{rel} no longer speaks a protocol: take it off SPEAKS_A_PROTOCOL"
        return
    assert not bad, f"{rel} imports {bad}: go through gesture_daemon.link.drone"


def test_the_daemon_has_no_branch_on_the_drone_model() -> None:
    tree = ast.parse((PACKAGE / "daemon.py").read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.Constant) and node.value in ("tello", "ardrone2"):
            raise AssertionError(f"daemon.py names a drone model at line {node.lineno}")
        drone_attr = isinstance(node, ast.Attribute) and node.attr in ("tello", "ardrone", "navdata", "model")
        if drone_attr and isinstance(node, ast.Attribute) and not _is_log_field(node, tree):
            raise AssertionError(f"daemon.py reads .{node.attr} at line {node.lineno}")


def _is_log_field(node: ast.Attribute, tree: ast.AST) -> bool:
    """``settings.drone.model`` passed as a log field (``model=...``) names the drone; it branches on nothing."""
    for call in ast.walk(tree):
        if isinstance(call, ast.Call):
            for kw in call.keywords:
                if kw.value is node and kw.arg == "model":
                    return True
    return False
