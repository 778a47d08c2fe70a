"""Typed configuration: the one source of every setting, its unit, its default and its docs.

Owns: the pydantic models behind ``config.yaml``, loading and validating a YAML file, and turning
validation failures into one readable line per problem (dotted key path, bad value, what was
expected). Must not: open sockets, start tasks, or know how a setting is used.

Every field's ``description`` is user documentation: the config table in docs/configuration.md is generated from it.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from enum import StrEnum
from pathlib import Path
from typing import Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from gesture_daemon.errors import UserInputError

GESTURES: tuple[str, ...] = ("fist", "palm", "go", "v_shape", "little_finger")
"""The paper's five gestures, in the order the recognizer reports them."""


class Command(StrEnum):
    """What the state machine may decide for the drone."""

    TAKEOFF = "takeoff"
    LAND = "land"
    HOVER = "hover"
    LEFT = "left"
    RIGHT = "right"
    FORWARD = "forward"
    BACK = "back"
    STANDOFF = "standoff"
    PICTURE = "picture"


MOTION_COMMANDS: frozenset[Command] = frozenset(
    {Command.LEFT, Command.RIGHT, Command.FORWARD, Command.BACK, Command.STANDOFF}
)
DISCRETE_COMMANDS: frozenset[Command] = frozenset({Command.TAKEOFF, Command.LAND, Command.PICTURE})


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, validate_default=True)


DroneModel = Literal["ardrone2", "tello"]

#: What ``drone.model: tello`` changes when the file does not set it (the Tello SDK's address and
#: ports: command 8889 on the drone, state 8890 and video 11111 on this host).
TELLO_DRONE_DEFAULTS: dict[str, Any] = {
    "host": "192.168.10.1",
    "command_port": 8889,
    "state_port": 8890,
    "video_port": 11111,
}
#: The ``drone:`` keys of earlier versions, still read (with a warning naming the new key).
RENAMED_DRONE_KEYS: dict[str, str] = {"at_port": "command_port", "navdata_port": "state_port"}
#: The Tello's camera: 960x720 and an 82.6° diagonal field of view (DJI's figure).
TELLO_CAMERA_DEFAULTS: dict[str, Any] = {"width_px": 960, "height_px": 720, "diagonal_fov_deg": 82.6}
#: The Tello's failsafe timings, from its 10 Hz state lines (the AR.Drone's demo navdata is 15 Hz and
#: its 0.5 s would be five lines, one late datagram from a hover): hover after 10 silent lines (1 s,
#: when the link also enters SDK mode again), land after 50 (5 s: two SDK re-entries tried first).
TELLO_WATCHDOG_DEFAULTS: dict[str, Any] = {"navdata_hover_s": 1.0, "navdata_land_s": 5.0}


def _with_defaults(data: Any, defaults: dict[str, Any]) -> Any:
    """``data`` (a section as read) with ``defaults`` under the keys it does not set."""
    if data is None:
        data = {}
    if not isinstance(data, dict):
        return data  # pydantic reports the wrong type
    return {**defaults, **data}


def _renamed_keys(data: Any) -> Any:
    """``data`` (the ``drone:`` section as read) with the old port keys under their new names, each
    one logged (``config_key_renamed``); an old key beside its new one is an error."""
    if not isinstance(data, dict) or not any(old in data for old in RENAMED_DRONE_KEYS):
        return data
    from gesture_daemon.logs import get_logger  # only when an old file is read

    out = dict(data)
    for old, new in RENAMED_DRONE_KEYS.items():
        if old not in out:
            continue
        if new in out:
            raise ValueError(f"`{old}` is the old name of `{new}`: give only `{new}`")
        out[new] = out.pop(old)
        get_logger("config").warning(
            "config_key_renamed", old=f"drone.{old}", new=f"drone.{new}", value=out[new]
        )
    return out


