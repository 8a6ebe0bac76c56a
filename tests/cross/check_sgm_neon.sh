#!/usr/bin/env bash
# The SGM matcher's NEON path on the boards' two ARM targets (aarch64 and the
# armhf Cortex-A8 of toolchains/armhf-cortex-a8.cmake): cross-compiles the
# matcher with sgm_neon_agreement.cpp, statically, and runs it under
# qemu-user. Exit status 0: bit-identical to the scalar path on both;
# 77 (skipped): no cross compiler or no qemu-user on this machine.
# usage: tests/cross/check_sgm_neon.sh REPO OUT_DIR
set -euo pipefail
repo="$1"
out="$2"
mkdir -p "${out}"
targets=(
  "aarch64-linux-gnu-g++|qemu-aarch64|"
  "arm-linux-gnueabihf-g++|qemu-arm|-mcpu=cortex-a8 -mfpu=neon -mfloat-abi=hard -Wno-psabi"
)
for target in "${targets[@]}"; do
  IFS='|' read -r compiler emulator flags <<<"${target}"
  if ! command -v "${compiler}" >/dev/null || ! command -v "${emulator}" >/dev/null; then
    echo "check_sgm_neon: ${compiler} or ${emulator} missing (apt-get install g++-aarch64-linux-gnu" \
         "g++-arm-linux-gnueabihf qemu-user): skipped"
    exit 77
  fi
done
sources=()
for source in "${repo}"/companion/stereo/sgm/*.cpp; do
  [[ "${source}" == *_avx2.cpp ]] || sources+=("${source}")
done
for target in "${targets[@]}"; do
  IFS='|' read -r compiler emulator flags <<<"${target}"
  binary="${out}/sgm_neon_agreement_${emulator#qemu-}"
  # shellcheck disable=SC2086
  "${compiler}" -std=c++20 -O2 -Wall -Wextra -Werror ${flags} -I"${repo}" "${sources[@]}" \
    "${repo}/tests/cross/sgm_neon_agreement.cpp" -pthread -static -o "${binary}"
  echo "== ${compiler} ${flags}"
  "${emulator}" "${binary}"
done
