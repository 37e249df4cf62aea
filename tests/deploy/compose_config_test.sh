#!/bin/bash
# deploy.compose_config: the compose files validate (`docker-compose config -q`, no engine
# needed), hold the four services (and the Discovery Server only on request), and name DDS
# profiles that deploy/dds/profiles.xml defines. deploy.compose_run runs the containers for real;
# this one checks what can be checked without an engine.
set -u
root="$1"
compose_dir="$root/deploy/compose"
fail=0
check() {  # check DESCRIPTION COMMAND...
  if "${@:2}"; then echo "ok   $1"; else echo "FAIL $1"; fail=1; fi
}
contains() { grep -qx -- "$2" <<<"$1"; }

command -v docker-compose >/dev/null || { echo "FAIL docker-compose not installed (tests/run.sh installs it)"; exit 1; }
for f in docker-compose.yml docker-compose.host.yml; do
  check "$f validates" docker-compose -f "$compose_dir/$f" config -q
  services="$(docker-compose -f "$compose_dir/$f" config --services)"
  for s in plant sensors controller supervisor; do
    check "$f has service $s" contains "$services" "$s"
  done
done
# the Discovery Server is behind a compose profile (started only with --profile discovery-server)
bridge="$compose_dir/docker-compose.yml"
check "discovery service under compose profile discovery-server" bash -c \
  "docker-compose -f '$bridge' config --profiles | grep -qx discovery-server"
# every DDS participant profile the files default to exists in the profiles file
for p in $(grep -ho 'HELI_PROFILE:-[a-z_]*' "$compose_dir"/*.yml | sed 's/.*:-//' | sort -u) \
         compose_bridge_ds; do
  check "participant profile $p in deploy/dds/profiles.xml" \
    grep -q "<participant profile_name=\"$p\">" "$root/deploy/dds/profiles.xml"
done
# the settings reach every service's command line (rendered YAML read by python3-yaml, which
# docker-compose itself depends on)
rendered="$(HELI_MODE=realtime HELI_SCENARIO=doublets.yaml HELI_DOMAIN_ID=7 \
  docker-compose -f "$bridge" config)"
check "HELI_MODE / HELI_SCENARIO / HELI_DOMAIN_ID reach the four services" /usr/bin/python3 -c '
import sys, yaml
doc = yaml.safe_load(sys.argv[1])
want = "--scenario deploy/scenarios/doublets.yaml --mode realtime --domain 7"
for s in ("plant", "sensors", "controller", "supervisor"):
    args = doc["services"][s]["environment"]["HELI_ARGS"]
    assert want in args, (s, args)
' "$rendered"
# the HIL override replaces the plant's program and leaves the other three as they are
hil="$(docker-compose -f "$bridge" -f "$compose_dir/docker-compose.hil.yml" config)"
check "docker-compose.hil.yml runs heli-plant-linear in the plant container only" /usr/bin/python3 -c '
import sys, yaml
doc = yaml.safe_load(sys.argv[1])
cmd = lambda s: " ".join(doc["services"][s]["command"])
assert "heli-plant-linear" in cmd("plant"), cmd("plant")
for s in ("sensors", "controller", "supervisor"):
    assert "heli-plant-linear" not in cmd(s) and ("heli-" + s) in cmd(s), (s, cmd(s))
' "$hil"
# DDS-Security: each container mounts its own identity's host bundle only, read-only, and its
# services read it; the HIL plant mounts the bridge's
check "each service mounts only hosts/<its identity> read-only at /security" /usr/bin/python3 -c '
import sys, yaml
for text, plant_id in ((sys.argv[1], "plant"), (sys.argv[2], "bridge")):
    doc = yaml.safe_load(text)
    for s in ("plant", "sensors", "controller", "supervisor"):
        ident = plant_id if s == "plant" else s
        vols = [v for v in doc["services"][s].get("volumes", []) if "/security" in str(v)]
        assert len(vols) == 1, (s, vols)
        v = vols[0] if isinstance(vols[0], str) else "%s:%s:%s" % (vols[0]["source"], vols[0]["target"], "ro" if vols[0].get("read_only") else "rw")
        assert v.endswith("/hosts/" + ident + ":/security:ro"), (s, v)
        assert "--security-dir /security" in doc["services"][s]["environment"]["HELI_ARGS"], s
' "$rendered" "$hil"
# the scenario a compose run defaults to exists
check "default scenario deploy/scenarios/paper.yaml exists" test -f "$root/deploy/scenarios/paper.yaml"
exit $fail
