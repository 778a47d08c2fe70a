"""Installing and removing the ground-station service under a prefix.

Owns: where the service's files go (a venv under ``PREFIX/opt/gesture-daemon/venv``, the unit in
``PREFIX/etc/systemd/system``, the config in ``PREFIX/etc/gesture-daemon``), rewriting the unit's
paths for the prefix, never overwriting a config the user changed (``config.yaml.new`` beside it
instead), and the manifest that lets ``uninstall`` tell an unchanged config from a changed one.

Must not: call ``systemctl`` (it prints the commands for the user), touch ``/var/lib/gesture-daemon``
(the pictures belong to the user), or run the daemon.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from gesture_daemon.config import ConfigError, parse_settings
from gesture_daemon.errors import UserInputError

UNIT_NAME = "gesture-daemon.service"
# The paths the unit template is written for; install rewrites them for the prefix.
TEMPLATE_HOME = "/opt/gesture-daemon"
TEMPLATE_VENV = "/opt/gesture-daemon/venv"
TEMPLATE_CONFIG = "/etc/gesture-daemon/config.yaml"
MANIFEST_NAME = "install-manifest.json"
# Trees systemd hides from the service (ProtectHome=yes): a venv there would not start.
_HIDDEN_FROM_SERVICE = ("/home", "/root", "/run/user")


class ServiceInstallError(UserInputError):
    """The install or uninstall cannot go on; the message says what to fix."""


@dataclass(frozen=True)
class Layout:
    """Every path the service uses under one prefix."""

    prefix: Path
    home: Path
    venv: Path
    unit: Path
    config_dir: Path
    config: Path
    cascades: Path
    models: Path
    docs: Path
    manifest: Path

    @property
    def executable(self) -> Path:
        """The console script the unit starts."""
        return self.venv / "bin" / "gesture-daemon"

    @property
    def config_new(self) -> Path:
        """Where a new default config goes when the user changed theirs."""
        return self.config.with_name(self.config.name + ".new")


def make_layout(prefix: Path | str = "/", venv: Path | str | None = None) -> Layout:
    """The layout under ``prefix`` (absolute); ``venv`` overrides the venv's location."""
    root = Path(os.path.abspath(prefix))
    home = root / TEMPLATE_HOME.lstrip("/")
    config_dir = root / "etc" / "gesture-daemon"
    return Layout(
        prefix=root,
        home=home,
        venv=Path(os.path.abspath(venv)) if venv is not None else home / "venv",
        unit=root / "etc" / "systemd" / "system" / UNIT_NAME,
        config_dir=config_dir,
        config=config_dir / "config.yaml",
        cascades=home / "cascades",
        models=home / "models",
        docs=home / "docs",
        manifest=home / MANIFEST_NAME,
    )


def find_source(explicit: Path | str | None = None) -> Path:
    """The project checkout to install from: ``explicit``, or the tree this package was loaded from."""
    candidate = Path(explicit) if explicit is not None else Path(__file__).resolve().parent.parent
    needed = ("pyproject.toml", "systemd/" + UNIT_NAME, "gesture_daemon/__init__.py")
    missing = [n for n in needed if not (candidate / n).is_file()]
    if missing:
        raise ServiceInstallError(
            f"{candidate} is not a gesture-daemon checkout (missing {', '.join(missing)}); "
            "run from a checkout or pass --source DIR"
        )
    return candidate.resolve()


def render_unit(template: str, layout: Layout) -> str:
    """The unit text with the venv, config and home paths rewritten for ``layout`` (in one pass, so
    a rewritten path is never rewritten again)."""
    targets = {
        TEMPLATE_VENV: str(layout.venv),
        TEMPLATE_CONFIG: str(layout.config),
        TEMPLATE_HOME: str(layout.home),
    }
    pattern = re.compile("|".join(re.escape(k) for k in targets) + r"(?=/|\s|$)")
    return pattern.sub(lambda m: targets[m.group(0)], template)


_CASCADES_DIR = re.compile(
    r"^(?P<lead>\s*cascades_dir:[ \t]*)(?P<value>[^#\n]*?)(?P<tail>[ \t]*(#.*)?)$", re.M
)


