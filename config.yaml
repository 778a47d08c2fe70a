# gesture-daemon configuration. Every key is optional; shown here with its default.
# Check a file with: gesture-daemon check-config FILE

# The drone link.
drone:
  # Which drone flies: `ardrone2` (Parrot AR.Drone 2.0) or `tello` (DJI/Ryze Tello, SDK 1.3 to 3.0). `tello` changes the defaults of `host` (192.168.10.1), the ports (8889/8890/11111), `vision.camera` (960x720, 82.6°) and the state-loss failsafe (`watchdog.navdata_hover_s` 1.0 s, `watchdog.navdata_land_s` 5.0 s: 10 and 50 state lines). Default: ardrone2.
  model: ardrone2
  # Drone IP address, or `sim` to start the built-in simulator on loopback. Default: 192.168.1.1.
  host: 192.168.1.1
  # The drone's UDP port for commands (AR.Drone: AT commands, 5556; Tello: SDK commands, 8889). Formerly `at_port`, still read with a warning. Default: 5556.
  command_port: 5556
  # UDP port of the drone's state stream (AR.Drone: navdata on the drone, 5554; Tello: state lines on this host, 8890). Formerly `navdata_port`, still read with a warning. Default: 5554.
  state_port: 5554
  # Video port (AR.Drone: TCP PaVE/H.264 on the drone, 5555; Tello: UDP H.264 on this host, 11111). Default: 5555.
  video_port: 5555
  # TCP port for the configuration dump. Default: 5559.
  control_port: 5559
  # Rate of the AT command loop, in Hz (the SDK uses about 30). Default: 30.0.
  command_rate_hz: 30.0
  # Ask for demo navdata (15 Hz) rather than full navdata (200 Hz). Default: true.
  navdata_demo: true
  # Re-send the navdata trigger after this much silence, in seconds. Default: 1.0.
  navdata_retrigger_s: 1.0
  # Wait this long for a CONFIG acknowledgement before retrying, in seconds. Default: 0.5.
  config_ack_timeout_s: 0.5
  # Retries of one CONFIG before giving up. Default: 5.
  config_retries: 5
  # First video reconnect delay, in seconds (doubles up to the maximum). Default: 0.5.
  video_reconnect_initial_s: 0.5
  # Cap of the video reconnect delay, in seconds. Default: 8.0.
  video_reconnect_max_s: 8.0
  # A video stream silent this long is treated as dead and reconnected, in seconds. Default: 2.0.
  video_read_timeout_s: 2.0
  # Local UDP port navdata is received on (0 = any free port). Default: 0.
  navdata_local_port: 0
  # Live video codec to request (`video:video_codec`). Default: h264_360p.
  video_codec: h264_360p
  # Live video frame rate to request (`video:codec_fps`); fewer frames to decode and classify on a slow ground station. Default: 30.
  video_fps: 30
  # Multiconfig session id, 8 hex digits. Default: 4a1d0c3e.
  session_id: 4a1d0c3e
  # Multiconfig profile id, 8 hex digits. Default: 6a7e5f21.
  profile_id: 6a7e5f21
  # Multiconfig application id, 8 hex digits. Default: 9c0b1d7a.
  application_id: 9c0b1d7a
  # Maximum tilt sent as `control:euler_angle_max`, in radians. Default: 0.2094.
  euler_angle_max_rad: 0.2094
  # Maximum climb rate (`control:control_vz_max`), in mm/s. Default: 700.0.
  control_vz_max_mm_s: 700.0
  # Maximum yaw rate (`control:control_yaw`), in rad/s. Default: 1.745.
  control_yaw_rad_s: 1.745
  # Drone-side altitude limit (`control:altitude_max`), in mm. Default: 3000.
  altitude_max_mm: 3000
  # Fly with the outdoor limits (`control:outdoor`). Default: false.
  outdoor: false
  # Tello: when the daemon's core dies, its last-ditch landing (`command` + `land` for 2 s) ends with `emergency` (the motors stop and the drone falls). Default: false.
  tello_last_ditch_emergency: false

# The frame pipeline.
video:
  # Frames waiting for a classifier; the newest wins, older ones are dropped. Default: 2.
  frame_queue_size: 2
  # A frame older than this since arrival is never acted on, in seconds. Default: 0.3.
  max_frame_age_s: 0.3
  # When the decoder falls behind, drop buffered frames up to the newest I-frame. Default: true.
  skip_to_newest_idr: true

