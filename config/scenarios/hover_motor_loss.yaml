# Table I: a motor is lost in hover. The front-right motor stops at 5 s
# (config/sim/motor_lost_hover.yaml). Its diagonal partner (rear-left) and the other two
# rotors must carry the vehicle; the yaw torque of the unbalanced spin is cancelled by
# tilting the remaining rotors (the redundancy the allocation paper exploits).
name: hover_motor_loss
description: front-right motor lost in hover, then a 6 m leg
sim: config/sim/motor_lost_hover.yaml
duration_s: 20.0
mission:
  acceptance_radius_m: 1.0
  cruise_acceptance_radius_m: 20.0
  waypoints:
    - action: hover
      position_ned_m: [0.0, 0.0, -10.0]
      hold_s: 9.0
    - action: hover
      position_ned_m: [6.0, 0.0, -10.0]
      hold_s: 60.0
criteria:
  max_attitude_error_deg: 30.0
  max_altitude_loss_m: 3.0
  max_cross_track_m: 3.0
  max_final_position_error_m: 1.5
  max_recovery_time_s: 12.0