class DroneConfig(_Model):
    """Where the drone is and how we talk to it."""

    model: DroneModel = Field(
        "ardrone2",
        description="Which drone flies: `ardrone2` (Parrot AR.Drone 2.0) or `tello` (DJI/Ryze Tello, "
        "SDK 1.3 to 3.0). `tello` changes the defaults of `host` (192.168.10.1), the ports "
        "(8889/8890/11111), `vision.camera` (960x720, 82.6°) and the state-loss failsafe "
        "(`watchdog.navdata_hover_s` 1.0 s, `watchdog.navdata_land_s` 5.0 s: 10 and 50 state lines).",
    )
    host: str = Field(
        "192.168.1.1",
        description="Drone IP address, or `sim` to start the built-in simulator on loopback.",
    )
    command_port: int = Field(
        5556,
        ge=1,
        le=65535,
        description="The drone's UDP port for commands (AR.Drone: AT commands, 5556; Tello: SDK "
        "commands, 8889). Formerly `at_port`, still read with a warning.",
    )
    state_port: int = Field(
        5554,
        ge=1,
        le=65535,
        description="UDP port of the drone's state stream (AR.Drone: navdata on the drone, 5554; "
        "Tello: state lines on this host, 8890). Formerly `navdata_port`, still read with a warning.",
    )
    video_port: int = Field(
        5555,
        ge=1,
        le=65535,
        description="Video port (AR.Drone: TCP PaVE/H.264 on the drone, 5555; Tello: UDP H.264 on "
        "this host, 11111).",
    )
    control_port: int = Field(5559, ge=1, le=65535, description="TCP port for the configuration dump.")
    command_rate_hz: float = Field(
        30.0, ge=5.0, le=100.0, description="Rate of the AT command loop, in Hz (the SDK uses about 30)."
    )
    navdata_demo: bool = Field(
        True, description="Ask for demo navdata (15 Hz) rather than full navdata (200 Hz)."
    )
    navdata_retrigger_s: float = Field(
        1.0, gt=0, description="Re-send the navdata trigger after this much silence, in seconds."
    )
    config_ack_timeout_s: float = Field(
        0.5, gt=0, description="Wait this long for a CONFIG acknowledgement before retrying, in seconds."
    )
    config_retries: int = Field(5, ge=0, le=50, description="Retries of one CONFIG before giving up.")
    video_reconnect_initial_s: float = Field(
        0.5, gt=0, description="First video reconnect delay, in seconds (doubles up to the maximum)."
    )
    video_reconnect_max_s: float = Field(
        8.0, gt=0, description="Cap of the video reconnect delay, in seconds."
    )
    video_read_timeout_s: float = Field(
        2.0,
        gt=0,
        description="A video stream silent this long is treated as dead and reconnected, in seconds.",
    )
    navdata_local_port: int = Field(
        0, ge=0, le=65535, description="Local UDP port navdata is received on (0 = any free port)."
    )
    video_codec: Literal["h264_360p", "h264_720p"] = Field(
        "h264_360p", description="Live video codec to request (`video:video_codec`)."
    )
    video_fps: int = Field(
        30,
        ge=5,
        le=30,
        description="Live video frame rate to request (`video:codec_fps`); fewer frames to decode and classify on a slow ground station.",
    )
    session_id: str = Field(
        "4a1d0c3e", pattern=r"^[0-9a-f]{8}$", description="Multiconfig session id, 8 hex digits."
    )
    profile_id: str = Field(
        "6a7e5f21", pattern=r"^[0-9a-f]{8}$", description="Multiconfig profile id, 8 hex digits."
    )
    application_id: str = Field(
        "9c0b1d7a", pattern=r"^[0-9a-f]{8}$", description="Multiconfig application id, 8 hex digits."
    )
    euler_angle_max_rad: float = Field(
        0.2094, gt=0, le=0.52, description="Maximum tilt sent as `control:euler_angle_max`, in radians."
    )
    control_vz_max_mm_s: float = Field(
        700.0, ge=200, le=2000, description="Maximum climb rate (`control:control_vz_max`), in mm/s."
    )
    control_yaw_rad_s: float = Field(
        1.745, ge=0.7, le=6.11, description="Maximum yaw rate (`control:control_yaw`), in rad/s."
    )
    altitude_max_mm: int = Field(
        3000, ge=500, le=100000, description="Drone-side altitude limit (`control:altitude_max`), in mm."
    )
    outdoor: bool = Field(False, description="Fly with the outdoor limits (`control:outdoor`).")
    tello_last_ditch_emergency: bool = Field(
        False,
        description="Tello: when the daemon's core dies, its last-ditch landing (`command` + `land` for 2 s) "
        "ends with `emergency` (the motors stop and the drone falls).",
    )

    @model_validator(mode="before")
    @classmethod
    def _model_defaults(cls, data: Any) -> Any:
        data = _renamed_keys(data)
        if isinstance(data, dict) and data.get("model") == "tello":
            return _with_defaults(data, TELLO_DRONE_DEFAULTS)
        return data


class VideoConfig(_Model):
    """The frame pipeline between the decoder and the classifiers."""

    frame_queue_size: int = Field(
        2,
        ge=1,
        le=30,
        description="Frames waiting for a classifier; the newest wins, older ones are dropped.",
    )
    max_frame_age_s: float = Field(
        0.3, gt=0, le=5, description="A frame older than this since arrival is never acted on, in seconds."
    )
    skip_to_newest_idr: bool = Field(
        True, description="When the decoder falls behind, drop buffered frames up to the newest I-frame."
    )


