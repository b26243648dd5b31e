#!/usr/bin/env bash
# Checks the DDS Security material of deploy/security/make_security.sh before a run, with
# openssl, so that a bad file is one line naming it and the reason (exit 2) rather than a
# participant Cyclone refuses, or worse, one that starts and is never matched: each
# certificate verifies against the CA and is valid now, each key is its certificate's, the
# governance and each permissions document carry a valid S/MIME signature of the CA.
#
#   deploy/security/check_security.sh DIR [IDENTITY...]    (default: every identity in DIR)
set -euo pipefail
dir=${1:?usage: check_security.sh DIR [IDENTITY...]}
shift
die() { echo "check_security.sh: $*" >&2; exit 2; }
[[ -d "$dir" ]] || die "no directory '$dir' (make it with deploy/security/make_security.sh $dir)"
ca=$dir/ca/ca_cert.pem
[[ -r "$ca" ]] || die "$ca: not found"
smime_ok() { openssl smime -verify -in "$1" -CAfile "$ca" -purpose any -out /dev/null 2>/dev/null; }
[[ -r "$dir/governance.p7s" ]] || die "$dir/governance.p7s: not found"
smime_ok "$dir/governance.p7s" || die "$dir/governance.p7s: no valid signature of $ca"
ids=("$@")
if [[ ${#ids[@]} -eq 0 ]]; then
  for d in "$dir"/*/; do [[ -f "$d/cert.pem" ]] && ids+=("$(basename "$d")"); done
fi
for id in "${ids[@]}"; do
  d=$dir/$id
  for f in cert.pem key.pem permissions.p7s cyclonedds.xml; do [[ -r "$d/$f" ]] || die "$d/$f: not found (identity '$id')"; done
  why=$(openssl verify -CAfile "$ca" "$d/cert.pem" 2>&1) || die "$d/cert.pem: does not verify against $ca: $(tail -n 1 <<<"$why")"
  openssl x509 -in "$d/cert.pem" -noout -checkend 0 >/dev/null || die "$d/cert.pem: expired"
  [[ "$(openssl x509 -in "$d/cert.pem" -noout -pubkey 2>/dev/null)" == "$(openssl pkey -in "$d/key.pem" -pubout 2>/dev/null)" ]] ||
    die "$d/key.pem: not the key of $d/cert.pem"
  smime_ok "$d/permissions.p7s" || die "$d/permissions.p7s: no valid signature of $ca"
done
echo "check_security.sh: $dir: CA, governance and ${#ids[@]} identities verified"
