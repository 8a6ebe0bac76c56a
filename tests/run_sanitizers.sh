#!/usr/bin/env bash
# The sanitizer runs of CI, each in an optimized build (-O1, assertions on)
# of only what it runs:
#   asan: AddressSanitizer + UndefinedBehaviorSanitizer over the unit and
#         scenario tests (ctest labels unit, scenario);
#   tsan: ThreadSanitizer over the executive (lock-free rings, seqlock), the
#         DDS link and navbox-rt-sim beside navbox-vo (labels executive,
#         integration, rt), one at a time; races inside the uninstrumented
#         Cyclone DDS library are suppressed (tests/tsan.supp). The tests
#         whose assertions are real-time bounds that TSan's slowdown breaks
#         (the closed-loop missions, the VO's delivery latency) run in the
#         ci build only (CMakePresets.json, test preset tsan).
# usage: tests/run_sanitizers.sh [asan] [tsan]   (default: both)
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "${repo_root}"

.ci/install_deps.sh

# make in a folder of the build tree builds that folder's targets and what they need.
build_folders() {
  local preset="$1"
  shift
  for folder in "$@"; do
    make -C "build/${preset}/${folder}" -j2 --no-print-directory
  done
}

run_asan() {
  echo "=== AddressSanitizer + UndefinedBehaviorSanitizer: unit and scenario tests"
  cmake --preset asan
  cmake --build --preset asan --target navbox-board-check navbox-sim
  build_folders asan tests/unit tests/unit/world tests/unit/estimation tests/unit/control tests/unit/vehicle \
    tests/unit/executive tests/unit/hal_linux tests/unit/board tests/unit/vehicle_file tests/unit/drivers \
    tests/examples/ud tests/sim
  ctest --preset asan
}

run_tsan() {
  echo "=== ThreadSanitizer: executive, DDS link, navbox-rt-sim with navbox-vo"
  cmake --preset tsan
  cmake --build --preset tsan --target navbox-rt navbox-rt-sim navbox-vo
  build_folders tsan tests/unit/executive tests/integration tests/rt
  ctest --preset tsan
}

runs=("$@")
[[ ${#runs[@]} -eq 0 ]] && runs=(asan tsan)
for run in "${runs[@]}"; do
  case "${run}" in
    asan) run_asan ;;
    tsan) run_tsan ;;
    *) echo "run_sanitizers: unknown run '${run}' (asan, tsan)" >&2; exit 2 ;;
  esac
done
