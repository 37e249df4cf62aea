#!/usr/bin/env bash
# Makes the DDS-Security material of the heli services (Fast DDS 2.9 builtin plugins
# DDS:Auth:PKI-DH, DDS:Access:Permissions, DDS:Crypto:AES-GCM-GMAC; OMG DDS-Security 1.1).
#
#   make_pki.sh [DIR]                  everything missing in DIR (default: build/security)
#   make_pki.sh issue DIR NAME ROLE    an identity NAME with ROLE's rights (a new host, a HIL bridge)
#   make_pki.sh revoke DIR NAME        revokes NAME's certificate (identity_crl.pem)
#   make_pki.sh check DIR              exits 0 when DIR holds a complete set
#
# DIR holds the two CA certificates (identity, permissions), one certificate, key and signed
# permissions document per identity, one signed governance document per security level and the
# identity CRL; DIR/ca/ holds the CAs' keys, which no participant reads (keep them off hosts).
# DIR/hosts/NAME/ is what one host or container of identity NAME needs and nothing more: the
# two CA certificates, the CRL, the governance documents and NAME's own certificate, key and
# permissions (point --security-dir at it). Idempotent:
# what exists is kept, so a run's certificates survive rebuilds; delete DIR to start over.
# Keys are 0600 and DIR 0700: readable by its owner only.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"

# Identity name -> role. A role names what the identity may publish and subscribe (below).
# bridge: a hardware-in-the-loop plant (docs/hil-contract.md) with the plant's rights.
kIdentities=(plant:plant sensors:sensors controller:controller supervisor:supervisor
  bridge:plant monitor:monitor bench:bench)
kLevels=(auth sign encrypt)
kOrg="heli-adrc"
kMaxDomain=232
kValidDays=3650

die() { echo "make_pki.sh: $*" >&2; exit 1; }
command -v openssl >/dev/null || die "openssl not found (apt-get install -y openssl)"

# Topics per role: "pub" and "sub" lists. Least privilege: a loop topic has one writer role.
role_topics() {
  local role="$1" kind="$2"
  local loop_all="heli/plant_state heli/sensor_sample heli/actuator_command heli/attitude_reference heli/controller_telemetry"
  local hb_all="heli/heartbeat/plant heli/heartbeat/sensors heli/heartbeat/controller heli/heartbeat/supervisor"
  case "$role:$kind" in
    plant:pub) echo "heli/plant_state heli/heartbeat/plant" ;;
    plant:sub) echo "heli/actuator_command heli/mode_command heli/run_status heli/heartbeat/supervisor" ;;
    sensors:pub) echo "heli/sensor_sample heli/heartbeat/sensors" ;;
    sensors:sub) echo "heli/plant_state heli/mode_command heli/run_status heli/heartbeat/supervisor" ;;
    controller:pub) echo "heli/actuator_command heli/controller_telemetry heli/heartbeat/controller" ;;
    controller:sub) echo "heli/sensor_sample heli/attitude_reference heli/mode_command heli/run_status heli/heartbeat/supervisor" ;;
    supervisor:pub) echo "heli/mode_command heli/attitude_reference heli/run_status heli/heartbeat/supervisor" ;;
    supervisor:sub) echo "$loop_all $hb_all heli/mode_command heli/run_status" ;;
    monitor:pub) echo "" ;;
    monitor:sub) echo "$loop_all $hb_all heli/mode_command heli/run_status" ;;
    bench:pub | bench:sub) echo "heli/bench/ping heli/bench/pong" ;;
    *) die "unknown role '$role' (accepted: plant, sensors, controller, supervisor, monitor, bench)" ;;
  esac
}

subject_of() { echo "/O=$kOrg/CN=heli-$1"; }
# The permissions document names the subject in RFC 2253 order, the reverse of openssl's -subj.
rfc2253_of() { echo "CN=heli-$1,O=$kOrg"; }

make_ca() {
  local dir="$1" name="$2"
  [ -f "$dir/$name.pem" ] && return 0
  mkdir -p "$dir/ca"
  chmod 700 "$dir/ca"
  openssl ecparam -name prime256v1 -genkey -noout -out "$dir/ca/$name.key" 2>/dev/null
  chmod 600 "$dir/ca/$name.key"
  openssl req -new -x509 -key "$dir/ca/$name.key" -out "$dir/$name.pem" -days "$kValidDays" \
    -subj "/O=$kOrg/CN=heli $name" \
    -addext "basicConstraints=critical,CA:TRUE" \
    -addext "keyUsage=critical,keyCertSign,cRLSign,digitalSignature" 2>/dev/null
}

