#!/usr/bin/env bash
# Differential check of one `{ fpc: same }` program: builds a copy of it with Free Pascal in
# Turbo Pascal mode (`fpc -Mtp -CF64`) inside WORKDIR (so .o/.ppu files stay out of the source
# tree), runs it like the roopc driver does and compares with the program's expected .out and
# .exit files. A folder with main.pas is a multi-file test: its units are copied with it.
# Usage: run-fpc.sh FPC SRC.pas WORKDIR
set -u
fpc=$1 src=$2 work=$3
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/../programs/compare-run.sh"

rm -rf "$work" && mkdir -p "$work"
name=$(stage_sources "$src" "$work")
exe=$work/${name%.pas}
# A folder's fpc/ holds Free Pascal stand-ins for units fpc lacks (tests/programs/roopl/fpc:
# the roopl unit's algebra in plain Pascal).
standins=()
[[ -d $(dirname "$src")/fpc ]] && standins=(-Fu"$(cd "$(dirname "$src")/fpc" && pwd)")
# a multi-file test (FOLDER/NAME/main.pas) uses its folder's stand-ins too
[[ $(basename "$src") == main.pas && -d $(dirname "$src")/../fpc ]] &&
  standins+=(-Fu"$(cd "$(dirname "$src")/../fpc" && pwd)")
# Any folder's program may use the roopl unit: the stand-in of roopl/ comes last.
standins+=(-Fu"$(cd "$here/../programs/roopl/fpc" && pwd)")
if ! (cd "$work/src" && timeout 300 "$fpc" -Mtp -CF64 -FU"$work/src" ${standins[@]+"${standins[@]}"} \
      -o"$exe" "$name") \
      >"$work/build.log" 2>&1; then
  echo "FAIL: fpc could not build $name (a copy of $src):"
  grep -a -E 'Error|Fatal' "$work/build.log" | head -20
  exit 1
fi
compare_run "$exe" "$src" "$work"
