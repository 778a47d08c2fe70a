"""``gesture-daemon simulate``: run the simulated AR.Drone 2.0 or Tello on real sockets until stopped.

Owns: the subcommand's arguments and running ``gesture_daemon.sim.Simulator`` under asyncio with
SIGINT/SIGTERM handled. Must not: hold any simulator logic.

By default it binds ``simulator.bind`` (127.0.0.1) on the drone's real ports (AT 5556/udp, navdata
5554/udp, video 5555/tcp, control 5559/tcp, or the ``drone.*_port`` values of the config file);
``--ports`` overrides them (0 picks a free port). With ``--scenario``, it plays the scenario; with
``--exit-at-end`` as well, it stops when the scenario ends. With ``--camera SOURCE`` the front camera
shows a webcam, a video file or a folder of images (``sim.camera_source``) instead of the rendered
operator.

``--model tello`` runs the simulated Tello instead (``sim.tello_server``): it binds the command port
(8889/udp) and sends state and video to the commanding host's ports 8890 and 11111; ``--ports
COMMAND,STATE,VIDEO`` overrides the three.
"""

from __future__ import annotations

import argparse
import asyncio
import contextlib
import signal
from typing import Any

from gesture_daemon.config import Settings, load_settings
from gesture_daemon.logs import configure_logging, get_logger
from gesture_daemon.sim.camera_args import add_camera_arguments
from gesture_daemon.sim.camera_source import SharedCamera, camera_from_args
from gesture_daemon.sim.scenario import Scenario, load_scenario
from gesture_daemon.sim.simulator import SimPorts, Simulator
from gesture_daemon.sim.tello_server import TelloPorts, TelloSimulator


def register(sub: Any) -> None:
    p = sub.add_parser(
        "simulate",
        help="run a simulated AR.Drone 2.0 (AT, navdata, video, control ports) or, with --model tello, a Tello",
    )
    p.add_argument("--config", metavar="FILE", help="config file (its drone.*_port and simulator sections)")
    p.add_argument("--scenario", metavar="FILE", help="scenario YAML: gestures, lighting, faults over time")
    p.add_argument("--bind", metavar="ADDR", help="address to bind (default: simulator.bind, 127.0.0.1)")
    p.add_argument(
        "--ports",
        metavar="AT,NAVDATA,VIDEO[,CONTROL]",
        help="ports to bind (default: the drone's real ports 5556,5554,5555,5559; 0 = any free port)",
    )
    p.add_argument(
        "--model",
        choices=("ardrone2", "tello"),
        help="which drone to simulate (default: the config's drone.model, else ardrone2)",
    )
    p.add_argument("--exit-at-end", action="store_true", help="stop when the scenario ends")
    add_camera_arguments(p)
    p.set_defaults(func=run)


def _settings(args: argparse.Namespace) -> Settings:
    settings = load_settings(args.config) if args.config else Settings()
    if args.bind:
        sim = settings.simulator.model_copy(update={"bind": args.bind})
        settings = settings.model_copy(update={"simulator": sim})
    return settings


async def _main(
    settings: Settings,
    scenario: Scenario | None,
    ports: SimPorts | TelloPorts | None,
    exit_at_end: bool,
    camera: SharedCamera | None = None,
) -> int:
    log = get_logger("simulate")
    sim: Simulator
    if isinstance(ports, TelloPorts):
        sim = TelloSimulator(settings, scenario, ports, camera_factory=camera)
    else:
        sim = Simulator(settings, scenario, ports, camera_factory=camera)
    await sim.start()
    stop = asyncio.Event()
    loop = asyncio.get_running_loop()
    for sig in (signal.SIGINT, signal.SIGTERM):
        with contextlib.suppress(NotImplementedError, RuntimeError):
            loop.add_signal_handler(sig, stop.set)
    waiters: list[asyncio.Task[Any]] = [asyncio.create_task(stop.wait())]
    if scenario is not None and exit_at_end:
        waiters.append(asyncio.create_task(sim.run_scenario()))
    try:
        await asyncio.wait(waiters, return_when=asyncio.FIRST_COMPLETED)
    finally:
        for w in waiters:
            w.cancel()
        await sim.stop()
        log.info("simulate_exited", reason="signal" if stop.is_set() else "scenario_end")
    return 0


def run(args: argparse.Namespace) -> int:
    settings = _settings(args)
    scenario = load_scenario(args.scenario) if args.scenario else None
    model = args.model or settings.drone.model
    ports: SimPorts | TelloPorts | None
    if model == "tello":
        ports = TelloPorts.parse(args.ports) if args.ports else TelloPorts.from_settings(settings)
    else:
        ports = SimPorts.parse(args.ports) if args.ports else None
    camera = camera_from_args(args)
    configure_logging(
        settings.logging.level, settings.logging.format, queue_lines=settings.logging.queue_lines
    )  # only once the input is good
    try:
        return asyncio.run(_main(settings, scenario, ports, args.exit_at_end, camera))
    finally:
        if camera is not None:
            camera.close()
