# Tiltrotor simulation: one commanded/measured pair per controlled quantity, as the sensing
# component pairs ControlSetpoint with SensorData in SignalFrame (idl/sensing.idl). Units:
# angles rad, rates rad/s, velocities m/s (NED), airspeed m/s (0 commanded in multirotor
# phases). frame_rate_hz must be the rate at which SignalFrames are published; seconds below
# are converted to samples at that rate.
#
# Channel choices: attitude and rate pairs carry the actuator faults most directly (a lost
# rotor or stuck surface shows as the attitude or rate no longer following its command);
# velocity and airspeed pairs catch loss of thrust. The scoring is the one validated on real
# flights in config/detection/alfa.yaml: 0.5 s window mean of the one-step error, Z-scored
# against a robust running spread (clipped at 3 sigma, 60 s memory), threshold 5 held for
# 0.2 s, after 5 s of model fitting and 5 s of statistics.
detector:
  frame_rate_hz: 50                 # the models run at 50 Hz; the detector takes every 5th of the 250 Hz SignalFrames
  angles: {yaw: rad}
  defaults:
    na: 2
    bias: true
    forgetting: 0.998
    initial_covariance: 100
    max_covariance_trace: 1.0e5
    settle_s: 1.5
    stabilisation_s: 1.5
    threshold: 5.0
    persistence_s: 0.2
    window_s: 0.5
    scale_memory_s: 60
    clip_sigma: 3.0
    min_sigma: 1.0e-6
    direction: both
    # Airborne only: on the gear the ground carries the vehicle and no commanded/measured
    # relation of flight holds (touchdown alone raised 7 alarms over mission_nominal). 1.5 m
    # is ~2 sigma of the GNSS height noise above the ground; the hold lets the take-off
    # transient pass and keeps a noisy height near the ground from re-arming the pairs.
    regime:
      - {signal: height.measured, min_abs: 1.5, hold_s: 3.0}
  # Spread floors (min_sigma, the smallest window-mean spread a Z-score divides by): a pair
  # learnt in a still hover knows a spread far below anything that matters, and then calls a
  # 0.3 deg heading wobble in the back-transition or a gust's 0.1 m/s a failure. The floors
  # sit at 2-3x the window mean's sensor noise (gyro 0.003 rad/s, GNSS velocity 0.05 m/s at
  # 10 Hz, airspeed 0.3 m/s, heading 0.005 rad per sample), so an alarm needs a mean error
  # change of at least 5 floors: 1 deg of heading, 0.015 rad/s, 0.1 m/s, 0.5 m/s.
  # The airspeed pair models the energy loop of wing-borne flight: it is scored above the
  # stall speed only (10 m/s, config/vehicle/tiltrotor.yaml), not in the back-transition's
  # stalled wing.
  pairs:
    - {name: roll,       output: roll.measured,       inputs: [{signal: roll.commanded,       nb: 3}]}
    - {name: pitch,      output: pitch.measured,      inputs: [{signal: pitch.commanded,      nb: 3}]}
    - {name: yaw,        output: yaw.measured,        inputs: [{signal: yaw.commanded,        nb: 3}], min_sigma: 0.0035}
    - {name: roll_rate,  output: roll_rate.measured,  inputs: [{signal: roll_rate.commanded,  nb: 3}], min_sigma: 0.003}
    - {name: pitch_rate, output: pitch_rate.measured, inputs: [{signal: pitch_rate.commanded, nb: 3}], min_sigma: 0.003}
    - {name: yaw_rate,   output: yaw_rate.measured,   inputs: [{signal: yaw_rate.commanded,   nb: 3}], min_sigma: 0.003}
    - {name: velocity_x, output: velocity_x.measured, inputs: [{signal: velocity_x.commanded, nb: 3}], min_sigma: 0.02}
    - {name: velocity_y, output: velocity_y.measured, inputs: [{signal: velocity_y.commanded, nb: 3}], min_sigma: 0.02}
    - {name: velocity_z, output: velocity_z.measured, inputs: [{signal: velocity_z.commanded, nb: 3}], min_sigma: 0.02}
    - {name: airspeed,   output: airspeed.measured,   inputs: [{signal: airspeed.commanded,   nb: 3}], min_sigma: 0.1,
       regime: [{signal: height.measured, min_abs: 1.5, hold_s: 3.0}, {signal: airspeed.measured, min_abs: 10.0, hold_s: 1.0}]}

    # Actuator-to-motion pairs (the seed's multi-input future work): each body rate from the
    # commands of the actuators that move it (sensing's commanded-only actuator signals, the
    # command in force at the sample), one model per flight phase: the phase is the scheduling
    # variable, as the same rotor command moves the vehicle differently in hover and in cruise,
    # and the transitions between them (tilts and airspeed sweeping) are no phase of either.
    # A command the actuator does not follow (a lost rotor, a stuck surface) is seen twice: as
    # motion the commands do not explain at the onset, and as an explained motion that does not
    # come when the allocator changes that actuator's command after identification. The
    # 0.006 rad/s floor is 2x the one-command pairs': the models learn a still hover's spread,
    # and at 0.003 a braking hover at 5 m/s (the wing's pitching moment, which no linear
    # command model holds) came within 0.1 of the threshold. An alarm needs 1.5 rad/s^2 of
    # angular acceleration the commands do not explain, over the 0.5 s window.
    - name: roll_rate_hover
      output: roll_rate.measured
      inputs: &rotor_commands
        - {signal: rotor_front_right.commanded, nb: 2}
        - {signal: rotor_rear_left.commanded, nb: 2}
        - {signal: rotor_front_left.commanded, nb: 2}
        - {signal: rotor_rear_right.commanded, nb: 2}
      min_sigma: 0.006
      regime: &hover_phase
        - {signal: height.measured, min_abs: 1.5, hold_s: 3.0}
        - {signal: phase.commanded, min_abs: 0.5, max_abs: 1.5, hold_s: 1.0}   # FlightPhase multirotor
    - {name: pitch_rate_hover, output: pitch_rate.measured, inputs: *rotor_commands, min_sigma: 0.006, regime: *hover_phase}
    - name: yaw_rate_hover
      output: yaw_rate.measured
      inputs:
        - {signal: rotor_front_right.commanded, nb: 2}
        - {signal: rotor_rear_left.commanded, nb: 2}
        - {signal: rotor_front_left.commanded, nb: 2}
        - {signal: rotor_rear_right.commanded, nb: 2}
        - {signal: tilt_front_right.commanded, nb: 2}
        - {signal: tilt_rear_left.commanded, nb: 2}
        - {signal: tilt_front_left.commanded, nb: 2}
        - {signal: tilt_rear_right.commanded, nb: 2}
      min_sigma: 0.006
      regime: *hover_phase
    - name: roll_rate_cruise
      output: roll_rate.measured
      inputs:
        - {signal: rotor_front_right.commanded, nb: 2}
        - {signal: rotor_rear_left.commanded, nb: 2}
        - {signal: rotor_front_left.commanded, nb: 2}
        - {signal: rotor_rear_right.commanded, nb: 2}
        - {signal: aileron_left.commanded, nb: 2}
        - {signal: aileron_right.commanded, nb: 2}
      min_sigma: 0.006
      regime: &cruise_phase
        - {signal: height.measured, min_abs: 1.5, hold_s: 3.0}
        - {signal: phase.commanded, min_abs: 2.5, max_abs: 3.5, hold_s: 1.0}   # FlightPhase fixed wing
    - name: pitch_rate_cruise
      output: pitch_rate.measured
      inputs:
        - {signal: rotor_front_right.commanded, nb: 2}
        - {signal: rotor_rear_left.commanded, nb: 2}
        - {signal: rotor_front_left.commanded, nb: 2}
        - {signal: rotor_rear_right.commanded, nb: 2}
        - {signal: elevator.commanded, nb: 2}
      min_sigma: 0.006
      regime: *cruise_phase
    - name: yaw_rate_cruise
      output: yaw_rate.measured
      inputs:
        - {signal: rotor_front_right.commanded, nb: 2}
        - {signal: rotor_rear_left.commanded, nb: 2}
        - {signal: rotor_front_left.commanded, nb: 2}
        - {signal: rotor_rear_right.commanded, nb: 2}
        - {signal: rudder.commanded, nb: 2}
        - {signal: aileron_left.commanded, nb: 2}
        - {signal: aileron_right.commanded, nb: 2}
      min_sigma: 0.006
      regime: *cruise_phase

    # Force pairs: the accelerometer's body specific force from the actuator commands, a static
    # model (na 0: no past output to absorb a force that persists). At rest in a hover the body
    # force is the rotors' thrust and nothing else: x from the tilts (T sin(tilt), linear near
    # upright at hover thrust), z from the rotor commands. A tilt that runs away or stops turns
    # its rotor's thrust where no command put it, and the error persists until the allocator
    # is told; the body rates only see the moment, which the attitude loop cancels. Scored only
    # while the controller commands near-rest (1.5 m/s horizontal, 1 m/s vertical): the wing's
    # drag and lift in a 2 m/s climb or at the end of a back-transition are forces this model
    # has no input for (1 N of vertical drag at the end of a climb raised these pairs in
    # nominal flight). Commanded, not measured, velocity: a failure's own sink (1.5 m/s after a
    # tilt runs away) must not close the gate. Floors at 3x the window mean's accelerometer
    # noise (0.05 m/s^2 per sample, 0.01 over the window): an alarm needs 0.15 m/s^2, 0.75 N,
    # a hover rotor tilted 3.6 deg from its command.
    - name: force_x_hover
      output: accel_x.measured
      na: 0
      inputs:
        - {signal: tilt_front_right.commanded, nb: 2}
        - {signal: tilt_rear_left.commanded, nb: 2}
        - {signal: tilt_front_left.commanded, nb: 2}
        - {signal: tilt_rear_right.commanded, nb: 2}
      min_sigma: 0.03
      regime: &hover_at_rest
        - {signal: height.measured, min_abs: 1.5, hold_s: 3.0}
        - {signal: phase.commanded, min_abs: 0.5, max_abs: 1.5, hold_s: 1.0}   # FlightPhase multirotor
        - {signal: velocity_x.commanded, max_abs: 1.5, hold_s: 2.0}
        - {signal: velocity_y.commanded, max_abs: 1.5, hold_s: 2.0}
        - {signal: velocity_z.commanded, max_abs: 1.0, hold_s: 2.0}
    - {name: force_z_hover, output: accel_z.measured, na: 0, inputs: *rotor_commands, min_sigma: 0.03, regime: *hover_at_rest}

    # Actuator feedback pairs (sensing's `<actuator>_fb`: the command in force beside the ESC
    # thrust estimate or the servo position, valid only where that sensor is fitted, so without
    # feedback these pairs see nothing and cost nothing). The detection paper's commanded vs
    # measured pair at the actuator itself: the command-to-feedback model is the actuator's own
    # lag (rotor spin-up 12.5-25 ms, servo 30-40 ms, both inside the 20 ms model step and na 2),
    # so a lost motor or a servo that runs away or stops raises the pair within its hold, before
    # the vehicle has moved. Floors at ~3x the window mean's sensor noise: ESC speed noise
    # 5 rad/s is 0.16 N of thrust estimate per sample at hover speed (dT = 2 k w dw), 0.03 N over
    # the window; a position sensor's 0.005 rad is 0.001 rad over the window. An alarm needs a
    # mean error of 0.5 N (4 % of a hover rotor's thrust) or 0.015 rad (0.9 deg).
    - {name: rotor_front_right_fb, output: rotor_front_right_fb.measured, inputs: [{signal: rotor_front_right_fb.commanded, nb: 3}], na: 0, min_sigma: 0.2}
    - {name: rotor_rear_left_fb, output: rotor_rear_left_fb.measured, inputs: [{signal: rotor_rear_left_fb.commanded, nb: 3}], na: 0, min_sigma: 0.2}
    - {name: rotor_front_left_fb, output: rotor_front_left_fb.measured, inputs: [{signal: rotor_front_left_fb.commanded, nb: 3}], na: 0, min_sigma: 0.2}
    - {name: rotor_rear_right_fb, output: rotor_rear_right_fb.measured, inputs: [{signal: rotor_rear_right_fb.commanded, nb: 3}], na: 0, min_sigma: 0.2}
    - {name: tilt_front_right_fb, output: tilt_front_right_fb.measured, inputs: [{signal: tilt_front_right_fb.commanded, nb: 3}], na: 0, min_sigma: 0.006}
    - {name: tilt_rear_left_fb, output: tilt_rear_left_fb.measured, inputs: [{signal: tilt_rear_left_fb.commanded, nb: 3}], na: 0, min_sigma: 0.006}
    - {name: tilt_front_left_fb, output: tilt_front_left_fb.measured, inputs: [{signal: tilt_front_left_fb.commanded, nb: 3}], na: 0, min_sigma: 0.006}
    - {name: tilt_rear_right_fb, output: tilt_rear_right_fb.measured, inputs: [{signal: tilt_rear_right_fb.commanded, nb: 3}], na: 0, min_sigma: 0.006}
    - {name: aileron_left_fb, output: aileron_left_fb.measured, inputs: [{signal: aileron_left_fb.commanded, nb: 3}], na: 0, min_sigma: 0.006}
    - {name: aileron_right_fb, output: aileron_right_fb.measured, inputs: [{signal: aileron_right_fb.commanded, nb: 3}], na: 0, min_sigma: 0.006}
    - {name: elevator_fb, output: elevator_fb.measured, inputs: [{signal: elevator_fb.commanded, nb: 3}], na: 0, min_sigma: 0.006}
    - {name: rudder_fb, output: rudder_fb.measured, inputs: [{signal: rudder_fb.commanded, nb: 3}], na: 0, min_sigma: 0.006}

