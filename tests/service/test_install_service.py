"""`gesture-daemon install-service` into temporary prefixes: a real venv and pip install, the unit's
paths, config preservation both ways, uninstall, and never a call to systemctl."""

from __future__ import annotations

import os
import shutil
import stat
import subprocess
import sys
from pathlib import Path

import pytest

from gesture_daemon.cli import main
from gesture_daemon.config import load_settings
from gesture_daemon.service_install import UNIT_NAME, make_layout, render_config, render_unit
from tests.system_programs import require

ROOT = Path(__file__).resolve().parents[2]


def fake_systemctl(tmp_path: Path) -> tuple[dict[str, str], Path]:
    """A PATH whose `systemctl` leaves a mark, to prove the installer never runs it."""
    bindir = tmp_path / "fakebin"
    bindir.mkdir()
    mark = tmp_path / "systemctl-was-called"
    script = bindir / "systemctl"
    script.write_text(f'#!/bin/sh\necho "$@" >> {mark}\n')
    script.chmod(script.stat().st_mode | stat.S_IXUSR)
    return {**os.environ, "PATH": f"{bindir}{os.pathsep}{os.environ['PATH']}"}, mark


def cli(*args: str, env: dict[str, str] | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "gesture_daemon.cli", "install-service", *args],
        capture_output=True,
        text=True,
        env=env,
        cwd=ROOT,
        timeout=600,
        check=False,
    )


def expected_config(prefix: Path) -> str:
    return render_config((ROOT / "config.yaml").read_text(), make_layout(prefix))


def test_install_then_uninstall_a_real_venv(tmp_path: Path) -> None:
    prefix = tmp_path / "root"
    layout = make_layout(prefix)
    env, mark = fake_systemctl(tmp_path)

    proc = cli("--prefix", str(prefix), "--no-deps", env=env)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    # The package really is in the new venv, not borrowed from the checkout.
    where = subprocess.run(
        [str(layout.venv / "bin" / "python"), "-c", "import gesture_daemon; print(gesture_daemon.__file__)"],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        check=True,
    ).stdout.strip()
    assert Path(where).is_relative_to(layout.venv)
    assert os.access(layout.executable, os.X_OK)
    # The unit starts that venv with that config.
    unit = layout.unit.read_text()
    assert f"ExecStart={layout.executable} run --config {layout.config}\n" in unit
    assert "/opt/gesture-daemon" not in unit.replace(str(layout.home), "")
    assert unit == render_unit((ROOT / "systemd" / UNIT_NAME).read_text(), layout)
    # The config is valid and finds the installed cascades.
    assert layout.config.read_text() == expected_config(prefix)
    assert load_settings(layout.config).vision.cascades_dir == layout.cascades
    # the hand models are copied beside the venv, checked, and the installed config points at them
    assert load_settings(layout.config).vision.landmarks.models_dir == str(layout.models)
    from gesture_daemon.vision.landmarks.models import MODEL_FILES, missing_or_corrupt

    assert sorted(p.name for p in layout.models.iterdir()) == sorted(MODEL_FILES)
    assert missing_or_corrupt(layout.models) == []
    # The service records its flights under its state directory (a relative record.dir).
    assert load_settings(layout.config).record.dir == Path("flights")
    assert "systemctl daemon-reload" in proc.stdout
    assert "systemctl enable --now gesture-daemon" in proc.stdout
    # With the real executable in place, systemd accepts the installed unit as it is.
    analyze = require("systemd-analyze", "systemd", "checking the installed unit")
    verify = subprocess.run(
        [analyze, "verify", str(layout.unit)], capture_output=True, text=True, cwd=tmp_path
    )
    assert verify.returncode == 0, verify.stdout + verify.stderr

    proc = cli("--uninstall", "--prefix", str(prefix), env=env)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert not layout.venv.exists()
    assert not layout.unit.exists()
    assert not layout.config.exists()  # unchanged, so removed
    assert not layout.home.exists() and not layout.config_dir.exists()
    assert "systemctl daemon-reload" in proc.stdout
    assert not mark.exists(), mark.read_text()


def make_venv(layout_venv: Path) -> None:
    """A real (pip-less) venv for the tests that reuse one instead of pip installing again."""
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(layout_venv)], check=True)


def run_cli(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str]:
    code = main(["install-service", *args])
    out = capsys.readouterr()
    return code, out.out + out.err


