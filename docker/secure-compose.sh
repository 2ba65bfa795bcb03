#!/usr/bin/env bash
# A compose file for a secure team (docs/security.md): one service per
# identity, each mounting only its own bundle (`umbra keys export`) read-only
# at /secure, where UMBRA_SECURE points. The CA key stays in KEYSTORE.
#
#   docker/secure-compose.sh KEYSTORE OUT_DIR A-B
#
# Needs identities supervisor, bridge and robot-A … robot-B in KEYSTORE
# (umbra keys issue KEYSTORE --robots A-B --supervisor --bridge). Writes
# OUT_DIR/bundles/NAME and OUT_DIR/compose.secure.yaml; run it like
# docker/compose.yaml (same settings: UMBRA_SCENARIO as an absolute path,
# UMBRA_RUN, UMBRA_DOMAIN, UMBRA_IMAGE, UMBRA_NETWORK):
#
#   docker compose -f OUT_DIR/compose.secure.yaml up
#
# UMBRA_BIN names the umbra program that exports the bundles (default: umbra
# on PATH). Exit 2 on bad input.
set -euo pipefail

die() { echo "secure-compose: $*" >&2; exit 2; }
(($# == 3)) || die "usage: $0 KEYSTORE OUT_DIR A-B"
keystore=$1 out=$2 range=$3
umbra=${UMBRA_BIN:-umbra}
[[ $range =~ ^([0-9]+)-([0-9]+)$ ]] || die "robot ids '$range': expected A-B"
first=${BASH_REMATCH[1]} last=${BASH_REMATCH[2]}
((first >= 1 && first <= last)) || die "robot ids '$range': expected 1 <= A <= B"
[[ -d $keystore ]] || die "no keystore $keystore"
mkdir -p "$out" && out=$(cd "$out" && pwd)

names=(supervisor bridge)
for ((id = first; id <= last; ++id)); do names+=("robot-$id"); done
rm -rf "$out/bundles"
for name in "${names[@]}"; do
  "$umbra" keys export "$keystore" "$name" "$out/bundles/$name" >/dev/null ||
    die "cannot export $name from $keystore (umbra keys issue first)"
done

compose=$out/compose.secure.yaml
{
  cat <<EOF
# Written by docker/secure-compose.sh for robots $first-$last: each service
# mounts only its own identity, read-only.
x-umbra: &umbra
  image: "\${UMBRA_IMAGE:-localhost/umbra:latest}"
  networks: [umbra]
  restart: "no"

services:
  supervisor:
    <<: *umbra
    environment:
      - "UMBRA_DOMAIN=\${UMBRA_DOMAIN:-0}"
      - UMBRA_SECURE=/secure
    command: [umbra, supervise, /mission/scenario.yaml, --out, "/runs/\${UMBRA_RUN:-run}", --quiet]
    volumes:
      - "$out/bundles/supervisor:/secure:ro"
      - "\${UMBRA_SCENARIO:?give the scenario as an absolute path}:/mission/scenario.yaml:ro"
      - runs:/runs

  sim:
    <<: *umbra
    environment:
      - "UMBRA_DOMAIN=\${UMBRA_DOMAIN:-0}"
      - UMBRA_SECURE=/secure
    command: [umbra-sim]
    volumes: ["$out/bundles/bridge:/secure:ro"]
EOF
  for ((id = first; id <= last; ++id)); do
    cat <<EOF

  agent-$id:
    <<: *umbra
    environment:
      - "UMBRA_DOMAIN=\${UMBRA_DOMAIN:-0}"
      - UMBRA_SECURE=/secure
    # The bundle's one robot identity gives the id.
    command: [umbra-agent]
    volumes: ["$out/bundles/robot-$id:/secure:ro"]
EOF
  done
  cat <<EOF

networks:
  umbra:
    name: "\${UMBRA_NETWORK:-umbra}"
    driver: bridge

volumes:
  runs:
EOF
} >"$compose"
echo "wrote $compose with ${#names[@]} identities"
