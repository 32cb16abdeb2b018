#!/usr/bin/env bash
# LIGGGHTS timing of the packed-bed DEM workload, dry (bench/lammps/README.md; the input and
# what differs from the LAMMPS model: in.bench.liggghts beside this file).
#
# Usage: BED=FILE bench/liggghts/run.sh [PROCS]     PROCS = MPI ranks (default 1)
#   BED=FILE        the settled bed of bench/lammps/make_bed.sh (.gz is decompressed first)
#   STEPS=20000     timed steps               WARM=2000    untimed warm-up steps
#   LIGGGHTS=liggghts  the binary (Debian: apt-get install liggghts)    MPIRUN=mpirun
#   BENCH_WORK=DIR  where the log goes (default: a new temporary directory)
# stdout: one line   particle_steps_per_s=<x> N=<n> steps=<s> procs=<p>
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
procs=${1:-1}
steps=${STEPS:-20000}
warm=${WARM:-2000}
liggghts=${LIGGGHTS:-liggghts}
mpirun=${MPIRUN:-mpirun}
work=${BENCH_WORK:-$(mktemp -d -t capillary_liggghts.XXXXXX)}
mkdir -p "$work"

command -v "$liggghts" >/dev/null || { echo "run.sh: LIGGGHTS binary '$liggghts' not found (Debian: apt-get install liggghts)" >&2; exit 2; }
bed=${BED:-}
[ -n "$bed" ] && [ -f "$bed" ] || { echo "run.sh: BED=FILE needed (make it with bench/lammps/make_bed.sh FILE)" >&2; exit 2; }
if [ "${bed%.gz}" != "$bed" ]; then  # LIGGGHTS's read_data takes a plain file
  gzip -dc "$bed" > "$work/bed.data"
  bed="$work/bed.data"
fi

launch=()
if [ "$procs" -ne 1 ]; then
  command -v "$mpirun" >/dev/null || { echo "run.sh: '$mpirun' not found, cannot run $procs ranks" >&2; exit 2; }
  launch=("$mpirun" -np "$procs")
  [ "$(id -u)" = 0 ] && launch+=(--allow-run-as-root)
  launch+=(--oversubscribe)
fi

log="$work/log.bench.p${procs}.liggghts"
(cd "$work" && "${launch[@]}" "$liggghts" -in "$here/in.bench.liggghts" -var bed "$bed" \
    -var nsteps "$steps" -var nwarm "$warm" -log "$log" -screen none)
# the first "Loop time" after the marker is the timed run's: seconds, procs, steps, atoms
read -r t p s n < <(awk '/^BENCH_TIMED_RUN_BEGIN/{f=1} f && /^Loop time of/{print $4, $6, $9, $12; exit}' "$log") \
  || { echo "run.sh: no timed loop in $log" >&2; exit 1; }
rate=$(awk -v n="$n" -v s="$s" -v t="$t" 'BEGIN{printf "%.6g", n*s/t}')
echo "run.sh: loop_time=${t}s procs=$p steps=$s N=$n particle_steps_per_s=$rate log=$log" >&2
echo "particle_steps_per_s=${rate} N=${n} steps=${steps} procs=${procs}"