def test_changed_config_is_kept_on_install_and_uninstall(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    prefix = tmp_path / "root"
    layout = make_layout(prefix)
    make_venv(layout.venv)
    assert run_cli(capsys, "--prefix", str(prefix), "--no-pip")[0] == 0
    mine = layout.config.read_text().replace("level: info", "level: debug")
    assert mine != layout.config.read_text()
    layout.config.write_text(mine)

    code, out = run_cli(capsys, "--prefix", str(prefix), "--no-pip")
    assert code == 0
    assert layout.config.read_text() == mine  # never overwritten
    assert layout.config_new.read_text() == expected_config(prefix)
    assert str(layout.config_new) in out

    code, out = run_cli(capsys, "--uninstall", "--prefix", str(prefix))
    assert code == 0
    assert layout.config.read_text() == mine
    assert not layout.config_new.exists()  # our default, unchanged: removed
    assert not layout.unit.exists() and not layout.venv.exists()
    assert f"keep {layout.config}" in out


def test_unchanged_config_is_refreshed_and_removed(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    prefix = tmp_path / "root"
    layout = make_layout(prefix)
    make_venv(layout.venv)
    assert run_cli(capsys, "--prefix", str(prefix), "--no-pip")[0] == 0
    code, out = run_cli(capsys, "--prefix", str(prefix), "--no-pip")
    assert code == 0
    assert not layout.config_new.exists()
    assert "no local changes" in out
    assert layout.config.read_text() == expected_config(prefix)
    assert run_cli(capsys, "--uninstall", "--prefix", str(prefix))[0] == 0
    assert not layout.config.exists() and not layout.config_dir.exists()


def test_config_from_an_older_install_still_counts_as_unchanged(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # After an upgrade changed the default, the manifest still knows what we wrote last time.
    prefix = tmp_path / "root"
    layout = make_layout(prefix)
    make_venv(layout.venv)
    source = tmp_path / "src"
    source.mkdir()
    for name in ("pyproject.toml", "config.yaml"):
        shutil.copy2(ROOT / name, source / name)
    shutil.copytree(ROOT / "systemd", source / "systemd")
    (source / "gesture_daemon").mkdir()
    (source / "gesture_daemon" / "__init__.py").write_text("")
    assert run_cli(capsys, "--prefix", str(prefix), "--no-pip", "--source", str(source))[0] == 0
    old = layout.config.read_text()
    (source / "config.yaml").write_text((source / "config.yaml").read_text().replace("seed: 7", "seed: 8"))
    code, _ = run_cli(capsys, "--prefix", str(prefix), "--no-pip", "--source", str(source))
    assert code == 0
    assert layout.config.read_text() != old and "seed: 8" in layout.config.read_text()
    assert not layout.config_new.exists()


def test_dry_run_changes_nothing(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    prefix = tmp_path / "root"
    code, out = run_cli(capsys, "--prefix", str(prefix), "--dry-run")
    assert code == 0
    assert not prefix.exists()
    actions = [line for line in out.splitlines() if line.startswith("would ")]
    assert any("create venv" in a for a in actions) and any(UNIT_NAME in a for a in actions)
    assert "systemctl enable --now gesture-daemon" in out


def test_custom_venv_is_what_the_unit_starts(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    prefix, venv = tmp_path / "root", tmp_path / "elsewhere" / "venv"
    make_venv(venv)
    assert run_cli(capsys, "--prefix", str(prefix), "--venv", str(venv), "--no-pip")[0] == 0
    unit = make_layout(prefix, venv).unit.read_text()
    assert f"ExecStart={venv}/bin/gesture-daemon run --config {prefix}/etc/gesture-daemon/config.yaml" in unit


def test_a_directory_that_is_not_a_venv_is_never_touched(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    prefix = tmp_path / "root"
    layout = make_layout(prefix)
    layout.venv.mkdir(parents=True)
    precious = layout.venv / "precious.txt"
    precious.write_text("keep me")
    code, out = run_cli(capsys, "--prefix", str(prefix))
    assert code == 2 and "is not a venv" in out
    code, out = run_cli(capsys, "--uninstall", "--prefix", str(prefix))
    assert code == 2 and "not removing it" in out
    assert precious.read_text() == "keep me"


def test_not_a_checkout_is_a_user_error(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, out = run_cli(capsys, "--prefix", str(tmp_path / "root"), "--source", str(tmp_path))
    assert code == 2 and "not a gesture-daemon checkout" in out


def test_make_install_and_uninstall_call_the_installer(tmp_path: Path) -> None:
    make = shutil.which("make")
    assert make is not None
    for target, want in (
        ("install", f"install-service --prefix {tmp_path}"),
        ("uninstall", f"install-service --uninstall --prefix {tmp_path}"),
    ):
        proc = subprocess.run(
            [make, "-n", target, f"PREFIX={tmp_path}"], capture_output=True, text=True, cwd=ROOT, check=True
        )
        lines = [line for line in proc.stdout.splitlines() if "install-service" in line]
        assert len(lines) == 1 and want in lines[0], proc.stdout
    default = subprocess.run([make, "-n", "install"], capture_output=True, text=True, cwd=ROOT, check=True)
    assert "install-service --prefix / " in default.stdout + " "
