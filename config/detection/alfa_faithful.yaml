# ALFA, the published method as faithfully as we can (our baseline): Keipour, Mousaei and
# Scherer, "Automatic real-time anomaly detection for autonomous aerial vehicles", ICRA 2019.
# One ARX model per commanded/measured pair, fitted online by RLS; the one-step prediction
# error is scored with a running Z-score and one threshold shared by every pair; the first
# pair over it is the detection. Only the reduced signals of ../shared/alfa are used.
#
# Choices the paper leaves open and we had to make: ARX orders (na = nb = 3, input delay 0),
# forgetting factor 0.99 (~5 s memory at 20 Hz), the score over the whole flight so far
# (no window, no robust clipping), 20 s warm-up, threshold 5 on |z| held for 3 samples.
frames:
  clock_topic: mavros-nav_info-roll      # ~20 Hz, one frame per message
  max_age_s: 1.0
  signals:
    roll:       {topic: mavros-nav_info-roll,     commanded: field.commanded, measured: field.measured}
    pitch:      {topic: mavros-nav_info-pitch,    commanded: field.commanded, measured: field.measured}
    yaw:        {topic: mavros-nav_info-yaw,      commanded: field.commanded, measured: field.measured}
    airspeed:   {topic: mavros-nav_info-airspeed, commanded: field.commanded, measured: field.measured}
    velocity_x: {topic: mavros-nav_info-velocity, commanded: field.des_x,     measured: field.meas_x}
    velocity_y: {topic: mavros-nav_info-velocity, commanded: field.des_y,     measured: field.meas_y}
    velocity_z: {topic: mavros-nav_info-velocity, commanded: field.des_z,     measured: field.meas_z}

detector:
  frame_rate_hz: 20
  angles: {yaw: deg}
  defaults:
    na: 3
    bias: true
    forgetting: 0.99
    initial_covariance: 1000
    max_covariance_trace: 1.0e6
    settle_s: 0
    stabilisation_s: 20
    threshold: 5.0
    persistence_s: 0.15
    direction: both
    min_sigma: 1.0e-6
  pairs:
    - {name: roll,       output: roll.measured,       inputs: [{signal: roll.commanded,       nb: 3}]}
    - {name: pitch,      output: pitch.measured,      inputs: [{signal: pitch.commanded,      nb: 3}]}
    - {name: yaw,        output: yaw.measured,        inputs: [{signal: yaw.commanded,        nb: 3}]}
    - {name: airspeed,   output: airspeed.measured,   inputs: [{signal: airspeed.commanded,   nb: 3}]}
    - {name: velocity_x, output: velocity_x.measured, inputs: [{signal: velocity_x.commanded, nb: 3}]}
    - {name: velocity_y, output: velocity_y.measured, inputs: [{signal: velocity_y.commanded, nb: 3}]}
    - {name: velocity_z, output: velocity_z.measured, inputs: [{signal: velocity_z.commanded, nb: 3}]}
