# gesture-daemon for a DJI/Ryze Tello (or Tello EDU): the lines that differ from the defaults.
# drone.model: tello brings the Tello's address (192.168.10.1), ports (command 8889 on the drone,
# state 8890 and video 11111 on this host), camera (960x720, 82.6 degrees) and failsafe timings as
# defaults; every other setting is the default of config.yaml (`gesture-daemon check-config
# config-tello.yaml` prints them all).
drone:
  model: tello

# The Tello sends its state 10 times a second: hover after 10 silent lines (the link also enters SDK
# mode and the video stream again), land after 50. These are the tello defaults, written out here.
watchdog:
  navdata_hover_s: 1.0
  navdata_land_s: 5.0
