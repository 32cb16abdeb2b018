#!/usr/bin/env bash
# LAMMPS reference timing of the packed-bed DEM workload (README.md beside this file).
#
# Usage: BED=FILE bench/lammps/run.sh [PROCS]     PROCS = MPI ranks (default 1)
#   BED=FILE        the settled bed (bench/lammps/make_bed.sh FILE makes it); without BED the
#                   bed is made first in the work directory (a few minutes, not timed)
#   STEPS=20000     timed steps               WARM=2000    untimed warm-up steps
#   REPEATS=1       timed repetitions; the printed rate is their median
#   LMP=lmp         LAMMPS binary             MPIRUN=mpirun
#   BENCH_WORK=DIR  where the logs go (default: a new temporary directory)
#   WAIT_IDLE=S     wait up to S seconds for an idle machine before each repetition
# stdout: one line   particle_steps_per_s=<x> N=<n> steps=<s> procs=<p>
# stderr: per repetition the loop time, LAMMPS' CPU share (lmp_cpu: well below 100 % means its
# ranks were preempted) and busy_cores (cores the whole machine kept busy: about PROCS when
# nothing else ran), and LAMMPS' timing breakdown. Either sign of competition voids a number.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
procs=${1:-1}
steps=${STEPS:-20000}
warm=${WARM:-2000}
repeats=${REPEATS:-1}
lmp=${LMP:-lmp}
mpirun=${MPIRUN:-mpirun}
work=${BENCH_WORK:-$(mktemp -d -t capillary_lammps.XXXXXX)}
mkdir -p "$work"
export OMP_NUM_THREADS=1  # Debian's LAMMPS has no OPENMP package: parallel through MPI only

command -v "$lmp" >/dev/null || { echo "run.sh: LAMMPS binary '$lmp' not found (Debian: apt-get install lammps)" >&2; exit 2; }

launch=()
if command -v "$mpirun" >/dev/null; then
  launch=("$mpirun" -np "$procs")
  if "$mpirun" --version 2>&1 | grep -qi 'open mpi'; then
    [ "$(id -u)" = 0 ] && launch+=(--allow-run-as-root)
    launch+=(--oversubscribe --bind-to core)
  fi
elif [ "$procs" -ne 1 ]; then
  echo "run.sh: '$mpirun' not found, cannot run $procs ranks" >&2; exit 2
fi

bed=${BED:-}
if [ -z "$bed" ]; then
  bed="$work/bed.data.gz"
  echo "run.sh: no BED given; making the bed in $work (not timed)" >&2
  "$here/make_bed.sh" "$bed"
fi
[ -f "$bed" ] || { echo "run.sh: BED=$bed: no such file (make it with $here/make_bed.sh FILE)" >&2; exit 2; }

# busy and total jiffies of the whole machine (/proc/stat)
cpu_sample() { awk '/^cpu /{b=$2+$3+$4+$7+$8+$9; print b, b+$5+$6; exit}' /proc/stat 2>/dev/null || echo "0 0"; }
ncpu=$(getconf _NPROCESSORS_ONLN 2>/dev/null || echo 1)
busy_between() { awk -v db=$(($3-$1)) -v dt=$(($4-$2)) -v n="$ncpu" 'BEGIN{if (dt>0) printf "%.2f", db/dt*n; else print "n/a"}'; }
wait_idle() {  # until less than a quarter core is busy over 2 s, at most $1 seconds
  local until=$((SECONDS + $1)) b0 t0 b1 t1
  while [ "$SECONDS" -lt "$until" ]; do
    read -r b0 t0 < <(cpu_sample); sleep 2; read -r b1 t1 < <(cpu_sample)
    awk -v b="$(busy_between "$b0" "$t0" "$b1" "$t1")" 'BEGIN{exit !(b == "n/a" || b < 0.25)}' && return 0
  done
  echo "run.sh: machine still busy after $1 s; running anyway" >&2
}

rates=()
for r in $(seq 1 "$repeats"); do
  log="$work/log.bench.p${procs}.r${r}.lammps"
  [ "${WAIT_IDLE:-0}" -gt 0 ] && wait_idle "$WAIT_IDLE"
  read -r b0 t0 < <(cpu_sample)
  (cd "$work" && "${launch[@]}" "$lmp" -in "$here/in.bench.lmp" -var bdir "$here" -var bed "$bed" \
      -var nsteps "$steps" -var nwarm "$warm" -log "$log" -screen none)
  read -r b1 t1 < <(cpu_sample)
  # the first "Loop time" after the marker is the timed run's: seconds, procs, steps, atoms
  read -r t p s n < <(awk '/^BENCH_TIMED_RUN_BEGIN/{f=1} f && /^Loop time of/{print $4, $6, $9, $12; exit}' "$log") \
    || { echo "run.sh: no timed loop in $log" >&2; exit 1; }
  cpu=$(awk '/^BENCH_TIMED_RUN_BEGIN/{f=1} f && /% CPU use with/{print $1; exit}' "$log")
  rate=$(awk -v n="$n" -v s="$s" -v t="$t" 'BEGIN{printf "%.6g", n*s/t}')
  rates+=("$rate")
  echo "run.sh: repeat $r: loop_time=${t}s procs=$p steps=$s N=$n particle_steps_per_s=$rate lmp_cpu=$cpu busy_cores=$(busy_between "$b0" "$t0" "$b1" "$t1")/$ncpu log=$log" >&2
  awk '/^BENCH_TIMED_RUN_BEGIN/{f=1} f && /^(Pair|Neigh|Comm|Output|Modify|Other) +\|/{print "run.sh:   " $0}
       f && /^(Ave neighs\/atom|Neighbor list builds|Dangerous builds)/{print "run.sh:   " $0} /^BENCH_TIMED_RUN_END/{exit}' "$log" >&2
done

median=$(printf '%s\n' "${rates[@]}" | sort -g | awk '{a[NR]=$1} END{if (NR%2) print a[(NR+1)/2]; else printf "%.6g\n", (a[NR/2]+a[NR/2+1])/2}')
echo "particle_steps_per_s=${median} N=${n} steps=${steps} procs=${procs}"
