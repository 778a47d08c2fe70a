"""``gesture-daemon install-service``: install (or ``--uninstall``) the systemd service under a prefix.

Owns: the command line of the installer and printing what it did. Must not: call ``systemctl``
(it prints the commands to run) or hold install logic (that is ``gesture_daemon.service_install``).
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

from gesture_daemon.service_install import (
    PipOptions,
    ServiceInstallError,
    find_source,
    install,
    make_layout,
    uninstall,
)


def register(sub: Any) -> None:
    p = sub.add_parser(
        "install-service",
        help="install the systemd service (venv, unit, config) under a prefix",
        description=(
            "Install gesture-daemon as a systemd service: a venv in PREFIX/opt/gesture-daemon/venv, "
            "the unit in PREFIX/etc/systemd/system and the config in PREFIX/etc/gesture-daemon "
            "(a changed config is kept; the new default goes to config.yaml.new). Never runs systemctl."
        ),
    )
    p.add_argument("--prefix", default="/", help="root of the installation (default: /)")
    p.add_argument("--venv", default=None, help="venv directory (default: PREFIX/opt/gesture-daemon/venv)")
    p.add_argument("--source", default=None, help="project checkout to install (default: this one)")
    p.add_argument("--dry-run", action="store_true", help="print what would be done, change nothing")
    p.add_argument(
        "--uninstall", action="store_true", help="remove the venv and unit, and an unchanged config"
    )
    p.add_argument("--python", default=sys.executable, help="interpreter that creates the venv")
    p.add_argument(
        "--system-site-packages", action="store_true", help="let the venv see the interpreter's packages"
    )
    p.add_argument("--no-deps", action="store_true", help="pip install without dependencies")
    p.add_argument("--no-build-isolation", action="store_true", help="build with the venv's setuptools")
    p.add_argument("--no-index", action="store_true", help="never contact a package index")
    p.add_argument("--no-pip", action="store_true", help="reuse the existing venv as it is (no pip install)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    layout = make_layout(args.prefix, args.venv)
    try:
        if args.uninstall:
            source = None
            try:
                source = find_source(args.source)
            except ServiceInstallError:
                if args.source is not None:
                    raise
            report = uninstall(layout, source, dry_run=args.dry_run)
        else:
            pip = PipOptions(
                python=args.python,
                system_site_packages=args.system_site_packages,
                no_deps=args.no_deps,
                no_build_isolation=args.no_build_isolation,
                no_index=args.no_index,
                reuse_venv=args.no_pip,
            )
            report = install(layout, find_source(args.source), pip=pip, dry_run=args.dry_run)
    except PermissionError as err:
        raise ServiceInstallError(
            f"{err.filename}: permission denied (run as root, or pick --prefix)"
        ) from None
    for line in report.lines():
        print(line)
    return 0
