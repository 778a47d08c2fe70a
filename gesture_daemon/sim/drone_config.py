"""The simulated drone's configuration store: keys, defaults, categories, the CTRL 4/6 dumps; sans-IO.

Owns: the AR.Drone 2.0 configuration keys the simulator knows (defaults and multiconfig categories
from the SDK's ``config_keys.h``), value checking, the multiconfig rule (only CAT_COMMON keys and the
``custom:*`` ids take effect without an ``AT*CONFIG_IDS`` right before them), and the text of the
configuration dump (``key = value\\n`` lines, NUL-terminated). Must not: touch sockets or the flight
model; ``sim/drone.py`` reads the values it cares about.

Unknown keys are stored as given (the real firmware ignores them; storing keeps the dump honest about
what was sent) and reported as unknown so the simulator can log them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

Category = Literal["common", "appli", "user", "session"]
Kind = Literal["bool", "int", "float", "str"]


@dataclass(frozen=True)
class KeySpec:
    default: str
    category: Category
    kind: Kind
    read_only: bool = False


# The subset of config_keys.h that matters to a ground station, plus what a dump usually shows.
KEYS: dict[str, KeySpec] = {
    "general:num_version_config": KeySpec("1", "common", "int", read_only=True),
    "general:num_version_mb": KeySpec("33", "common", "int", read_only=True),
    "general:num_version_soft": KeySpec("2.4.8", "common", "str", read_only=True),
    "general:drone_serial": KeySpec("XXXXXXXXXXX", "common", "str", read_only=True),
    "general:soft_build_date": KeySpec("2013-06-06 14:40", "common", "str", read_only=True),
    "general:motor1_soft": KeySpec("1.41", "common", "str", read_only=True),
    "general:ardrone_name": KeySpec("My ARDrone", "common", "str"),
    "general:flying_time": KeySpec("0", "common", "int", read_only=True),
    "general:navdata_demo": KeySpec("FALSE", "common", "bool"),
    "general:navdata_options": KeySpec("65537", "appli", "int"),
    "general:com_watchdog": KeySpec("2", "common", "int"),
    "general:video_enable": KeySpec("TRUE", "common", "bool"),
    "general:vision_enable": KeySpec("TRUE", "common", "bool"),
    "general:vbat_min": KeySpec("9000", "common", "int", read_only=True),
    "control:accs_offset": KeySpec("{ 0 0 0 }", "common", "str", read_only=True),
    "control:altitude_max": KeySpec("3000", "common", "int"),
    "control:altitude_min": KeySpec("50", "common", "int"),
    "control:control_level": KeySpec("0", "appli", "int"),
    "control:euler_angle_max": KeySpec("0.2094395", "user", "float"),
    "control:control_iphone_tilt": KeySpec("0.3490659", "user", "float"),
    "control:control_vz_max": KeySpec("700.0000000", "user", "float"),
    "control:control_yaw": KeySpec("1.7453293", "user", "float"),
    "control:outdoor": KeySpec("FALSE", "common", "bool"),
    "control:flight_without_shell": KeySpec("FALSE", "common", "bool"),
    "control:autonomous_flight": KeySpec("FALSE", "common", "bool"),
    "control:manual_trim": KeySpec("FALSE", "user", "bool"),
    "control:indoor_euler_angle_max": KeySpec("0.2094395", "user", "float"),
    "control:indoor_control_vz_max": KeySpec("700.0000000", "user", "float"),
    "control:indoor_control_yaw": KeySpec("1.7453293", "user", "float"),
    "control:outdoor_euler_angle_max": KeySpec("0.3490659", "user", "float"),
    "control:outdoor_control_vz_max": KeySpec("1000.0000000", "user", "float"),
    "control:outdoor_control_yaw": KeySpec("3.4906585", "user", "float"),
    "control:flying_mode": KeySpec("0", "session", "int"),
    "control:hovering_range": KeySpec("1000", "session", "int"),
    "control:flight_anim": KeySpec("0,0", "common", "str"),
    "network:ssid_single_player": KeySpec("ardrone2_sim", "common", "str"),
    "network:ssid_multi_player": KeySpec("ardrone2_sim", "common", "str"),
    "network:wifi_mode": KeySpec("0", "common", "int"),
    "network:wifi_rate": KeySpec("0", "common", "int"),
    "network:owner_mac": KeySpec("00:00:00:00:00:00", "common", "str"),
    "pic:ultrasound_freq": KeySpec("8", "common", "int"),
    "pic:ultrasound_watchdog": KeySpec("3", "common", "int"),
    "pic:pic_version": KeySpec("184877090", "common", "int", read_only=True),
    "video:camif_fps": KeySpec("30", "common", "int", read_only=True),
    "video:codec_fps": KeySpec("30", "session", "int"),
    "video:camif_buffers": KeySpec("2", "common", "int", read_only=True),
    "video:num_trackers": KeySpec("12", "common", "int", read_only=True),
    "video:video_codec": KeySpec("129", "session", "int"),
    "video:video_slices": KeySpec("0", "session", "int"),
    "video:video_live_socket": KeySpec("0", "session", "int"),
    "video:video_storage_space": KeySpec("15360", "common", "int", read_only=True),
    "video:bitrate": KeySpec("1000", "appli", "int"),
    "video:max_bitrate": KeySpec("1000", "session", "int"),
    "video:bitrate_ctrl_mode": KeySpec("0", "appli", "int"),
    "video:bitrate_storage": KeySpec("4000", "appli", "int"),
    "video:video_channel": KeySpec("0", "session", "int"),
    "video:video_on_usb": KeySpec("TRUE", "common", "bool"),
    "video:video_file_index": KeySpec("1", "common", "int"),
    "leds:leds_anim": KeySpec("0,0,0", "common", "str"),
    "detect:enemy_colors": KeySpec("1", "common", "int"),
    "detect:groundstripe_colors": KeySpec("16", "session", "int"),
    "detect:enemy_without_shell": KeySpec("0", "common", "int"),
    "detect:detect_type": KeySpec("3", "session", "int"),
    "detect:detections_select_h": KeySpec("0", "session", "int"),
    "detect:detections_select_v_hsync": KeySpec("0", "session", "int"),
    "detect:detections_select_v": KeySpec("0", "session", "int"),
    "syslog:output": KeySpec("7", "common", "int"),
    "syslog:max_size": KeySpec("102400", "common", "int"),
    "syslog:nb_files": KeySpec("5", "common", "int"),
    "custom:application_id": KeySpec("00000000", "session", "str"),
    "custom:application_desc": KeySpec("Default application configuration", "appli", "str"),
    "custom:profile_id": KeySpec("00000000", "session", "str"),
    "custom:profile_desc": KeySpec("Default profile configuration", "user", "str"),
    "custom:session_id": KeySpec("00000000", "session", "str"),
    "custom:session_desc": KeySpec("Default session configuration", "session", "str"),
    "userbox:userbox_cmd": KeySpec("0", "session", "str"),
    "gps:latitude": KeySpec("5.0000000000000000e+02", "session", "float", read_only=True),
    "gps:longitude": KeySpec("5.0000000000000000e+02", "session", "float", read_only=True),
    "gps:altitude": KeySpec("0.0000000000000000e+00", "session", "float", read_only=True),
}

ID_KEYS = ("custom:session_id", "custom:profile_id", "custom:application_id")
"""Switching ids works without CONFIG_IDS (it is how a client creates its session)."""


@dataclass(frozen=True)
class SetResult:
    """What a CONFIG did: ``applied``, or why not (``reason``)."""

    applied: bool
    reason: str  # "ok", "needs_config_ids", "read_only", "bad_value", "unknown_key"
    value: str


def _check(spec: KeySpec, value: str) -> str | None:
    """The normalised value, or None if it does not fit the key's type."""
    if spec.kind == "bool":
        v = value.strip().upper()
        return v if v in ("TRUE", "FALSE") else None
    if spec.kind == "int":
        try:
            return str(int(value.strip(), 10))
        except ValueError:
            return None
    if spec.kind == "float":
        try:
            f = float(value.strip())
        except ValueError:
            return None
        return f"{f:.7f}" if math.isfinite(f) else None
    return value


