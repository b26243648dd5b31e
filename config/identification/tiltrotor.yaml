# Fault identification of the tiltrotor (components/identification): which actuator failed,
# how (loss, lock) and at what value, from what the vehicle measures. Two sources of
# evidence, each with its own trigger; see docs/IDENTIFICATION.md for the method.

# Actuator feedback, where SensorData marks it valid (ESC thrust estimate, servo position),
# compared with the command through the actuator's own lag (vehicle file time constants).
feedback:
  rotor_loss:
    min_expected_thrust_n: 1.0        # below this a rotor's ratio is noise: no judgement
    max_thrust_ratio: 0.75            # feedback / expected below this counts as loss evidence
    persistence_s: 0.02               # evidence on every sample for this long -> LOSS
    lost_below_ratio: 0.3             # a ratio below this is reported as efficiency 0 (a lost
                                      # rotor is spinning down: the allocator removes it)
    value_update: 0.05                # reported efficiency refreshed when it falls this much
  servo_lock:
    min_disagreement_rad: 0.05        # |feedback - expected| above this counts as lock evidence
                                      # (about 3 deg, 10 x the potentiometer noise)
    persistence_s: 0.06               # evidence on every sample for this long -> LOCK
    value_update_rad: 0.02            # reported stuck angle refreshed when it moves this much,
    value_time_constant_s: 0.02       # the position low-passed (noise 0.005 rad -> ~0.002)

# Model-based wrench residual for actuators without valid feedback: the measured body wrench
# (mass x specific force, inertia x angular acceleration + gyroscopic term) minus the
# airframe's estimated aerodynamics minus the effectiveness model's wrench of the expected
# actuator state. A change of it is matched against each candidate actuator's signature.
residual:
  min_airspeed_mps: 12.0              # below, surfaces move no air: the path sleeps
  aero_fade_start_mps: 3.0            # airframe aerodynamics estimate, faded in over
  aero_fade_full_mps: 8.0             # this airspeed range (as the controller's estimate)
  wind_time_constant_s: 30.0          # its flow: GNSS velocity less the mean wind, learned while no
                                      # fit runs (pitot along the nose, as the controller's) over
                                      # far longer than the turbulence's 1-3 s and a fault's
                                      # transient, which the wind hypotheses and the fit take;
                                      # 0: none, and a crab in a crosswind reads as sideslip
  window_s: 0.04                      # angular acceleration by differences over this window
  # Residual weights: about the residual's spread per axis in nominal cruise (body x, y, z).
  # Heave is the noisiest: the airframe estimate's angle of attack comes from GNSS velocity.
  force_scale_n: [0.3, 0.3, 3.0]
  moment_scale_nm: [0.05, 0.15, 0.1]
  baseline_time_constant_s: 1.0       # slow mean of the residual: the model's own mismatch
  baseline_delay_s: 0.2               # the baseline used is this old (onset not absorbed)
  trigger_threshold: 6.0              # weighted norm of (residual - baseline) ...
  trigger_persistence_s: 0.04         # ... above the threshold on every sample this long
  fit_window_s: 0.1                   # hypotheses fitted over this much data after onset
  max_fit_window_s: 1.0               # undecided after this: evidence dropped, trigger re-armed
  min_explained_fraction: 0.75        # the best hypothesis explains this much of the change
  min_confidence: 0.2                 # 1 - SSE_best / SSE_runner_up
  lock_range_margin_rad: 0.05         # a fitted stuck angle this far outside travel is no fit
  loss_efficiency_margin: 0.1         # a fitted efficiency this far outside [0, 1] is no fit
  rearm_hold_s: 1.0                   # after a report (or a dropped fit), wait this long
  resume_after_dropped_fit: true      # a fit that named nothing re-arms at once, from the
                                      # residual as it is (gusts trigger every 1-3 s: a hold
                                      # and warm-up after each left the path deaf 2.2 s in 3)
  wind_hypotheses: true               # an unseen gust (air velocity along body y, z that GNSS
                                      # and pitot do not show) competes with every actuator:
                                      # a change a gust explains better names nothing
  further_fault:                      # a second actuator, named while another already is: after
    fit_window_s: 0.3                 # a failure the vehicle flies near saturation, where the model
    min_explained_fraction: 0.9       # is poorest, and two failures are far rarer than one (fits
    min_confidence: 0.8               # on 0.1 s named healthy ailerons in gusty cruise, 0.79-0.87)

