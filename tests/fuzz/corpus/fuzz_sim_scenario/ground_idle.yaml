# On the ground, motors stopped, level: the start of a take-off.
name: ground_idle
seed: 1
duration_s: 10.0
initial:
  trim: none
  on_ground: true
  position_ned_m: [0.0, 0.0, 0.0]
