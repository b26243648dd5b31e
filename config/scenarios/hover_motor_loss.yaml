# Table I: a motor is lost in hover. The front-right motor stops at 5 s
# (config/sim/motor_lost_hover.yaml). Its diagonal partner (rear-left) and the other two
# rotors must carry the vehicle; the yaw torque of the unbalanced spin is cancelled by
# tilting the remaining rotors (the redundancy the allocation paper exploits).
name: hover_motor_loss
description: front-right motor lost in hover, then a 6 m leg
sim: config/sim/motor_lost_hover.yaml
duration_s: 30.0
mission:
  acceptance_radius_m: 1.0
  cruise_acceptance_radius_m: 20.0
  waypoints:
    - action: hover
      position_ned_m: [0.0, 0.0, -10.0]
      hold_s: 22.0
    - action: hover
      position_ned_m: [6.0, 0.0, -10.0]
      hold_s: 60.0
criteria:                            # measured (seed 42): 7-8 deg, 0.1 m, 0.7 m, 0.2 m, 1.3 s
  max_attitude_error_deg: 25.0       # other sensor seeds: up to 19.5 deg on the leg
  max_altitude_loss_m: 1.0
  max_cross_track_m: 2.0
  max_final_position_error_m: 1.0
  recovery_window_end_s: 22.0        # the failure at 5 s, the next leg at 22 s
  max_recovery_time_s: 13.0          # the most the window can show; other seeds 2-13 s