_MODELS_DIR = re.compile(r"^(?P<lead>\s*models_dir:[ \t]*)(?P<value>[^#\n]*?)(?P<tail>[ \t]*(#.*)?)$", re.M)
_RECORD_DIR = re.compile(r"^(?P<lead>record:\n(?:[ \t]+#[^\n]*\n)*[ \t]+dir:[ \t]*)null[ \t]*$", re.M)
SERVICE_RECORD_DIR = "flights"
"""``record.dir`` of the installed service: relative, so under the unit's state directory."""


def render_config(source_text: str, layout: Layout) -> str:
    """The config the service gets: the checkout's ``config.yaml`` with a relative
    ``vision.cascades_dir`` pointed at the installed cascades, and the flight recorder on
    (``record.dir: flights``, when the checkout leaves it empty). Pictures and flights stay
    relative: the unit's ``WorkingDirectory`` is the state directory, so they land in
    ``/var/lib/gesture-daemon``."""
    import yaml

    def absolute(match: re.Match[str]) -> str:
        value = match.group("value").strip().strip("'\"")
        if not value.startswith("/"):
            value = str(layout.cascades)  # install copies the checkout's cascades/*.xml there
        return f"{match.group('lead')}{value}{match.group('tail')}"

    def models(match: re.Match[str]) -> str:
        value = match.group("value").strip().strip("'\"")
        if not value.startswith("/"):
            value = str(layout.models)  # install copies the checked hand models there
        return f"{match.group('lead')}{value}{match.group('tail')}"

    text = _CASCADES_DIR.sub(absolute, source_text, count=1)
    text = _MODELS_DIR.sub(models, text, count=1)
    text = _RECORD_DIR.sub(lambda m: f"{m.group('lead')}{SERVICE_RECORD_DIR}", text, count=1)
    try:
        parse_settings(yaml.safe_load(text), "config.yaml")
    except (ConfigError, yaml.YAMLError) as err:
        raise ServiceInstallError(f"the checkout's config.yaml is not valid: {err}") from None
    return text


def _sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


@dataclass
class Report:
    """What an install or uninstall did (or, with ``dry_run``, would do), line by line."""

    dry_run: bool
    actions: list[str] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    next_steps: list[str] = field(default_factory=list)

    def act(self, text: str) -> None:
        self.actions.append(("would " if self.dry_run else "") + text)

    def lines(self) -> list[str]:
        out = [*self.actions]
        out += [f"note: {n}" for n in self.notes]
        if self.next_steps:
            out.append("next, as root:" if not self.dry_run else "then, as root:")
            out += [f"  {s}" for s in self.next_steps]
        return out


Runner = Callable[[list[str]], None]


def run_checked(argv: list[str]) -> None:
    """Run a command; a failure becomes a ``ServiceInstallError`` with the end of its output."""
    proc = subprocess.run(argv, capture_output=True, text=True, check=False)
    if proc.returncode != 0:
        tail = "\n".join((proc.stdout + proc.stderr).strip().splitlines()[-15:])
        raise ServiceInstallError(f"`{' '.join(argv)}` failed with exit code {proc.returncode}:\n{tail}")


@dataclass(frozen=True)
class PipOptions:
    """How the venv is made and the package installed into it."""

    python: str = sys.executable
    system_site_packages: bool = False
    no_deps: bool = False
    no_build_isolation: bool = False
    no_index: bool = False
    reuse_venv: bool = False
    """Neither create the venv nor pip install into it (it must already exist)."""


def _stage_source(source: Path, into: Path) -> Path:
    """A clean copy of what the build needs, so pip never writes into the shared checkout."""
    stage = into / "src"
    stage.mkdir()
    for name in ("pyproject.toml", "README.md", "LICENSE", "setup.cfg", "setup.py"):
        if (source / name).is_file():
            shutil.copy2(source / name, stage / name)
    shutil.copytree(
        source / "gesture_daemon",
        stage / "gesture_daemon",
        ignore=shutil.ignore_patterns("__pycache__", "*.pyc"),
    )
    return stage


def _write(path: Path, data: bytes, mode: int) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_bytes(data)
    os.chmod(tmp, mode)
    os.replace(tmp, path)