class CameraConfig(_Model):
    """The pinhole model of the drone's front camera, for the distance estimate."""

    width_px: int = Field(640, ge=16, description="Frame width, in pixels.")
    height_px: int = Field(360, ge=16, description="Frame height, in pixels.")
    diagonal_fov_deg: float = Field(
        92.0, gt=10, lt=170, description="Diagonal field of view of the front camera, in degrees."
    )
    hand_height_m: float = Field(
        0.19, gt=0.05, lt=0.5, description="Height of the operator's hand (wrist to fingertip), in metres."
    )

    @property
    def focal_px(self) -> float:
        """Focal length in pixels from the diagonal field of view and the frame size."""
        diag = math.hypot(self.width_px, self.height_px)
        return (diag / 2.0) / math.tan(math.radians(self.diagonal_fov_deg) / 2.0)


def _gesture_keys(value: dict[str, Any]) -> dict[str, Any]:
    """A per-gesture mapping whose keys are all gesture names (else a ValueError naming the stray key)."""
    unknown = sorted(set(value) - set(GESTURES))
    if unknown:
        raise ValueError(f"unknown gesture {unknown[0]!r}; expected one of {', '.join(GESTURES)}")
    return value


HandSide = Literal["any", "left", "right"]


def _any_hand() -> dict[str, HandSide]:
    return {g: "any" for g in GESTURES}


class LandmarksConfig(_Model):
    """The landmark backend: MediaPipe's palm detector and hand-landmark model on LiteRT."""

    models_dir: str = Field(
        "",
        description="Folder of the model files (empty: `$GESTURE_DAEMON_MODELS`, else `~/.cache/gesture-daemon/models`).",
    )
    palm_model: Literal["full", "lite"] = Field("full", description="Palm detector variant.")
    landmark_model: Literal["full", "lite"] = Field(
        "full", description="Hand landmark model variant for a hand just found (and for still images)."
    )
    tracking_model: Literal["full", "lite"] = Field(
        "full",
        description="Hand landmark model variant while a hand is tracked from frame to frame (lite: half the time per frame, but it loses the simulator's little finger).",
    )
    threads: int = Field(1, ge=1, le=16, description="LiteRT threads per worker.")
    palm_score: float = Field(0.5, ge=0.05, le=0.99, description="Minimum palm detector score.")
    presence: float = Field(
        0.8, ge=0.0, le=1.0, description="Minimum hand presence for a newly found hand (landmark model)."
    )
    face_veto: bool = Field(
        True,
        description=(
            "Drop a newly found hand that sits on a frontal face (OpenCV's stock face cascade, run only"
            " around a new find): a small face on its neck reads as an open hand."
        ),
    )
    track_presence: float = Field(
        0.5, ge=0.0, le=1.0, description="Minimum hand presence to keep tracking a hand into the next frame."
    )
    search_tiles: list[float] = Field(
        default_factory=lambda: [0.6, 0.4],
        description="Square search tiles while no hand is tracked, as fractions of the frame height (coarse to fine).",
    )
    search_tiles_hd: list[float] = Field(
        default_factory=lambda: [0.6, 0.4, 0.25],
        description="The same for frames of 720 rows or more (the 720p stream: a far operator's hand is a smaller part of the picture).",
    )
    tile_overlap: float = Field(0.3, ge=0.0, le=0.75, description="Overlap of neighbouring search tiles.")
    max_hands: int = Field(2, ge=1, le=4, description="Hands examined per frame (the best gesture wins).")
    min_gesture_score: float = Field(
        0.6,
        ge=0.0,
        le=1.0,
        description="Weakest finger's agreement with a gesture's pattern for it to count.",
    )
    straight_deg: float = Field(
        50.0, ge=0, le=180, description="Finger bend at or below this: extended, in degrees."
    )
    curled_deg: float = Field(
        110.0, ge=0, le=360, description="Finger bend at or above this: curled, in degrees."
    )
    thumb_reach: float = Field(
        1.2,
        ge=0.2,
        le=3.0,
        description="Thumb tip to little-finger base, in palm sizes: the thumb is out beyond it.",
    )
    go_max_tilt_deg: float = Field(
        45.0, ge=5, le=90, description="Go: the index and the hand within this of horizontal, in degrees."
    )
    max_hand_tilt_deg: float = Field(
        70.0,
        ge=10,
        le=180,
        description="Fist, palm, V, little finger: the hand (wrist to middle base) within this of up, in degrees.",
    )
    go_points_to: Literal["picture_right", "picture_left"] = Field(
        "picture_left",
        description="Go: where the index points in the drone's unmirrored picture (as the renderer and `evaluate` draw it).",
    )
    decision: Literal["rules", "classifier", "both"] = Field(
        "both",
        description="Who names the gesture: the finger rules, the shape classifier (with the rules' direction checks), or both agreeing.",
    )
    min_shape_probability: float = Field(
        0.5, ge=0.0, le=1.0, description="The shape classifier's probability for its shape to count."
    )
    shape_classifier: str = Field(
        "",
        description="Weights of the shape classifier (`gesture-daemon train-gestures`; empty: the one shipped with the package).",
    )
    mirrored: bool = Field(
        False, description="The picture is mirrored (a selfie webcam); the drone's is not."
    )
    hands: dict[str, HandSide] = Field(
        default_factory=lambda: _any_hand(),
        description="Which of the operator's hands may show each gesture.",
    )

    @field_validator("hands")
    @classmethod
    def _known_gestures(cls, value: dict[str, Any]) -> dict[str, Any]:
        return _gesture_keys(value)

    @model_validator(mode="after")
    def _ordered(self) -> LandmarksConfig:
        if self.curled_deg <= self.straight_deg:
            raise ValueError("curled_deg must be above straight_deg")
        for name in ("search_tiles", "search_tiles_hd"):
            if any(not 0.05 <= t <= 1.0 for t in getattr(self, name)):
                raise ValueError(f"{name}: each tile is a fraction of the frame height in [0.05, 1]")
        return self


