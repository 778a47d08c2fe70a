"""The unit's riskier sandboxing is safe for our native stack.

MemoryDenyWriteExecute=yes: the probe runs numpy/OpenCV/PyAV under the same seccomp rules systemd 252
loads. ProcSubset=pid + ProtectProc=invisible: the probe runs again with /proc mounted that way in a
private mount and pid namespace (what systemd does for the service).
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from tests.guard import PROCESS_GUARD_S
from tests.system_programs import require

PROBE = Path(__file__).with_name("mdwe_probe.py")
ROOT = Path(__file__).resolve().parents[2]


def test_native_stack_runs_with_no_writable_executable_memory() -> None:
    proc = subprocess.run(
        [sys.executable, str(PROBE)], capture_output=True, text=True, timeout=300, cwd=ROOT, check=False
    )
    lines = proc.stdout.splitlines()
    assert proc.returncode == 0, proc.stdout + proc.stderr
    # The filter was shown to refuse W+X memory before anything else ran.
    assert lines[0] == "ok filter_active"
    steps = [line.split()[1] for line in lines if line.startswith("ok ")]
    assert steps == [
        "filter_active",
        "imports",
        "numpy",
        "opencv",
        "x264_encode",
        "h264_decode",
        "asyncio",
        "aiohttp",
        "litert",
    ]
    assert lines[-1] == "ALL OK"


def test_probe_notices_a_library_that_needs_writable_executable_memory() -> None:
    # A JIT-style allocation after the filter is in place must fail, or the probe proves nothing.
    code = (
        "import mmap, runpy, sys; sys.argv = ['probe']; "
        f"probe = runpy.run_path({str(PROBE)!r}); probe['install_filter'](); "
        "mmap.mmap(-1, 4096, prot=mmap.PROT_WRITE | mmap.PROT_EXEC)"
    )
    proc = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=PROCESS_GUARD_S, check=False
    )
    assert proc.returncode != 0
    assert "PermissionError" in proc.stderr


def test_native_stack_runs_with_only_process_entries_in_proc() -> None:
    unshare = require("unshare", "util-linux", "the /proc subset probe")
    script = (
        "mount -t proc -o subset=pid,hidepid=invisible proc /proc || exit 90; "
        "test -e /proc/cpuinfo && exit 91; "
        f'exec "{sys.executable}" "{PROBE}"'
    )
    proc = subprocess.run(
        [unshare, "--mount", "--pid", "--fork", "--propagation", "private", "sh", "-c", script],
        capture_output=True,
        text=True,
        timeout=300,
        cwd=ROOT,
        check=False,
    )
    assert proc.returncode == 0, f"exit {proc.returncode}: {proc.stdout}{proc.stderr}"
    assert proc.stdout.splitlines()[-1] == "ALL OK"
