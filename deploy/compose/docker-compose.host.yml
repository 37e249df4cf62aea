# The four heli services on the host's network and IPC namespace: DDS over shared memory with
# data-sharing between the containers (Fast DDS decides "same host" from the network
# interfaces, and shared memory needs the host's /dev/shm: both `network_mode: host` and
# `ipc: host`), profile shm, which has no network transport at all. Lowest latency; the
# containers see every host interface, so only the host profiles (shm, udp_loopback) are used.
#
#   docker-compose -f deploy/compose/docker-compose.host.yml up -d --build
#
# Settings as in docker-compose.yml; HELI_PROFILE defaults to shm here.
version: "3.9"

x-heli: &heli
  image: localhost/heli:latest
  build:
    context: ../..
    dockerfile: deploy/Dockerfile
    args:
      BASE_IMAGE: ${BASE_IMAGE:-debian:bookworm}
  network_mode: host
  ipc: host
  restart: "no"

x-args: &args >-
  --scenario deploy/scenarios/${HELI_SCENARIO:-paper.yaml}
  --mode ${HELI_MODE:-lockstep}
  --domain ${HELI_DOMAIN_ID:-42}
  --run-id ${HELI_RUN_ID:-1}
  --profile ${HELI_PROFILE:-shm}
  --security ${HELI_SECURITY:-auto}
  --security-dir /security

services:
  plant:
    <<: *heli
    command: ["sh", "-c", "exec heli-plant $$HELI_ARGS"]
    environment: {HELI_ARGS: *args}
    volumes:
      - ${HELI_PKI_DIR:-../../build/security}/hosts/plant:/security:ro
  sensors:
    <<: *heli
    command: ["sh", "-c", "exec heli-sensors $$HELI_ARGS"]
    environment: {HELI_ARGS: *args}
    volumes:
      - ${HELI_PKI_DIR:-../../build/security}/hosts/sensors:/security:ro
  controller:
    <<: *heli
    command: ["sh", "-c", "exec heli-controller $$HELI_ARGS"]
    environment: {HELI_ARGS: *args}
    volumes:
      - ${HELI_PKI_DIR:-../../build/security}/hosts/controller:/security:ro
  supervisor:
    <<: *heli
    command: ["sh", "-c", "exec heli-supervisor $$HELI_ARGS --out /out"]
    environment: {HELI_ARGS: *args}
    volumes:
      - ${HELI_OUT_DIR:-heli-out}:/out
      - ${HELI_PKI_DIR:-../../build/security}/hosts/supervisor:/security:ro

volumes:
  heli-out:
