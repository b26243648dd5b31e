# ALFA, our best detector: a few physically motivated channels, each an online RLS-fitted
# linear model whose error is scored by a robust, windowed Z-score. One configuration and
# one warm-up for every flight; only the reduced signals of ../shared/alfa are used (no
# servo outputs, no throttle, no failure_status).
#
# Channels (why each exists):
#   thrust    body-x specific force (IMU, = (T - D)/m) explained by what the autopilot's
#             energy controller reacts to: vertical specific force (lift, hence induced
#             drag), airspeed and altitude errors, the pitch command and the bank angle. An
#             engine that quits removes T at once: f_x falls below the model. One-sided.
#             Saturation: the throttle goes to full in a steep climb and towards idle in any
#             descent, so the pitch command also enters as two hinges (the part above +15 deg
#             and the part below -3 deg): the model bends there instead of going blind (the
#             former regime gate, |pitch command| <= 15 deg + 10 s, left the channel blind in
#             15 % of frames and in the emergency manoeuvres after an engine failure).
#             Contradiction hold: f_x far *above* the model is something no engine failure
#             does; it means the model does not hold in this manoeuvre, so a low f_x in the
#             10 s after it is not taken as a failure either.
#   sideforce lateral specific force explained by yaw and roll rates. A stuck rudder
#             produces sideslip, hence a side force no turn explains.
#   pitch_oe  measured pitch simulated 1 s ahead from the pitch commands with the
#             parameters held (output error): a stuck elevator makes pitch stop following
#             its command, which a one-step model would absorb within samples.
#   roll_effect  roll effectiveness: roll rate (IMU) per degree of roll command error 0.2 s
#             earlier, estimated only in turns (|error| > 5 deg, error RMS >= 7 deg over the
#             last 2 s), against its own 60 s history. With ailerons stuck the roll rate
#             bought per degree of error drops (one of two: about half before the loop
#             compensates; both: to near zero). Alarm when the ratio stays below 0.5 (half
#             the control power) for 1 s. It judges turns against turns, so straight flight
#             and turn entries cost nothing; a failure in straight flight waits for the
#             next turn.
# Scoring: errors are averaged over 1 s (a fault is a persistent bias, sensor noise is
# not), the average is Z-scored against its own running mean and spread over 60 s, and the
# statistics learn only errors clipped at 3 sigma, so a fault cannot hide by inflating the
# spread (thrust: 0.5 s and 2 sigma, the cv choice). Model memory: forgetting 0.998 (~25 s at 20 Hz), slow against a failure, fast
# against changes of flight condition. Warm-up: 10 s of model fitting, then 10 s of
# statistics, before any alarm.
#
# Thresholds, the thrust channel's window, clip and hold and its hinge knees are the free
# parameters declared in `cv:` below; the values here are the ones `vtol-alfa cv` chooses on
# all 30 flights of ../shared/alfa and ../shared/alfa_more (the choice of most of the 30
# leave-one-flight-out folds); thresholds step by 0.5 sigma, a finer grid only finds edges.
# What they are worth on a flight they were not chosen on is the cross-validated figure, not
# the in-sample one: see docs/DETECTION.md, which also gives the margins and what is still
# missed.
frames:
  clock_topic: mavros-nav_info-roll      # ~20 Hz, one frame per message
  max_age_s: 1.0
  signals:
    roll:       {topic: mavros-nav_info-roll,   commanded: field.commanded, measured: field.measured}
    pitch:      {topic: mavros-nav_info-pitch,  commanded: field.commanded, measured: field.measured}
    alt_error:  {topic: mavros-nav_info-errors, measured: field.alt_error}
    aspd_error: {topic: mavros-nav_info-errors, measured: field.aspd_error, scale: 0.01}   # cm/s -> m/s
    accel_x:    {topic: mavros-imu-data_raw,    measured: field.linear_acceleration.x}
    accel_y:    {topic: mavros-imu-data_raw,    measured: field.linear_acceleration.y}
    accel_z:    {topic: mavros-imu-data_raw,    measured: field.linear_acceleration.z}
    gyro_x:     {topic: mavros-imu-data_raw,    measured: field.angular_velocity.x}
    gyro_z:     {topic: mavros-imu-data_raw,    measured: field.angular_velocity.z}

detector:
  frame_rate_hz: 20
  defaults:
    na: 0
    bias: true
    forgetting: 0.998
    initial_covariance: 100
    max_covariance_trace: 1.0e5
    settle_s: 10
    stabilisation_s: 10
    persistence_s: 0.25
    window_s: 1.0
    scale_memory_s: 60
    clip_sigma: 3.0
    min_sigma: 1.0e-6
    direction: both
  pairs:
    - name: thrust
      output: accel_x.measured
      inputs:
        - {signal: accel_z.measured, nb: 1}
        - {signal: aspd_error.measured, nb: 1}
        - {signal: pitch.commanded, nb: 1}
        - {signal: alt_error.measured, nb: 1}
        - {signal: roll.measured, nb: 1}
        - {signal: pitch.commanded, nb: 1, above: 15}   # deg: climbing at full throttle
        - {signal: pitch.commanded, nb: 1, below: -3}   # deg: descending towards idle
      direction: below
      threshold: 4.5
      window_s: 0.5
      clip_sigma: 2.0
      contradiction_hold_s: 10
    - name: sideforce
      output: accel_y.measured
      inputs:
        - {signal: gyro_z.measured, nb: 2}
        - {signal: gyro_x.measured, nb: 2}
      threshold: 7.0
    - name: pitch_oe
      output: pitch.measured
      na: 2
      inputs: [{signal: pitch.commanded, nb: 3}]
      horizon_s: 1.0
      threshold: 7.0
    - name: roll_effect
      model: effectiveness
      output: gyro_x.measured              # roll rate, rad/s (FLU x = FRD x); the ratio has no unit
      inputs: [{signal: roll.error, delay: 4}]   # roll command - roll, deg, 4 samples = 0.2 s earlier
      excitation_min: 5                    # deg
      min_rms: 7                           # deg
      fast_memory_s: 2
      reference_memory_s: 60
      persistence_s: 1.0
      threshold: 0.5
      freeze_when_alarmed: true            # a detected loss is not learnt as the new normal

# Free parameters for `vtol-alfa cv` (tools/alfa/include/vtol/alfa/search_space.hpp): each
# list in value order (neighbours in the list are neighbours in value, which the choice uses
# to prefer a plateau over an edge); inputs.5 and inputs.6 are the thrust hinges. Grid:
# 5 x 3 x 2 x 3 x 4 x 4 x 3 x 3 x 3 = 38880 points; the leave-one-flight-out run over the
# 30 flights takes about 25 s of CPU on one core.
cv:
  folds: flight
  parameters:
    - {pair: thrust, key: threshold, values: [3.5, 4.0, 4.5, 5.0, 5.5]}
    - {pair: thrust, key: window_s, values: [0.5, 1.0, 2.0]}
    - {pair: thrust, key: clip_sigma, values: [2.0, 3.0]}
    - {pair: thrust, key: contradiction_hold_s, values: [5, 10, 20]}
    - {pair: thrust, key: inputs.5.above, values: [3, 5, 10, 15]}
    - {pair: thrust, key: inputs.6.below, values: [-15, -10, -5, -3]}
    - {pair: sideforce, key: threshold, values: [5.0, 7.0, 9.0]}
    - {pair: pitch_oe, key: threshold, values: [6.0, 7.0, 8.0]}
    - {pair: roll_effect, key: threshold, values: [0.4, 0.5, 0.6]}
