# Level cruise at the envelope's cruise airspeed, heading north, 50 m up, rotors tilted
# fully forward, started in the cruise trim.
name: cruise
seed: 1
duration_s: 30.0
initial:
  trim: cruise
  airspeed_mps: 18.0
  position_ned_m: [0.0, 0.0, -50.0]
  euler_rpy_rad: [0.0, 0.0, 0.0]
