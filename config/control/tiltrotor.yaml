# Flight controller gains, limits and envelopes for the tiltrotor of
# config/vehicle/tiltrotor.yaml (mass, inertia, rotor limits, aero plates and the envelope
# airspeeds come from there). Read by components/control (parse_controller_config).
#
# Units SI, angles rad; vectors [roll, pitch, yaw] for body axes. Frames: NED world, FRD body.
# Every key is required; an unknown key is an error (a typo must not pass silently).

dt_s: 0.004                          # control step, 250 Hz
max_sample_gap_s: 0.1                # a step takes the time since the last sample taken (in whole
                                     # steps: a lost or overtaken sample's time still passed, for the
                                     # mission's clock and the integrators); a longer gap counts as this
quaternion_norm_tolerance: 0.01      # input check: |q| within 1 +- this
max_moment_body_nm: [15.0, 15.0, 6.0]  # saturation of the commanded moment
moment_saturation_tolerance_nm: 0.05   # unallocated moment (allocator feedback) above which a
                                       # rate integral stops growing in that direction

# Quaternion attitude loop -> body-rate PI loop. The laws scale by the vehicle's inertia
# (moment = J x angular acceleration), so these are bandwidths in rad/s whatever the
# inertia. Tuned in the DART plant with the real actuator lags (rotors 12-25 ms, tilt
# servos 40 ms, surfaces 30 ms) and sensor noise, through the allocator
# (vtol-scenario-loop, docs/SCENARIOS.md): the multirotor attitude loop at 8 rad/s under a
# 20 rad/s rate loop tracks the 50-60 deg/s attitude swings of a waypoint leg within
# ~10 deg; a faster pair (10 / 25) loses the hover with a motor out, whose weak axis has
# little moment authority left.
attitude_multirotor:
  attitude_gain_per_s: [8.0, 8.0, 3.0]
  rate_gain_per_s: [20.0, 20.0, 10.0]
  rate_integral_gain_per_s2: [10.0, 10.0, 5.0]
  rate_integral_limit_radps2: [5.0, 5.0, 3.0]
  max_rate_radps: [3.0, 3.0, 1.5]
attitude_fixed_wing:
  attitude_gain_per_s: [5.0, 5.0, 2.5]
  rate_gain_per_s: [15.0, 15.0, 8.0]
  rate_integral_gain_per_s2: [8.0, 8.0, 4.0]
  rate_integral_limit_radps2: [5.0, 5.0, 3.0]
  max_rate_radps: [2.0, 1.5, 1.0]

# Rotor-borne translational loops. Poles of the horizontal loop (Kp 1, Kv 3, Ki 1):
# s^3 + 3 s^2 + 4 s + 1 -> -1.34 +- 1.16j, -0.32: no overshoot on a 10 m step at the
# speed limit, steady disturbances removed in ~10 s.
multirotor:
  position_gain_horizontal_per_s: 1.0
  position_gain_vertical_per_s: 1.0
  velocity_gain_horizontal_per_s: 3.0
  velocity_gain_vertical_per_s: 3.0
  velocity_integral_gain_horizontal_per_s2: 1.0
  velocity_integral_gain_vertical_per_s2: 1.0
  velocity_integral_limit_mps2: 3.0
  max_horizontal_speed_mps: 5.0
  max_climb_speed_mps: 2.0
  max_descent_speed_mps: 1.5
  max_horizontal_accel_mps2: 4.0     # ~22 deg of body tilt
  setpoint_accel_mps2: 1.5            # approach profile: half the authority, a margin for the loop
  feedforward_time_constant_s: 0.5   # the slew's acceleration as feedforward, low-passed: no
                                     # attitude-setpoint step at the start and end of a leg
  max_up_accel_mps2: 3.0
  max_down_accel_mps2: 3.0
  max_tilt_rad: 0.6                  # ~34 deg: hard limit of the thrust-vector law
  min_thrust_fraction: 0.05          # of the 4 rotors' total maximum thrust (180 N)
  max_thrust_fraction: 0.85          # keep a margin for differential thrust (moments)
  hover_accept_speed_mps: 0.5
  yaw_align_tolerance_rad: 0.1

landing:
  descent_speed_mps: 0.7             # touchdown well below the crash speed (3 m/s)
  touchdown_height_m: 0.5            # the CG rests above the ground by the gear height
  touchdown_vertical_speed_mps: 0.15
  touchdown_time_s: 0.5
  max_tilt_rad: 0.1                  # ~6 deg while descending: near the minimum thrust the tilt
                                     # is the force's direction, and touchdown kicks it

