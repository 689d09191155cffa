#!/bin/sh
# pamsim's peak memory does not grow with the run's length (issue 12 item 3): peak RSS of
# `pamsim run` on the C test FMU `integrator` (tests/c/test_fmu.c), 1e6 and 1e7 steps, every row
# written to a CSV (default /dev/null; pass a folder to keep the files), by /usr/bin/time -v.
#
#     cargo test --release -p pamsim --test integration cli::   # builds the test FMUs
#     pamsim/benches/streamed_rss.sh [OUT_DIR]
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
pamsim=${PAMSIM:-$root/target/release/pamsim}
fmu=$root/target/tmp/pamsim-test-fmus/integrator.fmu
[ -f "$fmu" ] || { echo "build the test FMUs first: cargo test --release -p pamsim --test integration cli::" >&2; exit 2; }
for steps in 1000000 10000000; do
    stop=$(awk "BEGIN { print $steps / 1000 }")
    out=/dev/null
    [ $# -ge 1 ] && out=$1/rss-$steps.csv
    /usr/bin/time -v "$pamsim" run "$fmu" --stop-time "$stop" --step 1e-3 --out "$out" --no-progress \
        >/dev/null 2>/tmp/pamsim-rss-$$.txt
    rss=$(sed -n 's/.*Maximum resident set size (kbytes): //p' /tmp/pamsim-rss-$$.txt)
    wall=$(sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' /tmp/pamsim-rss-$$.txt)
    echo "$steps steps: max RSS $rss kB, wall $wall"
done
rm -f /tmp/pamsim-rss-$$.txt
