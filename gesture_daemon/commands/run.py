"""``gesture-daemon run``: fly the configured drone (or the built-in simulator) until stopped."""

from __future__ import annotations

import argparse
import asyncio
import json
import sys
import time
from pathlib import Path
from typing import Any, TextIO, cast

from gesture_daemon.config import Settings, load_settings
from gesture_daemon.errors import UserInputError
from gesture_daemon.logs import close_outputs, configure_logging, output_for


def _speed(text: str) -> float:
    """``--lockstep-speed``: a number of at least 1, or ``inf``."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number of at least 1 or 'inf', got {text!r}") from None
    if not value >= 1.0:
        raise argparse.ArgumentTypeError(f"expected a number of at least 1 or 'inf', got {text!r}")
    return value


def register(sub: Any) -> None:
    p = sub.add_parser("run", help="fly the drone by gestures (the daemon)")
    p.add_argument(
        "--config",
        type=Path,
        default=None,
        help="config file (default: the built-in defaults, which config.yaml writes out)",
    )
    p.add_argument(
        "--simulate", action="store_true", help="start the built-in simulator on loopback and fly it"
    )
    p.add_argument(
        "--scenario",
        type=Path,
        default=None,
        help="with --simulate: play this scenario, then exit (without one: run until stopped)",
    )
    p.add_argument(
        "--lockstep",
        action="store_true",
        help="with --simulate: simulated time waits for the recognizer (same flight on a slow machine)",
    )
    p.add_argument(
        "--lockstep-speed",
        type=_speed,
        default=1.0,
        metavar="X",
        help="with --lockstep: let simulated time run up to X times real time between frames "
        "(default 1, as a person watching expects; `inf`: as fast as the machine goes)",
    )
    p.add_argument("--narrate", action="store_true", help="print readable progress and a summary")
    p.add_argument(
        "--console",
        action="store_true",
        help="serve the operator console (console.enabled) and print its address",
    )
    p.add_argument(
        "--log-file", type=Path, default=None, help="write the structured logs here instead of stdout"
    )
    p.add_argument("--summary-json", type=Path, default=None, help="write the run summary as JSON here")
    from gesture_daemon.sim.camera_args import add_camera_arguments

    add_camera_arguments(p)  # with --simulate
    p.set_defaults(func=run)


def _with_sim_ports(settings: Settings, ports: Any) -> Settings:
    drone = settings.drone.model_copy(
        update={
            "host": settings.simulator.bind,
            "command_port": ports.at,
            "state_port": ports.navdata,
            "video_port": ports.video,
            "control_port": ports.control,
        }
    )
    return settings.model_copy(update={"drone": drone})


def with_flags(settings: Settings, args: argparse.Namespace) -> Settings:
    """The settings with the command line's overrides (``--console``) applied."""
    if args.console:
        console = settings.console.model_copy(update={"enabled": True})
        settings = settings.model_copy(update={"console": console})
    return settings


def _print_summary(summary: dict[str, Any], out: TextIO) -> None:
    frames = summary["frames"]
    lat = summary["latency_ms"]
    loop = summary["command_loop"]
    cmds = ", ".join(f"{k} x{v}" for k, v in sorted(summary["commands"].items())) or "none"
    out.write("\n== summary ==\n")
    out.write(f"exit code        {summary['exit_code']} ({summary['reason'] or 'stopped'})\n")
    out.write(f"duration         {summary['duration_s']} s\n")
    out.write(f"commands         {cmds}\n")
    if summary["refused"]:
        out.write(f"rejected         {summary['refused']}\n")
    out.write(f"failsafes        {', '.join(summary['failsafes']) or 'none'}\n")
    out.write(f"flight phases    {' -> '.join(summary['flight_phases']) or '-'}\n")
    out.write(
        f"frames           {frames['received']} received, {frames['decoded']} decoded, "
        f"{frames['classified']} classified, {frames['dropped_queue']} dropped (queue), "
        f"{frames['dropped_stale']} too old, {frames['decode_errors']} decode errors\n"
    )
    work = summary["processing_ms"]
    out.write(
        f"recognizer       p50 {work['p50']} ms, p95 {work['p95']} ms, p99 {work['p99']} ms per frame"
        " (real processing time)\n"
    )
    if summary["clock"] == "simulated":
        out.write(
            "                 lockstep: simulated time stands while a frame is classified, so the daemon's"
            " own latencies and periods are not real time; run without --lockstep to measure them\n"
        )
        out.write(
            f"command loop     {loop['ticks']} ticks, work per tick p50 {loop['tick_work_p50_ms']} ms,"
            f" p99 {loop['tick_work_p99_ms']} ms (real)\n"
        )
    else:
        out.write(f"latency          frame to decision p50 {lat['p50']} ms, p95 {lat['p95']} ms\n")
        out.write(
            f"command loop     {loop['ticks']} ticks, period p50 {loop['period_p50_ms']} ms,"
            f" p99 {loop['period_p99_ms']} ms; work per tick p99 {loop['tick_work_p99_ms']} ms\n"
        )
    out.write(f"pictures         {', '.join(summary['pictures']) or 'none'}\n")
    out.flush()


