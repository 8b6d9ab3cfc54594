#!/usr/bin/env bash
# The generated C++ is byte-identical for the same sources wherever the tree sits, so ccache
# and distcc serve builds of many copies: a program with a unit in another folder (found
# through -I), an include file beside the program and one beside the unit, and the built-in
# roopl unit (with its include file), copied to two folders at different absolute paths and
# depths, translated
#   1. in the program's folder with relative paths,
#   2. with absolute paths for the input, -I and --out-dir (as add_roopl_program passes them),
#   3. through add_roopl_program() in a CMake project (Ninja), one build folder inside each
#      copy and one outside it;
# every .cpp and .hpp must be the same bytes in both copies, and name no folder of either.
# Usage: reproducible.sh ROOPC ROOPL_CMAKE_DIR WORKDIR
set -u
roopc=$1 cmake_dir=$2 work=$3
root=${cmake_dir%/cmake} # the toolchain's source tree
rm -rf "$work" && mkdir -p "$work"
fails=0
fail() {
  echo "FAIL: $1"
  fails=$((fails + 1))
}

tree=$work/original
mkdir -p "$tree/app" "$tree/lib/units"
cat >"$tree/app/cell.pas" <<'PAS'
program Cell;
{ a work cell: the tool frame comes from the roopl unit, the layout from our own unit }
uses roopl, Layout;
{$I cellcfg.inc}
var
  Tool: frame;
begin
  Tool.Create(0, 0, ToolLength, 0, 0, 0);
  Writeln(StationCount, ' stations, first at ', StationX(1):6:1);
  Tool.Destroy
end.
PAS
cat >"$tree/app/cellcfg.inc" <<'PAS'
const
  ToolLength = 100.0; { mm }
PAS
cat >"$tree/lib/units/layout.pas" <<'PAS'
unit Layout;
interface
{$I layout.inc}
function StationX(i: integer): real;
implementation
function StationX(i: integer): real;
begin
  StationX := 250.0 + (i - 1) * Pitch
end;
end.
PAS
cat >"$tree/lib/units/layout.inc" <<'PAS'
const
  StationCount = 4;
  Pitch = 120.0;
PAS
cat >"$tree/CMakeLists.txt" <<CMAKE
cmake_minimum_required(VERSION 3.25)
project(cell LANGUAGES CXX)
add_executable(roopl::roopc IMPORTED)
set_target_properties(roopl::roopc PROPERTIES IMPORTED_LOCATION "$roopc")
add_library(roopl::runtime INTERFACE IMPORTED)
include("$cmake_dir/RooplFunctions.cmake")
add_roopl_program(cell SOURCES app/cell.pas app/cellcfg.inc UNIT_PATH lib/units)
CMAKE

one=$work/a/tree
two=$work/b/c/d/tree
mkdir -p "$work/a" "$work/b/c/d"
cp -r "$tree" "$one"
cp -r "$tree" "$two"

compare() { # compare WHAT DIR1 DIR2: every .cpp and .hpp the same, no absolute folder inside
  local what=$1 d1=$2 d2=$3 n=0
  for f in "$d1"/*.cpp "$d1"/*.hpp; do
    [[ -e "$f" ]] || continue
    n=$((n + 1))
    local g=$d2/${f##*/}
    if [[ ! -e "$g" ]]; then
      fail "$what: ${f##*/} only in the first copy"
    elif ! cmp -s "$f" "$g"; then
      fail "$what: ${f##*/} differs between the copies"
      diff "$f" "$g" | head -10
    fi
    if grep -q -e "$work" -e "$root/" "$f"; then
      fail "$what: ${f##*/} names an absolute folder"
      grep -n -e "$work" -e "$root/" "$f" | head -5
    fi
  done
  # the program, its units file, the unit's .hpp and .cpp, the roopl unit's
  if [[ $n -lt 5 ]]; then
    fail "$what: only $n files of C++ in $d1"
  fi
}

for t in "$one" "$two"; do
  (cd "$t/app" && "$roopc" --out-dir out-rel -I ../lib/units cell.pas) ||
    fail "relative translation in $t"
  (cd "$t/app" && "$roopc" --out-dir "$t/out-abs" -I "$t/lib/units" --depfile "$t/cell.d" \
     "$t/app/cell.pas") || fail "absolute translation in $t"
done
compare "relative paths" "$one/app/out-rel" "$two/app/out-rel"
compare "absolute paths" "$one/out-abs" "$two/out-abs"
compare "relative and absolute paths" "$one/app/out-rel" "$one/out-abs"
grep -q "$one/lib/units/layout.pas" "$one/cell.d" ||
  fail "the depfile lists the unit (absolute paths are fine there)"

# add_roopl_program: only the translation step is built (the generated files as targets).
while read -r src build; do
  cmake -S "$src" -B "$build" -G Ninja >/dev/null || fail "configure $build"
  cmake --build "$build" --target cell.roopc/cell.cpp >/dev/null || fail "translate in $build"
done <<PAIRS
$one $one/build
$one $work/a/build-outside
$two $two/build
$two $work/b/build-outside
PAIRS
compare "add_roopl_program, build inside" "$one/build/cell.roopc" "$two/build/cell.roopc"
compare "add_roopl_program, build outside" "$work/a/build-outside/cell.roopc" \
  "$work/b/build-outside/cell.roopc"
compare "add_roopl_program, inside and outside" "$one/build/cell.roopc" \
  "$work/b/build-outside/cell.roopc"

if [[ $fails -ne 0 ]]; then
  exit 1
fi
echo "ok: the generated C++ is the same bytes in both copies of the tree"
