#!/usr/bin/env bash
# The main job on the mock HAL: installs missing dependencies, builds
# navbox-rt-sim (navbox-rt's process on the simulated hardware) and navbox-vo
# (release preset), starts the simulated VO process and runs navbox-rt-sim on
# the pc-sim board in real time: the simulated
# quadrotor flies the square mission closed loop on navbox-rt's own estimate
# (the control thread's position controller and state machine through the
# real autopilot-link driver and the mock CAN bus), with the simulated
# ADIS16407, camera trigger line and world inside navbox-rt-sim, and delta poses
# from navbox-vo over Cyclone DDS (loopback). Prints a health line each
# second, the flight's transitions and the per-thread report; writes
# out/rt.json.
#   tools/run_rt.sh                        # the square mission (about 50 s)
#   tools/run_rt.sh --mission window       # another mission (navbox-rt-sim --help)
#   tools/run_rt.sh --duration 60          # replay the thesis flight instead; extra args go to navbox-rt-sim
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "${repo_root}"

.ci/install_deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target navbox-rt-sim navbox-vo

domain="${NAVBOX_DOMAIN:-42}"
rt_args=(--board boards/pc-sim --domain "${domain}" --loopback --json out/rt.json)
if [[ "$(id -u)" -ne 0 ]]; then
  echo "not root: SCHED_FIFO and mlockall will be refused, running best-effort" >&2
  rt_args+=(--best-effort)
fi
if [[ $# -eq 0 ]]; then set -- --mission square; fi
mkdir -p out
build/release/companion/vo/navbox-vo --source sim --domain "${domain}" --loopback --f 14.6 2> out/vo.log &
vo_pid=$!
trap 'kill "${vo_pid}" 2>/dev/null || true' EXIT
build/release/sim/pc_sim/navbox-rt-sim "${rt_args[@]}" "$@"
echo "report: out/rt.json (navbox-vo's log: out/vo.log)"