async def _main(
    args: argparse.Namespace, settings: Settings, narrate: TextIO | None
) -> tuple[int, dict[str, Any]]:
    from gesture_daemon.daemon import Daemon

    simulator: Any = None
    simulate = args.simulate or settings.drone.host == "sim"
    if args.scenario is not None and not simulate:
        raise UserInputError("--scenario needs --simulate (or drone.host: sim)")
    if getattr(args, "camera", None) is not None and not simulate:
        raise UserInputError("--camera needs --simulate (or drone.host: sim)")
    camera = None
    if args.lockstep and not simulate:
        raise UserInputError("--lockstep needs --simulate (or drone.host: sim)")
    if args.lockstep_speed != 1.0 and not args.lockstep:
        raise UserInputError("--lockstep-speed needs --lockstep")
    if simulate:
        from gesture_daemon.sim.camera_source import camera_from_args
        from gesture_daemon.sim.scenario import load_scenario
        from gesture_daemon.sim.simulator import SimPorts, Simulator

        scenario = load_scenario(args.scenario) if args.scenario is not None else None
        camera = camera_from_args(args)
        from gesture_daemon.sim.lockstep import Lockstep

        lockstep = Lockstep(speed=args.lockstep_speed) if args.lockstep else False
        if settings.drone.model == "tello":
            from gesture_daemon.sim.tello_server import LOCKSTEP_MAX_PAUSE_S, start_for_daemon

            if args.lockstep:
                lockstep = Lockstep(LOCKSTEP_MAX_PAUSE_S, speed=args.lockstep_speed)
            simulator, settings = await start_for_daemon(
                settings, scenario, camera_factory=camera, lockstep=lockstep
            )
        else:
            ardrone = Simulator(settings, scenario, SimPorts.free(), camera_factory=camera, lockstep=lockstep)
            await ardrone.start()
            simulator = ardrone
            settings = _with_sim_ports(settings, ardrone.ports)
    try:
        daemon = Daemon(
            settings,
            config_path=args.config,
            simulator=simulator,
            narrate=narrate,
            clock=simulator.clock if simulator is not None else time.monotonic,
        )
        code = await daemon.run()
        return code, daemon.summary_dict()
    finally:
        if simulator is not None:
            await simulator.stop()
        if camera is not None:
            camera.close()


def run(args: argparse.Namespace) -> int:
    settings = load_settings(args.config) if args.config is not None else Settings()
    if args.console:
        settings = settings.model_copy(
            update={"console": settings.console.model_copy(update={"enabled": True})}
        )
    log_stream: TextIO | None = None
    if args.log_file is not None:
        args.log_file.parent.mkdir(parents=True, exist_ok=True)
        log_stream = args.log_file.open("a", encoding="utf-8")
    configure_logging(
        settings.logging.level,
        "json" if log_stream else settings.logging.format,
        stream=log_stream,
        queue_lines=settings.logging.queue_lines,
    )
    # Narration shares stdout's queued writer with the log: a reader that stops reading loses lines,
    # never the flight.
    narrate = cast(TextIO, output_for(sys.stdout, settings.logging.queue_lines)) if args.narrate else None
    try:
        code, summary = asyncio.run(_main(args, settings, narrate))
        if args.summary_json is not None:
            args.summary_json.write_text(json.dumps(summary, indent=2) + "\n")
        if narrate is not None:
            _print_summary(summary, narrate)
            if args.log_file is not None:
                narrate.write(f"structured log   {args.log_file}\n")
    finally:
        close_outputs()
        if log_stream is not None:
            log_stream.close()
    return code