class DroneConfigStore:
    """The configuration of one drone power cycle (``reset()`` is a reboot)."""

    def __init__(self) -> None:
        self._values: dict[str, str] = {}
        self.reset()

    def reset(self) -> None:
        self._values = {k: s.default for k, s in KEYS.items()}

    def get(self, key: str) -> str | None:
        return self._values.get(key)

    def get_bool(self, key: str) -> bool:
        return (self._values.get(key) or "").upper() == "TRUE"

    def get_float(self, key: str, default: float) -> float:
        try:
            v = float(self._values.get(key, ""))
        except ValueError:
            return default
        return v if math.isfinite(v) else default

    def get_int(self, key: str, default: int) -> int:
        try:
            return int(self._values.get(key, ""), 10)
        except ValueError:
            return default

    @property
    def ids(self) -> tuple[str, str, str]:
        """(session, profile, application) ids in force."""
        return (
            self._values["custom:session_id"],
            self._values["custom:profile_id"],
            self._values["custom:application_id"],
        )

    def set(self, key: str, value: str, *, with_ids: bool) -> SetResult:
        """Apply ``AT*CONFIG``; ``with_ids`` tells whether an ``AT*CONFIG_IDS`` came right before."""
        spec = KEYS.get(key)
        if spec is None:
            if ":" not in key:
                return SetResult(False, "unknown_key", value)
            self._values[key] = value
            return SetResult(True, "unknown_key", value)
        if spec.read_only:
            return SetResult(False, "read_only", value)
        if key in ID_KEYS:
            v = value.strip().lower()
            if v.startswith("-"):
                # "-<id>" / "-all" delete entries; the simulator keeps no id lists, so fall back to default.
                self._values[key] = spec.default
                return SetResult(True, "ok", spec.default)
            if len(v) != 8 or any(c not in "0123456789abcdef" for c in v):
                return SetResult(False, "bad_value", value)
            self._values[key] = v
            return SetResult(True, "ok", v)
        if spec.category != "common" and not with_ids:
            return SetResult(False, "needs_config_ids", value)
        checked = _check(spec, value)
        if checked is None:
            return SetResult(False, "bad_value", value)
        self._values[key] = checked
        return SetResult(True, "ok", checked)

    def dump(self) -> bytes:
        """The CTRL 4 answer: every key as ``key = value`` lines, then a NUL byte."""
        lines = "".join(f"{k} = {v}\n" for k, v in self._values.items())
        return lines.encode("utf-8", "replace") + b"\x00"

    def dump_ids(self) -> bytes:
        """The CTRL 6 answer: the multiconfig id lists (the ids in force), NUL-terminated."""
        session, profile, app = self.ids
        text = (
            f"[applis]\n{app},{self._values['custom:application_desc']}\r"
            f"[profiles]\n{profile},{self._values['custom:profile_desc']}\r"
            f"[sessions]\n{session},{self._values['custom:session_desc']}\r"
        )
        return text.encode("utf-8", "replace") + b"\x00"
