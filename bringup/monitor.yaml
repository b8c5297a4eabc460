# A monitoring host: read-only views of a robot elsewhere on the DDS domain.
#   conbe-launch bringup/monitor.yaml [--dds discovery.yaml]
description: the live state of the robot (conbe-monitor robot); more views join as they exist
components:
  - name: robot_view
    executable: conbe-monitor
    args: [robot]
    restart: on-failure
