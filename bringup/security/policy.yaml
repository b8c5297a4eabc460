# Who may publish and subscribe what on the robot's DDS domain: the one source of every enclave's
# permissions document (conbe-keystore enclave KEYSTORE NAME signs what this file grants NAME).
# Topics are DDS names ("rt/conbe/<topic>" for a component's topic, "rt/diagnostics" for
# /diagnostics, "ros_discovery_info"); '*' matches any characters, '/' included. Everything not
# granted is denied. Derived from each component's main.cpp (publisher<...>/subscribe<...>) and
# docs/architecture.md; a topic added there must be added here, or the secured robot refuses it.
#
# every_enclave: what the component runtime itself publishes for every component (node.cpp: the
# 1 Hz diagnostics, the latched parameters, the ROS graph).
every_enclave:
  publish: [rt/diagnostics, rt/conbe/parameters, ros_discovery_info]
  subscribe: [ros_discovery_info]

enclaves:
  camera:
    publish: ["rt/conbe/features/*", "rt/conbe/image/*"]
  replay:             # stands in for the cameras; in lockstep it waits on the chain's last topic
    publish: ["rt/conbe/features/*", "rt/conbe/image/*"]
    subscribe: ["rt/conbe/*"]
  dopamine:
    publish: [rt/conbe/dopamine]
    subscribe: ["rt/conbe/features/*"]
  motivation:
    publish: [rt/conbe/motivation]
    subscribe: [rt/conbe/dopamine]
  cognition:
    publish: [rt/conbe/factors, rt/conbe/behavior/map, rt/conbe/emotion/map]
    subscribe: [rt/conbe/motivation, "rt/conbe/features/*"]
  emotion:
    publish: [rt/conbe/emotion, rt/conbe/emotion/matrix]
    subscribe: [rt/conbe/factors]
  behavior:
    publish: [rt/conbe/behavior, rt/conbe/behavior/matrix]
    subscribe: [rt/conbe/emotion, rt/conbe/factors]
  motion:             # alone commands the servos
    publish: ["rt/conbe/joint_targets/*", rt/conbe/motion/applied]
    subscribe: [rt/conbe/behavior, rt/conbe/emotion, "rt/conbe/features/*"]
  hw_dynamixel:       # alone reports the servos
    publish: [rt/conbe/joint_states, rt/conbe/servo_states]
    subscribe: ["rt/conbe/joint_targets/*"]
  eyes:
    publish: [rt/conbe/eyes/image]
    subscribe: [rt/conbe/emotion, rt/conbe/behavior, rt/conbe/features/head]
  stall_detector:
    subscribe: ["rt/conbe/*"]
  report:
    subscribe: ["rt/conbe/*"]
  monitor:            # conbe-monitor, conbe-bridge, conbe-record: read everything, command nothing
    subscribe: ["*"]
