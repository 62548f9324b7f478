#!/usr/bin/env bash
# Creates the DDS Security material of a radbias deployment (README.md in this
# directory): an identity CA, a permissions CA, the signed governance, and for
# the service, each gateway and each subscriber a certificate, its private key
# and signed permissions. ECDSA on prime256v1 throughout.
#
#   make-credentials.sh OUT_DIR [--gateways N | --gateway NAME ...]
#                       [--subscriber NAME ...] [--bench NAME] [--domains MIN-MAX]
#                       [--days D] [--force]
#
# Run again on the same OUT_DIR, it keeps the CAs and every identity already
# there, adds the ones asked for, and re-signs the governance and every
# permissions document (so that an edit of a template or of --days reaches
# them all). --force replaces the CAs and therefore every identity.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
program="$(basename "$0")"

usage() {
  cat <<EOF
usage: $program OUT_DIR [--gateways N | --gateway NAME ...] [--subscriber NAME ...]
                        [--bench NAME] [--domains MIN-MAX] [--days D] [--force]

  --gateways N       identities gateway-1 .. gateway-N (default: 1 unless --gateway)
  --gateway NAME     a gateway identity called NAME (repeatable)
  --subscriber NAME  a subscriber identity (repeatable; default: subscriber)
  --bench NAME       a test driver: a gateway that also reads biases and status
                     (radbias-throughput --security-dir); none unless asked for
  --domains MIN-MAX  the DDS domain ids governed and granted (default 0-232)
  --days D           validity of the certificates and permissions (default 3650)
  --force            replace existing CAs (and so re-issue every identity)
EOF
}

die() {
  echo "$program: $*" >&2
  exit 1
}

command -v openssl >/dev/null 2>&1 || die "openssl not found (apt-get install openssl)"

