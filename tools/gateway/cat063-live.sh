#!/usr/bin/env bash
# A live run end to end, on one machine: a simulated 2D three-radar capture
# replayed by radbias-gateway into radbias-service over DDS, the service's
# corrections read back by a second gateway that sends them as ASTERIX
# CAT063 to a multicast group on the loopback interface, captured by
# tshark, while radbias-echo records every radbias/biases sample. At the
# end it prints one radar's last CAT063 record as tshark dissects it beside
# the radbias/biases sample it carries (tools/gateway/README.md, "CAT063 of
# a live run").
#
#   tools/gateway/cat063-live.sh [--build DIR] [--domain N] [--radar ID]
#                                [--rate R] [--keep DIR]
#
# Needs tshark (and the right to capture on lo: root, or the wireshark
# group). Exits non-zero with a message if a step fails.
set -euo pipefail

root=$(cd "$(dirname "$0")/../.." && pwd)
build=$root/build
domain=143
radar=1
rate=20
keep=""
group=239.255.6.3
port=40630
while [[ $# -gt 0 ]]; do
  case $1 in
    --build) build=$(cd "$2" && pwd); shift 2 ;;
    --domain) domain=$2; shift 2 ;;
    --radar) radar=$2; shift 2 ;;
    --rate) rate=$2; shift 2 ;;
    --keep) keep=$2; shift 2 ;;
    -h | --help) sed -n '2,15p' "$0"; exit 0 ;;
    *) echo "cat063-live.sh: unknown option '$1' (--help)" >&2; exit 2 ;;
  esac
done
for program in tools/radbias tools/gateway/radbias-gateway service/radbias-service \
  tools/echo/radbias-echo; do
  [[ -x $build/$program ]] || { echo "cat063-live.sh: $build/$program is not built" >&2; exit 2; }
done
command -v tshark > /dev/null || { echo "cat063-live.sh: tshark is not installed" >&2; exit 2; }
if ! [[ $radar =~ ^[0-9]+$ ]] || ((radar > 65535)); then
  echo "cat063-live.sh: --radar takes a radar id, 0-65535 (SAC * 256 + SIC)" >&2
  exit 2
fi

work=${keep:-$(mktemp -d)}
mkdir -p "$work"
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2> /dev/null || true; done
  wait 2> /dev/null || true
  [[ -n $keep ]] || rm -rf "$work"
}
trap cleanup EXIT

qos=$root/deploy/radbias-qos.xml
profile=radbias_participant_loopback
dds=(--domain "$domain" --qos "$qos" --participant-profile "$profile")

echo "== simulating scenarios/three-radar-2d.yaml to $work/sim"
"$build/tools/radbias" simulate --scenario "$root/scenarios/three-radar-2d.yaml" --out "$work/sim" \
  --asterix "$work/sim/capture.pcap" > "$work/simulate.log" ||
  { echo "cat063-live.sh: the simulation failed (above)" >&2; exit 1; }

# The shipped configuration, only the domain, QoS file and profile changed.
sed -e "s|^domain_id: .*|domain_id: $domain|" -e "s|^qos_file: .*|qos_file: $qos|" \
  -e "s|^participant_profile: .*|participant_profile: $profile|" \
  "$root/deploy/radbias-service.yaml" > "$work/service.yaml"

tshark -q -i lo -f "udp and dst host $group and dst port $port" -w "$work/cat063.pcap" \
  > "$work/tshark.log" 2>&1 &
pids+=($!)
"$build/service/radbias-service" --config "$work/service.yaml" > "$work/service.log" 2>&1 &
pids+=($!)
"$build/tools/echo/radbias-echo" "${dds[@]}" --json --biases-only > "$work/biases.jsonl" \
  2> "$work/echo.log" &
pids+=($!)
"$build/tools/gateway/radbias-gateway" "${dds[@]}" --cat063-out "$group:$port@lo" \
  --cat063-sac 25 --cat063-sic 200 > "$work/cat063-gateway.log" 2>&1 &
cat063_gateway=$!
pids+=("$cat063_gateway")
sleep 3 # tshark and the readers up before the first plot

echo "== replaying the capture at rate $rate through radbias-gateway (domain $domain)"
"$build/tools/gateway/radbias-gateway" "${dds[@]}" --pcap "$work/sim/capture.pcap" \
  --rate "$rate" --sites "$work/sim/sites.yaml" --wait-readers 1 > "$work/gateway.log" 2>&1 ||
  { echo "cat063-live.sh: the replay failed:" >&2; tail -5 "$work/gateway.log" >&2; exit 1; }
sleep 3 # the last solve and its CAT063 record
kill -TERM "$cat063_gateway"
wait "$cat063_gateway" || true
for pid in "${pids[@]}"; do kill -TERM "$pid" 2> /dev/null || true; done
wait 2> /dev/null || true
pids=()

sac=$((radar / 256))
sic=$((radar % 256))
asterix=(-d "udp.port==$port,asterix")
# The radar's last record sent while its estimate was VALID (CON operational).
filter="asterix.063_050_SAC == $sac && asterix.063_050_SIC == $sic && asterix.063_060_CON == 0"
fields=$(tshark -r "$work/cat063.pcap" "${asterix[@]}" -Y "$filter" -T fields -e frame.number \
  -e asterix.063_080_SRB -e asterix.063_080_SRG -e asterix.063_081_VALUE 2> /dev/null | tail -1)
[[ -n $fields ]] ||
  { echo "cat063-live.sh: no CAT063 record of radar $radar while VALID was captured" >&2; exit 1; }
read -r frame srb_nm srg azimuth_deg <<< "$fields"
echo "== radar $radar (SAC $sac, SIC $sic): its last CAT063 record while VALID, as tshark reads it:"
tshark -r "$work/cat063.pcap" "${asterix[@]}" -Y "frame.number == $frame" -O asterix 2> /dev/null |
  sed -n '/ASTERIX packet/,$p'
echo "== the radbias/biases sample it carries (the last VALID one within half an LSB of every item):"
python3 - "$work/biases.jsonl" "$radar" "$srb_nm" "$srg" "$azimuth_deg" << 'PYTHON'
import json, math, sys
path, radar, srb_nm, srg, azimuth_deg = sys.argv[1], int(sys.argv[2]), *map(float, sys.argv[3:])
# Each item's LSB (interfaces.md section 5): 1/128 NM, 1e-5, 360/2^16 deg.
lsb = {"range_offset_m": 1852.0 / 128, "range_gain": 1e-5, "azimuth_offset_rad": 2 * math.pi / 65536}
sent = {"range_offset_m": srb_nm * 1852.0, "range_gain": srg,
        "azimuth_offset_rad": math.radians(azimuth_deg)}
match = None
for line in open(path):
    sample = json.loads(line)
    if sample["radar_id"] != radar or sample["status"] != "VALID":
        continue
    if all(abs(sample[k] - sent[k]) <= 0.5 * lsb[k] + 1e-12 for k in lsb):
        match = sample
if match is None:
    sys.exit(f"cat063-live.sh: no VALID radbias/biases sample of radar {radar} matches the record")
print(json.dumps(match, indent=1, sort_keys=True))
for k in lsb:
    print(f"{k}: radbias/biases {match[k]:.9g} +- {match['std_' + k]:.3g}, CAT063 {sent[k]:.9g}, "
          f"{(sent[k] - match[k]) / lsb[k]:+.3f} LSB")
PYTHON
