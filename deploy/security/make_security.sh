#!/usr/bin/env bash
# Makes the DDS Security material of the stack with openssl: one CA (it issues the identities
# and signs the governance and every permissions document), a key and a certificate per
# identity, the domain's governance, a permissions document per identity granting exactly
# the topics its process publishes and subscribes, and per identity the Cyclone DDS
# <Security> fragment that deploy/component.sh appends to the process's CYCLONEDDS_URI.
#
#   deploy/security/make_security.sh OUTDIR [--days N]
#
# OUTDIR (for example build/security; never in the repository: it holds private keys):
#   ca/ca_cert.pem ca/ca_key.pem        the CA (its key signs everything below; keep it off the vehicle)
#   governance.xml governance.p7s       the domain rule, and its S/MIME signature by the CA
#   IDENTITY/cert.pem IDENTITY/key.pem  the identity (key readable by its owner only)
#   IDENTITY/permissions.xml .p7s       what the identity may publish and subscribe, signed
#   IDENTITY/cyclonedds.xml             <Security> for Cyclone DDS: plugins and file:// paths
#
# Idempotent: an existing CA, key or certificate is kept (a certificate is re-issued only
# when it no longer verifies against the CA, or expires within a day); the governance, the
# permissions and the fragments are written and signed again each time, from this file.
# Identities (the processes of deploy/component.sh, and the tools that join a secured domain):
# see the grants below. Exit 2 on a bad argument or when openssl fails.
set -euo pipefail
die() { echo "make_security.sh: $*" >&2; exit 2; }
out=${1:?usage: make_security.sh OUTDIR [--days N]}
shift
days=3650
while [[ $# -gt 0 ]]; do
  case "$1" in
    --days) days=${2:?--days needs a number}; shift 2 ;;
    *) die "unknown argument '$1'" ;;
  esac
done
[[ "$days" =~ ^[0-9]+$ && "$days" -ge 1 ]] || die "--days must be a whole number of days >= 1, got '$days'"
command -v openssl >/dev/null || die "openssl not found (apt-get install openssl)"
plugins=${VTOL_DDS_SECURITY_PLUGINS:-/usr/lib/x86_64-linux-gnu/libddsc0debian}
for p in auth ac crypto; do
  [[ -f "$plugins/libdds_security_$p.so" ]] || die "no $plugins/libdds_security_$p.so (Debian package libddsc0debian; or set VTOL_DDS_SECURITY_PLUGINS)"
done

# What each identity's process publishes and subscribes, from its node code. Every process on
# the component host (components/common/src/component_host.cpp) reads SimEnd (the final
# step) and writes StepAck and ComponentStatus. "*" is every topic.
host_pub="StepAck ComponentStatus"
host_sub="SimEnd"
declare -A pub sub
pub[plant]="VehicleState ActuatorState SimStep SimEnd ComponentStatus"    # sim/node/plant_node.cpp
sub[plant]="ActuatorCommand FaultInjection StepAck"
pub[sensing]="SensorData SignalFrame $host_pub"                           # components/sensing/node
sub[sensing]="VehicleState ActuatorState ControlSetpoint ActuatorCommand $host_sub"
pub[controller]="WrenchSetpoint ControlSetpoint $host_pub"                # components/control/node
sub[controller]="SensorData AllocationStatus $host_sub"
pub[allocator]="ActuatorCommand AllocationStatus $host_pub"               # components/allocation/node
sub[allocator]="WrenchSetpoint SensorData FaultReport $host_sub"
pub[identifier]="FaultReport $host_pub"                                   # components/identification/node
sub[identifier]="SensorData ActuatorCommand Alarm $host_sub"
pub[detector]="PairResidual Alarm $host_pub"                              # components/detection/node
sub[detector]="SignalFrame $host_sub"
pub[scenario]="FaultReport $host_pub"                                     # components/scenario/node (the judge)
sub[scenario]="VehicleState ControlSetpoint ActuatorCommand Alarm FaultReport ComponentStatus $host_sub"
pub[recorder]=""                                                          # vtol-topic record --all
sub[recorder]="*"
pub[monitor]=""                                                           # vtol-topic list/echo/hz, bench_latency: read only
sub[monitor]="*"
pub[bench]="SimStep StepAck"                                              # bench_dds and vtol-bus-peer pong
sub[bench]="SimStep StepAck"
identities=(plant sensing controller allocator identifier detector scenario recorder monitor bench)

org="VTOL flight stack"
subject() { echo "/O=$org/CN=$1"; }
ossl() { openssl "$@" 2>"$out/.openssl.err" || { cat "$out/.openssl.err" >&2; die "openssl $1 failed"; }; }
mkdir -p "$out/ca"
out=$(cd "$out" && pwd)
umask 077

