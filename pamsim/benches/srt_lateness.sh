#!/bin/sh
# Soft real time against the emulated rig (issue 20 finding 14): `late_steps` and the largest
# lateness of a session of SECONDS (default 600) of dist/rig-ilc.ssp with rig.mode = 2 (SRT) against
# `pamsim rig --mode srt`, read from the run's last CSV row (columns rig.rig.late_steps and
# rig.rig.max_lateness). The claim "late_steps 0 over a 600 s session" holds only on an idle machine:
# run this there (a loaded machine measures its load).
#
#     scripts/build-fmus                       # dist/rig-ilc.ssp and the release pamsim
#     pamsim/benches/srt_lateness.sh [SECONDS]
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
pamsim=${PAMSIM:-$root/target/release/pamsim}
seconds=${1:-600}
ssp=$root/dist/rig-ilc.ssp
[ -f "$ssp" ] || { echo "$ssp missing: run scripts/build-fmus" >&2; exit 2; }
work=$(mktemp -d)
trap 'kill -TERM "$rig" 2>/dev/null || true; wait "$rig" 2>/dev/null || true; rm -rf "$work"' EXIT
"$pamsim" rig --bind 127.0.0.1:0 --mode srt >"$work/rig.out" 2>"$work/rig.err" &
rig=$!
for _ in $(seq 100); do
    grep -q "listening on" "$work/rig.out" 2>/dev/null && break
    sleep 0.05
done
address=$(sed -n 's/^listening on \([^ ]*\).*/\1/p' "$work/rig.out")
[ -n "$address" ] || { cat "$work/rig.err" >&2; exit 1; }
"$pamsim" run "$ssp" --param "rig.rig.address=$address" --param rig.rig.mode=2 \
    --stop-time "$seconds" --out "$work/run.csv" --no-progress >"$work/run.out" 2>"$work/run.err" \
    || { tail -5 "$work/run.err" >&2; exit 1; }
awk -F, -v seconds="$seconds" '
    NR == 1 { for (k = 1; k <= NF; k++) { gsub(/"/, "", $k); column[$k] = k } next }
    { rows++; last = $0 }
    END {
        split(last, v, ",")
        printf "%s s of SRT: %d steps, late_steps %s, max lateness %s s\n", seconds, rows - 1,
            v[column["rig.rig.late_steps"]], v[column["rig.rig.max_lateness"]]
    }' "$work/run.csv"
