# Joint limits of Conbe-I, shared by conbe-motion (never commands outside them) and conbe-hw-dynamixel
# (clamps every target to them). One list; each entry:
#   name                joint name, as in JointTargets / JointState
#   min_rad, max_rad    allowed range, rad, in the kinematic convention of docs/motion.md (0 = the arm
#                       stretched forward, horizontal; positive pitch lifts); the servo offset and
#                       direction that map this to servo ticks belong to the hardware's own config
#   max_velocity_rad_s  the fastest conbe-motion ever moves this joint, rad/s (> 0)
#   home_rad            the rest posture (start, before the first behavior, and look-around)
#
# Sources: thesis §3.1.1 (7-DOF arm, DX-117: 300 deg running range = +-2.618 rad, 85 rpm = 8.9 rad/s
# no load), §3.1.2 (head: RX-64 yaw, 0.162 s/60 deg = 6.5 rad/s; DX-117 pitch). Every range below is
# well inside +-2.618 rad and every speed well below the servos' no-load speeds; the ranges are our
# choice (the thesis gives none), see docs/motion.md.
joints:
  # shoulder (Joint 1 yaw about z, Joint 2 pitch), eqs. 3-1, 3-2
  - {name: arm_joint1, min_rad: -1.57, max_rad: 1.57, max_velocity_rad_s: 1.0, home_rad: 0.0}
  - {name: arm_joint2, min_rad: -1.57, max_rad: 1.20, max_velocity_rad_s: 1.0, home_rad: -1.0}
  # elbow (Joint 3 roll of the upper arm, Joint 4 pitch), eqs. 3-3, 3-4
  - {name: arm_joint3, min_rad: -1.57, max_rad: 1.57, max_velocity_rad_s: 1.0, home_rad: 0.0}
  - {name: arm_joint4, min_rad: -0.30, max_rad: 2.20, max_velocity_rad_s: 1.0, home_rad: 1.3}
  # wrist (Joint 5 roll of the forearm, Joint 6 pitch), eqs. 3-5, 3-6, 3-9, 3-10
  - {name: arm_joint5, min_rad: -1.70, max_rad: 1.70, max_velocity_rad_s: 1.5, home_rad: 0.0}
  - {name: arm_joint6, min_rad: -1.20, max_rad: 1.20, max_velocity_rad_s: 1.5, home_rad: -0.3}
  # hand (Joint 7): the three fingers, 0 = open, max = closed on a ball
  - {name: arm_joint7, min_rad: 0.0, max_rad: 1.00, max_velocity_rad_s: 1.5, home_rad: 0.0}
  # head (§3.1.2): RX-64 yaw (positive turns left), DX-117 pitch (positive looks up)
  - {name: head_yaw, min_rad: -1.40, max_rad: 1.40, max_velocity_rad_s: 2.0, home_rad: 0.0}
  - {name: head_pitch, min_rad: -0.50, max_rad: 0.60, max_velocity_rad_s: 1.5, home_rad: 0.0}
