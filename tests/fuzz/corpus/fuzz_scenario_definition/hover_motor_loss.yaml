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
criteria:                            # pass bounds; measured values in docs/SCENARIOS.md
  max_attitude_error_deg: 20.0
  max_altitude_loss_m: 1.0
  max_cross_track_m: 2.0
  max_final_position_error_m: 1.0
  recovery_window_end_s: 22.0        # the failure at 5 s, the next leg at 22 s
  max_recovery_time_s: 3.0           # issue 12's goal; measured 0.78-0.88 s over five seeds, identified 1.0 s
  command_quality:                   # issue 12: no more motion after the failure than 3x before it;
    rotors: {max_tv_ratio: 3.0}      # the surfaces, held in still air (0 rad/s before), by their
    tilts: {max_tv_ratio: 3.0}       # own motion: 0.03 rad/s measured, 18 rad/s when they beat
    surfaces: {max_post_recovery_tv_per_s: 0.1}
