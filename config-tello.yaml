# gesture-daemon for a DJI/Ryze Tello (or Tello EDU): the one line that differs from the defaults.
# drone.model: tello brings the Tello's address (192.168.10.1), ports (command 8889 on the drone,
# state 8890 and video 11111 on this host) and camera (960x720, 82.6 degrees) as defaults; every
# other setting is the default of config.yaml (`gesture-daemon check-config config-tello.yaml`
# prints them all).
drone:
  model: tello
