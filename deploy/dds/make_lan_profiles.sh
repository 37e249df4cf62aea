#!/bin/bash
# Writes the Fast DDS profiles file for one host of a multi-host run: deploy/dds/profiles.xml
# plus the participant profile `lan` for that host. `lan` is UDPv4 bound to the host's one
# interface address (whitelist), user data and discovery by unicast on that address, and
# discovery of the peers by unicast to their addresses (initial peers): no multicast at all, and
# nothing leaves by any other interface. The addresses differ per host, hence a generated file
# rather than a fixed profile (Fast DDS 2.9 whitelists take addresses, not interface names).
#
#   deploy/dds/make_lan_profiles.sh OUT_FILE HOST_ADDRESS PEER_ADDRESS...
#   deploy/dds/make_lan_profiles.sh --discovery-server SERVER_ADDRESS OUT_FILE HOST_ADDRESS
#   heli-plant ... --profile lan --profiles OUT_FILE
#
# Every host of the run lists the other hosts as peers (listing itself too is harmless). With
# --discovery-server the host lists no peers: it is a client of the Fast DDS Discovery Server
# (`fastdds discovery -i 0 -l SERVER_ADDRESS -p 11811`, fastdds-tools) and learns of the others
# from it only; user data still goes host to host by unicast. Ports follow the domain id as on
# one host (7400 + 250 * domain + offsets; the server 11811): open them between the hosts.
# README, "Across hosts".
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
usage="usage: $0 [--discovery-server SERVER_ADDRESS] OUT_FILE HOST_ADDRESS [PEER_ADDRESS...]
(IPv4 addresses, e.g. 10.0.0.2; peers required without --discovery-server)"
server=""
if [ "${1:-}" = "--discovery-server" ]; then
  server="${2:-}"
  shift 2 || { echo "$usage" >&2; exit 1; }
fi
[ $# -ge 2 ] || { echo "$usage" >&2; exit 1; }
[ -n "$server" ] || [ $# -ge 3 ] || { echo "$usage" >&2; exit 1; }
out="$1"
host="$2"
shift 2
ipv4='^((25[0-5]|2[0-4][0-9]|1?[0-9]?[0-9])\.){3}(25[0-5]|2[0-4][0-9]|1?[0-9]?[0-9])$'
for a in "$host" "$@" ${server:+"$server"}; do
  [[ "$a" =~ $ipv4 ]] || { echo "$0: address '$a': accepted: a dotted IPv4 address" >&2; exit 1; }
done
case "$host" in
  127.*|0.0.0.0) echo "$0: HOST_ADDRESS '$host': accepted: the host's own interface address (for one host use --profile udp_loopback)" >&2; exit 1 ;;
esac

locator() { printf '<locator><udpv4><address>%s</address></udpv4></locator>' "$1"; }
if [ -n "$server" ]; then
  # The GUID prefix 2.9 derives from server id 0 (`fastdds discovery -i 0`).
  discovery="<discovery_config><discoveryProtocol>CLIENT</discoveryProtocol><discoveryServersList><RemoteServer prefix=\"44.53.00.5f.45.50.52.4f.53.49.4d.41\"><metatrafficUnicastLocatorList><locator><udpv4><address>$server</address><port>11811</port></udpv4></locator></metatrafficUnicastLocatorList></RemoteServer></discoveryServersList></discovery_config>"
  what="client of the Discovery Server at $server:11811"
else
  peers=""
  for p in "$@"; do peers+="$(locator "$p")"; done
  discovery="<initialPeersList>$peers</initialPeersList>"
  what="peers $*"
fi

transport="      <!-- lan (make_lan_profiles.sh): UDPv4 on $host only. -->
      <transport_descriptor>
        <transport_id>heli_udpv4_lan</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>$host</address>
        </interfaceWhiteList>
      </transport_descriptor>
"
participant="    <!-- lan (make_lan_profiles.sh): this host at $host, $what; unicast only. -->
    <participant profile_name=\"lan\">
      <domainId>0</domainId>
      <rtps>
        <name>heli_lan</name>
        <userTransports>
          <transport_id>heli_udpv4_lan</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <defaultUnicastLocatorList>$(locator "$host")</defaultUnicastLocatorList>
        <builtin>
          <metatrafficUnicastLocatorList>$(locator "$host")</metatrafficUnicastLocatorList>
          $discovery
        </builtin>
      </rtps>
    </participant>
"
/usr/bin/python3 - "$here/profiles.xml" "$out" "$transport" "$participant" <<'EOF'
import sys
src, out, transport, participant = sys.argv[1:]
text = open(src).read()
for marker in ("    </transport_descriptors>", "  </profiles>"):
    if text.count(marker) != 1:
        sys.exit(f"{src}: expected exactly one '{marker.strip()}' line")
if 'profile_name="lan"' in text:
    sys.exit(f"{src}: already defines a profile 'lan'")
text = text.replace("    </transport_descriptors>", transport + "    </transport_descriptors>")
text = text.replace("  </profiles>", participant + "  </profiles>")
open(out, "w").write(text)
EOF
echo "$out: profile lan for $host, $what"
