# Hover at 10 m in still air, all actuators healthy, started in the hover trim.
name: hover
seed: 1
duration_s: 20.0
initial:
  trim: hover
  position_ned_m: [0.0, 0.0, -10.0]
