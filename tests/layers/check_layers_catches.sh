#!/usr/bin/env bash
# tools/check_layers.py fails, with file:line, on an include that goes up a
# layer, and passes the same tree without it. usage: check_layers_catches.sh ROOT
set -euo pipefail
root="$1"
tree="$(mktemp -d)"
trap 'rm -rf "${tree}"' EXIT
mkdir -p "${tree}/hal/interfaces" "${tree}/drivers/imu" "${tree}/rt_core/estimation" "${tree}/sim/world"
printf '#pragma once\n' > "${tree}/hal/interfaces/clock.hpp"
printf '#include "hal/interfaces/clock.hpp"\n#include <vector>\n#include "Generated.h"\n' > "${tree}/drivers/imu/imu.hpp"
printf '#include "drivers/imu/imu.hpp"\n' > "${tree}/rt_core/estimation/filter.hpp"
printf '#include "rt_core/estimation/filter.hpp"\n' > "${tree}/sim/world/world.hpp"
python3 "${root}/tools/check_layers.py" "${tree}"
printf '#pragma once\n\n#include "sim/world/world.hpp"\n' > "${tree}/drivers/imu/bad.hpp"
if out="$(python3 "${root}/tools/check_layers.py" "${tree}" 2>&1)"; then
  echo "check_layers passed a driver that includes the simulator"; exit 1
fi
grep -q '^drivers/imu/bad.hpp:3: drivers (layer 3) includes "sim/world/world.hpp" of sim (layer 7)' <<<"${out}" || {
  echo "unexpected report: ${out}"; exit 1; }
echo "check_layers caught: ${out}"
