# Tiltrotor VTOL of the allocation paper (Mousaei et al., IROS 2022): 4 rotors on
# individually tilting arms, 2 ailerons, elevator, rudder. 12 actuators.
#
# Frames: body FRD (x forward, y right, z down), origin at the centre of gravity; world NED.
# The reference Gazebo model is FLU: a reference point (x, y, z) becomes (x, -y, -z) here.
# Units are SI; angles in rad.
#
# Actuator index order (used by every topic): rotors 0..3 in the order listed (thrust, N),
# tilts 4..7 in the same rotor order (rad), then the surfaces 8.. in the order listed (rad).
#
# This description is read by the flight code (control, allocation, identification) and by
# the plant. The plant computes its own, richer physics from it (rotor and servo dynamics,
# full plate aerodynamics with stall); the flight code only linearises it.

name: tiltrotor

mass_kg: 5.0                       # reference airframe mass
gravity_mps2: 9.80665
air_density_kgpm3: 1.225
# Changed from the reference (Ixx, Iyy, Izz = 0.197563, 0.1458929, 0.1477): those cannot
# hold four 45 N rotor units 0.49 m from the centre of gravity (4 x 0.15 kg there alone give
# Izz = 0.147) plus a 2 m wing. Now from a mass breakdown of the 5 kg:
#   4 tilting rotor units 0.15 kg at the rotor hubs (config/sim/plant.yaml arms.mass_kg),
#   wing 0.6 kg (2.0 m x 0.5 m plate, 5 cm above the CG), tail group 0.3 kg at x = -0.6 m,
#   fuselage, battery, avionics and booms 3.5 kg (0.7 x 0.16 x 0.16 m box, placed to put
#   the CG at the origin): Ixx 0.293, Iyy 0.359, Izz 0.630; the product Ixz (0.013) is
#   neglected.
inertia_kgm2:
  xx: 0.293
  yy: 0.359
  zz: 0.630
  xy: 0.0
  xz: 0.0
  yz: 0.0

rotor_defaults:
  thrust_coefficient_n_per_radps2: 2.0e-5   # reference motorConstant: T = k omega^2
  max_speed_radps: 1500.0                   # reference: 45 N per rotor, thrust/weight ~3.7
  drag_torque_coefficient_m: 0.06           # reference momentConstant: Q = c T
  time_constant_up_s: 0.0125                # reference spin-up
  time_constant_down_s: 0.025               # reference spin-down
  # Tilt servo: 0 rad = thrust straight up (-z body); positive tilts the thrust forward
  # (direction (sin t, 0, -cos t) in body). The paper tilts a little past 90 deg forward,
  # and a lost motor in hover needs the remaining tilts to reach ~10 deg back of vertical
  # (static trim check in the vehicle reference), hence -20 deg .. +100 deg.
  tilt_min_rad: -0.349
  tilt_max_rad: 1.745
  tilt_rate_limit_radps: 2.0                # servo slew limit
  tilt_time_constant_s: 0.04                # servo lag

# Spin as seen from above (looking down the body z axis): quad-X with diagonal pairs
# spinning alike, as the reference model. Positions are the reference geometry (+-0.35 m).
rotors:
  - name: front_right
    position_body_m: [0.35, 0.35, -0.02]
    spin: ccw
  - name: rear_left
    position_body_m: [-0.35, -0.35, -0.02]
    spin: ccw
  - name: front_left
    position_body_m: [0.35, -0.35, -0.02]
    spin: cw
  - name: rear_right
    position_body_m: [-0.35, 0.35, -0.02]
    spin: cw

# Control surfaces. `force_axis_body` is the direction of the aerodynamic force a positive
# deflection adds near level flight; `lift_slope_per_rad` is dC/d(deflection) referred to
# the surface's own area. The moment follows from the centre of pressure. Signs follow the
# aircraft convention: positive aileron rolls right (right wing down), positive elevator
# (trailing edge down) pitches nose down, positive rudder yaws left.
surfaces:
  - name: aileron_left             # on the left wing: positive deflection adds lift left
    plate: wing_left
    area_m2: 0.08
    centre_of_pressure_body_m: [-0.05, -0.6, -0.05]
    force_axis_body: [0.0, 0.0, -1.0]
    lift_slope_per_rad: 2.5
    min_rad: -0.53
    max_rad: 0.53
    rate_limit_radps: 6.0
    time_constant_s: 0.03
  - name: aileron_right            # positive deflection removes lift right (rolls right)
    plate: wing_right
    area_m2: 0.08
    centre_of_pressure_body_m: [-0.05, 0.6, -0.05]
    force_axis_body: [0.0, 0.0, 1.0]
    lift_slope_per_rad: 2.5
    min_rad: -0.53
    max_rad: 0.53
    rate_limit_radps: 6.0
    time_constant_s: 0.03
  - name: elevator                 # trailing edge down adds tail lift: nose down
    plate: horizontal_tail
    area_m2: 0.04
    centre_of_pressure_body_m: [-0.6, 0.0, 0.0]
    force_axis_body: [0.0, 0.0, -1.0]
    lift_slope_per_rad: 3.0
    min_rad: -0.53
    max_rad: 0.53
    rate_limit_radps: 6.0
    time_constant_s: 0.03
  - name: rudder                   # trailing edge left: side force right at the tail, yaws left
    plate: vertical_tail
    area_m2: 0.03
    centre_of_pressure_body_m: [-0.6, 0.0, -0.1]
    force_axis_body: [0.0, 1.0, 0.0]
    lift_slope_per_rad: 3.0
    min_rad: -0.53
    max_rad: 0.53
    rate_limit_radps: 6.0
    time_constant_s: 0.03

