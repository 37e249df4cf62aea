#!/bin/bash
# deploy.multihost: the four services on four "hosts": each in its own network namespace with
# its own address (veth pair to a bridge that lives in a fifth namespace, so the test touches no
# interface of the machine), DDS over UDP with the `lan` profile of deploy/dds/make_lan_profiles.sh
# (unicast to the peers, no multicast). Runs, each checked:
#   1. lockstep, paper scenario: exit 0, completed, metrics and timeseries.csv identical to a
#      local heli-launch lockstep run (the exact equality of integration.distributed.lockstep_paper)
#   2. realtime, paper scenario cut to 10 s: completed, all 10000 steps, no failsafe (tracking
#      criteria reported, not judged: they depend on the CPU the machine gives)
#   3. realtime over a degraded controller link: tc netem delay 10 ms +- 2 ms and 5 % loss; on a
#      kernel without sch_netem (this VM's) 5 % loss by an iptables random-drop rule in the
#      controller's namespace, and the test says that delay and jitter were not applied. The run
#      ends as README documents, completed or failed safe (exit 0 or 3, never diverged, a crash
#      or a hang), and the supervisor's timing section shows the link: actuator-command sequence gaps
#      >= 1 % of the samples and more than in run 2 (with netem also: period p99 above run 2's)
#   4. Discovery Server: fast-discovery-server (fastdds-tools) in a fifth namespace, the four
#      services its clients (no peers listed, so they can only find each other through it),
#      lockstep paper scenario: identical to the local run as in 1
#   5. no RTPS packet left by any interface of the machine but lo while the runs went on
#      (an iptables counter on OUTPUT and FORWARD of the root namespace, first shown to count a
#      hand-sent RTPS datagram, which a rule after it drops), the same counter on each
#      service's LAN link (eth0 of its namespace) counting the runs' traffic, and no Fast DDS
#      file left in /dev/shm
# Usage: multihost_test.sh SOURCE_DIR BIN_DIR [WORK_DIR]
set -u
root="$1"
bin="$2"
work="${3:-/tmp/heli_multihost}"
prefix=helimh             # namespace and interface names
subnet=10.231.7
domain=47
services=(plant sensors controller supervisor)
declare -A address=([plant]=$subnet.1 [sensors]=$subnet.2 [controller]=$subnet.3 [supervisor]=$subnet.4
                    [ds]=$subnet.5)
chain=HELI_MH_RTPS
profiles_suffix=""        # ".ds" while the Discovery Server run goes on
run_timeout_s=300
t0=$(date +%s)

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# shellcheck source=lib.sh
source "$here/lib.sh"
not_lo="! -o lo"

for tool in ip tc iptables; do
  command -v "$tool" >/dev/null || fail "'$tool' not found (apt-get install -y iproute2 iptables)"
done
[ "$(id -u)" -eq 0 ] || fail "needs root (network namespaces, tc, iptables)"
[ -x "$bin/heli-supervisor" ] || fail "no binaries in $bin: build first (./tests/run.sh)"

