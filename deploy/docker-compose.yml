# One service per component, all from the same image, on one bridge network (multicast
# discovery works across containers there). Lockstep: the plant waits for sensing,
# controller, allocator and scenario at every step, exactly as deploy/run.sh runs them.
#
#   SCENARIO=hover_motor_loss KNOWLEDGE=known docker-compose -f deploy/docker-compose.yml up
#
# Identified runs add the identifier (profile "identified") to the services and to the
# plant's lockstep set:
#
#   SCENARIO=hover_motor_loss KNOWLEDGE=identified LOCKSTEP=sensing,controller,allocator,scenario,identifier \
#     docker-compose -f deploy/docker-compose.yml --profile identified up
#
# The plant's scenario file and duration come from `vtol-scenario --describe`; here they
# are given by SIM_FILE and DURATION_S (defaults: the hover motor-loss scenario).
version: "3.8"

x-component: &component
  image: vtol-ftc:latest
  build:
    context: ..
    dockerfile: deploy/Dockerfile
  environment:
    VTOL_DOMAIN_ID: "${VTOL_DOMAIN_ID:-0}"
    CYCLONEDDS_URI: "file:///opt/vtol-ftc/config/dds/cyclonedds-container.xml"
  networks: [vtol]
  volumes:
    - ../out:/opt/vtol-ftc/out

services:
  recorder:
    <<: *component
    command: ["vtol-topic", "record", "--all", "--until-final-step",
              "--out", "out/${SCENARIO:-hover_motor_loss}/${KNOWLEDGE:-known}/recording"]
  allocator:
    <<: *component
    command: ["vtol-allocator"]
  controller:
    <<: *component
    command: ["vtol-controller", "--mission", "config/scenarios/${SCENARIO:-hover_motor_loss}.yaml", "--allocation-feedback"]
  sensing:
    <<: *component
    command: ["vtol-sensing", "--expect-setpoints"]
  identifier:
    <<: *component
    profiles: [identified]
    command: ["vtol-identifier"]
  scenario:
    <<: *component
    command: ["vtol-scenario", "--scenario", "config/scenarios/${SCENARIO:-hover_motor_loss}.yaml",
              "--knowledge", "${KNOWLEDGE:-known}",
              "--summary", "out/${SCENARIO:-hover_motor_loss}/${KNOWLEDGE:-known}/summary.json"]
  plant:
    <<: *component
    depends_on: [recorder, allocator, controller, sensing, scenario]
    command: ["vtol-plant", "--scenario", "${SIM_FILE:-config/sim/motor_lost_hover.yaml}",
              "--duration", "${DURATION_S:-20}",
              "--mode", "lockstep", "--lockstep", "${LOCKSTEP:-sensing,controller,allocator,scenario}"]

networks:
  vtol:
    driver: bridge
