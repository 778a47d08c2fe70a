"""Tests of gesture_daemon.link."""
