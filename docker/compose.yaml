# Umbra's distributed runtime in containers: one supervisor, one simulated
# hardware bridge and N agents that claim their robot ids, all on one bridge
# network, DDS over UDPv4 (the umbra_network profile). docs/containers.md has
# the commands for Docker and Podman.
#
#   docker compose -f docker/compose.yaml up --scale agent=10
#   UMBRA_AGENTS=10 podman-compose -f docker/compose.yaml -p umbra up -d supervisor sim agent
#
# Settings (environment variables, all optional):
#   UMBRA_SCENARIO  scenario file on the host, relative to this folder
#                   (default ../scenarios/default.yaml)
#   UMBRA_RUN       name of the run directory in the "runs" volume (default: run)
#   UMBRA_EXPECT    live agents the supervisor waits for (default 0: every robot)
#   UMBRA_AGENTS    agent replicas without --scale (default 1; podman-compose
#                   1.0 ignores --scale and reads only this)
#   UMBRA_DOMAIN    DDS domain id (default 0)
#   UMBRA_IMAGE     image name (default localhost/umbra:latest)
#   UMBRA_BASE      base image of the build (default debian:bookworm-slim)
#   UMBRA_NETWORK   name of the bridge network (default umbra)
#   ROS_DISCOVERY_SERVER  discovery:11811 to discover through the optional
#                   Discovery Server (service "discovery") instead of multicast

x-umbra: &umbra
  image: ${UMBRA_IMAGE:-localhost/umbra:latest}
  build:
    context: ..
    dockerfile: docker/Dockerfile
    target: runtime
    args:
      BASE: ${UMBRA_BASE:-debian:bookworm-slim}
  environment:
    - UMBRA_DOMAIN=${UMBRA_DOMAIN:-0}
    # Passed on only when set where compose runs.
    - ROS_DISCOVERY_SERVER
  networks:
    - umbra
  # Agents that stop are not restarted: an agent that finds no free id exits 2.
  restart: "no"

services:
  supervisor:
    <<: *umbra
    command:
      - umbra
      - supervise
      - /mission/scenario.yaml
      - --out
      - /runs/${UMBRA_RUN:-run}
      - --expect
      - "${UMBRA_EXPECT:-0}"
      - --quiet
    volumes:
      - ${UMBRA_SCENARIO:-../scenarios/default.yaml}:/mission/scenario.yaml:ro
      - runs:/runs

  sim:
    <<: *umbra
    command: [umbra-sim]

  agent:
    <<: *umbra
    # No --id: each replica claims a free robot id of the mission.
    command: [umbra-agent]
    deploy:
      replicas: ${UMBRA_AGENTS:-1}

  # Optional Fast DDS Discovery Server (`--profile discovery`; podman-compose
  # 1.0 ignores profiles: name the services to start). Start it first, then
  # the others with ROS_DISCOVERY_SERVER=discovery:11811: clients resolve the
  # name once, when they start. It is an Umbra process (`umbra status` with
  # docker/discovery_server.xml): fast-discovery-server 2.9.1 crashes on
  # Umbra's type information.
  discovery:
    <<: *umbra
    profiles: [discovery]
    # Not ROS_DISCOVERY_SERVER: the server must not list itself as a remote server.
    environment:
      - UMBRA_DOMAIN=${UMBRA_DOMAIN:-0}
    command:
      - sh
      - -c
      - >-
        exec umbra status --profiles /usr/local/share/umbra/discovery_server.xml
        --transport umbra_discovery_server > /dev/null

networks:
  umbra:
    name: ${UMBRA_NETWORK:-umbra}
    driver: bridge

volumes:
  runs:
