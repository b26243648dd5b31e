# Sensor suite without any actuator feedback (no ESC telemetry, no servo position), as on
# most small vehicles. Otherwise as sensors.yaml.
seed: 42

imu:
  rate_hz: 250.0                      # one sample per control step
  accel_noise_std_mps2: 0.05          # MEMS accelerometer, ~5 mg white noise at 250 Hz, on the
                                      # specific force averaged over the control period (the
                                      # plant's truth: an IMU integrates between its samples)
  accel_bias_initial_std_mps2: 0.02   # turn-on bias after calibration, per axis
  accel_bias_walk_std_mps2: 2.0e-5
  gyro_noise_std_radps: 0.003         # ~0.17 deg/s white noise at 250 Hz
  gyro_bias_initial_std_radps: 0.002
  gyro_bias_walk_std_radps: 1.0e-6

attitude:                             # the estimator's output, not a raw sensor
  rate_hz: 250.0
  roll_pitch_noise_std_rad: 0.002     # ~0.1 deg
  yaw_noise_std_rad: 0.005            # ~0.3 deg, magnetometer-aided heading

airspeed:
  enabled: true
  rate_hz: 50.0
  noise_std_mps: 0.3

gnss:
  enabled: true
  rate_hz: 10.0
  horizontal_noise_std_m: 0.5
  vertical_noise_std_m: 0.8
  velocity_noise_std_mps: 0.05

# No actuator feedback at all: what most small vehicles have.
actuator_feedback:
  rate_hz: 250.0
  rotor_speed:                        # ESC telemetry, turned into a thrust estimate
    enabled: false
    noise_std: 5.0                    # rad/s (~50 rpm)
  tilt_position:                      # tilt servo potentiometer
    enabled: false
    noise_std: 0.005                  # rad
  surface_position:                   # most surface servos report nothing
    enabled: false
    noise_std: 0.005                  # rad
