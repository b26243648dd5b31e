# Table I: the left aileron locks at 15 deg in cruise at 18 m/s, 50 m up, heading north,
# at 10 s (config/sim/aileron_locked_cruise.yaml). The right aileron, rudder and the rotors
# must cancel its roll moment and fly the line on.
name: cruise_aileron_lock
description: left aileron locked at 15 deg in cruise
sim: config/sim/aileron_locked_cruise.yaml
duration_s: 35.0
mission:
  acceptance_radius_m: 1.0
  cruise_acceptance_radius_m: 20.0
  waypoints:
    - action: cruise
      position_ned_m: [250.0, 0.0, -50.0]
    - action: cruise
      position_ned_m: [560.0, 0.0, -50.0]
criteria:                            # pass bounds; measured values in docs/SCENARIOS.md
  max_attitude_error_deg: 10.0
  max_altitude_loss_m: 2.0
  max_cross_track_m: 6.0             # the stuck aileron's side force: a steady 3 m offset
  max_final_position_error_m: 5.0
  # How long the actuator commands take to converge is measured (summary.json
  # recovery_time_s), not a pass bound: it is what the allocator makes of the failure.
  command_quality:                   # issue 12: the tilts of the two rotors the roll trim leaves
    tilts: {max_post_recovery_tv_per_s: 0.3}  # idle make no wrench and hold their trim: 0.05
                                     # rad/s over five seeds (2.5-2.7 before the idle-tilt hold
                                     # held them wing-borne too)
    rotors: {max_tv_ratio: 3.0}      # 2.1-2.4 over five seeds, known and identified
