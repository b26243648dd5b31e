# Table I: a motor is lost in fixed-wing cruise at 18 m/s (front-right motor at 10 s).
name: motor_lost_cruise
seed: 13
duration_s: 30.0
initial:
  trim: cruise
  airspeed_mps: 18.0
  position_ned_m: [0.0, 0.0, -50.0]
faults:
  - actuator: rotor_front_right
    kind: loss
    efficiency: 0.0
    at_time_s: 10.0
