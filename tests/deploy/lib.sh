# Shared by the deploy tests that run the services for real (compose_run_test.sh,
# multihost_test.sh). Sourced, not run; the sourcing script sets t0=$(date +%s) first.

say() { echo "[$(($(date +%s) - t0)) s] $*"; }
fail() { echo "FAIL $*"; exit 1; }

# The machine's external interface: the one of its default route (empty without one).
external_interface() { ip route show default 2>/dev/null | awk '{print $5; exit}'; }

# rtps_counter_on CHAIN "MATCH": counts the RTPS datagrams whose output interface matches
# (iptables words: "-o eth0", or "! -o lo" for every interface but loopback), sent from this
# host (OUTPUT) or forwarded by it (FORWARD: containers), until rtps_counter_off CHAIN "MATCH".
rtps_rule() { echo "$2 -p udp -m string --string RTPS --algo bm --from 28 --to 40 -j $1"; }
rtps_counter_off() {
  local chain="$1" match="$2"
  # shellcheck disable=SC2046
  iptables -D OUTPUT $(rtps_rule "$chain" "$match") 2>/dev/null
  # shellcheck disable=SC2046
  iptables -D FORWARD $(rtps_rule "$chain" "$match") 2>/dev/null
  iptables -F "$chain" 2>/dev/null
  iptables -X "$chain" 2>/dev/null
}
rtps_counter_on() {
  local chain="$1" match="$2"
  rtps_counter_off "$chain" "$match"
  # shellcheck disable=SC2046
  iptables -N "$chain" && iptables -A "$chain" -j RETURN &&
    iptables -I OUTPUT $(rtps_rule "$chain" "$match") &&
    iptables -I FORWARD $(rtps_rule "$chain" "$match")
}
# rtps_counted CHAIN: the datagrams counted so far.
rtps_counted() { iptables -L "$1" -v -n -x | awk 'NR == 3 {print $1}'; }