# How the main job hosts the pairs (deploy/run.sh, deploy/docker-compose.yml): one
# vtol-detector process per entry, each a lockstep participant acknowledging under its id.
# One process per pair, the shape of the detection paper (pairs are independent); group
# pairs into one entry to save processes on a small flight computer. The twelve feedback
# pairs share one process: each is a two-parameter actuator check on one signal pair, and a
# process apiece would add twelve lockstep participants for the work of one. The two force
# pairs share one: they are the x and z rows of one model of the rotors' thrust, with one gate.
processes:
  - {id: detector_roll,       pairs: [roll]}
  - {id: detector_pitch,      pairs: [pitch]}
  - {id: detector_yaw,        pairs: [yaw]}
  - {id: detector_roll_rate,  pairs: [roll_rate]}
  - {id: detector_pitch_rate, pairs: [pitch_rate]}
  - {id: detector_yaw_rate,   pairs: [yaw_rate]}
  - {id: detector_velocity_x, pairs: [velocity_x]}
  - {id: detector_velocity_y, pairs: [velocity_y]}
  - {id: detector_velocity_z, pairs: [velocity_z]}
  - {id: detector_airspeed,   pairs: [airspeed]}
  - {id: detector_roll_rate_hover,   pairs: [roll_rate_hover]}
  - {id: detector_pitch_rate_hover,  pairs: [pitch_rate_hover]}
  - {id: detector_yaw_rate_hover,    pairs: [yaw_rate_hover]}
  - {id: detector_roll_rate_cruise,  pairs: [roll_rate_cruise]}
  - {id: detector_pitch_rate_cruise, pairs: [pitch_rate_cruise]}
  - {id: detector_yaw_rate_cruise,   pairs: [yaw_rate_cruise]}
  - {id: detector_force_hover,       pairs: [force_x_hover, force_z_hover]}
  - id: detector_actuator_feedback
    pairs: [rotor_front_right_fb, rotor_rear_left_fb, rotor_front_left_fb, rotor_rear_right_fb,
            tilt_front_right_fb, tilt_rear_left_fb, tilt_front_left_fb, tilt_rear_right_fb,
            aileron_left_fb, aileron_right_fb, elevator_fb, rudder_fb]
