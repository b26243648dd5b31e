# Table I: elevator locked at 6 deg (trailing edge down) in cruise at 10 s (config/sim/elevator_locked_cruise.yaml), 50 m up, heading north.
name: cruise_elevator_lock
description: elevator locked at 6 deg (trailing edge down) in cruise
sim: config/sim/elevator_locked_cruise.yaml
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
