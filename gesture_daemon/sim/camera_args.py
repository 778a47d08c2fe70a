"""The ``--camera`` arguments of ``simulate`` and ``run --simulate``, without importing OpenCV.

Owns: adding ``--camera``, ``--camera-fps`` and ``--camera-loop`` to a parser, and opening the camera
they ask for (``sim.camera_source``, imported only then). Must not: read pictures itself.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from gesture_daemon.sim.camera_source import SharedCamera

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


def camera_from_args(args: Any) -> SharedCamera | None:
    """The camera the arguments ask for, opened (a bad source is a ``UserInputError`` now), or None."""
    if getattr(args, "camera", None) is None:
        return None
    from gesture_daemon.sim.camera_source import SharedCamera

    return SharedCamera(args.camera, rate_hz=args.camera_fps, loop=args.camera_loop)
