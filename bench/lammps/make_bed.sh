#!/usr/bin/env bash
# Makes the settled packed bed of the DEM benchmark with LAMMPS (in.settle.lmp, one MPI rank,
# deterministic): 27,000 spheres, 30,000 steps, about 5 CPU-minutes.
#
# Usage: bench/lammps/make_bed.sh FILE        FILE ending in .gz is gzip-compressed
# Environment: LMP (LAMMPS binary, default lmp), MPIRUN (default mpirun), NSETTLE (30000).
# Then: capillary bench-dem --bed FILE   and   BED=FILE bench/lammps/run.sh 1
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
[ $# -eq 1 ] || { echo "usage: $0 FILE (e.g. build/bed.data.gz)" >&2; exit 2; }
out=$1
lmp=${LMP:-lmp}
mpirun=${MPIRUN:-mpirun}
command -v "$lmp" >/dev/null || { echo "make_bed.sh: LAMMPS binary '$lmp' not found (Debian: apt-get install lammps)" >&2; exit 2; }
mkdir -p "$(dirname "$out")"
work=$(mktemp -d -t capillary_bed.XXXXXX)
trap 'rm -rf "$work"' EXIT

launch=()
if command -v "$mpirun" >/dev/null && "$mpirun" --version 2>&1 | grep -qi 'open mpi'; then
  launch=("$mpirun" -np 1)
  [ "$(id -u)" = 0 ] && launch+=(--allow-run-as-root)
fi
export OMP_NUM_THREADS=1
(cd "$work" && "${launch[@]}" "$lmp" -in "$here/in.settle.lmp" -var bdir "$here" \
    -var nsettle "${NSETTLE:-30000}" -log "$work/log.settle.lammps" -screen none)
grep -E '^ +30000 |^Loop time' "$work/log.settle.lammps" >&2 || true
case "$out" in
  *.gz) gzip -9n -c "$work/bed.data" > "$out.tmp" ;;
  *) cp "$work/bed.data" "$out.tmp" ;;
esac
mv "$out.tmp" "$out"
echo "make_bed.sh: wrote $out" >&2
