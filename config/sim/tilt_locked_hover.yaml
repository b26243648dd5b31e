# Table I of the allocation paper: a tilt servo locks at ~60 deg in hover. The front-right
# arm's servo drives to 1.047 rad (60 deg) at 5 s with its own rate limit and stays there;
# the other rotors and tilts must hold the hover (a trim exists: tests/sim trim tests).
name: tilt_locked_hover
seed: 11
duration_s: 20.0
initial:
  trim: hover
  position_ned_m: [0.0, 0.0, -10.0]
faults:
  - actuator: tilt_front_right
    kind: lock
    angle_rad: 1.047
    at_time_s: 5.0
