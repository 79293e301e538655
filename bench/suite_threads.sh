#!/usr/bin/env bash
# The whole suite under each combination of reference threads (run --threads) and llvmpipe
# threads (LP_NUM_THREADS), REPEAT times each (default 2), in one go; prints per run the wall time
# per case, the CPU time, the harness overhead and the peak memory that `run --profile` reports,
# with the load average before each run (the machine may be shared). Run from the project root
# after a build:  bench/suite_threads.sh [REPEAT]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
repeat="${1:-2}"
report="$(mktemp -d)"
trap 'rm -rf "$report"' EXIT
printf '%-8s %-6s %-6s %-14s %s\n' threads LP run load profile
for threads in 1 2; do
  for lp in 0 1 2; do
    for ((i = 1; i <= repeat; i++)); do
      load="$(cut -d' ' -f1 /proc/loadavg)"
      out="$(LP_NUM_THREADS="$lp" build/shadecheck run --profile --threads "$threads" \
        --report-dir "$report")"
      wall="$(grep -o '([0-9.]* ms per case)' <<<"$out")"
      cpu="$(grep -o 'process CPU time [0-9.]* s' <<<"$out")"
      overhead="$(grep -o '[0-9.]*% of the sum' <<<"$out")"
      memory="$(grep -o 'peak resident memory [0-9.]* MB' <<<"$out")"
      printf '%-8s %-6s %-6s %-14s %s; %s; overhead %s; %s\n' "$threads" "$lp" "$i" "$load" \
        "$wall" "$cpu" "$overhead" "$memory"
    done
  done
done