class VisionConfig(_Model):
    """The five-gesture recognizer."""

    backend: Literal["landmarks", "cascades"] = Field(
        "landmarks",
        description="Recognizer backend: `landmarks` (MediaPipe hand models on LiteRT) or `cascades` (the paper's).",
    )
    cascades_dir: Path = Field(Path("cascades"), description="Folder holding the cascade XML files.")
    cascades: dict[str, str] = Field(
        default_factory=lambda: {g: f"{g}.xml" for g in GESTURES},
        description="Cascade file per gesture, relative to `cascades_dir`.",
    )
    scale_factor: float = Field(1.1, gt=1.0, le=2.0, description="Pyramid step between scanned scales.")
    min_neighbors: int = Field(3, ge=0, le=50, description="Raw detections a box needs to count.")
    min_size_px: int = Field(24, ge=8, description="Smallest hand box searched, in pixels.")
    max_size_px: int = Field(0, ge=0, description="Largest hand box searched, in pixels (0 = frame size).")
    score_thresholds: dict[str, float] = Field(
        default_factory=lambda: {
            "fist": 0.57,
            "palm": 0.62,
            "go": 0.61,
            "v_shape": 0.6,
            "little_finger": 0.61,
        },
        description="Minimum recognizer score per gesture (used only with `verifier` off).",
    )
    verifier: bool = Field(
        True, description="Check every cascade window with the verifier network, which names the gesture."
    )
    verifier_file: str = Field(
        "verifier.xml", description="The verifier network, relative to `cascades_dir`."
    )
    verifier_margin: float = Field(
        3.5,
        ge=-20.0,
        le=20.0,
        description="How much a window's gesture must beat `none` in the verifier (log-odds).",
    )
    hand_per_box: dict[str, float] = Field(
        default_factory=lambda: {
            "fist": 0.8946,
            "palm": 1.0217,
            "go": 0.701,
            "v_shape": 0.9703,
            "little_finger": 0.9858,
        },
        description="True hand height over detected box height, per gesture (fitted on synthetic frames).",
    )
    tracking: bool = Field(True, description="Search around the last detection first, then the whole frame.")
    track_margin: float = Field(
        0.75, ge=0.1, le=4.0, description="Tracking window margin on each side, in box sizes."
    )
    near_box_px: int = Field(
        64,
        ge=0,
        description="Boxes at least this big are searched with `near_scale_factor` (0 = off), in px.",
    )
    near_scale_factor: float = Field(
        1.15, gt=1.0, le=2.0, description="Pyramid step for boxes of at least `near_box_px`."
    )
    contrast_stretch: bool = Field(
        True,
        description="Stretch each grey frame's contrast first, so dim hands pass OpenCV's variance gate.",
    )
    search_slices: int = Field(
        3, ge=1, le=16, description="Frames a whole-frame sweep is spread over when nothing is tracked."
    )
    opencv_threads: int = Field(
        0, ge=0, le=64, description="cv2.setNumThreads for the process (0 = leave OpenCV's default)."
    )
    workers: int = Field(2, ge=1, le=16, description="Classifier workers.")
    worker_kind: Literal["thread", "process"] = Field(
        "thread", description="Classifier workers as threads (OpenCV releases the GIL) or processes."
    )
    search_fan_out: bool = Field(
        False,
        description=(
            "While no hand is tracked, give each frame to every free thread worker, each searching "
            "another view (two views per frame on two cores; off: one misread the demo flight's "
            "little finger as palm)."
        ),
    )
    camera: CameraConfig = Field(default_factory=CameraConfig, description="Front camera model.")
    landmarks: LandmarksConfig = Field(default_factory=LandmarksConfig, description="The landmark backend.")

    @field_validator("cascades", "score_thresholds", "hand_per_box")
    @classmethod
    def _known_gestures(cls, value: dict[str, Any]) -> dict[str, Any]:
        return _gesture_keys(value)


class Binding(_Model):
    """One gesture's meaning in one flight state."""

    command: Command = Field(description="What the gesture asks for.")
    hold_s: float = Field(
        0.0, ge=0.0, le=10.0, description="How long the gesture must be held first, in seconds."
    )


