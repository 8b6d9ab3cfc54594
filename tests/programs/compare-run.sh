#!/usr/bin/env bash
# Runs a built test program the way every program driver does: stdin from NAME.in (or
# /dev/null), stdout captured, then compared byte for byte with NAME.out and the exit status
# with NAME.exit (default 0). Prints a unified diff on a mismatch. Sourced by the drivers.
# Usage (after sourcing): compare_run EXE SRC.pas WORKDIR

compare_run() {
  local exe=$1 src=$2 work=$3
  local base=${src%.pas}
  local input=/dev/null expected_exit=0 status=0
  [[ -f $base.in ]] && input=$base.in
  [[ -f $base.exit ]] && expected_exit=$(tr -d ' \r\n' <"$base.exit")
  # NAME.env: VAR=VALUE lines set in the program's environment (@SRC@ is the test's folder),
  # for instance the built-in simulator's ROOPL_INPUTS script of a roopl program.
  local -a envs=()
  if [[ -f $base.env ]]; then
    local srcdir
    srcdir=$(cd "$(dirname "$src")" && pwd)
    mapfile -t envs < <(grep -v '^#' "$base.env" | grep . | sed "s|@SRC@|$srcdir|g")
  fi
  if [[ ! -f $base.out ]]; then
    echo "missing expected output $base.out" >&2
    return 1
  fi
  # Programs run in the work folder so any file they create stays out of the source tree,
  # and without a display, so a Graph program never opens a window (docs/graph.md).
  (cd "$work" && timeout 30 env -u DISPLAY -u WAYLAND_DISPLAY ${envs[@]+"${envs[@]}"} "$exe" \
    <"$input" >"$work/actual.out" 2>"$work/actual.err")
  status=$?
  if [[ $status -eq 124 ]]; then
    echo "FAIL: $exe timed out after 30 s" >&2
    return 1
  fi
  local ok=0
  if ! cmp -s "$base.out" "$work/actual.out"; then
    echo "FAIL: standard output differs from $base.out (- expected, + actual):"
    diff -u --label expected --label actual "$base.out" "$work/actual.out" | head -60
    ok=1
  fi
  if [[ $status -ne $expected_exit ]]; then
    echo "FAIL: exit status $status, expected $expected_exit"
    ok=1
  fi
  compare_pictures "$src" "$work" "$(basename "$exe")" || ok=1
  if [[ $ok -ne 0 && -s $work/actual.err ]]; then
    echo "standard error was:"
    head -20 "$work/actual.err"
  fi
  return $ok
}

# stage_sources SRC.pas WORKDIR: copies the test's sources into WORKDIR/src and prints the file
# name to build there. Building a copy, by its bare name, from inside that folder keeps the
# source tree clean and makes every path the compiler records (#line, run-time error messages)
# the plain file name, as when a user types `roopc build prog.pas`. A multi-file test (a folder
# with main.pas) is copied whole; a single-file test brings NAME.pas and the include files
# (*.inc) of its folder.
stage_sources() {
  local src=$1 work=$2
  local dir
  dir=$(dirname "$src")
  mkdir -p "$work/src"
  if [[ $(basename "$src") == main.pas ]]; then
    cp -R "$dir"/. "$work/src/"
  else
    cp "$src" "$work/src/"
    compgen -G "$dir/*.inc" >/dev/null && cp "$dir"/*.inc "$work/src/"
  fi
  basename "$src"
}

# compare_pictures SRC.pas WORKDIR NAME: a Graph program's pictures. NAME.png and NAME-N.png
# beside the test are the pictures its run must leave in WORKDIR (ROOPL_GRAPH=NAME.png in
# NAME.env, or the default NAME.png): each is compared by roopl_pngcmp ($ROOPL_PNGCMP), and
# a picture left without a golden one fails too. ROOPL_UPDATE_GOLDENS=1 makes the pictures
# left the new golden ones instead (docs/graph.md, "Tests").
compare_pictures() {
  local src=$1 work=$2 name=$3
  local dir base
  dir=$(dirname "$src")
  base=$(basename "${src%.pas}")
  [[ $base == main ]] && base=$name
  local -a golden=() left=()
  local f
  for f in "$dir/$base.png" "$dir/$base"-[0-9]*.png; do [[ -f $f ]] && golden+=("$f"); done
  for f in "$work/$name.png" "$work/$name"-[0-9]*.png; do [[ -f $f ]] && left+=("$f"); done
  [[ ${#golden[@]} -eq 0 && ${#left[@]} -eq 0 ]] && return 0
  if [[ ${ROOPL_UPDATE_GOLDENS:-} == 1 ]]; then
    rm -f "$dir/$base.png" "$dir/$base"-[0-9]*.png
    for f in ${left[@]+"${left[@]}"}; do
      local b=${f##*/}
      cp "$f" "$dir/${b/#$name/$base}"
      echo "updated ${dir}/${b/#$name/$base}"
    done
    return 0
  fi
  if [[ -z ${ROOPL_PNGCMP:-} || ! -x $ROOPL_PNGCMP ]]; then
    echo "FAIL: no picture comparer (roopl_pngcmp beside roopc; ROOPL_PNGCMP=${ROOPL_PNGCMP:-})"
    return 1
  fi
  local bad=0
  for f in ${golden[@]+"${golden[@]}"}; do
    local b=${f##*/}
    local mine="$work/${b/#$base/$name}"
    if [[ ! -f $mine ]]; then
      echo "FAIL: the program left no ${mine##*/} (expected: $f)"
      bad=1
    elif ! "$ROOPL_PNGCMP" "$f" "$mine" >"$work/pngcmp.log"; then
      echo "FAIL: ${mine##*/} differs from $f:"
      head -6 "$work/pngcmp.log"
      bad=1
    fi
  done
  for f in ${left[@]+"${left[@]}"}; do
    local b=${f##*/}
    [[ -f $dir/${b/#$name/$base} ]] || { echo "FAIL: the program left ${b}, which has no golden picture"; bad=1; }
  done
  if [[ $bad -ne 0 ]]; then
    echo "(if the new pictures are right: ROOPL_UPDATE_GOLDENS=1 ctest --test-dir build -R '^programs\.graph\.' ; then look at them)"
  fi
  return $bad
}
