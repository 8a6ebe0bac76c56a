#!/usr/bin/env bash
# navbox-rt, the build for real boards, contains no simulator code: none of
# its symbols is in namespace navbox::sim (the simulator) or navbox::mock (the
# mock ports). usage: check_no_simulator.sh NAVBOX_RT
set -euo pipefail
binary="$1"
symbols="$(nm -C "${binary}")"
count="$(grep -c -E 'navbox::(sim|mock)::' <<<"${symbols}" || true)"
if [[ "${count}" -ne 0 ]]; then
  grep -E 'navbox::(sim|mock)::' <<<"${symbols}" | head -20
  echo "check_no_simulator: ${binary} has ${count} simulator symbol(s): something under rt_core or drivers links sim/ or hal/mock"
  exit 1
fi
echo "check_no_simulator: no navbox::sim or navbox::mock symbol in ${binary} ($(wc -l <<<"${symbols}") symbols)"
