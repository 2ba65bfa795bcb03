#!/usr/bin/env bash
# A real container run with podman: builds the image (docker/Dockerfile) from a
# local Debian base, brings docker/compose.yaml up with N agents that claim
# their ids, and checks that the run converges with N distinct ids in N
# distinct containers. Everything is torn down on exit, whatever happens.
#
# Opt-in: it runs only with UMBRA_CONTAINER_TESTS=1 (exit 77, "skipped",
# otherwise), as root, with podman, podman-compose and debootstrap installed
# (UMBRA_CONTAINER_DEPS=1 scripts/install-deps.sh). scripts/container-test.sh
# does all that.
#
# Settings:
#   UMBRA_CONTAINER_AGENTS   agents to start (default 6)
#   UMBRA_CONTAINER_BASE     base image (default localhost/debian-base:bookworm,
#                            made with debootstrap when it does not exist)
#   UMBRA_CONTAINER_CACHE    where debootstrap puts the base root fs
#                            (default /var/cache/umbra)
#   UMBRA_CONTAINER_JOBS     compile jobs of the image build (default: nproc)
#   UMBRA_CONTAINER_DEADLINE seconds the run may take to converge (default 300)
#   UMBRA_CONTAINER_DISCOVERY 1: discover through the compose file's Discovery
#                            Server (ROS_DISCOVERY_SERVER=discovery:11811)
#                            instead of multicast
#   UMBRA_CONTAINER_REUSE_IMAGE 1: use the test image as it is when it exists
#                            (a run just before built it from this tree)
#   UMBRA_CONTAINER_SECURE   1: a secure team instead (docs/security.md): a
#                            keystore made with the image's umbra, the compose
#                            file of docker/secure-compose.sh, every container
#                            holding only its own identity
set -euo pipefail

root=$(cd "$(dirname "$0")/../.." && pwd)
if [[ "${UMBRA_CONTAINER_TESTS:-0}" != 1 ]]; then
  echo "container test: skipped (set UMBRA_CONTAINER_TESTS=1, or run scripts/container-test.sh)"
  exit 77
fi

agents=${UMBRA_CONTAINER_AGENTS:-6}
base=${UMBRA_CONTAINER_BASE:-localhost/debian-base:bookworm}
cache=${UMBRA_CONTAINER_CACHE:-/var/cache/umbra}
jobs=${UMBRA_CONTAINER_JOBS:-}
deadline_s=${UMBRA_CONTAINER_DEADLINE:-300}
discovery=${UMBRA_CONTAINER_DISCOVERY:-0}
secure=${UMBRA_CONTAINER_SECURE:-0}
[[ $secure == 1 && $discovery == 1 ]] && { echo "container test: a secure team cannot use the Discovery Server (Fast DDS 2.9)"; exit 2; }
project=umbra-ct-$$
network=$project-net
image=localhost/umbra:container-test
deps_image=localhost/umbra-deps:container-test
run_name=container-test
work=$(mktemp -d /tmp/umbra-container-test.XXXXXX)

log() { echo "[container test $(date +%H:%M:%S)] $*"; }
fail() { log "FAIL: $*"; exit 1; }

for tool in podman podman-compose python3; do
  command -v "$tool" >/dev/null || fail "$tool is not installed (UMBRA_CONTAINER_DEPS=1 scripts/install-deps.sh)"
done
[[ $(id -u) -eq 0 ]] || fail "run as root: rootful podman creates the bridge network"

# This machine's podman quirks (docs/containers.md): no default ulimits, the
# cgroupfs manager, and runc rather than crun. A CONTAINERS_CONF of the
# caller's wins.
if [[ -z "${CONTAINERS_CONF:-}" ]]; then
  export CONTAINERS_CONF=$work/containers.conf
  {
    printf '[containers]\ndefault_ulimits = []\n\n[engine]\ncgroup_manager = "cgroupfs"\n'
    if [[ -x /usr/sbin/runc ]]; then printf 'runtime = "runc"\n'; fi
  } >"$CONTAINERS_CONF"
fi

