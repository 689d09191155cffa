#!/bin/sh
# Sweep throughput (issue 12 item 5): runs per minute of `pamsim sweep` over the demo system
# dist/rehab-ilc.ssp (20 ILC trials, 600 s at 0.01 s, every row of every run streamed to its CSV),
# RUNS values of the axis-4 learning rate, on JOBS threads (default: all cores). Wall time by
# /usr/bin/time; CPU time too (on a shared machine the steadier number).
#
#     scripts/build-fmus && pamsim/benches/sweep_throughput.sh [RUNS] [JOBS]
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
pamsim=${PAMSIM:-$root/target/release/pamsim}
runs=${1:-8}
jobs=${2:-0}
values=$(awk "BEGIN { for (k = 1; k <= $runs; k++) printf \"%s%.4f\", (k > 1 ? \",\" : \"\"), 0.05 * k }")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
/usr/bin/time -f "%e %U %S" -o "$out/time.txt" "$pamsim" sweep "$root/dist/rehab-ilc.ssp" \
    --param "controller.axis[4].learning_rate=$values" --jobs "$jobs" --no-progress \
    --out-dir "$out/sweep" >/dev/null
read -r wall user system < "$out/time.txt"
awk -v runs="$runs" -v wall="$wall" -v user="$user" -v sys="$system" -v jobs="$jobs" 'BEGIN {
    printf "%d runs of the 600 s demo (jobs %s): %.2f s wall, %.2f s CPU; %.1f runs per minute (%.1f per CPU-minute)\n",
        runs, jobs == 0 ? "all cores" : jobs, wall, user + sys, 60 * runs / wall, 60 * runs / (user + sys)
}'