def _hidden_from_service(path: Path) -> bool:
    return any(str(path) == h or str(path).startswith(h + "/") for h in _HIDDEN_FROM_SERVICE)


def install(
    layout: Layout,
    source: Path,
    *,
    pip: PipOptions | None = None,
    dry_run: bool = False,
    runner: Runner = run_checked,
) -> Report:
    """Install the venv, unit, config, cascades and docs; return what was done."""
    pip = pip or PipOptions()
    report = Report(dry_run=dry_run)
    template = (source / "systemd" / UNIT_NAME).read_text(encoding="utf-8")
    unit_text = render_unit(template, layout)
    config_source = source / "config.yaml"
    if not config_source.is_file():
        raise ServiceInstallError(f"{config_source} is missing; it is the config the service starts with")
    config_text = render_config(config_source.read_text(encoding="utf-8"), layout)
    if _hidden_from_service(layout.venv):
        report.notes.append(
            f"{layout.venv} is under a home directory, which the unit hides (ProtectHome=yes); "
            "the service will not start from there"
        )

    # 1. the venv and the package
    if layout.venv.exists() and not (layout.venv / "pyvenv.cfg").is_file():
        raise ServiceInstallError(f"{layout.venv} exists and is not a venv; remove it or pick --venv")
    venv_python = layout.venv / "bin" / "python"
    if pip.reuse_venv:
        if not (layout.venv / "pyvenv.cfg").is_file():
            raise ServiceInstallError(f"no venv at {layout.venv} to reuse; install once without --no-pip")
        report.act(f"reuse venv {layout.venv} as it is")
        if not layout.executable.is_file():
            report.notes.append(f"{layout.executable} is missing: the unit will not start until it exists")
    elif not (layout.venv / "pyvenv.cfg").is_file():
        argv = [pip.python, "-m", "venv"]
        if pip.system_site_packages:
            argv.append("--system-site-packages")
        report.act(f"create venv {layout.venv}")
        if not dry_run:
            runner([*argv, str(layout.venv)])
    pip_argv = [
        str(venv_python),
        "-m",
        "pip",
        "install",
        "--quiet",
        "--disable-pip-version-check",
        "--upgrade",
    ]
    flags = {
        "--no-deps": pip.no_deps,
        "--no-build-isolation": pip.no_build_isolation,
        "--no-index": pip.no_index,
    }
    pip_argv += [flag for flag, on in flags.items() if on]
    if not pip.reuse_venv:
        report.act(f"pip install {source} into {layout.venv}")
    if not dry_run and not pip.reuse_venv:
        with tempfile.TemporaryDirectory(prefix="gesture-daemon-build-") as tmp:
            runner([*pip_argv, str(_stage_source(source, Path(tmp)))])
        if not layout.executable.is_file():
            raise ServiceInstallError(f"pip finished but {layout.executable} is missing")

    # 2. the unit
    report.act(f"write {layout.unit}")
    if not dry_run:
        _write(layout.unit, unit_text.encode("utf-8"), 0o644)

    # 3. cascades and docs beside the venv
    cascades = sorted((source / "cascades").glob("*.xml")) if (source / "cascades").is_dir() else []
    if cascades:
        report.act(f"copy {len(cascades)} cascade(s) to {layout.cascades}")
    else:
        report.notes.append(
            f"no cascades in {source / 'cascades'}; train them (`make cascades`) and re-install"
        )
    docs = [p for p in (source / "docs" / "service.md",) if p.is_file()]
    from gesture_daemon.vision.landmarks.models import MODEL_FILES, default_models_dir, missing_or_corrupt

    model_cache = default_models_dir()
    models = [] if missing_or_corrupt(model_cache) else [model_cache / n for n in MODEL_FILES]
    if models:
        report.act(f"copy {len(models)} hand model(s) to {layout.models}")
    else:
        report.notes.append(
            f"no intact hand models in {model_cache}: run `gesture-daemon fetch-models` and re-install "
            "(the default landmark backend needs them)"
        )
    if not dry_run:
        for model in models:
            _write(layout.models / model.name, model.read_bytes(), 0o644)
        for xml in cascades:
            _write(layout.cascades / xml.name, xml.read_bytes(), 0o644)
        for doc in docs:
            _write(layout.docs / doc.name, doc.read_bytes(), 0o644)

    # 4. the config, never overwriting the user's changes
    new_bytes = config_text.encode("utf-8")
    previous = _read_manifest(layout)
    known = {_sha256(new_bytes), previous.get("config_sha256", "")}
    if not layout.config.exists():
        report.act(f"write {layout.config}")
        if not dry_run:
            _write(layout.config, new_bytes, 0o644)
    elif _sha256(layout.config.read_bytes()) in known:
        report.act(f"update {layout.config} (it had no local changes)")
        if not dry_run:
            _write(layout.config, new_bytes, 0o644)
    else:
        report.act(
            f"keep {layout.config} (it has local changes); write the new default to {layout.config_new}"
        )
        report.notes.append(f"compare {layout.config} with {layout.config_new} and merge what you need")
        if not dry_run:
            _write(layout.config_new, new_bytes, 0o644)

    # 5. the manifest that uninstall reads
    manifest = {
        "venv": str(layout.venv),
        "unit": str(layout.unit),
        "config": str(layout.config),
        "config_sha256": _sha256(new_bytes),
        "files": [str(layout.cascades / x.name) for x in cascades]
        + [str(layout.models / m.name) for m in models]
        + [str(layout.docs / d.name) for d in docs],
    }
    report.act(f"write {layout.manifest}")
    if not dry_run:
        _write(layout.manifest, (json.dumps(manifest, indent=2) + "\n").encode("utf-8"), 0o644)

    if layout.prefix != Path("/"):
        report.notes.append(
            f"the unit is in {layout.unit}; systemd reads /etc/systemd/system, so link it there "
            f"(systemctl link {layout.unit}) unless {layout.prefix} is a staging root"
        )
    report.next_steps += ["systemctl daemon-reload", "systemctl enable --now gesture-daemon"]
    return report