FlightPhase = Literal["landed", "flying"]


def _default_mapping() -> dict[FlightPhase, dict[str, list[Binding]]]:
    return {
        "landed": {"palm": [Binding(command=Command.TAKEOFF, hold_s=1.0)]},
        "flying": {
            "palm": [Binding(command=Command.HOVER), Binding(command=Command.PICTURE, hold_s=2.0)],
            "fist": [Binding(command=Command.LAND, hold_s=1.0)],
            "go": [Binding(command=Command.LEFT)],
            "little_finger": [Binding(command=Command.RIGHT)],
            "v_shape": [Binding(command=Command.STANDOFF)],
        },
    }


class ControlConfig(_Model):
    """Debouncing and the gesture-to-command mapping."""

    debounce_k: int = Field(4, ge=1, description="A gesture counts when seen in K ...")
    debounce_n: int = Field(6, ge=1, description="... of the last N classified frames.")
    debounce_release_k: int = Field(
        2, ge=1, description="A recognised gesture stays recognised while seen in this many of the last N."
    )
    min_score: float = Field(0.0, description="Minimum recognizer score for a frame to count.")
    min_distance_m: float = Field(0.2, ge=0, description="Closest plausible operator distance, in metres.")
    max_distance_m: float = Field(4.0, gt=0, description="Farthest plausible operator distance, in metres.")
    cooldown_s: float = Field(
        2.0,
        ge=0,
        description="After a discrete command (take off, land, picture), ignore it this long, in s.",
    )
    release_hover_s: float = Field(
        0.2, gt=0, le=1.0, description="Hover this soon after a motion gesture is released or lost, in s."
    )
    hold_gap_s: float = Field(
        0.3,
        ge=0,
        le=1.0,
        description=(
            "A held gesture may go unseen this long without ending its hold (a blink of the tracker; "
            "0 = off), in s. Below `watchdog.operator_lost_s`; motion still hovers after `release_hover_s`."
        ),
    )
    motion_speed: float = Field(
        0.15, gt=0, le=1.0, description="PCMD magnitude for left/right/forward/back, fraction of the limits."
    )
    standoff_distance_m: float = Field(
        1.2, gt=0, description="Distance the `standoff` command holds from the operator, in metres."
    )
    standoff_tolerance_m: float = Field(
        0.15, gt=0, description="Dead band around the stand-off distance, in metres."
    )
    takeoff_timeout_s: float = Field(
        5.0,
        gt=0,
        le=30,
        description="Take-off not started this long after the command: give up (land bit), in s.",
    )
    yaw_enabled: bool = Field(
        True,
        description="Yaw to keep the operator centred in the picture while flying (see `control.yaw_*`).",
    )
    yaw_dead_band_deg: float = Field(
        6.0, ge=0, le=30, description="No yaw while the operator's bearing is within this, in degrees."
    )
    yaw_gain_deg_s_per_deg: float = Field(
        2.0, gt=0, le=10, description="Yaw rate per degree of the operator's bearing, in (deg/s)/deg."
    )
    yaw_rate_max_deg_s: float = Field(
        40.0, gt=0, le=100, description="Fastest yaw the centring asks for, in deg/s."
    )
    yaw_accel_max_deg_s2: float = Field(
        120.0, gt=0, description="Fastest change of the centring's yaw rate, in deg/s per second."
    )
    yaw_smoothing_s: float = Field(
        0.15, ge=0, le=2, description="Time constant of the bearing's smoothing before the yaw law, in s."
    )
    yaw_bearing_max_age_s: float = Field(
        0.3, gt=0, le=2, description="A bearing older than this is not steered on (the yaw stops), in s."
    )
    orbit_gain_per_m: float = Field(
        1.0,
        ge=0,
        le=5,
        description="Left/right orbit: pitch per metre of distance error from the distance at the start, per m.",
    )
    mapping: dict[FlightPhase, dict[str, list[Binding]]] = Field(
        default_factory=_default_mapping,
        description="Gesture meanings per flight phase (`landed`, `flying`); longer holds override shorter.",
    )

    @field_validator("mapping")
    @classmethod
    def _mapping_gestures(
        cls, value: dict[FlightPhase, dict[str, list[Binding]]]
    ) -> dict[FlightPhase, dict[str, list[Binding]]]:
        for phase, table in value.items():
            for gesture, bindings in table.items():
                if gesture not in GESTURES:
                    raise ValueError(
                        f"{phase}: unknown gesture {gesture!r}; expected one of {', '.join(GESTURES)}"
                    )
                holds = [b.hold_s for b in bindings]
                if len(set(holds)) != len(holds):
                    raise ValueError(f"{phase}.{gesture}: two bindings with the same hold_s")
                for b in bindings:
                    if phase == "landed" and b.command not in (Command.TAKEOFF,):
                        raise ValueError(f"landed.{gesture}: only `takeoff` makes sense on the ground")
                    if phase == "flying" and b.command is Command.TAKEOFF:
                        raise ValueError(f"flying.{gesture}: `takeoff` makes no sense in the air")
        return value

    @model_validator(mode="after")
    def _k_of_n(self) -> ControlConfig:
        if self.debounce_k > self.debounce_n:
            raise ValueError(f"debounce_k ({self.debounce_k}) must not exceed debounce_n ({self.debounce_n})")
        if self.debounce_release_k > self.debounce_k:
            raise ValueError(
                f"debounce_release_k ({self.debounce_release_k}) must not exceed debounce_k ({self.debounce_k})"
            )
        if self.min_distance_m >= self.max_distance_m:
            raise ValueError("min_distance_m must be below max_distance_m")
        return self


