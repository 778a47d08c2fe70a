"""The simulated Parrot AR.Drone 2.0: a drone on real sockets for tests, demos and development.

Owns: everything a ground station can observe of an AR.Drone 2.0 over WiFi, reproduced from the SDK
2.0 facts in ``docs/`` and ``shared/reference/ardrone-protocol.md``: AT commands on UDP 5556,
navdata on UDP 5554 (trigger, bootstrap, demo 15 Hz / full 200 Hz), PaVE-framed H.264 video on TCP
5555 (one client), the configuration dump on TCP 5559, a flight model, scenarios and faults. Must
not: share state with the daemon except over the wire; it reuses ``ardrone/`` for the bytes and
``synth/`` for the picture, nothing else.

Modules:

- ``flight_model``: phases and physics, sans-IO (``FlightModel.step(dt, inputs)``).
- ``drone``: the firmware: AT interpretation, watchdogs, state bits, navdata packets, event log; sans-IO.
- ``drone_config``: configuration keys, categories, multiconfig rule, CTRL 4/6 dumps; sans-IO.
- ``faults``: fault models and the active-fault bookkeeping; sans-IO.
- ``scenario``: scenario files (YAML, pydantic) and the scenario clock; sans-IO.
- ``video_encoder``: libx264 via PyAV set up like the drone's live stream.
- ``at_server``, ``navdata_server``, ``video_server``, ``control_server``: thin asyncio endpoints.
- ``simulator``: ``Simulator`` and ``SimPorts``, tying it all together.

Event names (structlog, component ``sim``; also in ``Simulator.events``): ``sim_started``,
``sim_stopped``, ``sim_command``, ``sim_command_refused``, ``sim_at_malformed``,
``sim_at_old_sequence``, ``sim_at_sequence_reset``, ``sim_config_set``, ``sim_config_ignored``,
``sim_config_ids_switched``, ``sim_config_ack_cleared``, ``sim_config_dump_queued``,
``sim_config_dump_sent``, ``sim_navdata_client``, ``sim_navdata_bootstrap_left``,
``sim_navdata_stopped``, ``sim_phase_changed``, ``sim_com_lost``, ``sim_com_restored``,
``sim_battery_low``, ``sim_battery_ok``, ``sim_fault_started``, ``sim_fault_ended``,
``sim_rebooted``, ``sim_video_client_connected``, ``sim_video_client_refused``,
``sim_video_client_dropped``, ``sim_video_client_disconnected``, ``sim_video_mode_changed``,
``sim_control_client_connected``, ``sim_control_client_refused``, ``sim_control_client_disconnected``,
``sim_scene_changed``, ``sim_operator_moved``, ``sim_scenario_started``, ``sim_scenario_ended``,
``sim_tick_failed``.
"""

from gesture_daemon.sim.faults import Fault
from gesture_daemon.sim.scenario import Scenario, load_scenario, parse_scenario
from gesture_daemon.sim.simulator import SimPorts, Simulator

__all__ = ["Fault", "Scenario", "SimPorts", "Simulator", "load_scenario", "parse_scenario"]
