# One service per component, all from the same image, on one bridge network (multicast
# discovery works across containers there). Every service starts its component through
# deploy/component.sh, as deploy/run.sh does: the scenario decides the plant's file and
# duration, each component's configuration files and the lockstep set, so the two ways of
# running the stack fly the same flight.
#
#   SCENARIO=hover_motor_loss KNOWLEDGE=known docker-compose -f deploy/docker-compose.yml up
#
# Identified runs add the identifier (profile "identified"); the plant then waits for it:
#
#   SCENARIO=hover_motor_loss KNOWLEDGE=identified docker-compose -f deploy/docker-compose.yml --profile identified up
#
# Further settings (deploy/component.sh): MODE=realtime, SENSORS=config/sensing/X.yaml,
# SOLVER=NAME. The detectors service runs one vtol-detector process per entry of
# config/detection/tiltrotor.yaml's processes: block.
version: "3.8"

x-component: &component
  image: vtol-ftc:latest
  build:
    context: ..
    dockerfile: deploy/Dockerfile
  environment:
    VTOL_DOMAIN_ID: "${VTOL_DOMAIN_ID:-0}"
    CYCLONEDDS_URI: "file:///opt/vtol-ftc/config/dds/cyclonedds-container.xml"
    SCENARIO: "${SCENARIO:-hover_motor_loss}"
    KNOWLEDGE: "${KNOWLEDGE:-known}"
    MODE: "${MODE:-lockstep}"
    SENSORS: "${SENSORS:-}"
    SOLVER: "${SOLVER:-}"
  networks: [vtol]
  volumes:
    - ../out:/opt/vtol-ftc/out

services:
  recorder:
    <<: *component
    command: ["deploy/component.sh", "recorder"]
  allocator:
    <<: *component
    command: ["deploy/component.sh", "allocator"]
  controller:
    <<: *component
    command: ["deploy/component.sh", "controller"]
  sensing:
    <<: *component
    command: ["deploy/component.sh", "sensing"]
  detectors:
    <<: *component
    command: ["deploy/component.sh", "detectors"]
  identifier:
    <<: *component
    profiles: [identified]
    command: ["deploy/component.sh", "identifier"]
  scenario:
    <<: *component
    command: ["deploy/component.sh", "scenario"]
  plant:
    <<: *component
    depends_on: [recorder, allocator, controller, sensing, detectors, scenario]
    command: ["deploy/component.sh", "plant"]

networks:
  vtol:
    driver: bridge
