#!/bin/sh
# Compiles and runs the consumers of src/ through pkg-config from an install prefix, as a
# Makefile-based host would: c++ -std=c++17 $(pkg-config --cflags X) a.cpp $(pkg-config --libs X)
# Usage: pkgconfig.sh CXX PREFIX SRC_DIR WORK_DIR COMPONENT...
set -u
cxx=$1 prefix=$2 src=$3 work=$4
shift 4
fail() { echo "FAIL: $*"; exit 1; }
command -v pkg-config >/dev/null || fail "pkg-config not found (Debian: pkg-config)"
rm -rf "$work" && mkdir -p "$work"
PKG_CONFIG_PATH="$prefix/share/pkgconfig${PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}"
export PKG_CONFIG_PATH
pkg-config --exists --print-errors "capillary = $(pkg-config --modversion capillary)" || fail "capillary.pc not usable"
# the core's include directory is the install prefix's, not this source tree's
case "$(pkg-config --cflags capillary)" in *"$prefix/"*include*) ;; *) fail "capillary.pc Cflags do not point into $prefix: $(pkg-config --cflags capillary)" ;; esac
for c in core "$@"; do
  pc=capillary-$c
  [ "$c" = core ] && pc=capillary
  pkg-config --exists --print-errors "$pc" || fail "$pc.pc not found or its Requires missing"
  cflags=$(pkg-config --cflags "$pc") libs=$(pkg-config --libs "$pc")
  echo "$pc: cflags: $cflags; libs: $libs"
  # shellcheck disable=SC2086
  "$cxx" -std=c++17 $cflags "$src/$c.cpp" -o "$work/$c" $libs || fail "$c did not compile through $pc"
  "$work/$c" || fail "$c built through $pc gave the wrong result"
done
echo "ok: consumers of capillary and $* built through pkg-config"
