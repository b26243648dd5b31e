# Nominal hover with waypoints in wind: hover_nominal's box of rotor-borne legs (a climb, a
# sidestep, a diagonal back) in config/sim/gusty_hover.yaml's 3 m/s north wind with 0.5 m/s
# turbulence and a 4 m/s side gust at 8-10 s. Braking into the wind at up to 7 m/s of
# airspeed the wing lifts with the body's pitch; the multirotor law takes that lift as a
# disturbance, not as part of the force it points the body along (docs/SCENARIOS.md).
name: hover_nominal_gusty
description: hover with waypoints in a gusty 3 m/s wind, all actuators healthy
sim: config/sim/gusty_hover.yaml
duration_s: 30.0
mission:
  acceptance_radius_m: 1.0
  cruise_acceptance_radius_m: 20.0
  waypoints:
    - action: hover
      position_ned_m: [10.0, 0.0, -10.0]
      hold_s: 1.0
    - action: hover
      position_ned_m: [10.0, 8.0, -14.0]
      hold_s: 1.0
    - action: hover
      position_ned_m: [0.0, 0.0, -10.0]
      hold_s: 5.0
criteria:                            # hover_nominal's bounds; measured values in docs/SCENARIOS.md
  max_attitude_error_deg: 15.0
  max_altitude_loss_m: 1.0
  max_cross_track_m: 1.5
  max_final_position_error_m: 0.5
