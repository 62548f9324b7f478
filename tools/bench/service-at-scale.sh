#!/bin/sh
# The live service at scale: a scenario simulated to an ASTERIX capture,
# replayed by radbias-gateway at --rate R over DDS into radbias-service
# with the shipped configuration (deploy/radbias-service.yaml: only the
# domain, the QoS file's path and the HTTP port changed), sampled while it
# runs, then compared with the offline `radbias estimate` (ml) of the same
# capture and with the truth. docs/performance.md, "The service at 60 radars".
#
#   tools/bench/service-at-scale.sh [--bin DIR] [--scenario S] [--part-s P]
#       [--rate R] [--feed-s S] [--domain N] [--port P] [--work DIR] [--interval-s S]
#
# --bin: where the programs are, a build tree (tools/radbias,
# tools/gateway/radbias-gateway, service/radbias-service,
# tools/echo/radbias-echo) or one folder holding all four (default ./build).
# --scenario (default tools/bench/national-60-1h-2d.yaml) is simulated in parts
# of --part-s seconds (default 1200; tools/bench/scenario_parts.py says why)
# whose captures are concatenated. --rate: the gateway's (default 4, four
# times real time). --feed-s: stop the gateway after S wall seconds (default 0:
# the whole capture); the offline estimate is then of the capture cut at the
# last plot the service received (editcap -B). --domain (default 126) and --port (default 18126): the
# DDS domain and the service's HTTP port. --work (default a new folder under
# /tmp): everything written, kept. Prints the summary of
# tools/bench/service_compare.py and leaves in the work folder samples.tsv
# (tools/bench/service_sampler.py), biases.jsonl (radbias-echo --json),
# service.log, gateway.log, offline.json and summary.txt.
# Needs python3, python3-yaml, mergecap and editcap (wireshark-common) and curl.
set -eu

root=$(cd "$(dirname "$0")/../.." && pwd)
bin=./build
scenario=$root/tools/bench/national-60-1h-2d.yaml
part_s=1200
rate=4
feed_s=0
domain=126
port=18126
work=
interval_s=1
while [ $# -gt 0 ]; do
  case $1 in
    --bin) bin=$2; shift 2 ;;
    --scenario) scenario=$2; shift 2 ;;
    --part-s) part_s=$2; shift 2 ;;
    --rate) rate=$2; shift 2 ;;
    --feed-s) feed_s=$2; shift 2 ;;
    --domain) domain=$2; shift 2 ;;
    --port) port=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    --interval-s) interval_s=$2; shift 2 ;;
    *) echo "service-at-scale.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
# The script works in --work: paths given relative to here are made absolute.
scenario=$(cd "$(dirname "$scenario")" && pwd)/$(basename "$scenario")
bin=$(cd "$bin" && pwd)

find_program() {  # NAME SUBDIR: the program in a build tree or a flat folder
  if [ -x "$bin/$2/$1" ]; then echo "$bin/$2/$1"
  elif [ -x "$bin/$1" ]; then echo "$bin/$1"
  else echo "service-at-scale.sh: no $1 in $bin or $bin/$2" >&2; exit 1
  fi
}
radbias=$(find_program radbias tools)
gateway=$(find_program radbias-gateway tools/gateway)
service=$(find_program radbias-service service)
echo_tool=$(find_program radbias-echo tools/echo)
qos=$root/deploy/radbias-qos.xml
[ -n "$work" ] || work=$(mktemp -d /tmp/service-at-scale.XXXXXX)
mkdir -p "$work"
cd "$work"
log() { echo "$(date -u +%H:%M:%S) $*" | tee -a steps.log >&2; }

# 1. The capture: the parts simulated one after the other, concatenated.
if [ ! -s plots.pcap ]; then
  log "simulating $scenario in parts of $part_s s"
  python3 "$root/tools/bench/scenario_parts.py" --scenario "$scenario" --part-s "$part_s" \
    --out-dir parts > parts.txt
  k=0
  pcaps=
  while [ -s "parts/part-$k.yaml" ]; do
    origin=$(python3 -c "print($k * $part_s)")
    "$radbias" simulate --scenario "parts/part-$k.yaml" --out "parts/sim-$k" \
      --asterix "parts/sim-$k/plots.pcap" --time-origin "$origin" 2>> simulate.log
    pcaps="$pcaps parts/sim-$k/plots.pcap"
    k=$((k + 1))
  done
  # shellcheck disable=SC2086
  mergecap -a -F pcap -w plots.pcap $pcaps
  cp parts/sim-0/sites.yaml sites.yaml
  cp parts/sim-0/truth.json truth.json
  log "capture: $(du -m plots.pcap | cut -f1) MB of $k parts"