# The recognizer.
vision:
  # Recognizer backend: `landmarks` (MediaPipe hand models on LiteRT) or `cascades` (the paper's). Default: landmarks.
  backend: landmarks
  # Folder holding the cascade XML files. Default: cascades.
  cascades_dir: cascades
  # Cascade file per gesture, relative to `cascades_dir`. Default: see below.
  cascades:
    fist: fist.xml
    go: go.xml
    little_finger: little_finger.xml
    palm: palm.xml
    v_shape: v_shape.xml
  # Pyramid step between scanned scales. Default: 1.1.
  scale_factor: 1.1
  # Raw detections a box needs to count. Default: 3.
  min_neighbors: 3
  # Smallest hand box searched, in pixels. Default: 24.
  min_size_px: 24
  # Largest hand box searched, in pixels (0 = frame size). Default: 0.
  max_size_px: 0
  # Minimum recognizer score per gesture (used only with `verifier` off). Default: see below.
  score_thresholds:
    fist: 0.57
    go: 0.61
    little_finger: 0.61
    palm: 0.62
    v_shape: 0.6
  # Check every cascade window with the verifier network, which names the gesture. Default: true.
  verifier: true
  # The verifier network, relative to `cascades_dir`. Default: verifier.xml.
  verifier_file: verifier.xml
  # How much a window's gesture must beat `none` in the verifier (log-odds). Default: 3.5.
  verifier_margin: 3.5
  # True hand height over detected box height, per gesture (fitted on synthetic frames). Default: see below.
  hand_per_box:
    fist: 0.8946
    go: 0.701
    little_finger: 0.9858
    palm: 1.0217
    v_shape: 0.9703
  # Search around the last detection first, then the whole frame. Default: true.
  tracking: true
  # Tracking window margin on each side, in box sizes. Default: 0.75.
  track_margin: 0.75
  # Boxes at least this big are searched with `near_scale_factor` (0 = off), in px. Default: 64.
  near_box_px: 64
  # Pyramid step for boxes of at least `near_box_px`. Default: 1.15.
  near_scale_factor: 1.15
  # Stretch each grey frame's contrast first, so dim hands pass OpenCV's variance gate. Default: true.
  contrast_stretch: true
  # Frames a whole-frame sweep is spread over when nothing is tracked. Default: 3.
  search_slices: 3
  # cv2.setNumThreads for the process (0 = leave OpenCV's default). Default: 0.
  opencv_threads: 0
  # Classifier workers. Default: 2.
  workers: 2
  # Classifier workers as threads (OpenCV releases the GIL) or processes. Default: thread.
  worker_kind: thread
  # While no hand is tracked, give each frame to every free thread worker, each searching another view (two views per frame on two cores; off: one misread the demo flight's little finger as palm). Default: false.
  search_fan_out: false
  # Front camera model.
  camera:
    # Frame width, in pixels. Default: 640.
    width_px: 640
    # Frame height, in pixels. Default: 360.
    height_px: 360
    # Diagonal field of view of the front camera, in degrees. Default: 92.0.
    diagonal_fov_deg: 92.0
    # Height of the operator's hand (wrist to fingertip), in metres. Default: 0.19.
    hand_height_m: 0.19
  # The landmark backend.
  landmarks:
    # Folder of the model files (empty: `$GESTURE_DAEMON_MODELS`, else `~/.cache/gesture-daemon/models`). Default: ''.
    models_dir: ''
    # Palm detector variant. Default: full.
    palm_model: full
    # Hand landmark model variant for a hand just found (and for still images). Default: full.
    landmark_model: full
    # Hand landmark model variant while a hand is tracked from frame to frame (lite: half the time per frame, but it loses the simulator's little finger). Default: full.
    tracking_model: full
    # LiteRT threads per worker. Default: 1.
    threads: 1
    # Minimum palm detector score. Default: 0.5.
    palm_score: 0.5
    # Minimum hand presence for a newly found hand (landmark model). Default: 0.8.
    presence: 0.8
    # Drop a newly found hand that sits on a frontal face (OpenCV's stock face cascade, run only around a new find): a small face on its neck reads as an open hand. Default: true.
    face_veto: true
    # Minimum hand presence to keep tracking a hand into the next frame. Default: 0.5.
    track_presence: 0.5
    # Square search tiles while no hand is tracked, as fractions of the frame height (coarse to fine). Default: [0.6, 0.4].
    search_tiles: [0.6, 0.4]
    # The same for frames of 720 rows or more (the 720p stream: a far operator's hand is a smaller part of the picture). Default: [0.6, 0.4, 0.25].
    search_tiles_hd: [0.6, 0.4, 0.25]
    # Overlap of neighbouring search tiles. Default: 0.3.
    tile_overlap: 0.3
    # Hands examined per frame (the best gesture wins). Default: 2.
    max_hands: 2
    # Weakest finger's agreement with a gesture's pattern for it to count. Default: 0.6.
    min_gesture_score: 0.6
    # Finger bend at or below this: extended, in degrees. Default: 50.0.
    straight_deg: 50.0
    # Finger bend at or above this: curled, in degrees. Default: 110.0.
    curled_deg: 110.0
    # Thumb tip to little-finger base, in palm sizes: the thumb is out beyond it. Default: 1.2.
    thumb_reach: 1.2
    # Go: the index and the hand within this of horizontal, in degrees. Default: 45.0.
    go_max_tilt_deg: 45.0
    # Fist, palm, V, little finger: the hand (wrist to middle base) within this of up, in degrees. Default: 70.0.
    max_hand_tilt_deg: 70.0
    # Go: where the index points in the drone's unmirrored picture (as the renderer and `evaluate` draw it). Default: picture_left.
    go_points_to: picture_left
    # Who names the gesture: the finger rules, the shape classifier (with the rules' direction checks), or both agreeing. Default: both.
    decision: both
    # The shape classifier's probability for its shape to count. Default: 0.5.
    min_shape_probability: 0.5
    # Weights of the shape classifier (`gesture-daemon train-gestures`; empty: the one shipped with the package). Default: ''.
    shape_classifier: ''
    # The picture is mirrored (a selfie webcam); the drone's is not. Default: false.
    mirrored: false
    # Which of the operator's hands may show each gesture. Default: see below.
    hands:
      fist: any
      go: any
      little_finger: any
      palm: any
      v_shape: any

