#!/usr/bin/env bash
# One command from a fresh Debian 12 clone to a built radbias: installs the
# dependencies, builds (Release) into build/, and estimates the biases of the
# shipped two-radar sample.
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build --parallel
./build/tools/radbias estimate --sites samples/paper-two-radar/sites.yaml \
  --plots samples/paper-two-radar/plots.csv --table
