# The embedded default: the whole robot on a replayed dataset, with the simulated Dynamixel bus.
#   conbe-launch bringup/sim.yaml dataset:=build/datasets/condition1 [replay.mode:=lockstep] [servos:=x]
#   (a bare mode:= would go to emotion and behavior too, whose mode is markov | direct)
# servos:=x simulates today's X series on Protocol 2.0 (config/dxl_sim_x.yaml, hw_dynamixel_x.yaml;
# issue 16) in place of the thesis's DX-117/RX-64 on Protocol 1.0.
#   ... secure:=true: DDS Security, each component in its enclave (docs/security.md; the robot's
#   keystore from $ROS_SECURITY_KEYSTORE, else one made for the run)
# Started together (hw_dynamixel once the simulator's pty is there), replay once all the others
# are set up, so that no frame is published before its consumers exist; stopped in reverse order
# (replay first, the hardware and its bus last).
# Every component restarts on failure (up to 5 times): a crash of one does not stop the robot (a
# restarted replay continues the stream's time from ${run_dir}/replay_position.yaml). A
# SIGKILLed hw_dynamixel leaves the servos' torque on until it is back (nothing in software can do
# otherwise); see docs/architecture.md for what each restart means.
description: replay (both cameras) -> dopamine -> motivation -> cognition -> emotion -> behavior -> motion -> hw_dynamixel on conbe-dxl-sim; eyes headless; conbe-bridge on port 8765
ready: notify
start: parallel
stop_timeout_s: 8
arguments:
  record: false                  # record:=true starts conbe-record first (docs/recording.md)
  servos:                        # which chain: ${servos} is its config files' suffix
    default: thesis              # DX-117/RX-64, Protocol 1.0: dxl_sim.yaml, hw_dynamixel.yaml
    choices: {thesis: "", x: _x} # x: the X series, Protocol 2.0: dxl_sim_x.yaml, hw_dynamixel_x.yaml
components:
  # Every topic to MCAP (conbe_YYYYmmdd_HHMMSS.mcap in the working folder; record.output:=FILE,
  # record.topics:='[features/*, emotion]', record.compression:=lz4). First, so it hears every topic
  # from the first frame (replay starts after it), and stopped last.
  - name: record
    executable: conbe-record
    args: [--enclave, monitor]   # secure:=true: read-only (bringup/security/enclaves.yaml)
    if: record
    restart: never               # a restarted recorder would start a new file over the old one
    overrides: ["launch_file:=${config_dir}/sim.yaml"]
  - name: dxl_sim
    executable: conbe-dxl-sim
    interface: none              # the simulated bus: a serial device, not on DDS
    restart: on-failure          # a crashed or SIGKILLed component comes back (backoff 0.5 s, doubled)
    args: [--config, "${config_dir}/config/dxl_sim${servos}.yaml", --link, "${run_dir}/dxl",
           --dump, "${run_dir}/dxl_registers.json"]
    ready: started
    wait_for_file: "${run_dir}/dxl"
  - name: hw_dynamixel
    executable: conbe-hw-dynamixel
    restart: on-failure          # a crashed or SIGKILLed component comes back (backoff 0.5 s, doubled)
    params: config/hw_dynamixel${servos}.yaml
    overrides: ["port:=${run_dir}/dxl"]
    after: [dxl_sim]             # its serial device
  - name: eyes
    executable: conbe-eyes
    restart: on-failure          # a crashed or SIGKILLed component comes back (backoff 0.5 s, doubled)
    params: config/eyes.yaml
    overrides: ["display:=false"]   # headless: eyes/image only
  - name: motion
    executable: conbe-motion
    restart: on-failure          # a crashed or SIGKILLed component comes back (backoff 0.5 s, doubled)
    params: config/motion.yaml
  - name: behavior
    executable: conbe-behavior
    restart: on-failure          # a crashed or SIGKILLed component comes back (backoff 0.5 s, doubled)
    params: config/behavior.yaml
  - name: emotion
    executable: conbe-emotion
    restart: on-failure          # a crashed or SIGKILLed component comes back (backoff 0.5 s, doubled)
    params: config/emotion.yaml
  - name: cognition
    executable: conbe-cognition
    restart: on-failure          # a crashed or SIGKILLed component comes back (backoff 0.5 s, doubled)
    params: config/cognition.yaml
    ready_timeout_s: 60            # trains its two maps at start-up
  - name: motivation
    executable: conbe-motivation
    restart: on-failure          # a crashed or SIGKILLed component comes back (backoff 0.5 s, doubled)
    params: config/motivation.yaml
  - name: dopamine
    executable: conbe-dopamine
    restart: on-failure          # a crashed or SIGKILLed component comes back (backoff 0.5 s, doubled)
    params: config/dopamine.yaml
  - name: stall_detector
    executable: conbe-stall-detector
    restart: never
    # No restart: a run whose frames stop reaching the end of the chain (behavior) for stall_after_s,
    # or whose motion stops publishing, fails at once with one line naming the last stage each
    # frame reached (docs/architecture.md), instead of hanging.
    overrides: ["stall_after_s:=10"]
  - name: bridge
    executable: conbe-bridge      # ws://HOST:8765 (Foxglove), http://HOST:8765/ (dashboard); bridge.bind_port:=0 for any free port
    args: [--enclave, monitor]   # secure:=true: read-only (bringup/security/enclaves.yaml)
    restart: on-failure
    params: config/bridge.yaml
    overrides: ["port_file:=${run_dir}/bridge_port"]
  - name: replay
    executable: conbe-replay
    restart: on-failure          # continues the stream's time from its state file (no stamp goes back)
    params: config/replay.yaml
    after: all                     # once every other component is set up
    # Wait until the whole chain is connected before the first frame (graph_file: every topic one
    # component of this file publishes and another subscribes, from their declared topics, which
    # conbe-launch writes to ${run_dir}/graph.json); keep the stream position.
    # The run is done once motion has applied the last frame (motion/applied: the chain's last
    # stage, one message per frame); in lockstep no frame runs ahead of motion either (at
    # motivation, the launcher would stop cognition and emotion before the last frames' states, and
    # a lockstep motion fell behind the window and lost inputs).
    # image/<camera> as conbe-camera's publish_image, 10 of 30 fps: the dashboard's and Foxglove's camera views.
    overrides: ["graph_file:=${run_dir}/graph.json", "terminal_topics:=[motion/applied]",
                "state_file:=${run_dir}/replay_position.yaml", "publish_image:=true", "image_every:=3"]
    on_exit: shutdown              # the end of the dataset ends the run
