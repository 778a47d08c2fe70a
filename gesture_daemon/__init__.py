"""gesture-daemon: fly a Parrot AR.Drone 2.0 by hand gestures seen through its front camera."""

__version__ = "0.1.0"
