# No component is restarted: a death is final (deploy/run.sh --supervision
# config/deploy/no_restarts.yaml). What the stack does without supervision, as in
# MainJob.AnAllocatorKilledInFlightIsJudgedToThePlantsEnd.
components:
  recorder:   {restart: never}
  plant:      {restart: never}
  scenario:   {restart: never}
  sensing:    {restart: never}
  controller: {restart: never}
  allocator:  {restart: never}
  identifier: {restart: never}
  detector:   {restart: never}
