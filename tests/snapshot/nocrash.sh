#!/usr/bin/env bash
# roopc never crashes or hangs, and never hands invalid C++ on: runs it over every Pascal file
# of the test suite (programs that must fail included) and over malformed inputs made here;
# each run must end with status 0, 1 or 2 within the timeout, and whatever roopc accepts must
# compile (g++ -fsyntax-only).
# Usage: nocrash.sh ROOPC RUNTIME_INCLUDE TESTS_DIR WORKDIR
set -u
roopc=$1 include=$2 tests=$3 work=$4
rm -rf "$work" && mkdir -p "$work/mal" "$work/out"
# malformed inputs
printf '' >"$work/mal/empty.pas"
printf 'program' >"$work/mal/just_program.pas"
head -c 3000 /dev/urandom >"$work/mal/garbage.pas" 2>/dev/null || printf '\001\002' >"$work/mal/garbage.pas"
printf 'program p; begin %s end.' "$(printf '(%.0s' $(seq 1 3000))" >"$work/mal/parens.pas"
printf 'program p; var x: integer; begin x := %s1 end.' "$(printf -- '-%.0s' $(seq 1 2000))" >"$work/mal/minus.pas"
printf "program p; begin writeln('unterminated end." >"$work/mal/string.pas"
printf 'program p; { never closed' >"$work/mal/comment.pas"
printf 'program p; type t = record a: t end; begin end.' >"$work/mal/selfrec.pas"
printf 'program p; type p1 = ^p2; p2 = ^p1; var x: p1; begin x := nil end.' >"$work/mal/ptrcycle.pas"
printf 'program p; procedure a; forward; procedure a; forward; begin end.' >"$work/mal/forward2.pas"
printf 'program p; var a: array[1..0] of integer; begin end.' >"$work/mal/emptyarray.pas"
printf 'program p; var s: string[300]; begin end.' >"$work/mal/longstring.pas"
printf 'program p; const c = c; begin end.' >"$work/mal/selfconst.pas"
printf 'program p; var i: integer; begin for i := 1 to 10 do i := 5 end.' >"$work/mal/forassign.pas"
printf 'program p; begin writeln(1 div 0, 1 mod 0, 1 / 0) end.' >"$work/mal/divzero.pas"
printf 'program p; label 1; begin goto 1; 1: 1: end.' >"$work/mal/labels.pas"
printf 'unit u; interface procedure p; implementation end.' >"$work/mal/unit_only.pas"
printf 'program p; uses nosuchunit; begin end.' >"$work/mal/nounit.pas"
printf 'program p; var x: set of integer; begin end.' >"$work/mal/bigset.pas"
printf 'program p; begin case 1 of 1..0: ; end end.' >"$work/mal/emptycase.pas"
# One file: roopc within the timeout, then g++ -fsyntax-only on what it accepted. A failure
# leaves its message in OUT/fail (the files are checked two at a time: the suite has grown
# to hundreds of them, and a loaded machine took longer than the test's timeout one by one).
check_one() {
  local f=$1 out=$2
  local name
  name=$(basename "$f" .pas)
  mkdir -p "$out"
  (cd "$(dirname "$f")" && timeout 20 "$roopc" --out-dir "$out" "$(basename "$f")") \
    >/dev/null 2>"$out/stderr"
  local rc=$?
  if [[ $rc -gt 2 ]]; then
    { echo "FAIL: roopc exited with $rc on $f"; head -c 2000 "$out/stderr"; } >"$out/fail"
    return
  fi
  if [[ $rc -eq 0 && -f $out/$name.cpp ]]; then
    if ! timeout 120 "${CXX:-c++}" -std=c++20 -fwrapv -fsyntax-only -I"$include" -I"$out" \
        "$out/$name.cpp" >"$out/cxx.log" 2>&1; then
      { echo "FAIL: roopc accepted $f but its C++ does not compile:"
        head -c 2000 "$out/cxx.log"; } >"$out/fail"
    fi
  fi
}
export -f check_one
export roopc include
count=0
while IFS= read -r -d '' f; do
  count=$((count + 1))
  printf '%s\0%s\0' "$f" "$work/out/$count"
done < <(find "$tests/programs" "$tests/snapshot/cases" "$work/mal" -name '*.pas' -print0 | sort -z) |
  xargs -0 -n 2 -P "${NOCRASH_JOBS:-2}" bash -c 'check_one "$0" "$1"'
count=$(find "$work/out" -mindepth 1 -maxdepth 1 -type d | wc -l)
fails=0
for f in "$work"/out/*/fail; do
  [[ -f $f ]] || continue
  cat "$f"
  echo
  fails=$((fails + 1))
done
echo "$count files, $fails failures"
[[ $fails -eq 0 ]]
