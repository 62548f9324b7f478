#!/bin/bash
# Soaks the real radbias-service through DDS: radbias-replay sends a day (by
# default) of a drifting two-radar scenario (tools/soak/make_scenario.py) many
# times faster than real time, radbias-echo records what the service
# publishes, and the service's resident memory (VmRSS of /proc/PID/status) is
# sampled every few seconds. Prints a table: hours simulated, RSS, the
# estimate of the drifting components and their truth at that time.
#
# usage: tools/soak/soak.sh BUILD_DIR [HOURS=24] [RATE=720] [SAMPLE_S=5] [DOMAIN=46]
#   RATE: replay speed-up (720: a day in two minutes). Domain 46 by default,
#   apart from the test suite's. KEEP=1 keeps the scratch directory.
set -euo pipefail

if [[ $# -lt 1 ]]; then
  sed -n '2,11p' "$0" >&2
  exit 2
fi
build=$(cd "$1" && pwd)
hours=${2:-24}
rate=${3:-720}
every=${4:-5}
domain=${5:-46}
src=$(cd "$(dirname "$0")/../.." && pwd)
service_bin="$build/service/radbias-service"
replay_bin="$build/tools/replay/radbias-replay"
echo_bin="$build/tools/echo/radbias-echo"
for bin in "$service_bin" "$replay_bin" "$echo_bin"; do
  [[ -x $bin ]] || { echo "soak.sh: $bin is not built" >&2; exit 1; }
done

work=$(mktemp -d /tmp/radbias-soak.XXXXXX)
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  if [[ ${KEEP:-0} == 1 ]]; then echo "kept $work" >&2; else rm -rf "$work"; fi
}
trap cleanup EXIT

/usr/bin/python3 "$src/tools/soak/make_scenario.py" "$src" "$work/scenario.yaml" "$hours"
# The deployment's estimator settings (deploy/radbias-service.yaml) with a
# slower solve period: a day at RATE 720 is 144 solves of 10 minutes.
cat > "$work/service.yaml" <<YAML
estimator_id: soak
domain_id: $domain
qos_file: $src/deploy/radbias-qos.xml
participant_profile: radbias_participant_loopback
log_level: info
estimator:
  deg_kind: scaled
  min_deg: 1.0e-4
  min_observations: 300
  solve_period_s: 600
  window_s: 3600
  max_observations: 15000
feed_silence_s: 30
status_period_s: 1
YAML

"$service_bin" --config "$work/service.yaml" > "$work/service.log" 2>&1 &
service_pid=$!
pids+=("$service_pid")
# Each line of radbias-echo stamped with the wall clock of its arrival; echo
# exits by itself in any case (its pid is the one kept, not the stamper's).
bound_s=$(echo "$hours * 3600 / $rate + 120" | bc)
"$echo_bin" --json --domain "$domain" --qos "$src/deploy/radbias-qos.xml" \
  --participant-profile radbias_participant_loopback --exit-after-s "$bound_s" \
  2> "$work/echo.err" > >(/usr/bin/python3 -u -c 'import sys, time
for line in sys.stdin: sys.stdout.write(f"{time.time():.3f} {line}")' > "$work/echo.jsonl") &
pids+=("$!")
sleep 2
start=$(date +%s.%N)
"$replay_bin" --scenario "$work/scenario.yaml" --rate "$rate" --domain "$domain" \
  --qos "$src/deploy/radbias-qos.xml" --participant-profile radbias_participant_loopback \
  --wait-readers 1 --wait-timeout-s 30 --linger-s 2 > "$work/replay.log" 2>&1 &
replay_pid=$!
pids+=("$replay_pid")

sample() {
  local rss
  rss=$(awk '/^VmRSS:/ {print $2}' "/proc/$service_pid/status" 2>/dev/null || echo 0)
  echo "$(date +%s.%N) $rss" >> "$work/rss.txt"
}
while kill -0 "$replay_pid" 2>/dev/null; do
  sample
  sleep "$every"
done
wait "$replay_pid" || { echo "soak.sh: radbias-replay failed:" >&2; cat "$work/replay.log" >&2; exit 1; }
sleep 3  # the last solve and status
sample
kill -0 "$service_pid" 2>/dev/null || { echo "soak.sh: radbias-service died" >&2; tail "$work/service.log" >&2; exit 1; }
end=$(date +%s.%N)
echo "replayed $hours h at rate $rate in $(echo "$end - $start" | bc) s; $(grep -c . "$work/rss.txt") RSS samples"
/usr/bin/python3 "$src/tools/soak/report.py" "$work/scenario.yaml" "$work/echo.jsonl" "$work/rss.txt"