class WatchdogConfig(_Model):
    """Failsafe thresholds. The most severe active rule wins; land latches."""

    navdata_hover_s: float = Field(
        0.5,
        gt=0,
        description="Navdata (Tello: state lines) silent this long: hover, in seconds (Tello: 1.0).",
    )
    navdata_land_s: float = Field(
        5.0, gt=0, description="Navdata (Tello: state lines) silent this long: land, in seconds (Tello: 5.0)."
    )
    video_hover_s: float = Field(1.0, gt=0, description="No decodable video this long: hover, in seconds.")
    video_land_s: float = Field(10.0, gt=0, description="No decodable video this long: land, in seconds.")
    min_safe_distance_m: float = Field(
        0.6, gt=0, description="Operator closer than this: back off to the stand-off distance, in metres."
    )
    battery_warn_pct: float = Field(25.0, ge=0, le=100, description="Battery warning level, in percent.")
    battery_land_pct: float = Field(
        15.0, ge=0, le=100, description="Battery landing level (latched), in percent."
    )
    ceiling_m: float = Field(2.5, gt=0, description="Above this altitude: descend, in metres.")
    pipeline_stall_s: float = Field(
        1.0, gt=0, description="No classifier result this long while flying: hover, in seconds."
    )
    operator_lost_s: float = Field(
        0.5,
        gt=0,
        description=(
            "No gesture seen this long: the operator is lost (the hold ends, motion needs a fresh gesture), "
            "in seconds. Motion itself stops sooner, `control.release_hover_s` after the last sighting."
        ),
    )
    operator_search_s: float = Field(
        3.0,
        gt=0,
        description="Operator not seen this long while flying: turn slowly toward where they were last seen, in s.",
    )
    operator_search_edge_deg: float = Field(
        20.0,
        ge=0,
        le=45,
        description=(
            "Search only for an operator last seen at least this far off the centre (leaving the picture), "
            "in degrees; one last seen in the middle has only dropped their hand."
        ),
    )
    operator_search_max_s: float = Field(
        15.0, gt=0, description="The search turn lasts at most this long (and at most one turn), in seconds."
    )
    operator_search_rate_deg_s: float = Field(
        30.0, gt=0, le=100, description="Yaw rate of the search turn, in deg/s."
    )
    operator_lost_land_s: float = Field(
        30.0, gt=0, description="Operator not seen this long while flying: land (latched), in seconds."
    )

    @model_validator(mode="after")
    def _ordered(self) -> WatchdogConfig:
        if self.navdata_land_s <= self.navdata_hover_s:
            raise ValueError("navdata_land_s must exceed navdata_hover_s")
        if self.video_land_s <= self.video_hover_s:
            raise ValueError("video_land_s must exceed video_hover_s")
        if self.battery_land_pct > self.battery_warn_pct:
            raise ValueError("battery_land_pct must not exceed battery_warn_pct")
        if self.operator_lost_land_s <= self.operator_search_s:
            raise ValueError("operator_lost_land_s must exceed operator_search_s")
        return self


class ShutdownConfig(_Model):
    """What SIGTERM / SIGINT do."""

    land_timeout_s: float = Field(
        15.0, gt=0, le=120, description="Keep sending land this long waiting for `landed`, in seconds."
    )


class PicturesConfig(_Model):
    """Where pictures go."""

    dir: Path = Field(Path("pictures"), description="Folder for pictures (JPEG plus a JSON sidecar).")
    countdown_s: float = Field(2.0, ge=0, le=10, description="LED countdown before a picture, in seconds.")
    jpeg_quality: int = Field(90, ge=10, le=100, description="JPEG quality of saved pictures.")


class LedConfig(_Model):
    """How the drone's LEDs talk to the operator."""

    enabled: bool = Field(True, description="Use the LEDs to confirm commands and signal failsafes.")
    accept_anim: int = Field(8, ge=0, le=20, description="LED animation confirming a command (8 = green).")
    failsafe_anim: int = Field(2, ge=0, le=20, description="LED animation for a failsafe (2 = blink red).")
    countdown_anim: int = Field(
        3, ge=0, le=20, description="LED animation of the picture countdown (3 = orange)."
    )
    freq_hz: float = Field(4.0, gt=0, le=20, description="LED animation frequency, in Hz.")
    duration_s: int = Field(1, ge=1, le=10, description="LED animation duration, in seconds.")