# The CA: EC P-256 (Cyclone's PKI-DH plugin takes RSA-2048 or EC prime256v1).
if [[ ! -f "$out/ca/ca_key.pem" || ! -f "$out/ca/ca_cert.pem" ]]; then
  ossl ecparam -name prime256v1 -genkey -noout -out "$out/ca/ca_key.pem"
  ossl req -new -x509 -key "$out/ca/ca_key.pem" -out "$out/ca/ca_cert.pem" -days "$days" -sha256 \
    -subj "$(subject "CA")" -addext "basicConstraints=critical,CA:TRUE" -addext "keyUsage=critical,digitalSignature,keyCertSign,cRLSign"
  echo "make_security.sh: new CA $out/ca/ca_cert.pem"
fi
chmod 644 "$out/ca/ca_cert.pem"

sign() {  # S/MIME, clear text: what the DDS Security access control plugin reads
  ossl smime -sign -in "$1" -text -out "$2" -signer "$out/ca/ca_cert.pem" -inkey "$out/ca/ca_key.pem"
  chmod 644 "$1" "$2"
}

# Dates for the permissions' validity, UTC.
not_before=$(date -u +%Y-%m-%dT%H:%M:%S -d "-1 day")
not_after=$(date -u +%Y-%m-%dT%H:%M:%S -d "+$days days")

cat >"$out/governance.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated by deploy/security/make_security.sh: the domain rule of the VTOL stack. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>230</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>ENCRYPT</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
XML
sign "$out/governance.xml" "$out/governance.p7s"

topics_xml() {  # not `for t in $1`: that would expand "*" to file names
  local t list
  read -ra list <<<"$1"
  for t in "${list[@]}"; do printf '            <topic>%s</topic>\n' "$t"; done
}

for id in "${identities[@]}"; do
  dir=$out/$id
  mkdir -p "$dir"
  [[ -f "$dir/key.pem" ]] || ossl ecparam -name prime256v1 -genkey -noout -out "$dir/key.pem"
  chmod 600 "$dir/key.pem"
  if [[ ! -f "$dir/cert.pem" ]] || ! openssl verify -CAfile "$out/ca/ca_cert.pem" "$dir/cert.pem" >/dev/null 2>&1 ||
     ! openssl x509 -in "$dir/cert.pem" -noout -checkend 86400 >/dev/null 2>&1; then
    ossl req -new -key "$dir/key.pem" -out "$dir/cert.csr" -subj "$(subject "$id")"
    ossl x509 -req -in "$dir/cert.csr" -CA "$out/ca/ca_cert.pem" -CAkey "$out/ca/ca_key.pem" -CAcreateserial \
      -out "$dir/cert.pem" -days "$days" -sha256
    rm -f "$dir/cert.csr"
  fi
  chmod 644 "$dir/cert.pem"
  sn=$(openssl x509 -in "$dir/cert.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')
  {
    cat <<XML
<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated by deploy/security/make_security.sh: what '$id' may publish and subscribe. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name="$id">
      <subject_name>$sn</subject_name>
      <validity><not_before>$not_before</not_before><not_after>$not_after</not_after></validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>230</max></id_range></domains>
XML
    if [[ -n "${pub[$id]}" ]]; then
      printf '        <publish>\n          <topics>\n%s\n          </topics>\n        </publish>\n' "$(topics_xml "${pub[$id]}")"
    fi
    if [[ -n "${sub[$id]}" ]]; then
      printf '        <subscribe>\n          <topics>\n%s\n          </topics>\n        </subscribe>\n' "$(topics_xml "${sub[$id]}")"
    fi
    cat <<XML
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
XML
  } >"$dir/permissions.xml"
  sign "$dir/permissions.xml" "$dir/permissions.p7s"
  cat >"$dir/cyclonedds.xml" <<XML
<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated by deploy/security/make_security.sh: DDS Security for identity '$id'.
     Appended to the process's CYCLONEDDS_URI after the transport config. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <Security>
      <Authentication>
        <Library path="$plugins/libdds_security_auth.so" initFunction="init_authentication" finalizeFunction="finalize_authentication"/>
        <IdentityCA>file:$out/ca/ca_cert.pem</IdentityCA>
        <IdentityCertificate>file:$dir/cert.pem</IdentityCertificate>
        <PrivateKey>file:$dir/key.pem</PrivateKey>
      </Authentication>
      <AccessControl>
        <Library path="$plugins/libdds_security_ac.so" initFunction="init_access_control" finalizeFunction="finalize_access_control"/>
        <PermissionsCA>file:$out/ca/ca_cert.pem</PermissionsCA>
        <Governance>file:$out/governance.p7s</Governance>
        <Permissions>file:$dir/permissions.p7s</Permissions>
      </AccessControl>
      <Cryptographic>
        <Library path="$plugins/libdds_security_crypto.so" initFunction="init_crypto" finalizeFunction="finalize_crypto"/>
      </Cryptographic>
    </Security>
  </Domain>
</CycloneDDS>
XML
  chmod 644 "$dir/cyclonedds.xml"
done
rm -f "$out/.openssl.err" "$out/ca/ca_cert.srl"
echo "make_security.sh: ${#identities[@]} identities in $out (${identities[*]})"