fi

# 2. The service: the shipped configuration, domain, QoS path and port changed.
sed -e "s|^domain_id: 0\$|domain_id: $domain|" \
    -e "s|^qos_file: radbias-qos.xml\$|qos_file: $qos|" \
    -e "s|^# http: {port: 9464}|http: {port: $port}|" \
    "$root/deploy/radbias-service.yaml" > service.yaml
diff "$root/deploy/radbias-service.yaml" service.yaml > service-yaml.diff || true
"$service" --config service.yaml > service.log 2>&1 &
service_pid=$!
"$echo_tool" --domain "$domain" --qos "$qos" --json --biases-only > biases.jsonl 2> echo.log &
echo_pid=$!
python3 "$root/tools/bench/service_sampler.py" --pid "$service_pid" --port "$port" \
  --interval-s "$interval_s" --out samples.tsv &
sampler_pid=$!
cleanup() {
  kill "$sampler_pid" "$echo_pid" "$service_pid" 2> /dev/null || true
}
trap cleanup EXIT INT TERM
sleep 2
uptime > load-before.txt

# 3. The feed: the gateway at --rate.
log "gateway --rate $rate (load: $(cut -d' ' -f1-3 /proc/loadavg))"
start=$(date +%s.%N)
"$gateway" --pcap plots.pcap --rate "$rate" --sites sites.yaml --domain "$domain" --qos "$qos" \
  --stats-interval-s 30 > gateway.log 2>&1 &
gateway_pid=$!
if [ "$feed_s" != 0 ]; then
  waited=0
  while [ "$waited" -lt "$feed_s" ] && kill -0 "$gateway_pid" 2> /dev/null; do
    sleep 1
    waited=$((waited + 1))
  done
  kill -TERM "$gateway_pid" 2> /dev/null || true
fi
wait "$gateway_pid" || true
end=$(date +%s.%N)
python3 -c "print('gateway wall s', round($end - $start, 1))" > gateway-wall.txt
log "gateway done: $(cat gateway-wall.txt) (load: $(cut -d' ' -f1-3 /proc/loadavg))"

# 4. The end: the feed silence (feed_silence_s) makes the last solve on
# everything held; wait until the service says the feed is silent and its
# queue is empty, then a few seconds for the last samples.
waited=0
while [ "$waited" -lt 600 ]; do
  silent=$(curl -s "http://127.0.0.1:$port/metrics" | awk '$1 == "radbias_feed_silent" {print $2}')
  [ "$silent" = "1" ] && break
  sleep 2
  waited=$((waited + 2))
done
sleep 5
curl -s "http://127.0.0.1:$port/metrics" > metrics-final.txt
curl -s "http://127.0.0.1:$port/api/state" > state-final.json
uptime > load-after.txt
grep -E '^(VmRSS|VmHWM)' "/proc/$service_pid/status" > service-memory-final.txt
awk '{print "user_s", $14 / 100, "sys_s", $15 / 100}' "/proc/$service_pid/stat" \
  > service-cpu-final.txt
kill "$sampler_pid" "$echo_pid" 2> /dev/null || true
kill -TERM "$service_pid"
wait "$service_pid" || true
trap - EXIT INT TERM
log "service stopped"

# 5. Offline, the same capture.
log "offline radbias estimate (load: $(cut -d' ' -f1-3 /proc/loadavg))"
offline_pcap=plots.pcap
if [ "$feed_s" != 0 ]; then
  # The plots the service received: the capture up to its last plot's time.
  last=$(python3 -c "import json; s = json.load(open('state-final.json'));
print(max(r['feed']['last_plot_time_ns'] for r in s['radars']) / 1e9 + 1e-6)")
  editcap -B "$last" plots.pcap offline.pcap
  offline_pcap=offline.pcap
fi
/usr/bin/time -f "offline wall_s %e user_s %U sys_s %S max_rss_kb %M" \
  "$radbias" estimate --sites sites.yaml --plots "$offline_pcap" > offline.json 2> offline.log
tail -1 offline.log >&2

python3 "$root/tools/bench/service_compare.py" --work . | tee summary.txt
