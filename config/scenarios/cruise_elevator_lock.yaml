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
criteria:                            # pass bounds; measured values in docs/SCENARIOS.md
  max_attitude_error_deg: 15.0       # the pitch transient while the rotors take over the
                                     # elevator's trim: five sensor seeds 2.1-2.3 deg known,
                                     # 8.2-9.1 identified (30 before the slewed pitch setpoint)
  max_altitude_loss_m: 3.0
  max_cross_track_m: 10.0           # other sensor seeds: up to 8.3 m
  max_final_position_error_m: 3.0
  # How long the actuator commands take to converge is measured (summary.json
  # recovery_time_s), not a pass bound: it is what the allocator makes of the failure.
  command_quality:                   # issue 12: the rotors that carry the elevator's trim move
    rotors: {max_tv_ratio: 3.0}      # at most 3x as much after it as before: five seeds 2.5-2.8
                                     # known, 2.1-2.4 identified (4.2-4.6 with the raw pitot's
                                     # dynamic pressure, before the airspeed filter)
