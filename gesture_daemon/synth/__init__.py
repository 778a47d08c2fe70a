"""Synthetic operator images for training and for the simulator's video.

Owns: the camera model (``camera``), the capsule hand and its poses (``hand``), rooms and lighting
(``scene``), the renderer and its ground truth (``render``), the live operator camera (``live``), the
OpenCV training lists and the dataset writer (``dataset``) and contact sheets (``preview``).
Must not: depend on the daemon, open sockets, or read clocks.
"""
