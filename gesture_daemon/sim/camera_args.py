"""The ``--camera`` arguments of ``simulate`` and ``run --simulate``, without importing OpenCV.

Owns: adding ``--camera``, ``--camera-fps`` and ``--camera-loop`` to a parser, and the default
picture rate. Must not: import ``sim.camera_source`` or read pictures (opening the camera the
arguments ask for is ``camera_source.camera_from_args``).
"""

from __future__ import annotations

from typing import Any

DEFAULT_RATE_HZ = 10.0
"""Images per second shown from a folder, unless told otherwise (``camera_source`` uses it too)."""


def add_camera_arguments(parser: Any) -> None:
    """``--camera``, ``--camera-fps`` and ``--camera-loop`` (for ``simulate`` and ``run --simulate``)."""
    parser.add_argument(
        "--camera",
        metavar="SOURCE",
        default=None,
        help="the simulated drone's front camera shows this instead of the rendered operator: "
        "/dev/videoN (a webcam), a video file, or a folder of images",
    )
    parser.add_argument(
        "--camera-fps",
        type=float,
        default=DEFAULT_RATE_HZ,
        metavar="HZ",
        help=f"with a folder of images: images per second (default {DEFAULT_RATE_HZ:g})",
    )
    parser.add_argument(
        "--camera-loop",
        action="store_true",
        help="with a file or folder: start again at the end (default: hold the last picture)",
    )
