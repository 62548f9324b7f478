#!/usr/bin/env bash
# What DDS Security costs radbias, unsecured against secured on loopback: for
# each run, a service and a radbias-echo are started, then radbias-replay
# sends the paper scenario (3583 plots, seed 3) as fast as the bus takes
# them. Printed per run: the replay's join and match time (start until its
# writers matched the service's readers), the time it took to send the
# plots, and the time from the replay's start to the first VALID estimate
# printed by the echo.
#
#   deploy/security/measure.sh [BUILD_DIR] [RUNS] [DOMAIN]   (default build 3 74)
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
runs="${2:-3}"
domain="${3:-74}"
service="$build/service/radbias-service"
replay="$build/tools/replay/radbias-replay"
echo_tool="$build/tools/echo/radbias-echo"
for program in "$service" "$replay" "$echo_tool"; do
  [[ -x "$program" ]] || { echo "measure.sh: $program not built" >&2; exit 1; }
done

work="$(mktemp -d)"
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
bash "$here/make-credentials.sh" "$work/security" --gateways 1 >/dev/null

now() { date +%s.%N; }
bus=(--domain "$domain" --qos "$root/deploy/radbias-qos.xml" --participant-profile radbias_participant_loopback)

run_once() {  # mode: unsecured or secured
  local mode="$1" config="$work/service.yaml"
  local replay_security=() echo_security=()
  cat >"$config" <<EOF
estimator_id: measure
domain_id: $domain
qos_file: $root/deploy/radbias-qos.xml
participant_profile: radbias_participant_loopback
log_level: warn
estimator: {deg_kind: scaled, min_deg: 1.0e-3, min_observations: 300, solve_period_s: 30, stale_after_s: 30}
feed_silence_s: 3
status_period_s: 0.5
EOF
  if [[ "$mode" == secured ]]; then
    printf 'security: {dir: %s, identity: service}\n' "$work/security" >>"$config"
    replay_security=(--security-dir "$work/security" --identity gateway-1)
    echo_security=(--security-dir "$work/security" --identity subscriber)
  fi
  "$service" --config "$config" >"$work/service.log" 2>&1 &
  pids=($!)
  "$echo_tool" --json --biases-only "${bus[@]}" "${echo_security[@]}" >"$work/echo.jsonl" 2>"$work/echo.err" &
  pids+=($!)
  sleep 2
  local start matched="" sent=""
  start="$(now)"
  while IFS= read -r line; do
    [[ -n "$matched" ]] || matched="$(now)"  # its first line comes once the writers matched
    [[ "$line" =~ sent\ [0-9]+\ plots\ in\ ([0-9.]+)\ s ]] && sent="${BASH_REMATCH[1]}"
  done < <(timeout 60 "$replay" --scenario "$root/scenarios/paper-two-radar.yaml" --seed 3 --rate max \
    --wait-readers 1 --linger-s 0.5 "${bus[@]}" "${replay_security[@]}" 2>&1)
  local valid=""
  for _ in $(seq 200); do
    if grep -q '"status":"VALID"' "$work/echo.jsonl"; then valid="$(now)"; break; fi
    sleep 0.05
  done
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  pids=()
  awk -v mode="$mode" -v s="$start" -v m="$matched" -v v="$valid" -v sent="$sent" 'BEGIN {
    printf "%-10s join+match %6.2f s   send 3583 plots %6.3f s   first VALID %6.2f s\n",
           mode, m - s, sent, (v == "" ? -1 : v - s) }'
}

for ((run = 1; run <= runs; ++run)); do
  run_once unsecured
  run_once secured
done
