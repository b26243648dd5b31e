# deploy/run.sh's supervisor: what happens when a component of a run dies (read by
# vtol-supervision, tools/supervision). Every component is named.
#   restart: never | on-failure (a non-zero exit or a signal; a clean exit at the final step
#            is never restarted, and nothing is restarted once the plant has ended)
#   max_restarts: restarts allowed in one run; the next death is final
#   backoff_s: wait before the first restart, doubled for each one after
# What a restart keeps and loses, and the measured gaps: docs/DEPLOYMENT.md, "Supervision and
# restarts".
components:
  recorder:   {restart: never}        # a new recorder would start its CSVs again: the recording ends
  plant:      {restart: never}        # the plant is the world: its end is the run's end
  scenario:   {restart: never}        # the judge and the known-failure FaultReport's writer
  sensing:    {restart: on-failure, max_restarts: 3, backoff_s: 0.0}
  controller: {restart: on-failure, max_restarts: 3, backoff_s: 0.0}   # the plant holds the last command meanwhile
  allocator:  {restart: on-failure, max_restarts: 3, backoff_s: 0.0}
  identifier: {restart: on-failure, max_restarts: 3, backoff_s: 0.5}
  detector:   {restart: on-failure, max_restarts: 3, backoff_s: 0.5}  # each detector process
