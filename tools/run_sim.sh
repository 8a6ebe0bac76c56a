#!/usr/bin/env bash
# The main job on the mock HAL: installs missing dependencies, builds
# navbox-sim (release preset) and flies the thesis' 300 s trajectory with the
# LR-INS (f = 9.5 Hz, d = 100 ms), writing out/flight.json and out/flight.png.
# Extra arguments replace the default ones, e.g. tools/run_sim.sh lr24h --hours 1
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "${repo_root}"

.ci/install_deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target navbox-sim
mkdir -p out
if [[ $# -eq 0 ]]; then
  set -- flight --f 9.5 --delay 0.1 --seed 1 --json out/flight.json --plot out/flight.png
fi
build/release/sim/scenarios/navbox-sim "$@"
echo "report: out/ (JSON and PNG where asked for)"