def _read_manifest(layout: Layout) -> dict[str, object]:
    try:
        data = json.loads(layout.manifest.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}
    return data if isinstance(data, dict) else {}


def uninstall(layout: Layout, source: Path | None = None, *, dry_run: bool = False) -> Report:
    """Remove the venv, unit, cascades, hand models, docs and an unchanged config; keep a changed config."""
    report = Report(dry_run=dry_run)
    manifest = _read_manifest(layout)
    known: set[str] = set()
    if isinstance(manifest.get("config_sha256"), str):
        known.add(str(manifest["config_sha256"]))
    if source is not None and (source / "config.yaml").is_file():
        known.add(
            _sha256(render_config((source / "config.yaml").read_text(encoding="utf-8"), layout).encode())
        )

    if layout.unit.exists():
        report.act(f"remove {layout.unit}")
        if not dry_run:
            layout.unit.unlink()
    if layout.venv.exists():
        if not (layout.venv / "pyvenv.cfg").is_file():
            raise ServiceInstallError(f"{layout.venv} is not a venv; not removing it")
        report.act(f"remove venv {layout.venv}")
        if not dry_run:
            shutil.rmtree(layout.venv)
    files = manifest.get("files", [])
    for name in files if isinstance(files, list) else []:
        path = Path(str(name))
        if path.is_file():
            report.act(f"remove {path}")
            if not dry_run:
                path.unlink()
    for path in (layout.config, layout.config_new):
        if not path.is_file():
            continue
        if _sha256(path.read_bytes()) in known:
            report.act(f"remove {path} (no local changes)")
            if not dry_run:
                path.unlink()
        else:
            report.act(f"keep {path} (it has local changes)")
    if layout.manifest.is_file():
        report.act(f"remove {layout.manifest}")
        if not dry_run:
            layout.manifest.unlink()
    if not dry_run:
        for folder in (layout.cascades, layout.models, layout.docs, layout.home, layout.config_dir):
            if folder.is_dir() and not any(folder.iterdir()):
                folder.rmdir()
    report.notes.append("pictures in /var/lib/gesture-daemon (the state directory) are left alone")
    report.notes.append("if the service was still enabled: systemctl disable --now gesture-daemon")
    report.next_steps.append("systemctl daemon-reload")
    return report
