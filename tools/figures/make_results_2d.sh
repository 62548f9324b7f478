#!/usr/bin/env bash
# Regenerates docs/results-2d.md from the radbias build in ./build (it builds
# nothing): the service's estimator (--methods online,ml) on the 2D networks
# scenarios/three-radar-2d.yaml and scenarios/cold-start-north-2d.yaml, RUNS
# runs each (default 200; about 15 minutes on two cores), then
# tools/figures/write_results_2d.py. Intermediate files stay in
# build/results-2d/ (WORK).
#
#   bash tools/figures/make_results_2d.sh
#
# Environment: RUNS, THREADS (default: every core), RADBIAS (default
# build/tools/radbias), PYTHON (default /usr/bin/python3), WORK.
set -euo pipefail
cd "$(dirname "$0")/../.."

RUNS=${RUNS:-200}
RADBIAS=${RADBIAS:-build/tools/radbias}
PYTHON=${PYTHON:-/usr/bin/python3}
threads=()
if [ -n "${THREADS:-}" ]; then threads=(--threads "$THREADS"); fi
if [ ! -x "$RADBIAS" ]; then
  echo "make_results_2d.sh: $RADBIAS not found: build first (bash deploy/setup.sh)" >&2
  exit 1
fi
work=${WORK:-build/results-2d}
mkdir -p "$work"
jsons=()
for scenario in three-radar-2d cold-start-north-2d; do
  echo "== radbias montecarlo --scenario scenarios/$scenario.yaml --runs $RUNS" \
    "--methods online,ml --no-prune" >&2
  "$RADBIAS" montecarlo --scenario "scenarios/$scenario.yaml" --runs "$RUNS" --deg raw \
    "${threads[@]}" --methods online,ml --no-prune --json "$work/online-$scenario.json" \
    > "$work/online-$scenario.txt"
  jsons+=("$work/online-$scenario.json")
done
"$PYTHON" tools/figures/write_results_2d.py --online "${jsons[@]}" --out docs/results-2d.md
echo "make_results_2d.sh: wrote docs/results-2d.md" >&2
