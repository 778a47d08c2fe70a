"""Tests of the ardrone package."""
