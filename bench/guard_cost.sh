#!/usr/bin/env bash
# What the DOS machine's guards cost the generated code (bench/NOTES.md, "The stack check"):
# bench/programs/recursion.pas (Fibonacci, Ackermann, Hanoi, permutations: calls and little
# else) built three ways with roopc build's flags, run ROUNDS times each, interleaved, and
# timed in user CPU seconds (steadier than wall time on a shared machine):
#   plain    without pas::StackCheck() and with the C++ compiler's sibling calls (the code
#            before the guards)
#   nosib    without the stack check, with -fno-optimize-sibling-calls
#   guarded  what roopc emits and builds now: the check at every routine's entry and
#            -fno-optimize-sibling-calls (TP's every-call-is-made, so recursion ends in 202)
# Usage: bench/guard_cost.sh [BUILD_DIR [ROUNDS]]   (default build, 5)
set -eu
build=${1:-build}
rounds=${2:-5}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
roopc=$build/bin/roopc
cxx=${CXX:-c++}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$roopc" "$root/bench/programs/recursion.pas" --out-dir "$work" >/dev/null
sed '/pas::StackCheck();/d' "$work/recursion.cpp" >"$work/plain.cpp"
flags=(-std=c++20 -fwrapv -fno-strict-aliasing -O2 -DNDEBUG -fno-tree-slp-vectorize
       -I"$root/runtime/include")
lib=$build/lib/libroopl_rt.a
"$cxx" "${flags[@]}" "$work/plain.cpp" "$work/recursion.units.cpp" "$lib" -lm -o "$work/plain"
"$cxx" "${flags[@]}" -fno-optimize-sibling-calls "$work/plain.cpp" "$work/recursion.units.cpp" \
  "$lib" -lm -o "$work/nosib"
"$cxx" "${flags[@]}" -fno-optimize-sibling-calls "$work/recursion.cpp" \
  "$work/recursion.units.cpp" "$lib" -lm -o "$work/guarded"
declare -A times
for ((i = 0; i < rounds; ++i)); do
  for v in plain nosib guarded; do
    t=$( { /usr/bin/time -f %U "$work/$v" >/dev/null; } 2>&1 )
    times[$v]="${times[$v]:-} $t"
  done
done
median() { tr ' ' '\n' | grep . | sort -g | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}'; }
p=$(echo "${times[plain]}" | median)
printf '%-8s %6s s  (rounds:%s)\n' plain "$p" "${times[plain]}"
for v in nosib guarded; do
  m=$(echo "${times[$v]}" | median)
  printf '%-8s %6s s  %5.3fx plain  (rounds:%s)\n' "$v" "$m" "$(echo "$m / $p" | bc -l)" "${times[$v]}"
done
