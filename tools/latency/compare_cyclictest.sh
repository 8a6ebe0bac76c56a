#!/usr/bin/env bash
# Runs rt-tests' cyclictest and navbox-latency one after the other with the
# same options under the same load (the thesis load of Paper 3 §3.2, started
# once by `navbox-latency --load-only` and kept running through both runs),
# prints both summary lines side by side with the ratio of the max latencies,
# and draws both histograms into one PNG like the thesis' Fig. 6.
# --concurrent runs the two at the same time instead, one thread each,
# cyclictest pinned to CPU 0 and navbox-latency to CPU 1, then a second round
# with the CPUs swapped: a VM's host stalls hit all its CPUs at once, so they
# land in both maxima and the ratio shows what the executive itself adds.
#
# usage: compare_cyclictest.sh [-D SECONDS] [--no-load] [--concurrent] [--out DIR]
#                              [--navbox PATH] [-- OPTIONS for both tools]
#   default OPTIONS: -t 1 -p 80 -i 1000 -h 400 -m   (the thesis used -t 4 -p 75 -h 500 -i 1000)
#   default -D 30, --out ./latency-compare, navbox-latency found next to the
#   build (build/*/tools/latency) or on PATH.
set -euo pipefail

duration=30
use_load=1
concurrent=0
out=./latency-compare
navbox=""
opts=(-t 1 -p 80 -i 1000 -h 400 -m)

usage() { sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'; }
while [[ $# -gt 0 ]]; do
  case "$1" in
    -D) duration="$2"; shift 2 ;;
    --no-load) use_load=0; shift ;;
    --concurrent) concurrent=1; shift ;;
    --out) out="$2"; shift 2 ;;
    --navbox) navbox="$2"; shift 2 ;;
    --help|-?) usage; exit 0 ;;
    --) shift; opts=("$@"); break ;;
    *) echo "compare_cyclictest.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

here="$(cd "$(dirname "$0")" && pwd)"
if [[ -z "$navbox" ]]; then
  navbox="$(ls -t "$here"/../../build/*/tools/latency/navbox-latency 2>/dev/null | head -1 || true)"
  [[ -z "$navbox" ]] && navbox="$(command -v navbox-latency || true)"
fi
[[ -x "$navbox" ]] || { echo "compare_cyclictest.sh: navbox-latency not found; build the target or pass --navbox PATH" >&2; exit 2; }
command -v cyclictest >/dev/null || { echo "compare_cyclictest.sh: cyclictest not found; apt-get install rt-tests" >&2; exit 2; }