# The CA database that `openssl ca` needs for revocation and the CRL.
ca_conf() {
  local dir="$1"
  mkdir -p "$dir/ca/db"
  [ -f "$dir/ca/db/index.txt" ] || : >"$dir/ca/db/index.txt"
  [ -f "$dir/ca/db/crlnumber" ] || echo 01 >"$dir/ca/db/crlnumber"
  cat >"$dir/ca/db/openssl.cnf" <<CNF
[ ca ]
default_ca = heli_identity_ca
[ heli_identity_ca ]
database = $dir/ca/db/index.txt
crlnumber = $dir/ca/db/crlnumber
certificate = $dir/identity_ca.pem
private_key = $dir/ca/identity_ca.key
default_md = sha256
default_crl_days = $kValidDays
CNF
  echo "$dir/ca/db/openssl.cnf"
}

make_crl() {
  local dir="$1" conf
  conf="$(ca_conf "$dir")"
  openssl ca -config "$conf" -gencrl -out "$dir/identity_crl.pem" 2>/dev/null
}

sign_doc() {
  local dir="$1" xml="$2"
  openssl smime -sign -text -in "$xml" -out "${xml%.xml}.p7s" \
    -signer "$dir/permissions_ca.pem" -inkey "$dir/ca/permissions_ca.key" 2>/dev/null
}

governance_xml() {
  # auth: authentication, join and topic access control; messages unprotected (keeps Fast DDS
  #       data-sharing on one host).
  # sign: every RTPS message signed (AES-GMAC): nothing forged or altered on the wire.
  # encrypt: every RTPS message encrypted and signed (AES-GCM): nothing readable on the wire.
  # Protection is per message (rtps_protection_kind), which covers discovery and liveliness
  # too, so no endpoint needs keys of its own: participants exchange one key each, after the
  # handshake, and there is no per-endpoint key exchange to race with endpoint matching.
  local level="$1" rtps
  case "$level" in
    auth) rtps=NONE ;;
    sign) rtps=SIGN ;;
    encrypt) rtps=ENCRYPT ;;
  esac
  cat <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>$kMaxDomain</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>NONE</discovery_protection_kind>
      <liveliness_protection_kind>NONE</liveliness_protection_kind>
      <rtps_protection_kind>$rtps</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>false</enable_discovery_protection>
          <enable_liveliness_protection>false</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>NONE</metadata_protection_kind>
          <data_protection_kind>NONE</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
XML
}

topics_xml() {
  local t
  for t in "$@"; do printf '            <topic>%s</topic>\n' "$t"; done
}

