# Control allocation: the per-step problem (Eq. 1-2 of the allocation paper, Mousaei et
# al., IROS 2022) and the solver that solves it. Read by components/allocation
# (load_allocation_config); every field is required.
#
# Actuators are normalised by their range (thrust / max thrust, angle / angle range) and
# the wrench by the vehicle (forces by the weight, moments by weight x largest rotor arm),
# so the weights below are dimensionless and need no change when the vehicle's numbers do.

solver: ipopt                  # ipopt | ipopt_default | ipopt_nlp | active_set | pinv | least_norm

control_period_s: 0.004        # rate limits act over one control step (250 Hz)
airspeed_time_constant_s: 0.5  # the dynamic pressure's airspeed: the pitot (50 Hz, 0.3 m/s of noise) completed by the
                               # acceleration along the flight path, as the controller's (sensing::AirspeedFilter); raw,
                               # each pitot sample stepped a locked elevator's moment, and the rotors followed
solve_budget_us: 2000          # deadline of one solve: over it, the best feasible point found is used

cost:
  trim_weight:                 # R of Eq. 1: distance from the trim
    rotor_thrust: 1.0
    tilt: 1.0
    surface: 0.5
  change_weight:               # penalty on the change from the previous command; each a number or one per flight phase
    rotor_thrust: 0.1
    tilt:                      # wing-borne a tilt turns a propeller of a few newtons, little wrench per radian: at 0.1
      ground: 0.1              # the moment demand's step-to-step noise slewed the tilts at their rate limit (4.7 rad/s
      multirotor: 0.1          # after a locked elevator, 0.4 before it). 1e5: one rate-limited step costs what a ~3 mNm
      transition_to_fw: 0.1    # moment error does, so a tilt moves for a lasting need or in a saturation, the fast part
      fixed_wing: 1.0e5        # of the demand goes to the rotors' thrust. Not in the transitions, whose schedule the
      transition_to_mc: 0.1    # tilts follow, nor rotor-borne, where they carry the yaw
      landing: 0.1
    surface: 0.1
  unmet_moment_change_weight_cap: 0.1  # after a step that left a moment unmet no change weight is above this: the
                               # attitude needs every actuator at its rate (held wing-borne tilts left a locked elevator's
                               # pitch unmet for longer: 30 deg of attitude error instead of 18 in one seed). Not for an
                               # unmet force: released by one, the tilts chased a force's step noise (a unit test)

tracking:
  penalty: 1.0e5               # wrench error weight against the cost: a reachable wrench is met to ~1e-5
  axis_priority: [1.0, 1.0, 1.0, 1000.0, 1000.0, 1000.0]   # Fx Fy Fz Mx My Mz: attitude before thrust
  saturation_tolerance: 1.0e-4 # normalised wrench error above which the outcome is "saturated"

trim:
  surface_rad: 0.0             # neutral surfaces
  thrust_weight_fraction:      # collective thrust trim by flight phase, fraction of the weight
    ground: 0.0
    multirotor: 1.0
    transition_to_fw: 0.6
    fixed_wing: 0.1
    transition_to_mc: 0.6
    landing: 1.0

faults:
  lost_rotor_tilt_rad: 0.0     # a lost motor's tilt is driven here, as in the paper

