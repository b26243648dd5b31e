# Table I: the elevator locks at 6 deg (trailing edge down, a nose-down moment) in cruise
# at 18 m/s, 50 m up, heading north, at 10 s (config/sim/elevator_locked_cruise.yaml). The
# rotors, tilted back from 90 deg, must carry the pitch trim the elevator no longer can.
name: cruise_elevator_lock
description: elevator locked at 6 deg (trailing edge down) in cruise
sim: config/sim/elevator_locked_cruise.yaml
duration_s: 40.0
mission:
  acceptance_radius_m: 1.0
  cruise_acceptance_radius_m: 20.0
  waypoints:
    - action: cruise
      position_ned_m: [250.0, 0.0, -50.0]
    - action: cruise
      position_ned_m: [640.0, 0.0, -50.0]
criteria:                            # measured (seed 42): 15.9 deg, 0.0 m, 1.1 m, 0.4 m, 22 s
  max_attitude_error_deg: 25.0       # the pitch transient while the rotors take over the elevator's trim
  max_altitude_loss_m: 3.0
  max_cross_track_m: 8.0
  max_final_position_error_m: 3.0
  max_recovery_time_s: 26.0          # the most a 40 s run shows; other seeds 8-18 s