teardown() {
  for s in "${services[@]}" ds sw; do ip netns del "${prefix}_$s" 2>/dev/null; done
  rtps_counter_off "$chain" "$not_lo"
}
pids=()
pids_ds=()
# SIGINT to the Discovery Server, then up to 5 s for its clean exit; false if it did not stop.
stop_server() {
  local p
  for p in "${pids_ds[@]}"; do
    kill -INT "$p" 2>/dev/null
    for _ in $(seq 1 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -0 "$p" 2>/dev/null && { kill -9 "$p"; return 1; }
    wait "$p" 2>/dev/null
  done
  pids_ds=()
}
cleanup() {
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null; done
  stop_server
  teardown
}
trap cleanup EXIT
teardown
rm -rf "$work"
mkdir -p "$work"
shm_before="$(ls /dev/shm | sort)"

# --- the network: a bridge in namespace _sw, one namespace per service -----------------------
ns_sw="${prefix}_sw"
ip netns add "$ns_sw" || fail "cannot create network namespaces (ip netns add)"
ip -n "$ns_sw" link add br0 type bridge
ip -n "$ns_sw" link set br0 up
ip -n "$ns_sw" link set lo up
peer_list=()
for s in "${services[@]}"; do peer_list+=("${address[$s]}"); done
i=0
for s in "${services[@]}" ds; do
  ns="${prefix}_$s"
  i=$((i + 1))
  ip netns add "$ns"
  ip -n "$ns" link set lo up
  # veth: eth0 in the service's namespace, port_<service> on the bridge
  ip link add "${prefix}$i" netns "$ns" type veth peer name "p_$s" netns "$ns_sw" ||
    fail "cannot create a veth pair into $ns"
  ip -n "$ns" link set "${prefix}$i" name eth0
  ip -n "$ns" addr add "${address[$s]}/24" dev eth0
  ip -n "$ns" link set eth0 up
  ip -n "$ns_sw" link set "p_$s" master br0 up
  [ "$s" = ds ] && continue
  bash "$root/deploy/dds/make_lan_profiles.sh" "$work/$s.profiles.xml" "${address[$s]}" \
    "${peer_list[@]}" >/dev/null || fail "make_lan_profiles.sh failed for $s"
  bash "$root/deploy/dds/make_lan_profiles.sh" --discovery-server "${address[ds]}" \
    "$work/$s.ds.profiles.xml" "${address[$s]}" >/dev/null ||
    fail "make_lan_profiles.sh --discovery-server failed for $s"
done
# UDP datagrams from the plant's namespace to the supervisor's: the bridge carries traffic.
/usr/bin/python3 - "${prefix}_supervisor" "${address[supervisor]}" "${prefix}_plant" <<'EOF' ||
import subprocess, sys
ns_rx, addr, ns_tx = sys.argv[1:]
rx = subprocess.Popen(["ip", "netns", "exec", ns_rx, "/usr/bin/python3", "-c",
    "import socket; s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM); "
    f"s.bind(('{addr}', 7399)); s.settimeout(5); print(s.recv(16).decode())"],
    stdout=subprocess.PIPE, text=True)
for _ in range(20):
    subprocess.run(["ip", "netns", "exec", ns_tx, "/usr/bin/python3", "-c",
        "import socket, time; s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM); "
        f"s.sendto(b'heli', ('{addr}', 7399)); time.sleep(0.1)"], check=True)
    if rx.poll() is not None:
        break
sys.exit(0 if rx.wait(6) == 0 and rx.stdout.read().strip() == "heli" else 1)
EOF
  fail "namespaces cannot reach each other over the bridge (UDP to ${address[supervisor]}:7399)"
say "5 namespaces on a bridge: ${peer_list[*]} and the Discovery Server's ${address[ds]}"

# --- RTPS counter on every interface of the machine but lo ------------------------------------
rtps_counter_on "$chain" "$not_lo" || fail "cannot install the iptables RTPS counter"
# Positive control: the counter counts one hand-made RTPS datagram on its way out by the
# machine's route to 203.0.113.1 (TEST-NET-3, RFC 5737), which the rule after it drops before it
# leaves. A machine with no route out has no interface RTPS could leave by.
probe_rule=(-d 203.0.113.1 -p udp --dport 7400 -j DROP)
if ip route get 203.0.113.1 >/dev/null 2>&1; then
  iptables -I OUTPUT 2 "${probe_rule[@]}" || fail "cannot install the probe's drop rule"
  /usr/bin/python3 -c 'import socket
s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
try:
    s.sendto(b"RTPS\x02\x03\x01\x0f" + bytes(12), ("203.0.113.1", 7400))
except OSError:
    pass  # EPERM: the drop rule refused it, after the counter saw it'
  probe_counted="$(rtps_counted "$chain")"
  iptables -D OUTPUT "${probe_rule[@]}"
  [ "$probe_counted" = 1 ] ||
    fail "the RTPS counter counted $probe_counted of 1 hand-sent RTPS datagram"
  iptables -Z "$chain"
  say "RTPS counter on every interface but lo: counted the 1 hand-sent RTPS datagram (dropped)"
else
  say "no route out of this machine: nothing can leave it; the counter's positive control skipped"
fi
# The same counter in each service's namespace on its LAN link (eth0), where the runs' traffic
# flows: each must count.
in_ns() {
  local ns="$1"
  shift
  ip netns exec "$ns" bash -c "$(declare -f rtps_rule rtps_counter_off rtps_counter_on rtps_counted); $*"
}
for s in "${services[@]}"; do
  in_ns "${prefix}_$s" rtps_counter_on "$chain" "'-o eth0'" ||
    fail "cannot install the RTPS counter in ${prefix}_$s"
done

# run NAME SCENARIO MODE [OPTION...]: the four services, each in its namespace, with the
# options for all of them; sets run_code (the supervisor's exit code)
# Fast DDS 2.9.1 can lose for good the security handshake of one pair of participants that
# discover each other at the same moment (README, Security), so, as heli-launch does, the
# services start 0.25 s apart and a run whose supervisor gave up before mode = run (exit 2) is
# started once more.
run() {
  local attempt
  for attempt in 1 2; do
    run_once "$@" || return 1
    if [ "$run_code" -ne 2 ] || grep -q "mode -> run" "$work/$1/supervisor.log"; then
      return 0
    fi
    say "$1: attempt $attempt did not start (supervisor exit 2 before mode = run)"
  done
}

run_once() {
  local name="$1" scenario="$2" mode="$3" out="$work/$1"
  shift 3
  local common=("$@")
  mkdir -p "$out"
  pids=()
  local s
  for s in "${services[@]}"; do
    local extra=()
    [ "$s" = supervisor ] && extra=(--out "$out" --no-plots)
    [ ${#pids[@]} -gt 0 ] && sleep 0.25
    ip netns exec "${prefix}_$s" "$bin/heli-$s" --scenario "$scenario" --mode "$mode" \
      --domain "$domain" --profile lan --profiles "$work/$s${profiles_suffix}.profiles.xml" \
      "${common[@]}" "${extra[@]}" \
      >"$out/$s.console.log" 2>&1 &
    pids+=($!)
  done
  local sup=${pids[3]} waited=0
  while kill -0 "$sup" 2>/dev/null && [ $waited -lt $((run_timeout_s * 10)) ]; do
    sleep 0.1
    waited=$((waited + 1))
  done
  if kill -0 "$sup" 2>/dev/null; then
    fail "$name: supervisor still running after $run_timeout_s s ($out/supervisor.console.log)"
  fi
  wait "$sup"
  run_code=$?
  local i
  if [ "$run_code" -eq 2 ] && ! grep -q "mode -> run" "$out/supervisor.log"; then
    # A service that never paired with the supervisor did not hear its stop either.
    for i in 0 1 2; do kill -TERM "${pids[$i]}" 2>/dev/null || true; done
  fi
  for i in 0 1 2; do  # the services stop on the supervisor's mode=stop
    for _ in $(seq 1 100); do kill -0 "${pids[$i]}" 2>/dev/null || break; sleep 0.1; done
    kill -0 "${pids[$i]}" 2>/dev/null && { kill -9 "${pids[$i]}"; echo "FAIL $name: ${services[$i]} did not stop"; return 1; }
  done
  pids=()
  say "$name: supervisor exit $run_code"
}

# --- 1. lockstep ------------------------------------------------------------------------------
paper="$root/deploy/scenarios/paper.yaml"
run lockstep "$paper" lockstep || exit 1
"$bin/heli-launch" --scenario "$paper" --mode lockstep --domain 165 --out "$work/local" \
  --no-plots >"$work/local.log" 2>&1 || fail "local lockstep reference run failed"
# --- 2. realtime (the paper scenario's first 10 s) --------------------------------------------
run realtime "$paper" realtime --duration 10 || exit 1
rt_code=$run_code
# --- 3. realtime over a degraded link -----------------------------------------------------------
ns_c="${prefix}_controller"
if ip netns exec "$ns_c" tc qdisc add dev eth0 root netem delay 10ms 2ms loss 5% 2>/dev/null; then
  netem=1
  say "controller link: tc netem delay 10 ms +- 2 ms, loss 5 %"
else
  netem=0
  ip netns exec "$ns_c" iptables -A OUTPUT -o eth0 -p udp -m statistic --mode random \
    --probability 0.05 -j DROP || fail "neither tc netem nor iptables statistic drop works here"
  say "controller link: 5 % loss (iptables); delay and jitter NOT applied: this kernel" \
    "($(uname -r)) has no sch_netem"
fi
run netem "$paper" realtime --duration 10 || exit 1
netem_code=$run_code
if [ $netem -eq 1 ]; then
  ip netns exec "$ns_c" tc qdisc del dev eth0 root
else
  ip netns exec "$ns_c" iptables -D OUTPUT -o eth0 -p udp -m statistic --mode random \
    --probability 0.05 -j DROP
fi
# --- 4. Discovery Server, lockstep ----------------------------------------------------------------
# The server program itself, not the `fastdds discovery` wrapper: the wrapper is a Python
# process that does not pass signals on, so stopping it orphaned the server. SIGINT is the
# server's clean stop (SIGTERM kills it with its /dev/shm segments left behind: the namespaces
# share the machine's /dev/shm).
server=/usr/bin/fast-discovery-server
[ -x "$server" ] || fail "$server (fastdds-tools) not found"
ip netns exec "${prefix}_ds" "$server" -i 0 -l "${address[ds]}" -p 11811 \
  >"$work/discovery_server.log" 2>&1 &
ds_pid=$!
pids_ds=("$ds_pid")
sleep 1
kill -0 "$ds_pid" 2>/dev/null || fail "Discovery Server did not start: $(cat "$work/discovery_server.log")"
say "Discovery Server at ${address[ds]}:11811 (pid $ds_pid)"
profiles_suffix=".ds"
# The Discovery Server (fast-discovery-server) runs without DDS-Security: secure clients cannot
# use it (README, Security), so this run is the one without it.
run ds "$paper" lockstep --security off || exit 1
ds_code=$run_code
stop_server || fail "Discovery Server did not stop on SIGINT within 5 s"
rtps_leaked="$(rtps_counted "$chain")"
rtps_lan=""
for s in "${services[@]}"; do
  rtps_lan+="$s=$(in_ns "${prefix}_$s" rtps_counted "$chain") "
done

same=0
/usr/bin/python3 "$here/same_as_local.py" "$work/lockstep" "$work/local" \
  "lockstep over UDP between namespaces" || same=1
/usr/bin/python3 "$here/same_as_local.py" "$work/ds" "$work/local" \
  "lockstep, discovery through the Discovery Server" || same=1

/usr/bin/python3 - "$work" "$rt_code" "$netem_code" "$rtps_leaked" "$netem" "$ds_code" "$rtps_lan" <<'EOF' || fail "checks failed (above)"
import json, pathlib, sys
work = pathlib.Path(sys.argv[1])
rt_code, netem_code, leaked, netem, ds_code = (int(a) for a in sys.argv[2:7])
lan = dict(item.split("=") for item in sys.argv[7].split())
bad, ok = [], []
def load(run):
    p = work / run / "summary.json"
    if not p.exists():
        bad.append(f"{run}: no summary.json")
        return {}
    return json.loads(p.read_text())
rt, net = (load(r) for r in ("realtime", "netem"))
if ds_code != 0:
    bad.append(f"ds: supervisor exit {ds_code}")
# Realtime tracking depends on the CPU the machine gives (CI: 2 noisy cores), so the test asks
# for a complete run (every step, no failsafe) and reports the criteria without judging them.
failed = [f"{x['channel']}.{x['metric']}" for x in rt.get("criteria", []) if not x.get("pass")]
if rt_code not in (0, 3) or rt.get("status") != "completed" or rt.get("steps") != 10000:
    bad.append(f"realtime: exit {rt_code}, status {rt.get('status')!r}, {rt.get('steps')} steps;"
               " expected a completed run of 10000 steps")
else:
    ok.append(f"realtime: completed, 10000 steps; criteria missed: {', '.join(failed) or 'none'}"
              " (the paper scenario cut to 10 s: yaw's step and the last settling windows are cut)")
# A lossy link may cost criteria or end in a failsafe stop, never a diverged helicopter.
if netem_code not in (0, 3) or net.get("status") not in ("completed", "aborted") or (
        net.get("status") == "aborted" and "failsafe" not in net.get("abort_reason", "")):
    bad.append(f"netem: exit {netem_code}, status {net.get('status')!r} "
               f"{net.get('abort_reason', '')}: expected exit 0 or 3, completed or failed safe")
def cmd(s):
    return s.get("timing", {}).get("topics", {}).get("actuator_command", {})
c_rt, c_net = cmd(rt), cmd(net)
if c_net:
    gaps, samples = c_net.get("seq_gaps", 0), max(1, c_net.get("samples", 0))
    if not (gaps >= 0.01 * samples and gaps > c_rt.get("seq_gaps", 0)):
        bad.append(f"netem: actuator_command seq_gaps {gaps} of {samples} samples "
                   f"(clean run {c_rt.get('seq_gaps')}): the 5 % loss does not show")
    if netem and not c_net.get("period_p99_us", 0) > c_rt.get("period_p99_us", 0):
        bad.append(f"netem: actuator_command period p99 {c_net.get('period_p99_us')} us "
                   f"not above the clean run's {c_rt.get('period_p99_us')} us")
    ok.append(f"netem: exit {netem_code}, status {net.get('status')}"
              f"{', ' + net['abort_reason'] if 'abort_reason' in net else ''}; actuator_command "
              f"seq gaps {c_net.get('seq_gaps')} of {c_net.get('samples')} (clean "
              f"{c_rt.get('seq_gaps')}), period p99 {c_net.get('period_p99_us', 0):.0f} us "
              f"(clean {c_rt.get('period_p99_us', 0):.0f} us)")
else:
    bad.append("netem: no timing section for actuator_command")
if leaked != 0:
    bad.append(f"{leaked} RTPS packet(s) left this machine by an interface other than lo")
else:
    ok.append("0 RTPS packets out of any interface but lo")
quiet = [s for s, n in lan.items() if not n.isdigit() or int(n) == 0]
if quiet:
    bad.append(f"no RTPS counted on the LAN link of {', '.join(quiet)}: the counter does not "
               "count where the traffic flows")
else:
    ok.append("RTPS datagrams counted on each service's LAN link: " +
              ", ".join(f"{s} {n}" for s, n in lan.items()))
for line in ok:
    print("ok   " + line)
for line in bad:
    print("FAIL " + line)
sys.exit(1 if bad else 0)
EOF
# Every process of the test deleted its participant: no new Fast DDS file in /dev/shm that no
# process holds (the test runs serially, so no other test's files appear meanwhile).
left=""
for f in $(comm -13 <(echo "$shm_before") <(ls /dev/shm | sort) | grep fastrtps); do
  fuser -s "/dev/shm/$f" 2>/dev/null || left+="$f "
done
[ -z "$left" ] || fail "left in /dev/shm by the test's processes: $left"
[ $same -eq 0 ] || fail "a lockstep run differs from the local one (above)"
say "ok   no Fast DDS file left in /dev/shm; done"
