# The demonstration flight that `make run` plays on the built-in simulator.
# The simulated operator stands 1.7 m in front of the drone, in a well-lit room with a plain wall,
# and shows the paper's gestures; a navdata blackout is thrown in to show the watchdog.
start_on: start
operator_distance_m: 1.7
lighting: well
background: clear
end: 46
steps:
  - {at: 0, gesture: none}
  - {at: 2, gesture: palm, hold: 1.8}          # palm held 1 s on the ground: take off
  - {at: 10, gesture: go, hold: 2.0}           # go (left hand pointing left): fly left
  - {at: 13.5, gesture: little_finger, hold: 2.0}  # little finger: fly right
  - {at: 16, gesture: none, operator_distance_m: 2.0}  # the operator steps back
  - {at: 17, gesture: v_shape, hold: 3.0}      # V: keep the stand-off distance (forward: the operator is far)
  - {at: 21, gesture: none, operator_distance_m: 0.8}  # the operator steps towards the drone
  - {at: 22, gesture: v_shape, hold: 2.5}      # V again: back off to the stand-off distance
  - {at: 26, gesture: palm, hold: 3.2}         # palm: hover; held 2 s: picture after the LED countdown
  - {at: 36, gesture: fist, hold: 1.8}         # fist held 1 s: land
faults:
  - {at: 31, fault: navdata_blackout, duration: 1.5}   # the watchdog hovers, then clears
