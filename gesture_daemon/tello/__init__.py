"""The DJI / Ryze Tello SDK (1.3, 2.0, 3.0) as sans-IO code: bytes and time in, bytes and events out.

Owns:

- ``commands``: the ASCII command texts (``command``, ``takeoff``, ``land``, ``emergency``, ``stop``,
  ``streamon``/``streamoff``, ``rc a b c d``, ``speed x``, reads such as ``battery?``), each with the
  reply it expects and how long to wait for it.
- ``replies``: ``classify_reply`` (``ok``/``OK``, ``error …``, ``out of range``, ``unknown command``,
  values, the 0xCC binary packet) and ``ReplyMatcher``, one outstanding command at a time.
- ``state``: the ``key:value;`` state lines of port 8890 (``parse_state``, ``encode_state``).
- ``video``: ``VideoReassembler``, 1460-byte datagrams of port 11111 into H.264 access units.
- ``errors``: the typed errors (``TelloProtocolError`` family for drone garbage,
  ``TelloCommandValueError`` for our bugs).

Must not: open sockets, read clocks, import asyncio, or decide what to fly. ``link/`` wraps these cores
in transports; ``sim/`` reuses them on the drone side.
"""
