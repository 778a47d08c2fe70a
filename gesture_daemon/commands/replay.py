"""``gesture-daemon replay FLIGHT``: what a recorded flight's video makes the recognizer and the pilot do.

Owns: the subcommand's arguments, choosing the settings (the ones recorded with the flight unless
``--config`` says otherwise) and the backend, and printing the replay. Must not: hold replay logic
(``recorder.replay``) or send anything to a drone.
"""

from __future__ import annotations

import argparse
import functools
import json
import sys
from pathlib import Path
from typing import Any

from gesture_daemon.config import ConfigError, Settings, load_settings, parse_settings
from gesture_daemon.errors import UserInputError


def register(sub: Any) -> None:
    p = sub.add_parser("replay", help="run a recorded flight through the recognizer and the pilot")
    p.add_argument("flight", type=Path, metavar="FLIGHT", help="a flight folder written by the recorder")
    p.add_argument(
        "--config", type=Path, default=None, help="settings to replay with (default: the flight's own)"
    )
    p.add_argument("--backend", choices=("cascades", "landmarks"), default=None, help="recognizer backend")
    p.add_argument(
        "--draw", type=Path, default=None, metavar="OUT.mp4", help="write the video with the overlay"
    )
    p.add_argument("--json", type=Path, default=None, metavar="FILE", help="write the replay as JSON here")
    p.add_argument(
        "--classify-hz",
        type=float,
        default=10.0,
        metavar="HZ",
        help="frames classified per second of flight (default 10; 0 = every frame)",
    )
    p.add_argument(
        "--workers",
        type=int,
        default=None,
        help="classifier processes (default: the settings' vision.workers)",
    )
    p.add_argument("--quiet", action="store_true", help="print only the summary")
    p.set_defaults(func=run)


def _settings(args: argparse.Namespace, recorded: dict[str, Any]) -> Settings:
    if args.config is not None:
        return load_settings(args.config)
    data = recorded.get("settings")
    if not isinstance(data, dict):
        return Settings()
    try:
        return parse_settings(data)
    except ConfigError as err:
        raise UserInputError(
            f"{args.flight}: the recorded settings do not load here ({err}); pass --config"
        ) from err


def run(args: argparse.Namespace) -> int:
    from gesture_daemon.recorder.layout import read_flight
    from gesture_daemon.recorder.replay import ReplayLine, replay_flight
    from gesture_daemon.vision.backends import make_recognizer

    flight = read_flight(args.flight)
    settings = _settings(args, flight.summary)
    if args.classify_hz < 0:
        raise UserInputError(f"--classify-hz: must be 0 or more, got {args.classify_hz}")
    factory = functools.partial(make_recognizer, settings.vision, None, args.backend)
    factory()  # a backend that does not load is an error here, not in a worker
    workers = settings.vision.workers if args.workers is None else args.workers
    out = sys.stdout

    def say(line: ReplayLine) -> None:
        if not args.quiet:
            out.write(line.text() + "\n")
            out.flush()

    result = replay_flight(
        flight,
        settings,
        factory,
        classify_hz=args.classify_hz or None,
        workers=workers,
        draw=args.draw,
        on_line=say,
    )
    recorded = flight.accepted_commands()
    out.write("\n== replay ==\n")
    out.write(f"flight           {flight.folder}\n")
    out.write(f"backend          {args.backend or settings.vision.backend}\n")
    out.write(
        f"frames           {result.frames} replayed, {result.classified} classified, "
        f"{result.frames_with_hand} with a hand; {result.navdata} navdata\n"
    )
    out.write(
        f"speed            {result.flight_s:.1f} s of flight in {result.wall_s:.1f} s ({result.speed:.1f}x real time)\n"
    )
    out.write(f"would command    {', '.join(result.accepted) or 'nothing'}\n")
    out.write(f"flight commanded {', '.join(recorded) or 'nothing'}\n")
    if args.draw is not None:
        out.write(f"overlay video    {args.draw}\n")
    if args.json is not None:
        args.json.write_text(
            json.dumps(
                {
                    "accepted": result.accepted,
                    "recorded_accepted": recorded,
                    "frames": result.frames,
                    "classified": result.classified,
                    "frames_with_hand": result.frames_with_hand,
                    "navdata": result.navdata,
                    "flight_s": result.flight_s,
                    "wall_s": result.wall_s,
                    "events": [{"t_s": ln.t_s, "event": ln.event, **ln.fields} for ln in result.lines],
                },
                indent=2,
                default=str,
            )
            + "\n"
        )
    return 0
