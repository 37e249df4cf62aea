#!/bin/bash
# deploy.compose_run: the compose deployment run for real on this machine. podman drives the
# containers, Debian's docker-compose (1.29) drives podman through its docker-compatible socket
# (notes: ../shared/notes/containers.md). Steps, each logged with its time:
#   1. the engine's tools are there (else FAIL naming the apt-get line: never a silent pass)
#   2. base image localhost/localbase from debootstrap (minbase bookworm, mirror read from apt's
#      own configuration), made once and kept in podman's image store (the cache)
#   3. image localhost/heli:latest, deploy/Dockerfile's `prebuilt` stage on that base with the
#      binaries of this build (podman's layer cache makes a rerun on unchanged binaries instant)
#   4. docker-compose config -q, then `up -d` of deploy/compose/docker-compose.yml (bridge
#      network, volume heli-out), the paper scenario in lockstep to completion; twice: DDS
#      discovery by multicast inside the bridge (compose_bridge), then through the Discovery
#      Server container (--profile discovery-server, compose_bridge_ds)
#   5. the report in the volume: supervisor exit 0, status completed, every criterion passed,
#      plots written, and metrics and timeseries.csv identical to a local heli-launch lockstep
#      run (the same tolerance as heli-sim against lockstep: exact, integration.distributed.
#      lockstep_paper)
#   6. `down -v` removes containers, network and volume; the podman service is stopped; no RTPS
#      packet left by the machine's external interface (iptables counter, OUTPUT and FORWARD)
# Usage: compose_run_test.sh SOURCE_DIR BIN_DIR [WORK_DIR]
set -u
root="$1"
bin="$2"
work="${3:-/tmp/heli_compose_run}"
project=heliconly
compose_file="$root/deploy/compose/docker-compose.yml"
domain=44              # DDS domain inside the compose network (its own network namespace)
local_domain=164       # the local reference run on this host
base_image=localhost/localbase
image=localhost/heli:latest
supervisor_timeout_s=600
t0=$(date +%s)

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# shellcheck source=lib.sh
source "$here/lib.sh"

# --- 1. tools -------------------------------------------------------------------------------
for tool in podman runc debootstrap docker-compose; do
  command -v "$tool" >/dev/null || fail "'$tool' not found: this test runs the compose \
deployment with podman and docker-compose; ./tests/run.sh installs them \
(apt-get install -y podman runc debootstrap docker-compose)"
done
[ "$(id -u)" -eq 0 ] || fail "needs root (debootstrap, podman bridge networks); run as root"
[ -x "$bin/heli-supervisor" ] || fail "no binaries in $bin: build first (./tests/run.sh)"

rm -rf "$work"
mkdir -p "$work"
# runc: crun fails on this machine's hybrid cgroups; default nofile exceeds the hard limit.
cat >"$work/containers.conf" <<'EOF'
[containers]
default_ulimits = ["nofile=20000:20000", "nproc=32768:32768"]
[engine]
runtime = "runc"
EOF
export CONTAINERS_CONF="$work/containers.conf"
podman info >/dev/null 2>"$work/podman_info.err" ||
  fail "podman cannot run containers on this machine: $(tail -3 "$work/podman_info.err")"

# --- 2. base image ----------------------------------------------------------------------------
if podman image exists "$base_image"; then
  say "base image $base_image cached"
else
  # The mirror apt already uses (deb822 URIs: lines, else a one-line sources.list entry).
  mirror="$(grep -hs '^URIs:' /etc/apt/sources.list.d/*.sources | awk '{print $2}' | head -1)"
  [ -n "$mirror" ] || mirror="$(grep -hs '^deb ' /etc/apt/sources.list | awk '{print $2}' | head -1)"
  [ -n "$mirror" ] || fail "no Debian mirror in apt's configuration (/etc/apt/sources.list*)"
  say "making $base_image: debootstrap --variant=minbase bookworm from $mirror"
  debootstrap --variant=minbase bookworm "$work/rootfs" "$mirror" >"$work/debootstrap.log" 2>&1 ||
    fail "debootstrap failed: $(tail -5 "$work/debootstrap.log")"
  tar -C "$work/rootfs" -c . | podman import - "$base_image" >"$work/import.log" 2>&1 ||
    fail "podman import of the debootstrap tree failed: $(tail -5 "$work/import.log")"
  rm -rf "$work/rootfs"
  say "base image $base_image made"
fi

# --- 3. heli image ----------------------------------------------------------------------------
# A small build context: the Dockerfile's prebuilt stage needs build/bin, deploy/ and the plot
# script only.
ctx="$work/context"
mkdir -p "$ctx/build" "$ctx/common/report"
cp -a "$bin" "$ctx/build/bin"
cp -a "$root/deploy" "$ctx/deploy"
cp "$root/common/report/plot_run.py" "$ctx/common/report/"
say "building $image (Dockerfile target prebuilt, base $base_image)"
podman build -q --build-arg BASE_IMAGE="$base_image" --target prebuilt -t "$image" \
  -f "$root/deploy/Dockerfile" "$ctx" >"$work/build.log" 2>&1 ||
  fail "podman build failed: $(tail -10 "$work/build.log")"
say "image built"

