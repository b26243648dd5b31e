# Topic names, their IDL types and their QoS: the one place the stack declares them.
# Profiles follow the design's QoS intent table. Durations in ms.

profiles:
  truth:            # plant ground truth: newest wins, losing one is harmless
    reliability: best_effort
    history: keep_last
    depth: 1
  sensor:           # what control flies on: must arrive, newest wins, silence is visible
    reliability: reliable
    history: keep_last
    depth: 1
    deadline_ms: 100
  signal:           # detector input: every frame matters to the RLS fits
    reliability: reliable
    history: keep_last
    depth: 64
  setpoint:
    reliability: reliable
    history: keep_last
    depth: 1
    deadline_ms: 100
  command:          # allocator -> plant: a silent allocator must be noticed
    reliability: reliable
    history: keep_last
    depth: 1
    deadline_ms: 100
    liveliness_lease_ms: 500
  # The command readers that need a given step's command (the plant's; the ActuatorCommand
  # joins of sensing, identifier and scenario): a command from a second writer (a rogue's, a
  # restarted allocator's first) is not overwritten unseen before it is taken. The plant still
  # applies only the newest (realtime) or its own step's (lockstep).
  command_every:
    reliability: reliable
    history: keep_last
    depth: 16
    deadline_ms: 100
    liveliness_lease_ms: 500
  residual:
    reliability: reliable
    history: keep_last
    depth: 64
  alarm:            # alarms are events: none may be dropped
    reliability: reliable
    history: keep_all
  fault:            # fault knowledge: late joiners (a restarted allocator) must get it
    reliability: reliable
    history: keep_all
    durability: transient_local
    durability_service_depth: 16
  feedback:         # allocator -> controller saturation feedback: a lockstep step waits for it
    reliability: reliable
    history: keep_last
    depth: 4
  status:
    reliability: best_effort
    history: keep_last
    depth: 4
  lockstep:         # the handshake: reliable, every step
    reliability: reliable
    history: keep_last
    depth: 16
  run_end:          # the final step, once: every hosted component ends on it, a late joiner too
    reliability: reliable
    history: keep_last
    depth: 1
    durability: transient_local
  component_status:
    reliability: reliable
    history: keep_last
    depth: 1
    durability: transient_local
  component_status_log:   # a reader that must see every state, STARTING included (the judge's restarts)
    reliability: reliable
    history: keep_all
    durability: transient_local

topics:
  VehicleState:     {type: VehicleState, profile: truth}
  ActuatorState:    {type: ActuatorState, profile: truth}
  SensorData:       {type: SensorData, profile: sensor}
  SignalFrame:      {type: SignalFrame, profile: signal}
  ControlSetpoint:  {type: ControlSetpoint, profile: setpoint}
  WrenchSetpoint:   {type: WrenchSetpoint, profile: setpoint}
  ActuatorCommand:  {type: ActuatorCommand, profile: command}
  PairResidual:     {type: PairResidual, profile: residual}
  Alarm:            {type: Alarm, profile: alarm}
  FaultReport:      {type: FaultReport, profile: fault}
  AllocationStatus: {type: AllocationStatus, profile: feedback}
  FaultInjection:   {type: FaultInjection, profile: fault}
  SimStep:          {type: SimStep, profile: lockstep}
  SimEnd:           {type: SimStep, profile: run_end}      # the final SimStep alone: hosts read it, not every step
  StepAck:          {type: StepAck, profile: lockstep}
  ComponentStatus:  {type: ComponentStatus, profile: component_status}
