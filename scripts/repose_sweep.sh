#!/usr/bin/env bash
# Repose angle versus water content: `capillary repose` on the small preset for a list of
# (water content, seed) cases, nproc runs at a time (one thread each), then DIR/summary.csv.
#   ./scripts/repose_sweep.sh                        # the default cases below, into build/sweep
#   ./scripts/repose_sweep.sh --cases "0:1 1:1"      # a subset: W:SEED with W in percent
#   ./scripts/repose_sweep.sh --summary-only         # only rewrite DIR/summary.csv
# Options: --out DIR (default build/sweep), --cases "W:S ...", --jobs N (default nproc),
#   --capillary BIN (or env CAPILLARY_BIN: use this binary, do not build),
#   --build-dir DIR (default build/repose-sweep-cli; Release build of the CLI), --summary-only.
# Case W:S runs  capillary repose --preset small --w W% --seed S --threads 1 --progress 60
#   --out DIR/wW_sS  with stdout (the JSON) in DIR/wW_sS.json and stderr in DIR/wW_sS.log.
# Resumable: a case whose JSON is complete (has alpha_deg) is skipped; a case with a
# checkpoint (DIR/wW_sS/checkpoint.bin, e.g. after kill -INT) continues with --resume.
# summary.csv: w_percent, seed, alpha_deg, alpha_std_deg, alpha_silhouette_deg,
#   alpha_height_deg, particles, stuck_to_wall, steps, wall_s (wall_s of a resumed case is
#   that of its last leg only, as the JSON reports it).
set -euo pipefail
cd "$(dirname "$0")/.."

# Default cases in priority order (the paper's Table 1: 0.1, 0.25, 0.5, 1, 2, 3, 4, 5 %).
cases="0:1 1:1 0.1:1 0.5:1 2:1 5:1 0:2 1:2 0.25:1 3:1 0:3 1:3"
out=build/sweep
jobs=$(nproc)
capillary=${CAPILLARY_BIN:-}
build_dir=build/repose-sweep-cli
summary_only=0
while [ $# -gt 0 ]; do
  case "$1" in
    --cases) cases=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --capillary) capillary=$2; shift 2 ;;
    --build-dir) build_dir=$2; shift 2 ;;
    --summary-only) summary_only=1; shift ;;
    -h | --help) sed -n '2,16p' "$0" | sed -e 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "repose_sweep.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
mkdir -p "$out"

complete() {  # complete CASE: the JSON exists and holds an angle
  [ -s "$out/$1.json" ] && /usr/bin/env python3 -c '
import json, sys
sys.exit(0 if "alpha_deg" in json.load(open(sys.argv[1])) else 1)' "$out/$1.json" 2>/dev/null
}

run_case() {  # run_case W SEED
  local name="w$1_s$2" rc=0
  if complete "$name"; then
    echo "[$name] complete, skipped"
    return 0
  fi
  local args=(--w "$1%" --preset small --seed "$2" --out "$out/$name")
  if [ -f "$out/$name/checkpoint.bin" ]; then
    args=(--resume "$out/$name")
    echo "[$name] resuming from $out/$name/checkpoint.bin"
  else
    echo "[$name] start"
  fi
  "$capillary" repose "${args[@]}" --threads 1 --progress 60 \
    >"$out/$name.json" 2>"$out/$name.log" || rc=$?
  echo "[$name] exit $rc ($(date -u +%H:%M:%S) UTC)"
  return 0
}

if [ "$summary_only" = 0 ]; then
  if [ -z "$capillary" ]; then
    cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
    cmake --build "$build_dir" --target capillary_cli -j"$(nproc)" >/dev/null
    capillary=$build_dir/examples/cli/capillary
  fi
  echo "repose sweep: $capillary, $jobs at a time, into $out ($(git rev-parse --short HEAD 2>/dev/null || echo '?'))"
  pids=()
  for c in $cases; do
    w=${c%%:*}
    s=${c##*:}
    # wait for a free slot
    while [ "${#pids[@]}" -ge "$jobs" ]; do
      alive=()
      for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null && alive+=("$p"); done
      pids=("${alive[@]+"${alive[@]}"}")
      [ "${#pids[@]}" -ge "$jobs" ] && sleep 5
    done
    run_case "$w" "$s" &
    pids+=("$!")
  done
  wait
fi

/usr/bin/env python3 - "$out" "$cases" <<'EOF'
import csv, json, os, sys
out, cases = sys.argv[1], sys.argv[2].split()
cols = ["alpha_deg", "alpha_std_deg", "alpha_silhouette_deg", "alpha_height_deg",
        "particles", "stuck_to_wall", "steps", "wall_s"]
rows, missing = [], []
for c in cases:
    w, s = c.split(":")
    path = f"{out}/w{w}_s{s}.json"
    try:
        r = json.load(open(path))
    except (OSError, ValueError):
        r = {}
    if "alpha_deg" not in r:
        missing.append(f"w{w}_s{s}")
        continue
    rows.append([w, s] + ["" if r.get(k) is None else r[k] for k in cols])
with open(f"{out}/summary.csv", "w", newline="") as f:
    wr = csv.writer(f)
    wr.writerow(["w_percent", "seed"] + cols)
    wr.writerows(rows)
print(f"{out}/summary.csv: {len(rows)} cases" + (f"; not finished: {' '.join(missing)}" if missing else ""))
for row in rows:
    print("  w = {:>5} %  seed {}  alpha A {:.2f} +- {:.2f}  B {}  C {}  stuck {}  {:.0f} s".format(
        row[0], row[1], row[2], row[3],
        "-" if row[4] == "" else f"{row[4]:.2f}", "-" if row[5] == "" else f"{row[5]:.2f}",
        row[7], row[9]))
EOF