containers() {  # names of this project's containers, optionally of one service
  local filter=(--filter "label=io.podman.compose.project=$project")
  if [[ $# -gt 0 ]]; then filter+=(--filter "label=com.docker.compose.service=$1"); fi
  podman ps -a "${filter[@]}" --format '{{.Names}}'
}

teardown() {
  local status=$?
  set +e
  if [[ $status -ne 0 && -n "$(containers 2>/dev/null)" ]]; then
    log "logs of the failed run:"
    for c in $(containers); do echo "----- $c"; podman logs --tail 30 "$c" 2>&1; done
  fi
  for c in $(containers 2>/dev/null); do podman rm -f -t 2 "$c" >/dev/null 2>&1; done
  podman network rm -f "$network" >/dev/null 2>&1
  podman volume rm -f "${project}_runs" >/dev/null 2>&1
  # Images this run left untagged: its build stage, the previous test image.
  # The tagged ones (base, deps, test image) stay as the next run's cache.
  if [[ -n "${dangling_before+x}" ]]; then
    for i in $(podman images -q --no-trunc --filter dangling=true); do
      grep -qx "$i" <<<"$dangling_before" || podman rmi "$i" >/dev/null 2>&1
    done
  fi
  rm -rf "$work"
  log "torn down (exit $status)"
  exit $status
}
trap teardown EXIT
trap 'exit 130' INT TERM

# 1. The base image: reuse it, else debootstrap one (cached root fs).
if ! podman image exists "$base"; then
  [[ "$base" == localhost/debian-base:bookworm ]] || fail "base image $base does not exist"
  command -v debootstrap >/dev/null || fail "debootstrap is not installed"
  rootfs=$cache/debian-bookworm
  if [[ ! -f $rootfs/etc/debian_version ]]; then
    log "debootstrap of bookworm into $rootfs"
    rm -rf "$rootfs.tmp"
    mkdir -p "$cache"
    debootstrap --variant=minbase bookworm "$rootfs.tmp" http://deb.debian.org/debian >"$work/debootstrap.log" 2>&1 ||
      { tail -20 "$work/debootstrap.log"; fail "debootstrap failed"; }
    mv "$rootfs.tmp" "$rootfs"
  fi
  log "importing $rootfs as $base"
  tar -C "$rootfs" -c . | podman import - "$base" >/dev/null
fi

# 2. The image: the whole project compiles inside the build stage. The deps
# stage is tagged so that its packages stay cached between runs.
dangling_before=$(podman images -q --no-trunc --filter dangling=true)
build_start=$(date +%s)
log "building $image from $base"
build() {
  podman build --network host --build-arg "BASE=$base" ${jobs:+--build-arg "UMBRA_JOBS=$jobs"} \
    -f "$root/docker/Dockerfile" "$@" "$root" >>"$work/build.log" 2>&1 ||
    { tail -40 "$work/build.log"; fail "podman build $* failed"; }
}
if [[ "${UMBRA_CONTAINER_REUSE_IMAGE:-0}" == 1 ]] && podman image exists "$image"; then
  log "reusing $image (UMBRA_CONTAINER_REUSE_IMAGE=1)"
else
  build --target deps -t "$deps_image"
  build --target runtime -t "$image"
fi
build_s=$(($(date +%s) - build_start))
log "image ready in ${build_s} s"

# 3. Compose up on a bridge network of our own; compose finds it and uses it.
# --internal: nothing on it is routed off the bridge. With the CNI backend an
# internal network has no DNS, which the Discovery Server's name needs.
if [[ $discovery == 1 ]]; then
  podman network create "$network" >/dev/null
else
  podman network create --internal "$network" >/dev/null
fi
run_start=$(date +%s)
export UMBRA_IMAGE=$image UMBRA_NETWORK=$network UMBRA_AGENTS=$agents UMBRA_EXPECT=$agents
export UMBRA_RUN=$run_name UMBRA_SCENARIO=$root/tests/container/six-robots.yaml UMBRA_DOMAIN=0
unset ROS_DISCOVERY_SERVER
compose_file=$root/docker/compose.yaml
if [[ $secure == 1 ]]; then
  # Keys made by the image's own umbra, at the same path inside and out.
  printf '#!/bin/sh\nexec podman run --rm --network none -v "%s:%s" "%s" umbra "$@"\n' "$work" "$work" "$image" >"$work/umbra"
  chmod +x "$work/umbra"
  "$work/umbra" keys init "$work/keys" >/dev/null || fail "umbra keys init failed"
  "$work/umbra" keys issue "$work/keys" --robots "1-$agents" --supervisor --bridge >/dev/null || fail "umbra keys issue failed"
  UMBRA_BIN=$work/umbra "$root/docker/secure-compose.sh" "$work/keys" "$work/secure" "1-$agents" ||
    fail "docker/secure-compose.sh failed"
  compose_file=$work/secure/compose.secure.yaml
fi
compose_up() {
  (cd "$(dirname "$compose_file")" && podman-compose -f "$compose_file" -p "$project" up -d --no-build "$@") \
    >>"$work/compose.log" 2>&1 || { tail -40 "$work/compose.log"; fail "podman-compose up $* failed"; }
}
if [[ $discovery == 1 ]]; then
  # The server first: clients resolve its name once, when they start.
  log "compose up: discovery"
  compose_up discovery
  [[ $(podman inspect -f '{{.State.Running}}' "$(containers discovery)") == true ]] ||
    fail "the discovery server is not running"
  export ROS_DISCOVERY_SERVER=discovery:11811
fi
log "compose up: supervisor, sim and $agents agents"
if [[ $secure == 1 ]]; then
  compose_up
else
  compose_up supervisor sim agent
fi

supervisor=$(containers supervisor)
[[ -n "$supervisor" ]] || fail "no supervisor container"
log "waiting up to ${deadline_s} s for $supervisor to finish"
status=$(timeout "$deadline_s" podman wait "$supervisor") || fail "the supervisor did not finish within ${deadline_s} s"
run_s=$(($(date +%s) - run_start))
podman logs "$supervisor" 2>&1 | tail -3
[[ "$status" == 0 ]] || fail "umbra supervise exited with $status (not converged)"
log "converged; compose run took ${run_s} s"

# 4. The summary: N live agents, distinct ids and distinct GUIDs.
volume_dir=$(podman volume inspect -f '{{.Mountpoint}}' "${project}_runs")
summary=$volume_dir/$run_name/summary.json
[[ -f $summary ]] || fail "no $summary"
python3 - "$summary" "$agents" <<'EOF' || fail "the summary does not list the agents as expected"
import json, sys
summary = json.load(open(sys.argv[1]))
expected = int(sys.argv[2])
live = [a for a in summary["agents"] if a.get("alive") and a.get("guid")]
ids = {a["id"] for a in live}
guids = {a["guid"] for a in live}
prefixes = {a["guid"].split("|")[0] for a in live}
print(f"summary: converged={summary['converged']} agents={len(live)} ids={sorted(ids)} guids={len(guids)} participants={len(prefixes)}")
ok = summary["converged"] and len(live) == expected and len(ids) == expected and len(prefixes) == expected
sys.exit(0 if ok else 1)
EOF

# 5s. Secure: N agent containers, all running, each holding its own robot's
# identity and no CA key.
if [[ $secure == 1 ]]; then
  for ((id = 1; id <= agents; ++id)); do
    c=$(containers "agent-$id")
    [[ -n $c && $(podman inspect -f '{{.State.Running}}' "$c") == true ]] || fail "agent-$id is not running"
    held=$(podman exec "$c" ls /secure/identities) || fail "$c has no /secure/identities"
    [[ $held == "robot-$id" ]] || fail "$c holds identities '$held', expected robot-$id alone"
    ! podman exec "$c" test -e /secure/private || fail "$c holds the CA's private folder"
  done
  log "PASS (secure): $agents agents in $agents containers, each with its own identity only; image build ${build_s} s, compose run ${run_s} s"
  exit 0
fi

# 5. N agent containers, all still running, each with its own claimed id and
# its own hostname.
mapfile -t agent_containers < <(containers agent)
[[ ${#agent_containers[@]} -eq $agents ]] || fail "${#agent_containers[@]} agent containers, expected $agents"
declare -A id_of_host=()
for c in "${agent_containers[@]}"; do
  [[ $(podman inspect -f '{{.State.Running}}' "$c") == true ]] || fail "$c is not running"
  # Whole logs first: grep -m1 on a pipe would SIGPIPE podman (pipefail).
  logs=$(podman logs "$c" 2>&1)
  line=$(grep -m1 -E 'claimed robot [0-9]+ .* on host ' <<<"$logs") || fail "$c logged no claim"
  id=$(sed -E 's/.*claimed robot ([0-9]+) .*/\1/' <<<"$line")
  host=$(sed -E 's/.* on host ([^ ]+).*/\1/' <<<"$line")
  [[ $host == $(podman inspect -f '{{.Config.Hostname}}' "$c") ]] || fail "$c logged host $host"
  [[ -z "${id_of_host[$host]:-}" ]] || fail "two agents on host $host"
  id_of_host[$host]=$id
  log "$c: robot $id on host $host"
done
distinct_ids=$(printf '%s\n' "${id_of_host[@]}" | sort -u | wc -l)
[[ $distinct_ids -eq $agents ]] || fail "$distinct_ids distinct ids over $agents containers"
if [[ $discovery == 1 ]]; then
  for c in "${agent_containers[@]}" "$supervisor"; do
    env=$(podman inspect -f '{{range .Config.Env}}{{println .}}{{end}}' "$c")
    grep -qx 'ROS_DISCOVERY_SERVER=discovery:11811' <<<"$env" || fail "$c does not have ROS_DISCOVERY_SERVER"
    logs=$(podman logs "$c" 2>&1)
    if grep -q "SERVER_CLIENT_DISCOVERY" <<<"$logs"; then fail "$c could not use the server"; fi
  done
  [[ $(podman inspect -f '{{.State.Running}}' "$(containers discovery)") == true ]] || fail "the discovery server died"
  log "every process discovered through the Discovery Server"
fi

mode=multicast; [[ $discovery == 1 ]] && mode="discovery server"
log "PASS ($mode): $agents agents, $agents ids, $agents containers; image build ${build_s} s, compose run ${run_s} s"
