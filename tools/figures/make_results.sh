#!/usr/bin/env bash
# Regenerates docs/results.md and docs/figures/*.png, every number and figure
# on them, from the radbias build in ./build (it builds nothing):
#
#   bash tools/figures/make_results.sh
#
# It runs `radbias montecarlo` on the two paper paths (RUNS runs each, every
# method, with raw and with scaled Deg for the pruning) and on
# three-radar-turning (TURNING_RUNS runs), `radbias simulate` and `radbias
# trace` on seed 1 of each paper path, tools/figures/make_figures.py for the
# figures and tools/figures/write_results.py for the page, which keeps its
# Discussion from docs/results-discussion.md. Intermediate files stay in
# build/results/ (WORK). 15-25 minutes on two cores, depending on their load.
#
# It also runs the service's estimator (--methods online,ml) on the paper
# scenario and three-radar-turning (ONLINE_RUNS runs) and one run of
# scenarios/national-24.yaml with wls, ml and online.
#
# Environment: RUNS (default 1000), TURNING_RUNS (default 300), ONLINE_RUNS
# (default 1000), THREADS
# (default: every core), RADBIAS (default build/tools/radbias), PYTHON
# (default /usr/bin/python3, Debian's, which has matplotlib), MC_ARGS (extra
# arguments for every montecarlo run, e.g. "--cluster-s 50"), WORK (default
# build/results).
set -euo pipefail
cd "$(dirname "$0")/../.."

RUNS=${RUNS:-1000}
TURNING_RUNS=${TURNING_RUNS:-300}
ONLINE_RUNS=${ONLINE_RUNS:-1000}
RADBIAS=${RADBIAS:-build/tools/radbias}
PYTHON=${PYTHON:-/usr/bin/python3}
MC_ARGS=${MC_ARGS:-}
threads=()
if [ -n "${THREADS:-}" ]; then threads=(--threads "$THREADS"); fi

if [ ! -x "$RADBIAS" ]; then
  echo "make_results.sh: $RADBIAS not found: build first (bash deploy/setup.sh)" >&2
  exit 1
fi
if ! "$PYTHON" -c 'import matplotlib, numpy, yaml' 2>/dev/null; then
  echo "make_results.sh: $PYTHON lacks matplotlib, numpy or yaml:" \
    "apt-get install python3-matplotlib python3-numpy python3-yaml" >&2
  exit 1
fi

work=${WORK:-build/results}
figures=docs/figures
mkdir -p "$work" "$figures"
make_figures=("$PYTHON" tools/figures/make_figures.py)

montecarlo() {  # scenario runs deg out.json [more arguments]
  echo "== radbias montecarlo --scenario $1 --runs $2 --deg $3 ${*:5}" >&2
  # shellcheck disable=SC2086  # MC_ARGS is a list of words on purpose
  "$RADBIAS" montecarlo --scenario "$1" --runs "$2" --deg "$3" "${threads[@]}" \
    --json "$4" "${@:5}" $MC_ARGS > "${4%.json}.txt"
}

for path in 1 2; do
  scenario=scenarios/paper-path$path.yaml
  montecarlo "$scenario" "$RUNS" raw "$work/path$path-raw.json"
  montecarlo "$scenario" "$RUNS" scaled "$work/path$path-scaled.json"
  "$RADBIAS" simulate --scenario "$scenario" --seed 1 --out "$work/path$path-seed1" 2> /dev/null
  # Deg(n) is that of the synchronised pairs, which wls and ml share: drawn once.
  for method in wls ml; do
    "$RADBIAS" trace --sites "$work/path$path-seed1/sites.yaml" \
      --plots "$work/path$path-seed1/plots.csv" --method "$method" \
      --json "$work/path$path-trace-$method.json"
    deg=(); if [ "$method" != wls ]; then deg=(--no-deg); fi
    "${make_figures[@]}" trace --trace "$work/path$path-trace-$method.json" "${deg[@]}" \
      --truth "$work/path$path-seed1/truth.json" --out "$figures/path$path-trace-$method"
  done
  for set in all pruned; do
    "${make_figures[@]}" histograms --montecarlo "$work/path$path-raw.json" --set "$set" \
      --out "$figures/path$path-histograms-$set.png"
  done
