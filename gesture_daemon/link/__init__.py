"""The asyncio transports around ``ardrone/``: everything that touches the drone's sockets.

Owns: ``command_loop`` (the fixed-rate AT sender on UDP 5556, one sequence counter for the whole
process), ``navdata_link`` (UDP 5554: trigger, bootstrap, re-trigger, re-bootstrap, COMWDG, the
address/checksum/sequence filters), ``video_link`` (TCP 5555 with reconnect and a fresh PaVE parser
per connection) and ``h264`` (PyAV decoding into BGR frames, safe to run in a worker thread).
Must not: decide what to fly (``control/`` does) or parse bytes itself (``ardrone/`` does).
"""