# --- 4. compose up --------------------------------------------------------------------------
sock="$work/podman.sock"
podman system service --time=0 "unix://$sock" >"$work/podman_service.log" 2>&1 &
service_pid=$!
export DOCKER_HOST="unix://$sock"
compose() { docker-compose -p "$project" -f "$compose_file" "$@"; }
cleanup() {
  compose down -v >"$work/down.log" 2>&1
  kill "$service_pid" 2>/dev/null
  wait "$service_pid" 2>/dev/null
}
trap cleanup EXIT
for _ in $(seq 1 100); do [ -S "$sock" ] && break; sleep 0.1; done
[ -S "$sock" ] || fail "podman system service did not open $sock: $(cat "$work/podman_service.log")"
compose down -v >/dev/null 2>&1  # leftovers of an interrupted earlier run

# RTPS out of the machine's external interface, from the host or forwarded from the compose
# bridge: counted for the whole test, must stay 0.
ext_if="$(external_interface)"
chain=HELI_COMPOSE_RTPS
if [ -n "$ext_if" ]; then
  rtps_counter_on "$chain" "-o $ext_if" || fail "cannot install the iptables RTPS counter"
fi
trap 'cleanup; rtps_counter_off "$chain" "-o $ext_if"' EXIT

export HELI_DOMAIN_ID="$domain" HELI_MODE=lockstep HELI_SCENARIO=paper.yaml
unset HELI_OUT_DIR  # the test reads the report from the compose volume, the default
compose config -q || fail "docker-compose config -q rejects $compose_file"
say "local reference: heli-launch --mode lockstep on the same scenario"
"$bin/heli-launch" --scenario "$root/deploy/scenarios/paper.yaml" --mode lockstep \
  --domain "$local_domain" --out "$work/local" --no-plots >"$work/local.log" 2>&1 ||
  fail "local lockstep run failed: $(tail -5 "$work/local.log")"

# compose_run NAME [docker-compose option...]: up -d, the supervisor to its end, the report from
# the volume checked against the local run, down -v leaving nothing.
compose_run() {
  local name="$1"
  shift
  local dir="$work/$name"
  mkdir -p "$dir/report"
  local supervisor="${project}_supervisor_1" code attempt
  # Fast DDS 2.9.1 can lose for good the security handshake of one pair of participants that
  # discover each other at once (README, Security); as heli-launch does, a run whose supervisor
  # gave up before mode = run (exit 2) is started once more.
  for attempt in 1 2; do
    say "$name: docker-compose $* up -d (paper scenario, lockstep, profile $HELI_PROFILE)"
    compose "$@" up -d --no-build >"$dir/up.log" 2>&1 ||
      fail "$name: docker-compose up failed: $(tail -10 "$dir/up.log")"
    code="$(timeout "$supervisor_timeout_s" podman wait "$supervisor")" ||
      { compose "$@" logs --no-color >"$dir/compose.log" 2>&1
        fail "$name: supervisor container did not finish within $supervisor_timeout_s s ($dir/compose.log)"; }
    compose "$@" logs --no-color >"$dir/compose.log" 2>&1
    say "$name: supervisor container exited with $code"
    if [ "$attempt" = 2 ] || [ "$code" != "2" ] || grep -q "mode -> run" "$dir/compose.log"; then
      break
    fi
    say "$name: the run did not start (attempt 1): down -v and up again"
    compose "$@" down -v >"$dir/down.log" 2>&1 ||
      fail "$name: docker-compose down -v failed: $(tail -5 "$dir/down.log")"
  done
  # --- 5. the report --------------------------------------------------------------------------
  local volume
  volume="$(podman volume inspect "${project}_heli-out" --format '{{.Mountpoint}}')" ||
    fail "$name: compose volume ${project}_heli-out not found"
  cp -a "$volume/." "$dir/report/"
  [ "$code" = "0" ] || fail "$name: supervisor exited $code, expected 0 ($dir/compose.log;
$(tail -20 "$dir/compose.log"))"
  /usr/bin/python3 "$here/same_as_local.py" "$dir/report" "$work/local" "$name" --criteria --plots ||
    fail "$name: report check failed (above)"
  # --- 6. down --------------------------------------------------------------------------------
  compose "$@" down -v >"$dir/down.log" 2>&1 ||
    fail "$name: docker-compose down -v failed: $(tail -5 "$dir/down.log")"
  local left
  left="$(podman ps -a --filter "name=${project}_" --format '{{.Names}}'; \
          podman volume ls --format '{{.Name}}' | grep "^${project}_"; \
          podman network ls --format '{{.Name}}' | grep "^${project}_")"
  [ -z "$left" ] || fail "$name: left after down -v: $left"
  say "ok   $name: down -v left no container, volume or network"
}

# DDS discovery by multicast inside the bridge network (the compose file's default)...
HELI_PROFILE=compose_bridge compose_run bridge
# ... and through the Discovery Server container, the four services its clients.
# The Discovery Server container runs without DDS-Security, so its clients must too (README,
# Security); the bridge run above is the secure one (encrypt).
HELI_SECURITY=off HELI_PROFILE=compose_bridge_ds compose_run discovery_server --profile discovery-server

if [ -n "$ext_if" ]; then
  leaked="$(rtps_counted "$chain")"
  [ "$leaked" = "0" ] || fail "$leaked RTPS packet(s) left by the external interface $ext_if"
  say "ok   0 RTPS packets out of the external interface $ext_if (host or forwarded)"
else
  say "no default route: no external interface to watch"
fi
trap - EXIT
cleanup
rtps_counter_off "$chain" "-o $ext_if"
say "done"