# Transitions. The tilt trim rises linearly from 0 at tilt_schedule_start_airspeed_mps to
# tilt_fixed_wing_rad at the vehicle's transition_airspeed_mps (14 m/s), at most at its
# max_tilt_rate_schedule_radps (0.5 rad/s).
transition:
  tilt_schedule_start_airspeed_mps: 3.0
  tilt_fixed_wing_rad: 1.5708
  tilt_complete_tolerance_rad: 0.02
  forward_accel_mps2: 2.0
  decel_mps2: 1.5
  max_horizontal_accel_mps2: 4.0
  min_pitch_rad: -0.05               # body pitch follows the wing's trim angle of attack
  max_pitch_rad: 0.1
  lift_share_gain_per_s: 0.2         # pitch up while the rotors still lift: the wing takes over
                                     # even where the aero estimate overrates it
  max_roll_rad: 0.3
  cross_track_gain_per_s: 0.5
  max_lateral_speed_mps: 3.0
  back_transition_end_speed_mps: 1.5
  crab_zero_airspeed_mps: 6.0        # the crab into the wind (wind, below) faded in between
  crab_full_airspeed_mps: 12.0       # these airspeeds; none in the rotor-borne phases
  hover_entry_blend_s: 1.0           # the back-transition's attitude setpoint (wing-trim pitch)
                                     # ramps into the multirotor law's over this, not a step

# Wing-borne flight: total-energy speed/height control, L1 line following.
fixed_wing:
  altitude_gain_per_s: 0.3
  airspeed_gain_per_s: 0.5
  max_climb_rate_mps: 3.0
  max_sink_rate_mps: 3.0
  max_airspeed_rate_mps2: 1.5
  energy_rate_gain: 0.3              # < 1: thrust acts on the measured energy rate at once
  energy_rate_integral_gain_per_s: 1.0
  energy_rate_integral_limit: 0.5
  balance_rate_gain_rad: 0.6
  balance_rate_integral_gain_per_s: 0.5
  balance_rate_integral_limit_rad: 0.2
  min_pitch_rad: -0.3
  max_pitch_rad: 0.3
  max_vertical_accel_mps2: 5.0
  max_bank_rad: 0.5
  max_thrust_fraction: 0.5
  l1_period_s: 18.0
  l1_damping: 0.75
  # A steady side force (a stuck rudder's fin load, sideslip in a crosswind with the heading
  # on the ground course) is cancelled by the bank instead of leaving the line: L1's gain near
  # the line, 0.12 m/s^2 per m, left 6 m for 0.8 m/s^2. Low-passed; at most this much.
  side_force_time_constant_s: 0.5
  max_side_force_compensation_mps2: 3.0

# Airframe aerodynamic estimate, faded in between these airspeeds.
aero_estimate:
  min_airspeed_mps: 2.0
  full_airspeed_mps: 5.0

# Position and velocity: GNSS (10 Hz, 0.5-0.8 m noise) fused with the accelerometer.
# Without it every fix steps the attitude setpoint (0.5 m x position gain x velocity gain).
# Acceleration and airspeed are filtered for the laws that use them directly: the
# accelerometer's noise (and the rotor-thrust ripple it sees) otherwise reaches the
# total-energy pitch setpoint, and thence the moment command, at every step.
navigation:
  position_time_constant_s: 2.0
  velocity_time_constant_s: 1.0      # critically damped with the 2 s position constant
  acceleration_time_constant_s: 0.2
  airspeed_time_constant_s: 0.5      # the pitot pulled into a prediction along the flight path
                                     # (sensing::AirspeedFilter, as the allocator's); a 0.1 s
                                     # low-pass before, whose pitot noise stepped the drag estimate

latency_compensation:                # the attitude loops act on the body as it will be when their command
  max_steps: 25                      # applies: the measurement carried over this controller's commands still
  disturbance_time_constant_s: 0.03  # in flight (SensorData.applied_command_step; none in lockstep), up to
                                     # max_steps (100 ms), and over the disturbance the gyro shows beyond the
                                     # demand in force, low-passed with this (latency_predictor.hpp)

# Attitude: the sensor's attitude (an estimator's output, with 0.002 rad of roll and pitch and
# 0.005 rad of heading noise per 250 Hz sample) carried along the gyro and pulled towards the
# sensor with this time constant (vtol/control/attitude_filter.hpp). Passed through, the
# heading noise alone asked ~0.1 N m of yaw moment noise at every step; at 0.2 s it is a
# tenth, and the gyro bias (0.002 rad/s) leaves 0.0004 rad.
attitude_estimate:
  time_constant_s: 0.2

# Horizontal wind: GNSS velocity less the pitot's airspeed along the nose, low-passed, while
# the airspeed is above min_airspeed_mps (held below). The wing-borne and transition laws
# point the nose along the air-relative course, a crab into the wind: in a 3 m/s crosswind
# at 18 m/s that is 9.5 deg, flown otherwise as 9.5 deg of sideslip with the nose on the
# ground course.
wind:
  time_constant_s: 5.0
  min_airspeed_mps: 10.0
