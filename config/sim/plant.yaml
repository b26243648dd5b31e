# Physics settings of the DART plant (sim/): what the plant needs beyond the vehicle
# description in config/vehicle/tiltrotor.yaml. Read by vtol::sim::load_plant_config.
# Units SI, body frame FRD with origin at the centre of gravity.

physics_rate_hz: 1000.0        # rigid-body step; 1 ms keeps the 12.5 ms motor lag well resolved
control_rate_hz: 250.0         # lockstep handshake rate: 4 physics steps per control period

# Each tilting arm is its own DART body (motor, rotor, arm tube) on a revolute joint at the
# rotor hub, centre of mass on the tilt axis. The airframe body gets the remaining mass and
# inertia so the assembly matches the description (mass 5 kg, reference inertia).
arms:
  mass_kg: 0.15                # a 45 N class motor with a 13-14 inch propeller and mount
  inertia_kgm2: 2.0e-4         # about its own centre of mass, isotropic

# In-plane rotor drag (H-force) F = -c w v_perp, the reference Gazebo rotor model's
# rotor_drag_coefficient.
rotor_drag_coefficient: 8.06e-5

contact:
  gear_radius_m: 0.02          # contact spheres; their lowest point is each gear point
  friction_coefficient: 0.8    # gear on grass or asphalt
  restitution: 0.0             # the gear absorbs the touchdown (no bounce)
  # Any ground contact of these boxes is a crash (landing is on the gear only). They must
  # stay above the gear points (checked): fuselage, then wing (span 2 m, as the reference's
  # b = 2.0 m).
  airframe_boxes:
    - size_m: [0.9, 0.16, 0.16]
      centre_body_m: [0.0, 0.0, 0.0]
    - size_m: [0.3, 2.0, 0.03]
      centre_body_m: [-0.02, 0.0, -0.05]

# The plant node (vtol-plant), not the physics: lockstep timing and reporting.
node:
  resend_after_s: 1.0          # a step's acks or command missing this long (wall clock): re-send the step
  give_up_after_s: 30.0        # still missing after this long, or not discovered before step 0: exit 1
  end_after_crash_s: 1.0       # simulated time from a crash to the final step
  status_period_s: 1.0         # simulated time between ComponentStatus samples
  # With --wait-readers N: once N readers of VehicleState and SimStep are matched, wait this
  # long more before step 0. Discovery is asymmetric (the plant can see a recorder's reader
  # before that reader knows the plant) and a volatile reader loses what came before it
  # matched; late matches of up to ~0.4 s were seen on a loaded 2-core machine.
  observer_settle_s: 0.5

# When ActuatorCommands stop (realtime only: in lockstep the plant waits for every command).
# The last command is held for hold_s of plant time, as ESCs and servos keep their last PWM
# value; then the failsafe: stop_rotors cuts every rotor to its minimum thrust (an ESC's
# signal-loss shutdown) while tilts and surfaces stay where they are, hold keeps holding.
# A restarted allocator or controller answers within hold_s (docs/DEPLOYMENT.md,
# "Supervision and restarts"); a dead stack does not fly on. Read by
# vtol::sim::parse_command_loss_config.
command_loss:
  hold_s: 1.0                  # plant time the last command is held
  failsafe: stop_rotors        # hold | stop_rotors
  report_after_s: 0.1          # commands older than this are a loss (logged, counted); the command QoS deadline
