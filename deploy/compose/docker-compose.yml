# The four heli services, each in its own container, on a user-defined bridge network; the
# supervisor writes the run's recording and report into the volume heli-out (or into the host
# folder HELI_OUT_DIR). Build context: the repository root. README, "Containers".
#
#   docker-compose -f deploy/compose/docker-compose.yml up -d --build
#   docker-compose -f deploy/compose/docker-compose.yml logs -f supervisor
#   docker-compose -f deploy/compose/docker-compose.yml down -v
#
# Settings (environment, with defaults): HELI_SCENARIO (paper.yaml: a file of
# deploy/scenarios/), HELI_MODE (lockstep | realtime), HELI_DOMAIN_ID (42), HELI_RUN_ID (1),
# HELI_PROFILE (compose_bridge: DDS discovery by multicast inside this network;
# compose_bridge_ds: through the Discovery Server container, start it with
# `--profile discovery-server`), BASE_IMAGE (debian:bookworm), HELI_OUT_DIR (a host folder
# instead of the volume), HELI_SECURITY (auto = encrypt on this network; off, auth, sign),
# HELI_PKI_DIR (build/security: deploy/security/make_pki.sh's folder; each container mounts only
# its own identity's hosts/NAME/ subfolder, read-only). Lowest latency: docker-compose.host.yml (host network, shared memory).
version: "3.9"

x-heli: &heli
  image: localhost/heli:latest
  build:
    context: ../..
    dockerfile: deploy/Dockerfile
    args:
      BASE_IMAGE: ${BASE_IMAGE:-debian:bookworm}
  networks: [heli]
  restart: "no"

x-args: &args >-
  --scenario deploy/scenarios/${HELI_SCENARIO:-paper.yaml}
  --mode ${HELI_MODE:-lockstep}
  --domain ${HELI_DOMAIN_ID:-42}
  --run-id ${HELI_RUN_ID:-1}
  --profile ${HELI_PROFILE:-compose_bridge}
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
  # Discovery Server (fastdds-tools) at a fixed address, for HELI_PROFILE=compose_bridge_ds.
  discovery:
    <<: *heli
    profiles: [discovery-server]
    # The server program itself (`fastdds discovery` is a Python wrapper that does not pass the
    # stop signal on) and SIGINT, its clean stop: `down` then takes no 10 s kill timeout.
    command: ["fast-discovery-server", "-i", "0", "-l", "172.30.42.2", "-p", "11811"]
    stop_signal: SIGINT
    networks:
      heli:
        ipv4_address: 172.30.42.2

networks:
  heli:
    ipam:
      config:
        - subnet: 172.30.42.0/24

volumes:
  heli-out:
