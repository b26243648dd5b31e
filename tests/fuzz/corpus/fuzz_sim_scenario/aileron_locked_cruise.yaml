# Table I: the left aileron locks at 15 deg (0.262 rad) in cruise at 10 s.
name: aileron_locked_cruise
seed: 15
duration_s: 30.0
initial:
  trim: cruise
  airspeed_mps: 18.0
  position_ned_m: [0.0, 0.0, -50.0]
faults:
  - actuator: aileron_left
    kind: lock
    angle_rad: 0.262
    at_time_s: 10.0
