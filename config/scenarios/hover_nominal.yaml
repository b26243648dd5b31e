# Nominal hover with waypoints: from the hover trim at 10 m, a box of short rotor-borne
# legs (a climb, a sidestep, a diagonal back) and a hold at the start point.
name: hover_nominal
description: hover with waypoints, all actuators healthy
sim: config/sim/hover.yaml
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
criteria:                            # pass bounds; measured values in docs/SCENARIOS.md
  max_attitude_error_deg: 15.0       # the swing from accelerating to braking on a leg
  max_altitude_loss_m: 1.0          # other sensor seeds: up to 0.6 m
  max_cross_track_m: 1.5
  max_final_position_error_m: 0.5
