# A flight through bad conditions: a dim cluttered room, lossy links, wind, a video stall,
# a battery sag and finally a drone reboot. Every fault type is listed in gesture_daemon/sim/faults.py.
start_on: connect
operator_distance_m: 1.8
lighting: dim
background: cluttered
end: 60
steps:
  - {at: 2, gesture: palm, hold: 2.0}          # take off
  - {at: 14, gesture: go, hold: 1.0}
  - {at: 20, gesture: other, hold: 2.0}        # a hand shape that is none of the five
  - {at: 26, gesture: v_shape, hold: 2.0, operator_distance_m: 2.5}  # the operator steps back
  - {at: 34, gesture: none, lighting: well}
  - {at: 50, gesture: fist, hold: 2.0}         # land
faults:
  - {at: 10, fault: navdata_loss, percent: 20, duration: 5}
  - {at: 12, fault: latency, channel: at, latency_ms: 80, jitter_ms: 40, duration: 6}
  - {at: 16, fault: wind, speed_m_s: 1.5, direction_deg: 90, duration: 4}
  - {at: 22, fault: video_stall, duration: 1.5}
  - {at: 28, fault: video_corrupt, percent: 30, mode: payload, duration: 2}
  - {at: 31, fault: navdata_blackout, duration: 0.8}
  - {at: 36, fault: tcp_drop, channel: video}
  - {at: 40, fault: battery, level_pct: 18}
  - {at: 44, fault: at_loss, percent: 50, duration: 2}
  - {at: 55, fault: reboot, duration: 2}
