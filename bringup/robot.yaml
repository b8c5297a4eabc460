# The robot: the two cameras and the real Dynamixel bus (port:=/dev/ttyUSB0).
#   conbe-launch bringup/robot.yaml port:=/dev/ttyUSB0 [servos:=x]
# servos:=x drives an X-series chain on Protocol 2.0 (config/hw_dynamixel_x.yaml; issue 16) in place
# of the thesis's DX-117/RX-64 on Protocol 1.0 (config/hw_dynamixel.yaml).
#   ... secure:=true: DDS Security, each component in its enclave (docs/security.md; the robot's
#   keystore from $ROS_SECURITY_KEYSTORE, else one made for the run)
# All start together but the cameras, which start once every other component is set up; the
# hardware stops last but the recorder, so the arm is left safe (torque off, or parked). Every
# component restarts on failure (hw_dynamixel up to 3 times, the others 5; backoff 0.5 s, doubled,
# the cameras 1 s) but the stall detector, whose failure stops the robot; see docs/architecture.md for what each restart means.
description: camera (head, hand) -> dopamine -> motivation -> cognition -> emotion -> behavior -> motion -> hw_dynamixel; eyes on the LCDs
ready: notify
start: parallel
stop_timeout_s: 8
arguments:
  record: false                  # record:=true starts conbe-record first (docs/recording.md)
  servos:                        # which chain: ${servos} is its config file's suffix
    default: thesis              # DX-117/RX-64, Protocol 1.0: hw_dynamixel.yaml
    choices: {thesis: "", x: _x} # x: the X series, Protocol 2.0: hw_dynamixel_x.yaml
components:
  # Every topic to MCAP (conbe_YYYYmmdd_HHMMSS.mcap in the working folder; record.output:=FILE,
  # record.topics:='[features/*, emotion]', record.compression:=lz4). First, so it hears every topic
  # from the first frame, and stopped last.
  - name: record
    executable: conbe-record
    args: [--enclave, monitor]   # secure:=true: read-only (bringup/security/enclaves.yaml)
    if: record
    restart: never               # a restarted recorder would start a new file over the old one
    overrides: ["launch_file:=${config_dir}/robot.yaml"]
  - name: hw_dynamixel
    executable: conbe-hw-dynamixel
    params: config/hw_dynamixel${servos}.yaml
    restart: on-failure
    max_restarts: 3
  - name: eyes
    executable: conbe-eyes
    params: config/eyes.yaml
    overrides: ["display:=true"]   # one window per LCD (windows: in eyes.yaml)
    restart: on-failure
  - name: motion
    executable: conbe-motion
    params: config/motion.yaml
    restart: on-failure
  - name: behavior
    executable: conbe-behavior
    params: config/behavior.yaml
    restart: on-failure
  - name: emotion
    executable: conbe-emotion
    params: config/emotion.yaml
    restart: on-failure
  - name: cognition
    executable: conbe-cognition
    params: config/cognition.yaml
    ready_timeout_s: 60
    restart: on-failure
  - name: motivation
    executable: conbe-motivation
    params: config/motivation.yaml
    restart: on-failure
  - name: dopamine
    executable: conbe-dopamine
    params: config/dopamine.yaml
    restart: on-failure
  - name: stall_detector
    executable: conbe-stall-detector
    restart: never
    # Set up before the cameras start, so it sees the first frames. When frames keep entering but none reaches
    # behavior for stall_after_s, or motion publishes nothing for that long, it logs one line naming
    # the last stage each frame reached and exits 1: the launch stops the robot in order (the
    # hardware last: torque off, or hold, as hw_dynamixel.yaml says) instead of acting on a stuck
    # chain. Never restarted: its failure is the run's.
    overrides: ["stall_after_s:=10"]
  - name: camera_head
    executable: conbe-camera
    params: config/camera.yaml
    overrides: ["camera:=head", "device:=0"]
    after: all                   # no frame before its consumers are set up
    restart: on-failure
    backoff_s: 1.0
  - name: camera_hand
    executable: conbe-camera
    params: config/camera.yaml
    overrides: ["camera:=hand", "device:=1"]
    after: all
    restart: on-failure
    backoff_s: 1.0
  - name: bridge
    executable: conbe-bridge      # ws://ROBOT:8765 (Foxglove), http://ROBOT:8765/ (dashboard); read-only
    args: [--enclave, monitor]   # secure:=true: read-only (bringup/security/enclaves.yaml)
    params: config/bridge.yaml
    restart: on-failure
