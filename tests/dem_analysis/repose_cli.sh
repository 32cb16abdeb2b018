#!/bin/sh
# End-to-end test of `capillary repose` on a tiny heap (~190 beads, shortened procedure):
#  1. an uninterrupted run writes the run directory and one JSON object;
#  2. the same run stopped at step 9000 (as if by SIGINT: --stop-at-step) exits 130 with a
#     checkpoint; --resume continues it and prints the same angles, steps and positions;
#  3. a real SIGINT during a run exits 130 and leaves a readable checkpoint.
# Usage: repose_cli.sh CAPILLARY_BINARY WORK_DIR
set -u
bin=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
# the tiny card of the CLI's Python tests (tests/cli/script_cases.py, TINY_CARD), wet, seed 3
tiny="--w 1% --diameter 14mm --fill-height 12mm --lift-speed 0.2 --dt 2e-5 --settle-max 0.1 --wet-settle 0.02 --rest-max 0.25 --rest-hold 0.02 --seed 3 --threads 1 --no-render --progress 1000"
fail() { echo "FAIL: $*"; exit 1; }
field() { grep -o "\"$1\":[^,}]*" "$2" | head -1; }

"$bin" repose $tiny --out "$work/full" > "$work/full.json" 2> "$work/full.log" || fail "uninterrupted run (see $work/full.log)"
for f in particles_final.csv particles_final.vtk particles_packed.csv particles_removed.vtk profile.csv fits.csv result.json checkpoint.bin; do
  [ -s "$work/full/$f" ] || fail "missing $f"
done
[ "$(grep -c . "$work/full.json")" = 1 ] || fail "stdout is not one line of JSON"

"$bin" repose $tiny --out "$work/cut" --stop-at-step 9000 > "$work/cut.json" 2> "$work/cut.log"
rc=$?
[ "$rc" = 130 ] || fail "stopped run exited $rc, expected 130"
grep -q '"status":"interrupted"' "$work/cut.json" || fail "no interrupted status"
[ -s "$work/cut/checkpoint.bin" ] || fail "no checkpoint after the stop"
[ ! -e "$work/cut/checkpoint.bin.tmp" ] || fail "temporary checkpoint left behind"

"$bin" repose --resume "$work/cut" --no-render --progress 1000 > "$work/resumed.json" 2> "$work/resumed.log" || fail "resume (see $work/resumed.log)"
for k in alpha_deg alpha_std_deg alpha_silhouette_deg alpha_height_deg particles stuck_to_wall steps simulated_s seed; do
  a=$(field $k "$work/full.json"); b=$(field $k "$work/resumed.json")
  [ -n "$a" ] && [ "$a" = "$b" ] || fail "resumed $k: '$b' differs from uninterrupted '$a'"
done
cmp -s "$work/full/particles_final.csv" "$work/cut/particles_final.csv" || fail "final particles differ after resume"

"$bin" repose --w 0 --threads 1 --no-render --progress 1000 --out "$work/sig" > "$work/sig.json" 2> "$work/sig.log" &
pid=$!
sleep 3
kill -INT $pid
wait $pid
rc=$?
[ "$rc" = 130 ] || fail "SIGINT run exited $rc, expected 130"
[ -s "$work/sig/checkpoint.bin" ] || fail "no checkpoint after SIGINT"
echo "repose CLI: ok"
