#!/usr/bin/env bash
# roopc's front door: `roopc --version` prints the toolchain's version (CMake's project
# version), `-D NAME` (and `-DNAME`, repeatable) defines a conditional symbol as {$DEFINE NAME}
# does, in the program and in every unit it uses, for `roopc FILE.pas`, `roopc build` and
# `roopc run`; `roopc --help` lists every subcommand's options, `roopc build --help` and
# `roopc run --help` their own.
# Usage: cli.sh ROOPC VERSION WORKDIR
set -u
roopc=$1 version=$2 work=$3
rm -rf "$work" && mkdir -p "$work/src/units" "$work/cache"
cd "$work/src" || exit 1
export XDG_CACHE_HOME=$work/cache
fails=0
check() { # check DESCRIPTION EXPECTED ACTUAL
  if [[ "$2" != "$3" ]]; then
    echo "FAIL: $1: expected [$2], got [$3]"
    fails=$((fails + 1))
  fi
}
contains() { # contains DESCRIPTION NEEDLE HAYSTACK
  if [[ "$3" != *"$2"* ]]; then
    echo "FAIL: $1: [$2] not in:"
    echo "$3"
    fails=$((fails + 1))
  fi
}

out=$("$roopc" --version)
check "roopc --version status" 0 $?
check "roopc --version" "roopc $version" "$out"

# A unit and a program that both choose their text by conditional symbols, the way a 1990s
# program chose between a debug and a release build or between two machines.
cat >units/machine.pas <<'PAS'
unit Machine;
interface
function ArmName: string;
implementation
function ArmName: string;
begin
{$IFDEF PUMA760}
  ArmName := 'PUMA 760';
{$ELSE}
  ArmName := 'PUMA 560';
{$ENDIF}
end;
end.
PAS
cat >cell.pas <<'PAS'
program Cell;
uses Machine;
begin
{$IFDEF TRACE}
  Writeln('trace on');
{$ENDIF}
{$IFNDEF TRACE}
  Writeln('trace off');
{$ENDIF}
  Writeln(ArmName)
end.
PAS

translated() { # translated ARGS...: the C++ roopc writes for cell.pas with ARGS
  rm -rf out && "$roopc" --out-dir out -I units "$@" cell.pas && cat out/cell.cpp out/machine.cpp
}
plain=$(translated)
check "translation without -D" 0 $?
contains "no -D: the {\$IFNDEF TRACE} branch" "trace off" "$plain"
contains "no -D: the unit's {\$ELSE} branch" "PUMA 560" "$plain"
if [[ "$plain" == *"trace on"* || "$plain" == *"PUMA 760"* ]]; then
  echo "FAIL: no -D: an inactive branch was translated"
  fails=$((fails + 1))
fi
both=$(translated -D TRACE -DPUMA760)
check "translation with -D TRACE -DPUMA760" 0 $?
contains "-D TRACE: the program's {\$IFDEF TRACE} branch" "trace on" "$both"
contains "-DPUMA760: the unit's {\$IFDEF} branch" "PUMA 760" "$both"
if [[ "$both" == *"trace off"* || "$both" == *"PUMA 560"* ]]; then
  echo "FAIL: -D: a branch that -D made inactive was translated"
  fails=$((fails + 1))
fi
lower=$(translated -D trace)
contains "-D is case-insensitive, as {\$DEFINE} is" "trace on" "$lower"

"$roopc" -D 'NOT AN IDENTIFIER' cell.pas 2>/dev/null
check "-D with a name that is not an identifier is bad usage" 2 $?

out=$(timeout 300 "$roopc" run -I units -D PUMA760 cell.pas)
check "roopc run -D status" 0 $?
check "roopc run -D passes the symbol on" "trace off
PUMA 760" "$out"
timeout 300 "$roopc" build -I units -DTRACE cell.pas -o cell-trace
check "roopc build -D status" 0 $?
out=$(timeout 20 ./cell-trace)
check "roopc build -D passes the symbol on" "trace on
PUMA 560" "$out"

help=$("$roopc" --help)
check "roopc --help status" 0 $?
for needle in "roopc $version" "-I DIR" "-D NAME" "--out-dir" "--depfile" "--no-line-directives" \
    "--version" "Translate and compile FILE.pas" "Build FILE.pas into a cache and run it" \
    "-o EXE" "Debug build" "Arguments for the program"; do
  contains "roopc --help shows $needle" "$needle" "$help"
done
build_help=$("$roopc" build --help)
check "roopc build --help status" 0 $?
contains "roopc build --help shows -o" "-o EXE" "$build_help"
contains "roopc build --help shows -D" "-D NAME" "$build_help"
run_help=$("$roopc" run --help)
check "roopc run --help status" 0 $?
contains "roopc run --help shows the program's arguments" "Arguments for the program" "$run_help"
contains "roopc run --help shows -D" "-D NAME" "$run_help"

if [[ $fails -ne 0 ]]; then
  exit 1
fi
echo "ok: --version, -D and --help checks passed"
