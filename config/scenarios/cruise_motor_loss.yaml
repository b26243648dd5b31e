# Table I: front-right motor lost in cruise at 18 m/s at 10 s (config/sim/motor_lost_cruise.yaml), 50 m up, heading north.
name: cruise_motor_loss
description: front-right motor lost in cruise at 18 m/s
sim: config/sim/motor_lost_cruise.yaml
duration_s: 30.0
mission:
  acceptance_radius_m: 1.0
  cruise_acceptance_radius_m: 20.0
  waypoints:
    - action: cruise
      position_ned_m: [250.0, 0.0, -50.0]
    - action: cruise
      position_ned_m: [480.0, 0.0, -50.0]
criteria:
  max_attitude_error_deg: 15.0
  max_altitude_loss_m: 5.0
  max_cross_track_m: 5.0
  max_final_position_error_m: 5.0
  max_recovery_time_s: 15.0
