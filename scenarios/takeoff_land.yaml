# The operator shows palm (take off), goes left and right, asks for the stand-off distance,
# then shows fist (land). Times are seconds after the scenario clock starts.
start_on: connect          # the clock starts with the first AT or navdata datagram
operator_distance_m: 2.0   # the drone starts 2 m in front of the operator, facing them
lighting: well
background: clear
end: 40
steps:
  - {at: 0, gesture: none}
  - {at: 3, gesture: palm, hold: 2.0}          # take off (held past its 1 s hold)
  - {at: 12, gesture: go, hold: 1.5}           # left
  - {at: 16, gesture: little_finger, hold: 1.5} # right
  - {at: 20, gesture: v_shape, hold: 3.0}      # hold the stand-off distance
  - {at: 26, gesture: palm, hold: 1.0}         # hover
  - {at: 30, gesture: fist, hold: 2.0}         # land
