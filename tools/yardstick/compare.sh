#!/usr/bin/env bash
# Times `radbias estimate --method wls --prune --deg raw` against the NumPy
# yardstick (tools/yardstick/estimate_numpy.py) on ~20,000 plots of three
# radars (tools/yardstick/three-radar-20k.yaml, seed 1), each as a whole
# process, median of N runs (default 5; `compare.sh N`), the two taking
# turns. Builds nothing: run from the root of the clone after the Release
# build into build/ (or set RADBIAS to the radbias of another build).
# Prints both medians, the ratio (target: >= 30) and both estimates.
set -euo pipefail
cd "$(dirname "$0")/../.."
runs=${1:-5}
radbias=${RADBIAS:-./build/tools/radbias}   # RADBIAS=path/to/radbias for another build
numpy_py=tools/yardstick/estimate_numpy.py
python=/usr/bin/python3   # Debian's, with numpy and yaml
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

"$radbias" simulate --scenario tools/yardstick/three-radar-20k.yaml --seed 1 --out "$dir"
args=(--sites "$dir/sites.yaml" --plots "$dir/plots.csv")

# wall_time OUT CMD...: runs CMD once (stdout to OUT), prints its wall time
# in seconds.
wall_time() {
  local out=$1; shift
  local t0 t1
  t0=$(date +%s.%N)
  "$@" > "$out"
  t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc -l
}
# median < numbers, one a line
median() {
  sort -g | awk '{a[NR] = $1} END {
    if (NR % 2) m = a[(NR + 1) / 2]; else m = (a[NR / 2] + a[NR / 2 + 1]) / 2
    printf "%.3f\n", m }'
}

# The two programs take turns, run after run: the speed of this kind of
# machine drifts by tens of per cent over minutes, and both medians should
# come from the same minutes.
cpp_times=()
np_times=()
for ((i = 0; i < runs; ++i)); do
  cpp_times+=("$(wall_time "$dir/radbias.json" "$radbias" estimate --method wls --prune --deg raw "${args[@]}")")
  np_times+=("$(wall_time "$dir/numpy.json" "$python" "$numpy_py" "${args[@]}")")
done
t_cpp=$(printf '%s\n' "${cpp_times[@]}" | median)
t_np=$(printf '%s\n' "${np_times[@]}" | median)

echo "plots: $(($(wc -l < "$dir/plots.csv") - 1)), median of $runs runs each"
echo "radbias estimate --method wls --prune: ${t_cpp} s"
echo "NumPy yardstick:                       ${t_np} s"
awk -v a="$t_np" -v b="$t_cpp" 'BEGIN { printf "ratio NumPy / radbias: %.1f (target >= 30)\n", a / b }'
"$python" - "$dir/radbias.json" "$dir/numpy.json" <<'PY'
import json, sys
c, n = (json.load(open(p)) for p in sys.argv[1:3])
print(f"observations used / total: radbias {c['observations_used']} / {c['observations_total']}, "
      f"numpy {n['observations_used']} / {n['observations_total']}")
print(f"{'radar':>5} {'key':>20} {'radbias':>14} {'numpy':>14} {'diff %':>8}")
for rc, rn in zip(c["radars"], n["radars"]):
    for k in ("range_offset_m", "range_gain", "azimuth_offset_rad"):
        d = 100.0 * (rn[k] - rc[k]) / abs(rc[k])
        print(f"{rc['id']:>5} {k:>20} {rc[k]:>14.6g} {rn[k]:>14.6g} {d:>8.2f}")
PY
