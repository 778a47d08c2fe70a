"""The landmark backend: MediaPipe's pretrained palm detector and hand-landmark model on LiteRT.

Owns: fetching and checking the model files (``models``), running them (``runtime``), decoding the
palm detector (``palm``), the rotated hand regions and tracking geometry (``region``), the landmark
model on a region (``hand``), gestures and distance from the 21 points (``gestures``), the
small-hand search over the frame (``search``) and the recognizer that ties them (``recognizer``).
Must not: know about the drone or the cascades; it answers through ``vision.detection.Detection``.
"""