class LoggingConfig(_Model):
    """Structured logs."""

    level: Literal["debug", "info", "warning", "error"] = Field("info", description="Lowest level logged.")
    format: Literal["auto", "json", "console"] = Field(
        "auto", description="`auto`: console on a terminal, JSON lines otherwise (journald)."
    )
    queue_lines: int = Field(
        10_000,
        ge=1,
        le=1_000_000,
        description=(
            "Log lines waiting for the writer thread. When stdout (or the log file) stops taking lines,"
            " the flight goes on: past this many, lines are dropped and counted, and one"
            " `log_records_dropped` event says how many once the writer catches up."
        ),
    )


class SimulatorConfig(_Model):
    """The built-in simulator used by `drone.host: sim` and `gesture-daemon simulate`."""

    bind: str = Field("127.0.0.1", description="Address the simulator binds to.")
    video_header_size: Literal[64, 68] = Field(64, description="PaVE header size the simulator sends.")
    seed: int = Field(7, description="Seed of the simulated scene.")


class ConsoleConfig(_Model):
    """The operator console: a web page showing the drone's video, the recognizer and the state."""

    enabled: bool = Field(False, description="Serve the operator console (`run --console` turns it on).")
    bind: str = Field(
        "127.0.0.1:8080",
        description="Address and port the console listens on, `HOST:PORT`; any address but loopback needs the token.",
    )
    token: str = Field(
        "",
        description="Token the console asks for when bound off loopback (empty = generate one at start and log it once).",
    )
    max_clients: int = Field(
        4, ge=1, le=32, description="Video streams served at once; more are refused (503)."
    )
    max_fps: float = Field(
        15.0, gt=0, le=30, description="Highest frame rate of the console's video, in frames/s."
    )
    jpeg_quality: int = Field(70, ge=10, le=100, description="JPEG quality of the console's video frames.")

    @field_validator("bind")
    @classmethod
    def _check_bind(cls, value: str) -> str:
        host, sep, port = value.rpartition(":")
        if not sep or not host or not port.isdigit() or not 0 <= int(port) <= 65535:
            raise ValueError("HOST:PORT, for example 127.0.0.1:8080 (port 0 = any free port)")
        return value

    @field_validator("token")
    @classmethod
    def _check_token(cls, value: str) -> str:
        if value and (len(value) < 16 or not value.isascii() or not value.isprintable() or " " in value):
            raise ValueError("at least 16 printable ASCII characters without spaces, or empty")
        return value


class RecordConfig(_Model):
    """The flight recorder (`run` records each flight when `dir` is set)."""

    dir: Path | None = Field(
        None,
        description="Folder for recorded flights, one sub-folder per flight (empty: no recording). "
        "A relative path is under the service's state directory when run by systemd.",
    )
    max_total_mb: float = Field(
        2000.0,
        gt=0,
        description="Cap on the whole folder, in megabytes: old flights are deleted, a full cap stops recording.",
    )
    keep_flights: int = Field(
        20, ge=1, le=10000, description="Most flights kept; older ones are deleted at start."
    )
    queue_items: int = Field(
        600,
        ge=16,
        le=100000,
        description="Items waiting for the writer thread before the newest are dropped.",
    )


class Settings(_Model):
    """The whole configuration file."""

    drone: DroneConfig = Field(default_factory=DroneConfig, description="The drone link.")
    video: VideoConfig = Field(default_factory=VideoConfig, description="The frame pipeline.")
    vision: VisionConfig = Field(default_factory=VisionConfig, description="The recognizer.")
    control: ControlConfig = Field(default_factory=ControlConfig, description="Gestures to commands.")
    watchdog: WatchdogConfig = Field(default_factory=WatchdogConfig, description="Failsafes.")
    shutdown: ShutdownConfig = Field(default_factory=ShutdownConfig, description="Signals.")
    pictures: PicturesConfig = Field(default_factory=PicturesConfig, description="Pictures.")
    leds: LedConfig = Field(default_factory=LedConfig, description="LED feedback.")
    logging: LoggingConfig = Field(default_factory=LoggingConfig, description="Logs.")
    simulator: SimulatorConfig = Field(default_factory=SimulatorConfig, description="Simulator.")
    console: ConsoleConfig = Field(default_factory=ConsoleConfig, description="Operator console.")
    record: RecordConfig = Field(default_factory=RecordConfig, description="Flight recorder.")

    @model_validator(mode="after")
    def _hold_gap_below_lost(self) -> Settings:
        if self.control.hold_gap_s >= self.watchdog.operator_lost_s:
            raise ValueError(
                f"control.hold_gap_s ({self.control.hold_gap_s}) must be below "
                f"watchdog.operator_lost_s ({self.watchdog.operator_lost_s})"
            )
        return self

    @model_validator(mode="before")
    @classmethod
    def _tello_defaults(cls, data: Any) -> Any:
        """``drone.model: tello``: the camera and failsafe defaults are the Tello's (keys set in the
        file win)."""
        if not isinstance(data, dict):
            return data
        drone = data.get("drone")
        if not isinstance(drone, dict) or drone.get("model") != "tello":
            return data
        vision = data.get("vision")
        if vision is None:
            vision = {}
        watchdog = data.get("watchdog")
        if not isinstance(vision, dict) or not isinstance(watchdog, dict | None):
            return data
        camera = _with_defaults(vision.get("camera"), TELLO_CAMERA_DEFAULTS)
        return {
            **data,
            "vision": {**vision, "camera": camera},
            "watchdog": _with_defaults(watchdog, TELLO_WATCHDOG_DEFAULTS),
        }