weak_actuators:                # hold their trim (extra trim weight hold x s^2, s the shortfall below the threshold); a
  surface_authority:           # saturated axis drove them bang-bang to a stop. A surface below this authority (largest
    ground: 0.2                # wrench of its column over its range, fraction of the wrench scale; 0.05 is ~5 m/s of
    multirotor: 0.2            # airspeed, 0.2 ~10 m/s). Rotor-borne the rotors carry the moments: at 0.05 a gusty
    transition_to_fw: 0.05     # hover's 5-7 m/s freed the surfaces and a saturated axis swung them. In the transitions
    fixed_wing: 0.05           # they are part of the blend (on a stop, the pitch moment of a back-transition at 7 m/s
    transition_to_mc: 0.05     # with a tilt locked forward)
    landing: 0.2
  surface_hold_weight: 1.0e6
  surface_change_hold_weight: 1.0e7  # a weak surface also holds its last command (extra change weight x s^2): what a
                               # saturation coming and going step to step moved it to, it leaves slowly
  idle_thrust_fraction: 0.05   # the tilt of a rotor below this fraction of the phase's rotor thrust trim (the partner of
  idle_tilt_hold_weight:       # a lost motor in hover: its wandering set the settling time; wing-borne the two rotors a
    ground: 0.0                # locked aileron's roll trim leaves idle, whose tilts a saturated roll swung at 2.5-2.7
    multirotor: 1.0e4          # rad/s). Not in the transitions, where an idle rotor's tilt is how it comes back (a
    transition_to_fw: 0.0      # locked elevator's pitch trim once lost the vehicle in 3 of 5 seeds held there; wing-
    fixed_wing: 1.0e4          # borne it no longer does since the energy loop's pitch setpoint is slewed)
    transition_to_mc: 0.0
    landing: 1.0e4
  idle_tilt_aim:               # after a saturated step, an idle rotor's tilt turns to where its thrust would cut the unmet
    ground: false              # wrench (vtol/allocation/idle_tilt_aim.hpp): at zero thrust the linearised problem has no
    multirotor: false          # column for the tilt, and a rotor scheduled 30 deg forward stayed idle while the vehicle
    transition_to_fw: true     # could not brake (a front tilt locked in the back-transition). Not rotor-borne, where an
    fixed_wing: false          # idle rotor's tilt is held (above)
    transition_to_mc: true
    landing: false

relinearisation:               # sequential QP: linearise again about the solution's rotor thrusts when they land far
  max_passes: 1                # from the measured ones the problem was linearised about (one pass removes the
  threshold: 0.005             # three-rotor limit cycle); fraction of the thrust range (0.01 lets part of it back)

active_bound_tolerance: 1.0e-6 # fraction of an actuator's range within which a limit counts as active
active_set_max_iterations: 100 # working-set changes of the active-set reference

ipopt:                         # the tuned linearised solver ("ipopt"); see docs/BENCHMARKS.md
  linear_solver: dense_ldl     # dense_ldl (our LDL^T behind the MA27 interface) | mumps
  tol: 1.0e-8
  max_iter: 60
  warm_start: true             # from the previous primal and dual solution
  mehrotra: false              # predictor-corrector: fewer iterations, but it can cycle (measured)
  mu_strategy: monotone
  mu_init: 1.0e-7              # a warm start is already close to the central path
  warm_start_bound_push: 1.0e-3
  warm_start_mult_bound_push: 1.0e-3
  relinearised_start:          # a step's re-linearised pass starts at the first pass's primal-dual solution, nearly optimal
    mu_init: 1.0e-9            # for a problem that differs only about the rotors' tilts: barely pushed off the bounds (also
    warm_start_bound_push: 1.0e-9       # warm_start_bound_frac), with a barrier near the tolerance (2.1 instead of 3.4
    warm_start_mult_bound_push: 1.0e-9  # iterations on the benchmark set; 1e-8 and 1e-10 gave 2.4 and 2.3)
  options:                     # further Ipopt options, by name
    min_refinement_steps: 0    # the dense factorisation is exact enough; Ipopt still refines on need
    fast_step_computation: "yes"  # no residual check of each KKT solve: the dense LDL^T is exact (3.6 % fewer instructions)
    kappa_d: 0.0               # no linear damping: no variable has a one-sided bound (2.3 %)
    accept_every_trial_step: "yes"  # convex QP: the fraction-to-boundary step needs no filter line search
    acceptable_iter: 0         # only the tolerance above ends a solve, no "acceptable" early stop

ipopt_nlp:                     # the exact nonlinear formulation ("ipopt_nlp")
  linear_solver: dense_ldl
  tol: 1.0e-8
  max_iter: 60
  warm_start: true
  mehrotra: false              # not for a nonconvex problem
  mu_strategy: monotone
  mu_init: 1.0e-7
  warm_start_bound_push: 1.0e-3
  warm_start_mult_bound_push: 1.0e-3
  options:
    min_refinement_steps: 0
