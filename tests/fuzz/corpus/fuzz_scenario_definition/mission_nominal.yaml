# The whole mission on healthy actuators: take-off from the ground to 20 m, forward
# transition along north, wing-borne cruise, back-transition, and landing beyond it.
name: mission_nominal
description: take-off, transition, cruise, back-transition and landing, all healthy
sim: config/sim/ground_idle.yaml
duration_s: 100.0
mission:
  acceptance_radius_m: 1.0
  cruise_acceptance_radius_m: 20.0
  waypoints:
    - action: takeoff
      position_ned_m: [0.0, 0.0, -20.0]
    - action: transition
      position_ned_m: [200.0, 0.0, -20.0]
      airspeed_mps: 18.0
    - action: cruise
      position_ned_m: [500.0, 0.0, -20.0]
    - action: back_transition
      position_ned_m: [620.0, 0.0, -20.0]
    - action: land
      position_ned_m: [620.0, 0.0, 0.0]
criteria:                            # pass bounds; measured values in docs/SCENARIOS.md
  max_attitude_error_deg: 15.0
  max_altitude_loss_m: 1.0
  max_cross_track_m: 2.0
  max_final_position_error_m: 1.0    # horizontal, on the ground
