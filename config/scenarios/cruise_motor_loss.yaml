# Table I: a motor is lost in fixed-wing cruise at 18 m/s: the front-right motor stops at
# 10 s (config/sim/motor_lost_cruise.yaml), 50 m up, heading north. The mission goes on:
# cruise to 350 m, then back-transition and hover at the destination on three rotors.
name: cruise_motor_loss
description: front-right motor lost in cruise at 18 m/s, then back-transition and hover
sim: config/sim/motor_lost_cruise.yaml
duration_s: 42.0
mission:
  acceptance_radius_m: 1.0
  cruise_acceptance_radius_m: 20.0
  waypoints:
    - action: cruise
      position_ned_m: [350.0, 0.0, -50.0]
    - action: back_transition
      position_ned_m: [500.0, 0.0, -50.0]
    - action: hover
      position_ned_m: [470.0, 0.0, -50.0]
      hold_s: 60.0
criteria:                            # pass bounds; measured values in docs/SCENARIOS.md
  max_attitude_error_deg: 15.0       # the back-transition on three rotors
  max_altitude_loss_m: 2.0
  max_cross_track_m: 2.0
  max_final_position_error_m: 1.0
  # How long the actuator commands take to converge is measured (summary.json
  # recovery_time_s), not a pass bound: it is what the allocator makes of the failure.
  recovery_window_end_s: 18.0        # the failure at 10 s, the back-transition at ~18.3 s