# The same residual rotor-borne (hover, slow legs), for rotors and tilts without feedback:
# in hover the surfaces move no air, so they are no candidates there. A lost or weakened
# rotor is a step of heave force with its own signs of roll and pitch moment (its arm) and
# of yaw moment (its spin); a stuck tilt a horizontal force and yaw moment of its rotor's
# thrust pointing elsewhere than commanded. Sleeps in transition (between
# max_ground_speed_mps and residual.min_airspeed_mps) and on or near the ground.
hover_residual:
  max_ground_speed_mps: 5.0           # rotor-borne: GNSS ground speed below this
  min_thrust_to_weight: 0.2           # on the ground: expected vertical rotor thrust below this
  ground_min_specific_force_ratio: 0.8  # x weight while the specific force is above this x g
                                      # (something holds the vehicle; in the air it falls)
  contact_min_support_to_weight: 2.0  # or the specific force exceeds the expected rotor thrust
                                      # by this x weight: a touchdown's impact (7-18 W in the
                                      # IMU sample at 0.7 m/s; no actuator fault adds lift, and
                                      # below residual.min_airspeed_mps the wing carries a
                                      # weight at most)
  min_height_m: 2.0                   # above the ground level last seen (take-off, landing:
                                      # a ground contact is no actuator); any height if never
  height_time_constant_s: 0.5         # GNSS altitude low-pass (0.8 m vertical noise)
  window_s: 0.012                     # angular acceleration over 3 steps (a loss kills in 0.1 s)
  force_scale_n: [0.3, 0.3, 1.5]      # about the nominal hover spread per axis; heave
  moment_scale_nm: [0.1, 0.1, 0.15]   # as wind on the wing makes it (gusty hover: 4 N rms)
  baseline_time_constant_s: 0.5
  baseline_delay_s: 0.1
  trigger_threshold: 5.0
  trigger_persistence_s: 0.008
  fit_window_s: 0.008
  max_fit_window_s: 0.5
  min_explained_fraction: 0.75
  min_confidence: 0.3
  lock_range_margin_rad: 0.05
  loss_efficiency_margin: 0.1
  rearm_hold_s: 0.3
  resume_after_dropped_fit: false     # resumed, the gusty hover's extra fits named a healthy
                                      # tilt 20 s after the right report (seeds 5 and 7)
  wind_hypotheses: true
  further_fault:                      # as wing-borne (a 2-sample fit named a healthy tilt stuck
    fit_window_s: 0.1                 # 0.9 s after a rotor loss in the gusty hover, explaining
    min_explained_fraction: 0.9       # 0.79 of the change)
    min_confidence: 0.8
  # After a report the value is refitted (a stuck tilt still slewing to where it stuck, no
  # faster than its slew limit; a rotor still spinning down) and re-reported when it moved
  # this much.
  follow_time_constant_s: 0.012
  follow_duration_s: 1.5              # at most; until the value moved less than an update
  follow_settle_s: 0.04               # over this (arrived: 0.5 rad/s, a quarter of the slew)
  follow_update_rad: 0.02
  follow_update_efficiency: 0.05

# The detectors' alarms (vtol-detector's Alarm topic) fused with the residual paths. An
# alarm says the vehicle stopped tracking its commands, not which actuator: it never names
# one alone. A raise that no fit has used starts one on a residual change of start_fraction
# x the path's trigger_threshold (a fault too small or too slow for the trigger alone), and
# accepted on the path's own thresholds; a fault named within window_s of an alarm's onset
# (before or after it) carries the detector_alarm evidence bit.
alarms:
  enabled: true
  window_s: 1.0                       # the detectors' holds are 0.2-3 s (config/detection)
  start_fraction: 0.5
