#!/usr/bin/env bash
# The test command: every test, each in one build. Installs missing Debian
# packages, then
#   1. the `ci` preset (Release -O3, warnings are errors): the product's
#      executables and the tests that run them as a whole or measure them —
#      navbox-rt's process, the multi-process DDS tests, the tools, the
#      benchmarks' smoke runs, the layer checks, the ARM cross builds (every
#      label but unit and scenario);
#   2. the `asan` preset (AddressSanitizer + UndefinedBehaviorSanitizer, -O1,
#      warnings are errors): the unit and scenario tests.
# Builds use 2 jobs. tests/run_sanitizers.sh adds the ThreadSanitizer run.
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "${repo_root}"

.ci/install_deps.sh

echo "=== Release (ci preset): the product, navbox-rt, DDS, tools, benchmarks, layers, cross builds"
cmake --preset ci
cmake --build --preset ci --target navbox-product navbox-tests-rt navbox-tests-integration \
  navbox-tests-tools navbox-tests-bench navbox-tests-layers navbox-tests-cross
ctest --preset ci

tests/run_sanitizers.sh asan