done
# Both paths on one map, with the plots of seed 1.
"$PYTHON" - "$work" <<'EOF'
import sys, yaml
work = sys.argv[1]
one = yaml.safe_load(open("scenarios/paper-path1.yaml"))
two = yaml.safe_load(open("scenarios/paper-path2.yaml"))
two["targets"][0]["id"] = 2
one["name"] = "paper paths 1 and 2"
one["targets"] += two["targets"]
yaml.safe_dump(one, open(work + "/paper-paths.yaml", "w"))
with open(work + "/paper-paths-plots.csv", "w") as out:
    for path, target in ((1, 1), (2, 2)):
        lines = open("%s/path%d-seed1/plots.csv" % (work, path)).read().splitlines()
        if path == 1:
            out.write(lines[0] + "\n")
        for line in lines[1:]:
            fields = line.split(",")
            fields[2] = str(target)
            out.write(",".join(fields) + "\n")
EOF
"${make_figures[@]}" map --scenario "$work/paper-paths.yaml" \
  --plots "$work/paper-paths-plots.csv" --out "$figures/map-paper-paths.png"

montecarlo scenarios/three-radar-turning.yaml "$TURNING_RUNS" raw "$work/turning.json"
"$RADBIAS" simulate --scenario scenarios/three-radar-turning.yaml --seed 1 \
  --out "$work/turning-seed1" 2> /dev/null
"${make_figures[@]}" map --scenario scenarios/three-radar-turning.yaml \
  --plots "$work/turning-seed1/plots.csv" --out "$figures/map-three-radar-turning.png"
for set in all pruned; do
  "${make_figures[@]}" histograms --montecarlo "$work/turning.json" --set "$set" \
    --out "$figures/turning-histograms-$set.png"
done

# The service's estimator against offline ml, and one run of a national network.
for scenario in paper-two-radar three-radar-turning; do
  montecarlo "scenarios/$scenario.yaml" "$ONLINE_RUNS" raw "$work/online-$scenario.json" \
    --methods online,ml --no-prune
done
montecarlo scenarios/national-24.yaml 1 raw "$work/national-24.json" --methods wls,ml,online \
  --no-prune

# Clocks and ADS-B: ml on three-radar-adsb in the four combinations of
# estimating the time offsets and using the ADS-B.
CLOCK_RUNS=${CLOCK_RUNS:-200}
clock_args=("--no-adsb" "--no-adsb --time-offset" "" "--time-offset")
clocks=()
for k in 0 1 2 3; do
  # shellcheck disable=SC2086  # the arguments are words on purpose
  montecarlo scenarios/three-radar-adsb.yaml "$CLOCK_RUNS" raw "$work/clocks-$k.json" \
    --methods ml --no-prune ${clock_args[$k]}
  clocks+=("$work/clocks-$k.json")
done
"$PYTHON" tools/figures/clocks_figure.py --clocks "${clocks[@]}" --out "$figures/clocks-adsb.png"

"$PYTHON" tools/figures/write_results.py --template tools/figures/results-template.md \
  --discussion docs/results-discussion.md \
  --path1 "$work/path1-raw.json" "$work/path1-scaled.json" \
  --path2 "$work/path2-raw.json" "$work/path2-scaled.json" \
  --turning "$work/turning.json" \
  --online "$work/online-paper-two-radar.json" "$work/online-three-radar-turning.json" \
  --national "$work/national-24.json" --clocks "${clocks[@]}" --out docs/results.md
echo "make_results.sh: wrote docs/results.md and $figures/" >&2
