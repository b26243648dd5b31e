# Table I: a motor is lost in hover. The front-right motor stops at 5 s (efficiency 0) and
# spins down with its motor time constant.
name: motor_lost_hover
seed: 12
duration_s: 20.0
initial:
  trim: hover
  position_ned_m: [0.0, 0.0, -10.0]
faults:
  - actuator: rotor_front_right
    kind: loss
    efficiency: 0.0
    at_time_s: 5.0
