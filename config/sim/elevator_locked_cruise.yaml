# Table I: the elevator locks at 6 deg (0.105 rad, trailing edge down) in cruise at 10 s.
name: elevator_locked_cruise
seed: 14
duration_s: 30.0
initial:
  trim: cruise
  airspeed_mps: 18.0
  position_ned_m: [0.0, 0.0, -50.0]
faults:
  - actuator: elevator
    kind: lock
    angle_rad: 0.105
    at_time_s: 10.0
