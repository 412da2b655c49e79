#!/usr/bin/env bash
# Makes the DDS Security material of a despin domain (docs/security.md):
#   DIR/ca.key, ca.pem          the CA (EC prime256v1): identity CA and permissions CA
#   DIR/governance.xml, .p7s    `despin topology governance`, S/MIME-signed by the CA
#   DIR/<process>/key.pem, cert.pem, permissions.xml, permissions.p7s
#                               one identity per process of deploy/topology/despin.topology,
#                               its grants made from the topology, signed by the CA
# Idempotent: an existing CA, key or certificate is kept (a certificate is re-issued only
# when it no longer verifies against the CA, expires within a day, or breaks the handshake
# order below); governance and permissions are rebuilt and re-signed on every run.
# Private keys are 0600 in a 0700 directory; DIR must never be committed. Default DIR: the
# default PKI of the despin binary used, $DESPIN_PKI_DIR or <its bin>/../etc/despin/pki
# (build/etc/despin/pki in the build tree; `despin run --mode distributed` looks there).
#
# Handshake order: with security on, Fast DDS 2.9 and Cyclone DDS 0.10 both take bytes 0-5
# of the GUID prefix from SHA-256 of the DER subject name (0x80 | the first 47 bits), and
# the participant with the smaller prefix initiates the handshake. Cyclone must initiate
# (Fast DDS 2.9 initiating proposes a DH key Cyclone 0.10 cannot decode), so the subject of
# every Cyclone process is chosen with hash bit 0 clear (prefix < 0xc0...) and every Fast DDS
# one with it set: CN=<process>, else CN=<process>-1, -2, ... the first that fits.
#
# Usage: make-pki.sh [--out DIR] [--days N] [--domains MIN-MAX] [--despin BIN]
set -euo pipefail
self="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"  # deploy/security, or <prefix>/share/despin/security
out=""; days=365; domains="0-230"; despin=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    --days) days="$2"; shift 2 ;;
    --domains) domains="$2"; shift 2 ;;
    --despin) despin="$2"; shift 2 ;;
    *) echo "make-pki.sh: unknown argument '$1' (allowed: --out DIR, --days N, --domains MIN-MAX, --despin BIN)" >&2; exit 2 ;;
  esac
done
[[ $days =~ ^[0-9]+$ && $days -ge 1 ]] || { echo "make-pki.sh: --days $days: expected a whole number >= 1" >&2; exit 2; }
if [[ -z $despin ]]; then
  for b in "${DESPIN_BUILD_DIR:-$self/../../build}/bin/despin" "$self/../../../bin/despin" "$(command -v despin || true)"; do
    [[ -n $b && -x $b ]] && { despin="$b"; break; }
  done
fi
[[ -x $despin ]] || { echo "make-pki.sh: no despin binary (build it, or pass --despin BIN)" >&2; exit 2; }
[[ -n $out ]] || out="${DESPIN_PKI_DIR:-$(cd "$(dirname "$despin")/.." && pwd)/etc/despin/pki}"
topology="$self/../topology/despin.topology"  # the source tree's deploy/ or the install's share/despin/
umask 077
mkdir -p "$out"; chmod 700 "$out"; out="$(cd "$out" && pwd)"
tmp="$(mktemp -d)"; trap 'rm -rf "$tmp"' EXIT

newkey() { [[ -s $1 ]] || openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:prime256v1 \
  -pkeyopt ec_param_enc:named_curve -out "$1"; chmod 600 "$1"; }

