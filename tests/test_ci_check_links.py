"""`.ci/check-links`: CI refuses a tracked symbolic link that a clone could not follow."""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest

from tests.system_programs import require

SCRIPT = Path(__file__).resolve().parents[1] / ".ci" / "check-links"


def _repo(tmp_path: Path) -> Path:
    require("git", "git", "the link check runs over a scratch repository")
    repo = tmp_path / "repo"
    repo.mkdir()
    subprocess.run(["git", "init", "-q", str(repo)], check=True)
    (repo / "README.md").write_text("hello\n")
    subprocess.run(["git", "-C", str(repo), "add", "README.md"], check=True)
    return repo


def _check(repo: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run(["bash", str(SCRIPT)], cwd=repo, capture_output=True, text=True)


def test_a_repository_without_links_passes(tmp_path: Path) -> None:
    repo = _repo(tmp_path)
    (repo / "inside").symlink_to("README.md")
    subprocess.run(["git", "-C", str(repo), "add", "inside"], check=True)
    result = _check(repo)
    assert result.returncode == 0, result.stderr


@pytest.mark.parametrize("target", ["/nowhere/.venv", "../../outside", "missing-file"])
def test_a_tracked_link_out_of_the_repository_fails_naming_it(tmp_path: Path, target: str) -> None:
    repo = _repo(tmp_path)
    (repo / ".venv").symlink_to(target)
    subprocess.run(["git", "-C", str(repo), "add", "-f", ".venv"], check=True)
    result = _check(repo)
    assert result.returncode == 1
    assert "'.venv'" in result.stderr and target in result.stderr


def test_the_project_itself_tracks_no_such_link() -> None:
    if not (SCRIPT.parents[1] / ".git").exists():
        pytest.skip("not a git checkout")
    result = subprocess.run(["bash", str(SCRIPT)], cwd=SCRIPT.parents[1], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
