"""``gesture-daemon check-config FILE``: print the effective config, or one line per problem."""

from __future__ import annotations

import argparse
import sys
from typing import Any

from gesture_daemon.config import ConfigError, load_settings, settings_to_yaml


def register(sub: Any) -> None:
    p = sub.add_parser("check-config", help="validate a config file and print the effective settings")
    p.add_argument("file", help="the YAML config file")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    try:
        settings = load_settings(args.file)
    except ConfigError as err:
        for problem in err.problems:
            print(f"{err.source}: {problem}", file=sys.stderr)
        return 2
    sys.stdout.write(settings_to_yaml(settings))
    return 0