# Gestures to commands.
control:
  # A gesture counts when seen in K ... Default: 4.
  debounce_k: 4
  # ... of the last N classified frames. Default: 6.
  debounce_n: 6
  # A recognised gesture stays recognised while seen in this many of the last N. Default: 2.
  debounce_release_k: 2
  # Minimum recognizer score for a frame to count. Default: 0.0.
  min_score: 0.0
  # Closest plausible operator distance, in metres. Default: 0.2.
  min_distance_m: 0.2
  # Farthest plausible operator distance, in metres. Default: 4.0.
  max_distance_m: 4.0
  # After a discrete command (take off, land, picture), ignore it this long, in s. Default: 2.0.
  cooldown_s: 2.0
  # Hover this soon after a motion gesture is released or lost, in s. Default: 0.2.
  release_hover_s: 0.2
  # A held gesture may go unseen this long without ending its hold (a blink of the tracker; 0 = off), in s. Below `watchdog.operator_lost_s`; motion still hovers after `release_hover_s`. Default: 0.3.
  hold_gap_s: 0.3
  # PCMD magnitude for left/right/forward/back, fraction of the limits. Default: 0.15.
  motion_speed: 0.15
  # Distance the `standoff` command holds from the operator, in metres. Default: 1.2.
  standoff_distance_m: 1.2
  # Dead band around the stand-off distance, in metres. Default: 0.15.
  standoff_tolerance_m: 0.15
  # Take-off not started this long after the command: give up (land bit), in s. Default: 5.0.
  takeoff_timeout_s: 5.0
  # Yaw to keep the operator centred in the picture while flying (see `control.yaw_*`). Default: true.
  yaw_enabled: true
  # No yaw while the operator's bearing is within this, in degrees. Default: 6.0.
  yaw_dead_band_deg: 6.0
  # Yaw rate per degree of the operator's bearing, in (deg/s)/deg. Default: 2.0.
  yaw_gain_deg_s_per_deg: 2.0
  # Fastest yaw the centring asks for, in deg/s. Default: 40.0.
  yaw_rate_max_deg_s: 40.0
  # Fastest change of the centring's yaw rate, in deg/s per second. Default: 120.0.
  yaw_accel_max_deg_s2: 120.0
  # Time constant of the bearing's smoothing before the yaw law, in s. Default: 0.15.
  yaw_smoothing_s: 0.15
  # A bearing older than this is not steered on (the yaw stops), in s. Default: 0.3.
  yaw_bearing_max_age_s: 0.3
  # Left/right orbit: pitch per metre of distance error from the distance at the start, per m. Default: 1.0.
  orbit_gain_per_m: 1.0
  # Gesture meanings per flight phase (`landed`, `flying`); longer holds override shorter. Default: see below.
  mapping:
    flying:
      fist:
      - command: land
        hold_s: 1.0
      go:
      - command: left
        hold_s: 0.0
      little_finger:
      - command: right
        hold_s: 0.0
      palm:
      - command: hover
        hold_s: 0.0
      - command: picture
        hold_s: 2.0
      v_shape:
      - command: standoff
        hold_s: 0.0
    landed:
      palm:
      - command: takeoff
        hold_s: 1.0