out=""
gateway_count=""
gateways=()
subscribers=()
benches=()
domain_min=0
domain_max=232
days=3650
force=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    -h | --help)
      usage
      exit 0
      ;;
    --gateways)
      [[ $# -ge 2 ]] || die "--gateways needs a number"
      [[ "$2" =~ ^[0-9]+$ && "$2" -ge 1 && "$2" -le 999 ]] || die "--gateways must be 1..999 (got '$2')"
      gateway_count="$2"
      shift 2
      ;;
    --gateway)
      [[ $# -ge 2 ]] || die "--gateway needs a name"
      gateways+=("$2")
      shift 2
      ;;
    --subscriber)
      [[ $# -ge 2 ]] || die "--subscriber needs a name"
      subscribers+=("$2")
      shift 2
      ;;
    --bench)
      [[ $# -ge 2 ]] || die "--bench needs a name"
      benches+=("$2")
      shift 2
      ;;
    --domains)
      [[ $# -ge 2 ]] || die "--domains needs MIN-MAX"
      [[ "$2" =~ ^([0-9]+)-([0-9]+)$ ]] || die "--domains must be MIN-MAX (got '$2')"
      domain_min="${BASH_REMATCH[1]}"
      domain_max="${BASH_REMATCH[2]}"
      ((domain_min <= domain_max && domain_max <= 232)) || die "--domains must satisfy MIN <= MAX <= 232 (got '$2')"
      shift 2
      ;;
    --days)
      [[ $# -ge 2 ]] || die "--days needs a number"
      [[ "$2" =~ ^[0-9]+$ && "$2" -ge 1 && "$2" -le 36500 ]] || die "--days must be 1..36500 (got '$2')"
      days="$2"
      shift 2
      ;;
    --force)
      force=1
      shift
      ;;
    -*)
      die "unknown option '$1' (--help)"
      ;;
    *)
      [[ -z "$out" ]] || die "one OUT_DIR only (got '$out' and '$1')"
      out="$1"
      shift
      ;;
  esac
done
[[ -n "$out" ]] || {
  usage >&2
  exit 2
}
[[ -n "$gateway_count" && ${#gateways[@]} -gt 0 ]] && die "--gateways and --gateway exclude each other"
if [[ -n "$gateway_count" ]]; then
  for ((i = 1; i <= gateway_count; ++i)); do gateways+=("gateway-$i"); done
fi
[[ ${#subscribers[@]} -gt 0 ]] || subscribers=(subscriber)

check_name() {
  [[ "$1" =~ ^[A-Za-z0-9][A-Za-z0-9._-]{0,63}$ ]] ||
    die "identity name '$1' must be 1-64 letters, digits, '.', '_' or '-', starting with a letter or digit"
  [[ "$1" != private ]] || die "'private' is the directory of the CA keys, not an identity name"
}

# The identities asked for, and every one already there.
declare -A roles=([service]=service)
ask() {  # name, role
  [[ -z "${roles[$1]:-}" ]] || die "'$1' asked for twice, or as a $2 and a ${roles[$1]}"
  roles[$1]="$2"
}
for name in "${gateways[@]}"; do ask "$name" gateway; done
for name in "${subscribers[@]}"; do ask "$name" subscriber; done
for name in "${benches[@]}"; do ask "$name" bench; done
[[ -n "$gateway_count" || ${#gateways[@]} -gt 0 ]] || [[ -f "$out/gateway-1/role" ]] ||
  roles[gateway-1]=gateway
for name in "${!roles[@]}"; do check_name "$name"; done
for role_file in "$out"/*/role; do
  [[ -f "$role_file" ]] || continue
  name="$(basename "$(dirname "$role_file")")"
  [[ -n "${roles[$name]:-}" ]] || roles[$name]="$(cat "$role_file")"
done
mkdir -p "$out" || die "cannot create $out"
out="$(cd "$out" && pwd)"
umask 077
mkdir -p "$out/private"
chmod 700 "$out/private"

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# X.509 dates: valid from a day ago, so that a host whose clock lags the one
# that made them by up to a day still accepts them.
start_date="$(date -u -d '1 day ago' +%Y%m%d%H%M%SZ)"
end_date() { date -u -d "+$1 days" +%Y%m%d%H%M%SZ; }

# Signs the request $1 into certificate $2 with `openssl ca`, the one openssl
# command that sets notBefore. $3: ca, permissions_ca or identity
# (extensions); $4: days; $5,
# $6: issuer certificate and key ("" "" with $7 = key: self-signed).
issue() {
  local csr="$1" cert="$2" kind="$3" validity="$4" issuer_cert="$5" issuer_key="$6" self_key="${7:-}"
  local db="$work/db.$RANDOM$RANDOM"
  mkdir -p "$db/new"
  : >"$db/index.txt"
  cat >"$db/ca.cnf" <<EOF
[ca]
default_ca = radbias_ca
[radbias_ca]
database = $db/index.txt
new_certs_dir = $db/new
rand_serial = yes
default_md = sha256
policy = anything
unique_subject = no
copy_extensions = none
# In this order: the subject reads O=radbias, OU=ROLE, CN=NAME.
[anything]
organizationName = optional
organizationalUnitName = optional
commonName = supplied
[ca_ext]
basicConstraints = critical, CA:TRUE
keyUsage = critical, keyCertSign, cRLSign
subjectKeyIdentifier = hash
[permissions_ca_ext]
basicConstraints = critical, CA:TRUE
# It signs the governance and permissions itself: S/MIME verification wants
# digitalSignature on the signer.
keyUsage = critical, digitalSignature, nonRepudiation, keyCertSign, cRLSign
subjectKeyIdentifier = hash
[identity_ext]
basicConstraints = critical, CA:FALSE
keyUsage = critical, digitalSignature, keyAgreement
subjectKeyIdentifier = hash
authorityKeyIdentifier = keyid
EOF
  local args=(ca -batch -notext -config "$db/ca.cnf" -in "$csr" -out "$cert" -extensions "${kind}_ext"
    -startdate "$start_date" -enddate "$(end_date "$validity")")
  if [[ -n "$self_key" ]]; then
    args+=(-selfsign -keyfile "$self_key")
  else
    args+=(-cert "$issuer_cert" -keyfile "$issuer_key")
  fi
  openssl "${args[@]}" >"$db/log" 2>&1 || die "openssl ca failed for $cert: $(cat "$db/log")"
}

new_key() {
  openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:prime256v1 \
    -pkeyopt ec_param_enc:named_curve -out "$1" 2>"$work/genpkey.log" ||
    die "cannot create the key $1: $(cat "$work/genpkey.log")"
  chmod 600 "$1"
}

# A CA: $1 stem (identity-ca, permissions-ca), $2 its common name. Kept when
# it exists, unless --force.
make_ca() {
  local stem="$1" cn="$2" cert="$out/$1.pem" key="$out/private/$1.key"
  if [[ -e "$cert" || -e "$key" ]] && ((force == 0)); then
    [[ -f "$cert" && -f "$key" ]] ||
      die "$cert and $key must both exist (one is missing); restore it, or --force to replace the CA"
    openssl x509 -in "$cert" -noout 2>/dev/null || die "$cert is not a PEM certificate"
    [[ "$(openssl x509 -in "$cert" -noout -pubkey)" == "$(openssl pkey -in "$key" -pubout 2>/dev/null)" ]] ||
      die "$key is not the key of $cert"
    echo "kept     $cert"
    return
  fi
  new_key "$key"
  openssl req -new -key "$key" -subj "/O=radbias/CN=$cn" -out "$work/$stem.csr" 2>"$work/req.log" ||
    die "cannot create a request for $cert: $(cat "$work/req.log")"
  # A CA outlives what it signs.
  local kind=ca
  [[ "$stem" != permissions-ca ]] || kind=permissions_ca
  issue "$work/$stem.csr" "$cert" "$kind" $((2 * days)) "" "" "$key"
  chmod 644 "$cert"
  echo "created  $cert"
}

# Signs $1 with the permissions CA into $2 (S/MIME, clear text: the format
# Fast DDS's Access-Permissions plugin reads).
smime_sign() {
  openssl smime -sign -text -in "$1" -out "$2" -signer "$out/permissions-ca.pem" \
    -inkey "$out/private/permissions-ca.key" 2>"$work/smime.log" ||
    die "cannot sign $1: $(cat "$work/smime.log")"
  # What Fast DDS will check, checked now.
  openssl smime -verify -text -CAfile "$out/permissions-ca.pem" -in "$2" -out /dev/null \
    2>"$work/smime.log" || die "$2 does not verify against $out/permissions-ca.pem: $(cat "$work/smime.log")"
  chmod 644 "$2"
}

fill() {  # template, output, then sed expressions
  local template="$1" output="$2"
  shift 2
  [[ -f "$template" ]] || die "template $template not found"
  sed "$@" "$template" >"$output"
}

topics_xml() {  # element (publish, subscribe), then topic names
  local element="$1"
  shift
  [[ $# -gt 0 ]] || return 0
  echo "        <$element>"
  echo "          <topics>"
  for topic in "$@"; do echo "            <topic>$topic</topic>"; done
  echo "          </topics>"
  echo "        </$element>"
}

# The allow rule of a role (interfaces.md: who publishes what).
rules_of() {
  case "$1" in
    service)
      topics_xml publish radbias/biases radbias/v2/biases radbias/v2/channel_biases radbias/status
      topics_xml subscribe radbias/plots radbias/plot_batches radbias/sites radbias/adsb \
        radbias/v2/sites radbias/v2/plot_batches
      ;;
    gateway)
      topics_xml publish radbias/plots radbias/plot_batches radbias/sites radbias/adsb \
        radbias/v2/sites radbias/v2/plot_batches
      ;;
    subscriber)
      topics_xml subscribe radbias/biases radbias/v2/biases radbias/v2/channel_biases radbias/status
      ;;
    bench)
      topics_xml publish radbias/plots radbias/plot_batches radbias/sites
      topics_xml subscribe radbias/biases radbias/v2/biases radbias/status
      ;;
    *) die "unknown role '$1'" ;;
  esac
}

# An identity: $1 name, $2 role. Keeps an existing certificate that the
# identity CA signed; then (re-)signs its permissions.
make_identity() {
  local name="$1" role="$2" dir="$out/$1"
  check_name "$name"
  mkdir -p "$dir"
  chmod 755 "$dir"
  if [[ -f "$dir/role" && "$(cat "$dir/role")" != "$role" ]]; then
    die "$name already exists as a $(cat "$dir/role"), not a $role; remove $dir to change its role"
  fi
  local cert="$dir/cert.pem" key="$dir/key.pem"
  if [[ -f "$cert" && -f "$key" ]]; then
    openssl verify -CAfile "$out/identity-ca.pem" "$cert" >/dev/null 2>&1 ||
      die "$cert is not signed by $out/identity-ca.pem (the CA was replaced?): remove $dir, or --force to re-issue everything"
    [[ "$(openssl x509 -in "$cert" -noout -pubkey)" == "$(openssl pkey -in "$key" -pubout 2>/dev/null)" ]] ||
      die "$key is not the key of $cert: remove $dir to re-issue it"
    echo "kept     $cert"
  else
    new_key "$key"
    openssl req -new -key "$key" -subj "/O=radbias/OU=$role/CN=$name" -out "$work/$name.csr" \
      2>"$work/req.log" || die "cannot create a request for $cert: $(cat "$work/req.log")"
    issue "$work/$name.csr" "$cert" identity "$days" "$out/identity-ca.pem" \
      "$out/private/identity-ca.key"
    chmod 644 "$cert"
    echo "created  $cert"
  fi
  echo "$role" >"$dir/role"
  chmod 644 "$dir/role"

  # The subject exactly as Fast DDS compares it: RFC 2253 (most specific
  # name first), read back from the certificate itself.
  local subject
  subject="$(openssl x509 -in "$cert" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')"
  rules_of "$role" >"$work/rules"
  # Validity in UTC, from a day ago (clock skew between hosts). Fast DDS reads
  # these times as local time: a day also covers any time zone offset.
  fill "$here/permissions.xml.in" "$dir/permissions.xml" \
    -e "s|@GRANT_NAME@|$name|" -e "s|@SUBJECT@|$subject|" \
    -e "s|@NOT_BEFORE@|$(date -u -d '1 day ago' +%Y-%m-%dT%H:%M:%S)|" \
    -e "s|@NOT_AFTER@|$(date -u -d "+$days days" +%Y-%m-%dT%H:%M:%S)|" \
    -e "s|@DOMAIN_MIN@|$domain_min|" -e "s|@DOMAIN_MAX@|$domain_max|" \
    -e "/@RULES@/{r $work/rules" -e "d}"
  chmod 644 "$dir/permissions.xml"
  smime_sign "$dir/permissions.xml" "$dir/permissions.p7s"
  echo "signed   $dir/permissions.p7s ($role: $subject)"
}

if ((force == 1)); then
  # New CAs invalidate every identity: re-issue them all.
  for role_file in "$out"/*/role; do
    [[ -f "$role_file" ]] || continue
    rm -f "$(dirname "$role_file")/cert.pem" "$(dirname "$role_file")/key.pem"
  done
fi
# Two CAs: the identity CA says who a participant is, the permissions CA what
# it may do. Kept apart, the key that edits permissions cannot mint
# identities, and the identity CA's key can stay offline once every
# identity is issued.
make_ca identity-ca "radbias identity CA"
make_ca permissions-ca "radbias permissions CA"

fill "$here/governance.xml.in" "$out/governance.xml" \
  -e "s|@DOMAIN_MIN@|$domain_min|" -e "s|@DOMAIN_MAX@|$domain_max|"
chmod 644 "$out/governance.xml"
smime_sign "$out/governance.xml" "$out/governance.p7s"
echo "signed   $out/governance.p7s (domains $domain_min-$domain_max)"

for name in $(printf '%s\n' "${!roles[@]}" | sort); do
  make_identity "$name" "${roles[$name]}"
done
echo "done: $out (CA keys in $out/private: keep them off the hosts)"
