"""ardrone."""
