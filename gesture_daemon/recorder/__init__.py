"""The flight recorder: one folder per flight with the video as received, every navdata packet, and
the daemon's events and decisions.

``layout`` names the files and reads them back (for ``replay``); ``writer`` writes one flight in a
thread; ``recorder`` is the daemon's task that feeds the writer from ``telemetry`` without ever
blocking the event loop; ``retention`` deletes old flights to keep the folder under its cap.
"""
