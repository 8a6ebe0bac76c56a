#!/usr/bin/env bash
# The sanitizer runs, each in an optimized build (-O1, line tables, assertions
# on) of only what it runs:
#   asan: AddressSanitizer + UndefinedBehaviorSanitizer over the unit and
#         scenario tests (ctest labels unit, scenario), warnings are errors;
#         the test command (tests/run_tests.sh) runs it: these tests run in
#         no other build;
#   tsan: ThreadSanitizer over the executive (lock-free rings, seqlock), the
#         DDS link and navbox-rt-sim beside navbox-vo (labels executive,
#         integration, rt), one at a time; races inside the uninstrumented
#         Cyclone DDS library are suppressed (tests/tsan.supp). The tests
#         whose assertions are real-time bounds that TSan's slowdown breaks
#         (the closed-loop missions, the VO's delivery latency) run in the
#         ci build only (CMakePresets.json, test preset tsan). CI runs it
#         after the test command.
# usage: tests/run_sanitizers.sh [asan] [tsan]   (default: both)
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "${repo_root}"

.ci/install_deps.sh

run_asan() {
  echo "=== AddressSanitizer + UndefinedBehaviorSanitizer: unit and scenario tests"
  cmake --preset asan
  cmake --build --preset asan --target navbox-tests-unit navbox-tests-scenario navbox-board-check navbox-sim \
    navbox-render
  ctest --preset asan
}

run_tsan() {
  echo "=== ThreadSanitizer: executive, DDS link, navbox-rt-sim with navbox-vo"
  cmake --preset tsan
  cmake --build --preset tsan --target navbox-tests-executive navbox-tests-integration navbox-tests-rt \
    navbox-rt navbox-rt-sim navbox-vo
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
