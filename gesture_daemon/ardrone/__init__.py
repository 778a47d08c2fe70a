"""The AR.Drone 2.0 wire protocol as sans-IO code: bytes and time in, bytes and events out.

Owns:

- ``at``: AT command constructors (REF, PCMD, PCMD_MAG, FTRIM, CALIB, CONFIG, CONFIG_IDS, COMWDG, CTRL,
  LED, ANIM) in SDK 2.0 format, float-as-int, sequence numbering and 1024-byte datagram packing
  (``AtEncoder``), and ``parse_datagram`` for the simulator.
- ``navdata``: packet decoding and encoding (header, state bits, options, checksum), typed options
  (demo, time, raw_measures, phys_measures, altitude, wifi), ``iter_navdata_stream`` for recorded files,
  and ``NavdataSequence`` (drop old numbers, reset on the com watchdog).
- ``pave``: PaVE video framing (``PaveParser`` reassembly and resync, ``encode_pave``).
- ``config_session``: ``ConfigSession``, the CONFIG → ACK → CTRL 5,0 → ACK cleared state machine.
- ``errors``: the typed errors (``ProtocolError`` family for drone garbage, ``CommandValueError`` for
  our bugs).

Must not: open sockets, read clocks, import asyncio, or decide what to fly. ``link/`` wraps these
cores in transports; ``sim/`` reuses them on the drone side.
"""
