#!/usr/bin/env bash
# Quick-start demo: the hollow-cylinder repose-angle test of the paper, dry against wet.
#   ./scripts/demo.sh            # small preset (D = 30 mm, 3,146 beads), w = 0 and w = 1 %
#   ./scripts/demo.sh --quick    # only the predictions (seconds)
# Builds the `capillary` CLI into build/, prints the paper's Bond number and repose-angle
# prediction at 1 % water (capillary predict), then runs `capillary repose` dry and wet side
# by side (one thread each; one after the other on a single core) and prints both angles.
# Run directories (frames, profile, fits, deposit.png): build/demo/w0 and build/demo/w1.
# CAPILLARY_DEMO_ARGS adds options to both runs, e.g. "--seed 2" or "--diameter 20mm".
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build >/dev/null
cmake --build build --target capillary_cli -j"$(nproc)" >/dev/null
capillary=build/examples/cli/capillary

show() {
  echo "\$ capillary $*"
  "$capillary" "$@" --pretty
  echo
}
show predict --w 1%
[ "${1:-}" = "--quick" ] && exit 0

out=build/demo
rm -rf "$out"
mkdir -p "$out"
echo "\$ capillary repose --w 0  --out $out/w0    # dry"
echo "\$ capillary repose --w 1% --out $out/w1    # wet, 1 % water"
echo "(small preset: settle, lift the cylinder at 2 cm/s, rest; a few minutes, progress every 30 s)"
start=$(date +%s)
run() {  # run NAME W; its wall time in seconds goes to $out/NAME.seconds
  local t0
  t0=$(date +%s)
  # shellcheck disable=SC2086  # word splitting of the extra options is wanted
  "$capillary" repose --w "$2" --threads 1 --progress 30 --out "$out/$1" ${CAPILLARY_DEMO_ARGS:-} \
    >"$out/$1.json" 2>"$out/$1.log"
  echo $(( $(date +%s) - t0 )) >"$out/$1.seconds"
}
if [ "$(nproc)" -ge 2 ]; then
  run w0 0 & p0=$!
  run w1 1% & p1=$!
  tick=0
  while kill -0 "$p0" 2>/dev/null || kill -0 "$p1" 2>/dev/null; do
    sleep 1  # notice the end at once; report every 30 s
    tick=$((tick + 1))
    [ $((tick % 30)) -eq 0 ] || continue
    for k in w0 w1; do
      line=$(tail -n 1 "$out/$k.log" 2>/dev/null | sed -e 's/^capillary repose: //' | cut -c1-110)
      [ -n "$line" ] && echo "  [$k] $line"
    done
  done
  wait "$p0"
  wait "$p1"
else
  run w0 0
  run w1 1%
fi
cpu=$(lscpu 2>/dev/null | sed -n 's/^Model name: *//p' | head -n 1)
/usr/bin/env python3 - "$out" "$(( $(date +%s) - start ))" "${cpu:-unknown CPU}" "$(nproc)" <<'EOF'
import json, sys
out, wall, cpu, ncpu = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
def fmt(x, f="{:.1f}"):
    return "-" if x is None else f.format(x)
card = json.load(open(f"{out}/w0.json")).get("card", {})
print(f"\nHollow-cylinder test, {card.get('preset', 'small')} preset, seed {json.load(open(f'{out}/w0.json'))['seed']} ({wall} s wall for both runs):")
print(f"{'w':>5} {'alpha A [deg]':>15} {'B silhouette':>13} {'C height':>9} {'beads':>6} {'stuck':>6}  picture")
for k, w in (("w0", "0"), ("w1", "1 %")):
    r = json.load(open(f"{out}/{k}.json"))
    a = f"{r['alpha_deg']:.1f} +- {r['alpha_std_deg']:.1f}"
    print(f"{w:>5} {a:>15} {fmt(r.get('alpha_silhouette_deg')):>13} {fmt(r.get('alpha_height_deg')):>9}"
          f" {r['particles']:>6} {r['stuck_to_wall']:>6}  {out}/{k}/deposit.png")
secs = {k: open(f"{out}/{k}.seconds").read().strip() for k in ("w0", "w1")}
print(f"Run time: dry {secs['w0']} s, wet {secs['w1']} s, {wall} s for both, on {cpu} ({ncpu} CPUs).")
print("Dry: a cone; wet: the steeper 'inverted bowl' of the paper's Figs. 3 and 5 (docs/dem.md).")
EOF