@dataclass(frozen=True)
class ConfigProblem:
    """One thing wrong with a config file."""

    path: str
    value: str
    expected: str

    def __str__(self) -> str:
        return f"{self.path}: got {self.value}; expected {self.expected}"


class ConfigError(UserInputError):
    """A config file that cannot be used; ``problems`` has one entry per bad key."""

    def __init__(self, source: str, problems: list[ConfigProblem]) -> None:
        self.source = source
        self.problems = problems
        super().__init__(f"{source}: " + "; ".join(str(p) for p in problems))


def short_repr(value: Any) -> str:
    """A value as it goes into a problem line: its repr, cut to 60 characters."""
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def validation_problems(
    err: ValidationError, relabel: Callable[[dict[str, Any]], tuple[list[str], str] | None] | None = None
) -> list[ConfigProblem]:
    """One ``ConfigProblem`` per pydantic error: dotted path, the bad value, what was expected.

    ``relabel(error)`` may return a better (path parts, message) for an error, or None to keep it.
    """
    out = []
    for e in err.errors(include_url=False):
        loc = [str(p) for p in e["loc"]]
        msg = e["msg"]
        if e["type"] == "extra_forbidden":
            msg = "no such key (check its spelling and section)"
        elif msg.startswith("Value error, "):
            msg = msg[len("Value error, ") :]
        better = relabel(dict(e)) if relabel is not None else None
        if better is not None:
            loc, msg = better
        value = "(missing)" if e["type"] == "missing" else short_repr(e.get("input"))
        out.append(ConfigProblem(path=".".join(loc) or "(top level)", value=value, expected=msg))
    return out


def read_yaml_file(path: Path | str) -> Any:
    """Parsed YAML of a file; a missing, unreadable or malformed file is a ``ConfigError``."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ConfigError(str(p), [ConfigProblem("(file)", str(p), "an existing YAML file")]) from None
    except (OSError, UnicodeDecodeError) as err:
        reason = getattr(err, "strerror", None) or "not UTF-8 text"
        raise ConfigError(str(p), [ConfigProblem("(file)", str(p), f"a readable file ({reason})")]) from None
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}" if mark is not None else "somewhere"
        raise ConfigError(str(p), [ConfigProblem("(syntax)", where, "valid YAML")]) from None


def parse_settings(data: Any, source: str = "<config>") -> Settings:
    """Validate already-parsed YAML data into ``Settings`` or raise ``ConfigError``."""
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise ConfigError(source, [ConfigProblem("(top level)", short_repr(data), "a mapping of sections")])
    try:
        return Settings.model_validate(data)
    except ValidationError as err:
        raise ConfigError(source, validation_problems(err)) from None


def load_settings(path: Path | str) -> Settings:
    """Read and validate a YAML config file; every failure is a ``ConfigError`` naming the key."""
    return parse_settings(read_yaml_file(path), str(path))


def settings_to_yaml(settings: Settings) -> str:
    """The effective configuration as YAML text."""
    return yaml.safe_dump(settings.model_dump(mode="json"), sort_keys=False)


def iter_fields(model: type[BaseModel] = Settings, prefix: str = "") -> Iterator[tuple[str, str, str, str]]:
    """Yield (dotted key, type, default, description) for every leaf setting, for the docs' table."""
    for name, field in model.model_fields.items():
        key = f"{prefix}{name}"
        ann = field.annotation
        if isinstance(ann, type) and issubclass(ann, BaseModel):
            yield from iter_fields(ann, key + ".")
            continue
        default = field.get_default(call_default_factory=True)
        if isinstance(default, BaseModel):
            default = default.model_dump(mode="json")
        type_name = getattr(ann, "__name__", None) or str(ann).replace("typing.", "")
        yield (
            key,
            type_name,
            short_repr(default if not isinstance(default, Path) else str(default)),
            (field.description or ""),
        )