# Lifting plates for the plant's aerodynamics (the flight code uses only the surfaces above
# and the trim values below). `normal_body` is the plate's lift-producing normal for zero
# incidence; lift acts in the plane of `normal_body` and the airflow.
aerodynamics:
  plates:
    - name: wing_left
      area_m2: 0.5                  # reference: 0.5 m^2 each
      centre_of_pressure_body_m: [-0.02, -0.3, -0.05]
      normal_body: [0.0, 0.0, -1.0]
      span_axis_body: [0.0, 1.0, 0.0]
      lift_slope_per_rad: 4.75      # reference
      zero_lift_alpha_rad: -0.06    # reference a0 = 0.06 rad: lift at zero angle of attack
      stall_alpha_rad: 0.34         # reference
      post_stall_lift_slope_per_rad: -3.85
      drag_zero: 0.02
      induced_drag_factor: 0.08     # C_D = C_D0 + k C_L^2 (aspect ratio 4, e ~ 0.8)
    - name: wing_right
      area_m2: 0.5
      centre_of_pressure_body_m: [-0.02, 0.3, -0.05]
      normal_body: [0.0, 0.0, -1.0]
      span_axis_body: [0.0, 1.0, 0.0]
      lift_slope_per_rad: 4.75
      zero_lift_alpha_rad: -0.06
      stall_alpha_rad: 0.34
      post_stall_lift_slope_per_rad: -3.85
      drag_zero: 0.02
      induced_drag_factor: 0.08
    - name: horizontal_tail
      area_m2: 0.06
      centre_of_pressure_body_m: [-0.6, 0.0, 0.0]
      normal_body: [0.0, 0.0, -1.0]
      span_axis_body: [0.0, 1.0, 0.0]
      lift_slope_per_rad: 3.5
      zero_lift_alpha_rad: 0.0
      stall_alpha_rad: 0.34
      post_stall_lift_slope_per_rad: -2.0
      drag_zero: 0.02
      induced_drag_factor: 0.1
    - name: vertical_tail
      area_m2: 0.04
      centre_of_pressure_body_m: [-0.6, 0.0, -0.1]
      normal_body: [0.0, 1.0, 0.0]
      span_axis_body: [0.0, 0.0, 1.0]
      lift_slope_per_rad: 3.0
      zero_lift_alpha_rad: 0.0
      stall_alpha_rad: 0.34
      post_stall_lift_slope_per_rad: -2.0
      drag_zero: 0.02
      induced_drag_factor: 0.1
  fuselage_drag_area_m2: 0.02       # C_D A of fuselage, booms and gear
  # Rotational damping (N m per rad/s per Pa of dynamic pressure, body axes), lumped for the
  # linearised flight code. Changed from [0.0012, 0.0015, 0.0008]: now the plant's own plate
  # damping (omega x r at each plate and surface) at the 18 m/s cruise; it scales as 1/V
  # per Pa, so it is ~30 % more at 14 m/s and ~20 % less at 22 m/s.
  damping_nm_per_radps_per_pa: [0.024, 0.0043, 0.0027]

# Operating envelope the flight code may rely on.
envelope:
  cruise_airspeed_mps: 18.0         # paper cruise
  # Changed from 9.0: the lowest speed the wing can carry the vehicle level with the rotors
  # forward. The wing plates' C_Lmax (1.62) would allow 7.0 m/s, but the elevator runs out of
  # nose-up travel first, at ~9.7 m/s (tests/sim vehicle_consistency_test computes both).
  stall_airspeed_mps: 10.0
  transition_airspeed_mps: 14.0     # above this, wing lift carries the vehicle
  max_tilt_rate_schedule_radps: 0.5

# Ground contact (plant): landing-gear contact points and the crash criterion.
ground:
  gear_points_body_m:
    - [0.25, 0.25, 0.15]
    - [0.25, -0.25, 0.15]
    - [-0.25, 0.25, 0.15]
    - [-0.25, -0.25, 0.15]
  crash_vertical_speed_mps: 3.0     # touchdown faster than this is a crash
  crash_tilt_rad: 1.2               # resting on the ground tilted more than this: flipped