hist=0
for o in "${opts[@]}"; do [[ "$o" == "-h" ]] && hist=1; done
nthreads=1
for ((i = 0; i < ${#opts[@]}; i++)); do
  if [[ "${opts[$i]}" == "-t" && $((i + 1)) -lt ${#opts[@]} && "${opts[$((i + 1))]}" =~ ^[0-9]+$ ]]; then
    nthreads="${opts[$((i + 1))]}"
  fi
done

mkdir -p "$out"
load_pid=""
cleanup() { if [[ -n "$load_pid" ]]; then kill "$load_pid" 2>/dev/null || true; wait "$load_pid" 2>/dev/null || true; fi; }
trap cleanup EXIT
if [[ $use_load -eq 1 ]]; then
  "$navbox" --load-only $((2 * duration + 30)) > "$out/load.log" 2>&1 &
  load_pid=$!
  sleep 3  # let the load settle
  echo "load: $(cat "$out/load.log")  loadavg: $(cut -d' ' -f1-3 /proc/loadavg)"
fi

histargs_ct=(); histargs_nb=()
if [[ $hist -eq 1 ]]; then
  histargs_ct=(--histfile="$out/cyclictest.hist"); histargs_nb=(--histfile "$out/navbox-latency.hist")
fi

final_lines() { sed 's/\x1b\[[0-9]*A/\n/g' "$1" | tr -d '\r' | grep -E '^T: *[0-9]+ ' | tail -n "$nthreads"; }
max_of() { final_lines "$1" | sed -E 's/.*Max: *([0-9]+).*/\1/' | sort -n | tail -1; }

if [[ $concurrent -eq 1 ]]; then
  [[ $nthreads -eq 1 ]] || { echo "compare_cyclictest.sh: --concurrent measures one thread per tool (-t 1)" >&2; exit 2; }
  [[ "$(nproc)" -ge 2 ]] || { echo "compare_cyclictest.sh: --concurrent needs two CPUs" >&2; exit 2; }
  for round in 1 2; do
    ct_cpu=$((round - 1)); nb_cpu=$((2 - round))
    echo "round $round: cyclictest on CPU $ct_cpu, navbox-latency on CPU $nb_cpu, at the same time: ${opts[*]} -D $duration ..."
    h_ct=(); h_nb=()
    [[ $hist -eq 1 ]] && h_ct=(--histfile="$out/cyclictest.$round.hist") && h_nb=(--histfile "$out/navbox-latency.$round.hist")
    cyclictest "${opts[@]}" -a "$ct_cpu" -D "$duration" "${h_ct[@]}" \
      --json="$out/cyclictest.$round.json" > "$out/cyclictest.$round.out" 2>&1 &
    ct_pid=$!
    "$navbox" "${opts[@]}" -a "$nb_cpu" -D "$duration" "${h_nb[@]}" \
      --json "$out/navbox-latency.$round.json" > "$out/navbox-latency.$round.out" 2>&1
    wait "$ct_pid"
  done
  loadavg="$(cut -d' ' -f1-3 /proc/loadavg)"
  cleanup; load_pid=""
  echo
  echo "loadavg at the end: $loadavg"
  for round in 1 2; do
    paste -d'\n' <(final_lines "$out/cyclictest.$round.out" | sed "s/^/round $round cyclictest     | /") \
                 <(final_lines "$out/navbox-latency.$round.out" | sed "s/^/round $round navbox-latency | /")
  done
  ct_max="$( (max_of "$out/cyclictest.1.out"; max_of "$out/cyclictest.2.out") | sort -n | tail -1)"
  nb_max="$( (max_of "$out/navbox-latency.1.out"; max_of "$out/navbox-latency.2.out") | sort -n | tail -1)"
  awk -v a="$nb_max" -v b="$ct_max" 'BEGIN { printf "max latency (both rounds): navbox-latency %d us, cyclictest %d us, ratio navbox/cyclictest %.2f\n", a, b, a / b }'
  if [[ $hist -eq 1 ]]; then
    "$navbox" --plot "$out/latency-histograms.png" \
      --plot-input "$out/cyclictest.1.hist:cyclictest (rt-tests), CPU 0" \
      --plot-input "$out/navbox-latency.1.hist:navbox-latency, CPU 1"
  fi
  exit 0
fi

echo "running cyclictest ${opts[*]} -D $duration ..."
cyclictest "${opts[@]}" -D "$duration" "${histargs_ct[@]}" --json="$out/cyclictest.json" > "$out/cyclictest.out" 2>&1
echo "running navbox-latency ${opts[*]} -D $duration ..."
"$navbox" "${opts[@]}" -D "$duration" "${histargs_nb[@]}" --json "$out/navbox-latency.json" > "$out/navbox-latency.out" 2>&1
loadavg="$(cut -d' ' -f1-3 /proc/loadavg)"
cleanup; load_pid=""

# The final summary lines: the last N "T:" lines, cursor-movement escapes removed.

echo
echo "loadavg at the end: $loadavg"
paste -d'\n' <(final_lines "$out/cyclictest.out" | sed 's/^/cyclictest     | /') \
             <(final_lines "$out/navbox-latency.out" | sed 's/^/navbox-latency | /')
ct_max="$(max_of "$out/cyclictest.out")"; nb_max="$(max_of "$out/navbox-latency.out")"
if [[ -n "$ct_max" && -n "$nb_max" && "$ct_max" -gt 0 ]]; then
  awk -v a="$nb_max" -v b="$ct_max" 'BEGIN { printf "max latency: navbox-latency %d us, cyclictest %d us, ratio navbox/cyclictest %.2f\n", a, b, a / b }'
else
  echo "max latency: could not read both summaries (see $out/*.out)" >&2
fi
grep '^# navbox' "$out/navbox-latency.out" || true

if [[ $hist -eq 1 ]]; then
  "$navbox" --plot "$out/latency-histograms.png" \
    --plot-input "$out/cyclictest.hist:cyclictest (rt-tests)" \
    --plot-input "$out/navbox-latency.hist:navbox-latency"
fi
