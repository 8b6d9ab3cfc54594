#!/usr/bin/env bash
# What the DOS machine's guards cost the generated code (bench/NOTES.md, "No signal ends a
# program"). Two programs, each built two ways with roopc build's release flags, run ROUNDS
# times each (interleaved) and timed in user CPU seconds (steadier than wall time on a shared
# machine):
#   bench/programs/recursion.pas (calls and little else):
#     before  the C++ compiler may turn calls into jumps (-foptimize-sibling-calls), no line
#             tables: the code before the guards
#     now     -fno-optimize-sibling-calls (TP makes every call, so unbounded recursion ends in
#             error 202 instead of looping) and -g1 (the line tables the fault handler reads)
#   a linked-list walk (pointers and little else, written below):
#     before  p^ as *p
#     now     p^ as *pas::Deref(p) (nil is error 216 at the line)
# Usage: bench/guard_cost.sh [BUILD_DIR [ROUNDS]]   (default: build, 5)
set -eu
build=$(cd "${1:-build}" && pwd)
rounds=${2:-5}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
roopc=$build/bin/roopc
cxx=${CXX:-c++}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

cat >lists.pas <<'EOF'
program Lists;
type
  PNode = ^TNode;
  TNode = record
    Value: Longint;
    Next: PNode;
  end;
var
  Head, P: PNode;
  I, Round: Longint;
  Sum: Longint;
begin
  Head := nil;
  for I := 1 to 2000 do
  begin
    New(P);
    P^.Value := I;
    P^.Next := Head;
    Head := P;
  end;
  Sum := 0;
  for Round := 1 to 40000 do
  begin
    P := Head;
    while P <> nil do
    begin
      Sum := Sum + P^.Value xor Round;
      P := P^.Next;
    end;
  end;
  Writeln(Sum);
end.
EOF

"$roopc" "$root/bench/programs/recursion.pas" --out-dir . >/dev/null
"$roopc" lists.pas --out-dir . >/dev/null
perl -0pe 's/pas::Deref(\(((?:[^()]++|(?1))*)\))/($2)/g' lists.cpp >lists_before.cpp

flags=(-std=c++20 -fwrapv -fno-strict-aliasing -O2 -DNDEBUG -fno-tree-slp-vectorize
       -I"$root/runtime/include")
now=(-fno-optimize-sibling-calls -g1)
libs=("$build/lib/libroopl_rt.a")
if grep -q 'ROOPL_HAVE_BACKTRACE:INTERNAL=1' "$build/CMakeCache.txt" 2>/dev/null; then
  libs+=(-lbacktrace)
fi
"$cxx" "${flags[@]}" recursion.cpp recursion.units.cpp "${libs[@]}" -lm -o recursion_before
"$cxx" "${flags[@]}" "${now[@]}" recursion.cpp recursion.units.cpp "${libs[@]}" -lm -o recursion_now
"$cxx" "${flags[@]}" "${now[@]}" lists_before.cpp lists.units.cpp "${libs[@]}" -lm -o lists_before
"$cxx" "${flags[@]}" "${now[@]}" lists.cpp lists.units.cpp "${libs[@]}" -lm -o lists_now

declare -A times
for ((i = 0; i < rounds; ++i)); do
  for v in recursion_before recursion_now lists_before lists_now; do
    t=$( { /usr/bin/time -f %U "./$v" >/dev/null; } 2>&1 )
    times[$v]="${times[$v]:-} $t"
  done
done
median() { tr ' ' '\n' | grep . | sort -g | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}'; }
for prog in recursion lists; do
  b=$(echo "${times[${prog}_before]}" | median)
  n=$(echo "${times[${prog}_now]}" | median)
  printf '%-10s before %5s s, now %5s s: %5.2fx  (before:%s; now:%s)\n' "$prog" "$b" "$n" \
    "$(echo "$n / $b" | bc -l)" "${times[${prog}_before]}" "${times[${prog}_now]}"
done
