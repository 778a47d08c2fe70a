"""Suite-wide: daemons started by the tests keep their run markers in a private folder, not in
the user's runtime folder where a real ``ctl`` would see them."""

from __future__ import annotations

import os
import tempfile

os.environ.setdefault("GESTURE_DAEMON_RUN_DIR", tempfile.mkdtemp(prefix="gesture-daemon-test-run-"))