permissions_xml() {
  local name="$1" role="$2" pub sub from to
  # shellcheck disable=SC2207
  pub=($(role_topics "$role" pub))
  # shellcheck disable=SC2207
  sub=($(role_topics "$role" sub))
  from="$(date -u +%Y-%m-%dT%H:%M:%S -d '-1 day')"
  to="$(date -u +%Y-%m-%dT%H:%M:%S -d "+$kValidDays days")"
  cat <<XML
<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="heli-$name">
      <subject_name>$(rfc2253_of "$name")</subject_name>
      <validity><not_before>$from</not_before><not_after>$to</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>$kMaxDomain</max></id_range></domains>
XML
  if [ ${#pub[@]} -gt 0 ]; then
    printf '        <publish>\n          <topics>\n%s\n          </topics>\n' "$(topics_xml "${pub[@]}")"
    printf '          <partitions><partition>*</partition></partitions>\n        </publish>\n'
  fi
  printf '        <subscribe>\n          <topics>\n%s\n          </topics>\n' "$(topics_xml "${sub[@]}")"
  printf '          <partitions><partition>*</partition></partitions>\n        </subscribe>\n'
  cat <<XML
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
XML
}

make_identity() {
  local dir="$1" name="$2" role="$3"
  if [ ! -f "$dir/$name.pem" ]; then
    openssl ecparam -name prime256v1 -genkey -noout -out "$dir/$name.key" 2>/dev/null
    chmod 600 "$dir/$name.key"
    openssl req -new -key "$dir/$name.key" -out "$dir/$name.csr" -subj "$(subject_of "$name")" 2>/dev/null
    openssl x509 -req -in "$dir/$name.csr" -CA "$dir/identity_ca.pem" -CAkey "$dir/ca/identity_ca.key" \
      -CAserial "$dir/ca/identity_ca.srl" -CAcreateserial -out "$dir/$name.pem" -days "$kValidDays" -sha256 2>/dev/null
    rm -f "$dir/$name.csr"
    # Registered with the CA database so that `revoke` can list it in the CRL.
    local serial end
    serial="$(openssl x509 -in "$dir/$name.pem" -noout -serial | cut -d= -f2)"
    end="$(date -u -d "$(openssl x509 -in "$dir/$name.pem" -noout -enddate | cut -d= -f2)" +%y%m%d%H%M%SZ)"
    ca_conf "$dir" >/dev/null
    printf 'V\t%s\t\t%s\tunknown\t%s\n' "$end" "$serial" "$(subject_of "$name")" >>"$dir/ca/db/index.txt"
  fi
  if [ ! -f "$dir/$name.permissions.p7s" ]; then
    permissions_xml "$name" "$role" >"$dir/$name.permissions.xml"
    sign_doc "$dir" "$dir/$name.permissions.xml"
  fi
}

# DIR/hosts/NAME: the public documents and NAME's own three files (refreshed: the CRL changes).
make_bundle() {
  local dir="$1" name="$2" b="$1/hosts/$2" f
  mkdir -p "$b"
  chmod 700 "$dir/hosts" "$b"
  for f in identity_ca.pem permissions_ca.pem identity_crl.pem governance_*.p7s \
    "$name.pem" "$name.key" "$name.permissions.p7s"; do
    cp -p "$dir"/$f "$b/"
  done
}

complete() {
  local dir="$1" entry level
  for f in identity_ca.pem permissions_ca.pem identity_crl.pem; do [ -f "$dir/$f" ] || return 1; done
  for level in "${kLevels[@]}"; do
    [ -f "$dir/governance_$level.p7s" ] || return 1
    governance_xml "$level" | cmp -s - "$dir/governance_$level.xml" || return 1
  done
  for entry in "${kIdentities[@]}"; do
    for f in pem key permissions.p7s; do [ -f "$dir/${entry%%:*}.$f" ] || return 1; done
    [ -f "$dir/hosts/${entry%%:*}/${entry%%:*}.key" ] || return 1
  done
}

# Governance documents whose rules differ from this script's are made again (they are public
# and signed by the permissions CA; keys and certificates are never remade).
refresh_governance() {
  local dir="$1" level
  for level in "${kLevels[@]}"; do
    [ -f "$dir/governance_$level.xml" ] || continue
    if ! governance_xml "$level" | cmp -s - "$dir/governance_$level.xml"; then
      rm -f "$dir/governance_$level.xml" "$dir/governance_$level.p7s"
    fi
  done
}

make_all() {
  local dir="$1" level entry
  [ -d "$dir" ] && refresh_governance "$dir"
  complete "$dir" && return 0
  mkdir -p "$dir"
  chmod 700 "$dir"
  make_ca "$dir" identity_ca
  make_ca "$dir" permissions_ca
  for level in "${kLevels[@]}"; do
    if [ ! -f "$dir/governance_$level.p7s" ]; then
      governance_xml "$level" >"$dir/governance_$level.xml"
      sign_doc "$dir" "$dir/governance_$level.xml"
    fi
  done
  for entry in "${kIdentities[@]}"; do make_identity "$dir" "${entry%%:*}" "${entry##*:}"; done
  [ -f "$dir/identity_crl.pem" ] || make_crl "$dir"
  for entry in "${kIdentities[@]}"; do make_bundle "$dir" "${entry%%:*}"; done
  complete "$dir" || die "$dir: incomplete after generation"
  echo "make_pki.sh: DDS-Security material in $dir" >&2
}

check_name() {
  [[ "$1" =~ ^[a-z][a-z0-9_-]{0,31}$ ]] || die "NAME: got '$1', accepted: [a-z][a-z0-9_-]{0,31}"
}

case "${1:-}" in
  -h | --help)
    sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'
    ;;
  issue)
    [ $# -eq 4 ] || die "usage: make_pki.sh issue DIR NAME ROLE"
    check_name "$3"
    make_all "$2"
    role_topics "$4" pub >/dev/null
    [ -f "$2/$3.pem" ] && die "$2/$3.pem exists: revoke it first or choose another NAME"
    make_identity "$2" "$3" "$4"
    make_bundle "$2" "$3"
    echo "make_pki.sh: issued $3 (role $4): copy $2/hosts/$3/ to that host and give its program --security-dir <that folder> --identity $3" >&2
    ;;
  revoke)
    [ $# -eq 3 ] || die "usage: make_pki.sh revoke DIR NAME"
    [ -f "$2/$3.pem" ] || die "$2/$3.pem: no such identity"
    conf="$(ca_conf "$2")"
    openssl ca -config "$conf" -revoke "$2/$3.pem" 2>/dev/null || die "revoking $2/$3.pem failed"
    make_crl "$2"
    rm -rf "${2:?}/hosts/$3"
    for b in "$2"/hosts/*/; do cp -p "$2/identity_crl.pem" "$b"; done
    echo "make_pki.sh: $3 revoked; copy $2/identity_crl.pem to every host (read when a participant starts)" >&2
    ;;
  check)
    [ $# -eq 2 ] || die "usage: make_pki.sh check DIR"
    complete "$2"
    ;;
  *)
    make_all "${1:-$root/build/security}"
    ;;
esac
