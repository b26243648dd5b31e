# Hover in a 3 m/s north wind with turbulence and one 1-cosine side gust: exercises the
# wind model (seeded: the same seed gives the same wind).
name: gusty_hover
seed: 21
duration_s: 20.0
initial:
  trim: hover
  position_ned_m: [0.0, 0.0, -10.0]
wind:
  mean_ned_mps: [-3.0, 0.0, 0.0]        # from the north, blowing south
  turbulence_std_mps: [0.5, 0.5, 0.2]
  turbulence_time_constant_s: 2.0
  gusts:
    - start_s: 8.0
      duration_s: 2.0
      amplitude_ned_mps: [0.0, 4.0, 0.0]