# Failsafes.
watchdog:
  # Navdata (Tello: state lines) silent this long: hover, in seconds (Tello: 1.0). Default: 0.5.
  navdata_hover_s: 0.5
  # Navdata (Tello: state lines) silent this long: land, in seconds (Tello: 5.0). Default: 5.0.
  navdata_land_s: 5.0
  # No decodable video this long: hover, in seconds. Default: 1.0.
  video_hover_s: 1.0
  # No decodable video this long: land, in seconds. Default: 10.0.
  video_land_s: 10.0
  # Operator closer than this: back off to the stand-off distance, in metres. Default: 0.6.
  min_safe_distance_m: 0.6
  # Battery warning level, in percent. Default: 25.0.
  battery_warn_pct: 25.0
  # Battery landing level (latched), in percent. Default: 15.0.
  battery_land_pct: 15.0
  # Above this altitude: descend, in metres. Default: 2.5.
  ceiling_m: 2.5
  # No classifier result this long while flying: hover, in seconds. Default: 1.0.
  pipeline_stall_s: 1.0
  # No gesture seen this long: the operator is lost (the hold ends, motion needs a fresh gesture), in seconds. Motion itself stops sooner, `control.release_hover_s` after the last sighting. Default: 0.5.
  operator_lost_s: 0.5
  # Operator not seen this long while flying: turn slowly toward where they were last seen, in s. Default: 3.0.
  operator_search_s: 3.0
  # Search only for an operator last seen at least this far off the centre (leaving the picture), in degrees; one last seen in the middle has only dropped their hand. Default: 20.0.
  operator_search_edge_deg: 20.0
  # The search turn lasts at most this long (and at most one turn), in seconds. Default: 15.0.
  operator_search_max_s: 15.0
  # Yaw rate of the search turn, in deg/s. Default: 30.0.
  operator_search_rate_deg_s: 30.0
  # Operator not seen this long while flying: land (latched), in seconds. Default: 30.0.
  operator_lost_land_s: 30.0

# Signals.
shutdown:
  # Keep sending land this long waiting for `landed`, in seconds. Default: 15.0.
  land_timeout_s: 15.0

# Pictures.
pictures:
  # Folder for pictures (JPEG plus a JSON sidecar). Default: pictures.
  dir: pictures
  # LED countdown before a picture, in seconds. Default: 2.0.
  countdown_s: 2.0
  # JPEG quality of saved pictures. Default: 90.
  jpeg_quality: 90

# LED feedback.
leds:
  # Use the LEDs to confirm commands and signal failsafes. Default: true.
  enabled: true
  # LED animation confirming a command (8 = green). Default: 8.
  accept_anim: 8
  # LED animation for a failsafe (2 = blink red). Default: 2.
  failsafe_anim: 2
  # LED animation of the picture countdown (3 = orange). Default: 3.
  countdown_anim: 3
  # LED animation frequency, in Hz. Default: 4.0.
  freq_hz: 4.0
  # LED animation duration, in seconds. Default: 1.
  duration_s: 1

# Logs.
logging:
  # Lowest level logged. Default: info.
  level: info
  # `auto`: console on a terminal, JSON lines otherwise (journald). Default: auto.
  format: auto
  # Log lines waiting for the writer thread. When stdout (or the log file) stops taking lines, the flight goes on: past this many, lines are dropped and counted, and one `log_records_dropped` event says how many once the writer catches up. Default: 10000.
  queue_lines: 10000

# Simulator.
simulator:
  # Address the simulator binds to. Default: 127.0.0.1.
  bind: 127.0.0.1
  # PaVE header size the simulator sends. Default: 64.
  video_header_size: 64
  # Seed of the simulated scene. Default: 7.
  seed: 7

# Operator console.
console:
  # Serve the operator console (`run --console` turns it on). Default: false.
  enabled: false
  # Address and port the console listens on, `HOST:PORT`; any address but loopback needs the token. Default: 127.0.0.1:8080.
  bind: 127.0.0.1:8080
  # Token the console asks for when bound off loopback (empty = generate one at start and log it once). Default: ''.
  token: ''
  # Video streams served at once; more are refused (503). Default: 4.
  max_clients: 4
  # Highest frame rate of the console's video, in frames/s. Default: 15.0.
  max_fps: 15.0
  # JPEG quality of the console's video frames. Default: 70.
  jpeg_quality: 70

# Flight recorder.
record:
  # Folder for recorded flights, one sub-folder per flight (empty: no recording). A relative path is under the service's state directory when run by systemd. Default: null.
  dir: null
  # Cap on the whole folder, in megabytes: old flights are deleted, a full cap stops recording. Default: 2000.0.
  max_total_mb: 2000.0
  # Most flights kept; older ones are deleted at start. Default: 20.
  keep_flights: 20
  # Items waiting for the writer thread before the newest are dropped. Default: 600.
  queue_items: 600
