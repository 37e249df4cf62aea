#!/usr/bin/env bash
# integration.security.make_pki: deploy/security/make_pki.sh makes a verifiable PKI, keeps it on a
# second call, keeps keys to their owner, gives each host only its own key, issues and revokes.
set -euo pipefail
script="$1"
dir="$(mktemp -d)/pki"
trap 'rm -rf "$(dirname "$dir")"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# GIVEN an empty folder WHEN the script runs twice THEN the second run changes nothing
"$script" "$dir" 2>/dev/null
before="$(cd "$dir" && find . -type f -exec sha256sum {} + | sort)"
"$script" "$dir" 2>/dev/null
after="$(cd "$dir" && find . -type f -exec sha256sum {} + | sort)"
[ "$before" = "$after" ] || fail "a second run changed the material"
"$script" check "$dir" || fail "check says incomplete"

# AND the folder and every key are readable by their owner only
[ "$(stat -c %a "$dir")" = 700 ] || fail "$dir is $(stat -c %a "$dir"), not 700"
while IFS= read -r k; do
  [ "$(stat -c %a "$k")" = 600 ] || fail "$k is $(stat -c %a "$k"), not 600"
done < <(find "$dir" -name '*.key')
[ "$(find "$dir" -name '*.key' | wc -l)" -ge 9 ] || fail "fewer keys than identities and CAs"

# AND every certificate verifies against the identity CA, every document against the permissions CA
for id in plant sensors controller supervisor bridge monitor bench; do
  openssl verify -CAfile "$dir/identity_ca.pem" "$dir/$id.pem" >/dev/null || fail "$id.pem does not verify"
  openssl smime -verify -in "$dir/$id.permissions.p7s" -CAfile "$dir/permissions_ca.pem" \
    -out /dev/null 2>/dev/null || fail "$id.permissions.p7s does not verify"
  subject="$(openssl x509 -in "$dir/$id.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')"
  grep -q "<subject_name>$subject</subject_name>" "$dir/$id.permissions.xml" ||
    fail "$id.permissions.xml does not name the certificate's subject $subject"
  # A host bundle holds the public documents and its own key only.
  [ "$(find "$dir/hosts/$id" -name '*.key' | wc -l)" = 1 ] || fail "hosts/$id holds another key"
  [ -f "$dir/hosts/$id/$id.key" ] || fail "hosts/$id lacks its key"
done
for level in auth sign encrypt; do
  openssl smime -verify -in "$dir/governance_$level.p7s" -CAfile "$dir/permissions_ca.pem" \
    -out /dev/null 2>/dev/null || fail "governance_$level.p7s does not verify"
done
# AND least privilege: only the controller publishes commands, only the supervisor mode commands
for id in plant sensors supervisor bridge monitor bench; do
  sed -n '/<publish>/,/<\/publish>/p' "$dir/$id.permissions.xml" | grep -q "heli/actuator_command" &&
    fail "$id may publish heli/actuator_command"
done
for id in plant sensors controller bridge monitor bench; do
  sed -n '/<publish>/,/<\/publish>/p' "$dir/$id.permissions.xml" | grep -q "heli/mode_command" &&
    fail "$id may publish heli/mode_command"
done
grep -q "<publish>" "$dir/monitor.permissions.xml" && fail "the monitor may publish"

# WHEN an identity is issued for a new host and then revoked
"$script" issue "$dir" hil2 plant 2>/dev/null
openssl verify -CAfile "$dir/identity_ca.pem" "$dir/hil2.pem" >/dev/null || fail "issued hil2 does not verify"
serial="$(openssl x509 -in "$dir/hil2.pem" -noout -serial | cut -d= -f2)"
"$script" revoke "$dir" hil2 2>/dev/null
# THEN the CRL lists it and every remaining host bundle carries that CRL
openssl crl -in "$dir/identity_crl.pem" -noout -text | grep -qi "$serial" || fail "CRL lacks hil2"
openssl verify -crl_check -CRLfile "$dir/identity_crl.pem" -CAfile "$dir/identity_ca.pem" \
  "$dir/hil2.pem" >/dev/null 2>&1 && fail "hil2 still verifies against the CRL"
cmp -s "$dir/identity_crl.pem" "$dir/hosts/plant/identity_crl.pem" || fail "hosts/plant has an old CRL"
[ ! -d "$dir/hosts/hil2" ] || fail "hosts/hil2 kept after revocation"
# AND a bad name or role is refused naming it
if "$script" issue "$dir" 'Bad Name' plant 2>/tmp/make_pki_err.$$; then fail "accepted 'Bad Name'"; fi
grep -q "Bad Name" /tmp/make_pki_err.$$ || fail "refusal does not name the value"
if "$script" issue "$dir" hil3 pilot 2>/tmp/make_pki_err.$$; then fail "accepted role 'pilot'"; fi
grep -q "pilot" /tmp/make_pki_err.$$ || fail "refusal does not name the role"
rm -f /tmp/make_pki_err.$$
echo "make_pki: ok"
