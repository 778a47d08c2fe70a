"""The ``gesture-daemon`` command line: a thin dispatcher over ``gesture_daemon.commands``.

Owns: the top-level parser, turning user errors into one line and exit code 2, and Ctrl-C into
exit 130, and importing lazily: when the command line names a subcommand, only that subcommand's
module is imported (``ctl land``, the panic button, must not wait for the simulator, numpy or
OpenCV to load). Without one (``--help``, a typo) every module is imported to list them all.
Must not: hold any logic of its own, or import a subcommand's module at import time.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence

from gesture_daemon import __version__
from gesture_daemon.errors import UserInputError

COMMAND_MODULES: tuple[str, ...] = (
    "check_config",
    "run",
    "simulate",
    "ctl",
    "inspect",
    "synth",
    "train",
    "train_gestures",
    "detect",
    "evaluate",
    "replay",
    "review",
    "install_service",
    "fetch_models",
)


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # type: ignore[override]
        self.print_usage(sys.stderr)
        print(f"{self.prog}: error: {message}", file=sys.stderr)
        raise SystemExit(2)


def _module_for(argv: Sequence[str]) -> str | None:
    """The one command module the command line names (its first non-option word), if any."""
    for word in argv:
        if word.startswith("-"):
            continue
        name = word.replace("-", "_")
        return name if name in COMMAND_MODULES else None
    return None


def build_parser(argv: Sequence[str] | None = None) -> argparse.ArgumentParser:
    """The parser: with ``argv`` naming a subcommand, only that one is registered; else all of them."""
    parser = _Parser(
        prog="gesture-daemon", description="Fly a Parrot AR.Drone 2.0 or a DJI Tello by hand gestures."
    )
    parser.add_argument("--version", action="version", version=f"gesture-daemon {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    only = _module_for(argv) if argv is not None else None
    for name in (only,) if only is not None else COMMAND_MODULES:
        try:
            module = importlib.import_module(f"gesture_daemon.commands.{name}")
        except ModuleNotFoundError as err:
            if err.name == f"gesture_daemon.commands.{name}":
                continue  # a subcommand not built yet
            raise
        module.register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the console script."""
    words = list(sys.argv[1:] if argv is None else argv)
    if argv is None:  # the console script: the panic button's first datagram before any import
        from gesture_daemon.commands.panic import send_early_land

        send_early_land(words)
    parser = build_parser(words)
    args = parser.parse_args(words)
    try:
        return int(args.func(args) or 0)
    except UserInputError as err:
        print(f"gesture-daemon {args.command}: {err}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:
        return 0


if __name__ == "__main__":
    sys.exit(main())
