#!/bin/sh
# The repository stands on its own: no tracked file refers to reference notes or paths that
# exist only on the machine it was written on (the physics and conventions are restated in
# docs/theory.md, docs/dem-model.md and docs/test-procedure.md instead).
# Fails on any tracked text file that mentions one of
#   the names of the reference notes kept outside the repository (the physics spec, the DEM
#   notes, the style notes), their directory, and the development machine's work directory
# The pattern is assembled from pieces so that this script does not match itself.
# Files in pending.txt (beside this script) are being rewritten elsewhere; they are reported,
# not failed. A listed file that is already clean is reported so that the entry is removed.
# Usage: check_self_contained.sh SOURCE_DIR        (exit 0: clean; skipped outside a git checkout)
set -u
src=$1
here=$(cd "$(dirname "$0")" && pwd)
if ! git -C "$src" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  echo "not a git checkout: nothing to check (skipped)"
  exit 0
fi
S=SP; D=DEM_; T=STY; H=sha; W=wo
pattern="\\b${S}EC\\b|${S}EC\\.md|${D}NOTES|${T}LE\\.md|${H}red/|/${W}rk/"
self=tests/standalone
pending=$(grep -v '^#' "$here/pending.txt" 2>/dev/null | sed '/^$/d')
hits=$(git -C "$src" grep -n -I -E "$pattern" -- . ":(exclude)$self/*")
bad=0
for f in $(printf '%s\n' "$hits" | cut -d: -f1 | sort -u); do
  if printf '%s\n' "$pending" | grep -qx "$f"; then
    echo "pending (rewritten elsewhere): $f: $(printf '%s\n' "$hits" | grep -c "^$f:") references"
  else
    printf '%s\n' "$hits" | grep "^$f:"
    bad=1
  fi
done
for f in $pending; do
  printf '%s\n' "$hits" | grep -q "^$f:" || echo "note: $f is clean now; remove it from $self/pending.txt"
done
if [ "$bad" -ne 0 ]; then
  echo "FAIL: the lines above refer to material outside the repository; say it in docs/ in our own words"
  exit 1
fi
echo "ok: no tracked file refers to material or machine paths outside the repository"
