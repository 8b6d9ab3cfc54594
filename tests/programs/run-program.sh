#!/usr/bin/env bash
# CTest driver for one test program: builds SRC.pas (or a folder holding main.pas and its
# units) with `roopc build`, runs it with SRC.in on stdin and compares stdout with SRC.out and
# the exit status with SRC.exit (default 0).
# Usage: run-program.sh ROOPC SRC.pas WORKDIR
set -u
roopc=$1 src=$2 work=$3
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/compare-run.sh"
# Graph programs' pictures are compared by roopl_pngcmp, built beside roopc.
export ROOPL_PNGCMP=${ROOPL_PNGCMP:-$(dirname "$roopc")/roopl_pngcmp}

rm -rf "$work" && mkdir -p "$work"
name=$(stage_sources "$src" "$work")
exe=$work/${name%.pas}
if ! (cd "$work/src" && timeout 300 "$roopc" build "$name" -o "$exe") >"$work/build.log" 2>&1; then
  echo "FAIL: roopc build $name (a copy of $src in $work/src) did not succeed:"
  head -40 "$work/build.log"
  exit 1
fi
compare_run "$exe" "$src" "$work"