# prefix REQ_DER: the 6 GUID prefix bytes (hex) both vendors derive from the request's subject.
prefix() {
  local line off hl len h
  line="$(openssl asn1parse -inform DER -in "$1" | awk '/d=2/ && /cons: SEQUENCE/ {print; exit}')"
  off="$(sed -E 's/^ *([0-9]+):.*/\1/' <<<"$line")"
  hl="$(sed -E 's/.*hl= *([0-9]+).*/\1/' <<<"$line")"
  len="$(sed -E 's/.* l= *([0-9]+).*/\1/' <<<"$line")"
  h="$(tail -c +$((off + 1)) "$1" | head -c $((hl + len)) | openssl dgst -sha256 -r | cut -c1-12)"
  local b=() i; for i in 0 1 2 3 4 5; do b[i]=$((16#${h:$((2 * i)):2})); done
  printf '%02x' $((0x80 | (b[0] >> 1)))
  for i in 1 2 3 4 5; do printf '%02x' $((((b[i - 1] << 7) | (b[i] >> 1)) & 0xff)); done
}
fits() {  # fits VENDOR PREFIX: Cyclone below 0xc0, Fast DDS at or above it
  if [[ $1 == CYCLONE_DDS ]]; then [[ $((16#${2:0:2})) -lt $((0xc0)) ]]; else [[ $((16#${2:0:2})) -ge $((0xc0)) ]]; fi
}
cert_prefix() {
  openssl x509 -x509toreq -in "$1" -key "$2" -out "$tmp/c.csr" 2>/dev/null
  openssl req -in "$tmp/c.csr" -outform DER -out "$tmp/c.der"
  prefix "$tmp/c.der"
}

newkey "$out/ca.key"
if [[ ! -s $out/ca.pem ]]; then
  openssl req -x509 -new -key "$out/ca.key" -sha256 -days $((days * 2)) \
    -subj "/C=NL/O=despin/CN=despin-ca" -out "$out/ca.pem"
fi
"$despin" topology governance --domains "$domains" >"$out/governance.xml"
openssl smime -sign -in "$out/governance.xml" -text -out "$out/governance.p7s" \
  -signer "$out/ca.pem" -inkey "$out/ca.key"

# Processes and vendors in topology order: "name VENDOR" per line.
processes="$(awk '/^process *\{/ {inp=1} inp && /^  name:/ {gsub(/"/, "", $2); n=$2}
  inp && /vendor:/ {for (i = 1; i <= NF; i++) if ($i == "vendor:") v=$(i+1); print n, v; inp=0}' "$topology")"
[[ -n $processes ]] || { echo "make-pki.sh: no process found in $topology" >&2; exit 1; }

while read -r name vendor; do
  d="$out/$name"; mkdir -p "$d"; chmod 700 "$d"
  newkey "$d/key.pem"
  ok=0
  if [[ -s $d/cert.pem ]] && openssl verify -CAfile "$out/ca.pem" "$d/cert.pem" >/dev/null 2>&1 &&
     openssl x509 -in "$d/cert.pem" -noout -checkend 86400 >/dev/null &&
     fits "$vendor" "$(cert_prefix "$d/cert.pem" "$d/key.pem")"; then ok=1; fi
  if [[ $ok == 0 ]]; then
    for n in "" $(seq 1 64); do
      cn="$name${n:+-$n}"
      openssl req -new -key "$d/key.pem" -subj "/C=NL/O=despin/CN=$cn" -outform DER -out "$tmp/r.der"
      fits "$vendor" "$(prefix "$tmp/r.der")" && { ok=1; break; }
    done
    [[ $ok == 1 ]] || { echo "make-pki.sh: no subject for $name fits the handshake order" >&2; exit 1; }
    openssl req -inform DER -in "$tmp/r.der" -out "$tmp/r.csr"
    openssl x509 -req -in "$tmp/r.csr" -CA "$out/ca.pem" -CAkey "$out/ca.key" -CAcreateserial \
      -CAserial "$out/ca.srl" -sha256 -days "$days" -out "$d/cert.pem" 2>/dev/null
  fi
  subject="$(openssl x509 -in "$d/cert.pem" -noout -subject -nameopt RFC2253 | sed 's/^subject=//')"
  until_utc="$(date -u -d "$(openssl x509 -in "$d/cert.pem" -noout -enddate | sed 's/^notAfter=//')" +%Y-%m-%dT%H:%M:%S)"
  from_utc="$(date -u -d "$(openssl x509 -in "$d/cert.pem" -noout -startdate | sed 's/^notBefore=//')" +%Y-%m-%dT%H:%M:%S)"
  "$despin" topology permissions --process "$name" --subject "$subject" --domains "$domains" \
    --not-before "$from_utc" --not-after "$until_utc" >"$d/permissions.xml"
  openssl smime -sign -in "$d/permissions.xml" -text -out "$d/permissions.p7s" \
    -signer "$out/ca.pem" -inkey "$out/ca.key"
  chmod 600 "$d"/key.pem
  printf '%-18s %-12s %-36s guid-prefix[0:6]=%s\n' "$name" "$vendor" "$subject" "$(cert_prefix "$d/cert.pem" "$d/key.pem")"
done <<<"$processes"
chmod 600 "$out/ca.key"
echo "make-pki.sh: wrote $out (domains $domains; identities valid $days days)"
