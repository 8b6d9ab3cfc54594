#!/usr/bin/env bash
# End-to-end checks of the roopc driver: exit statuses (0, 1 source errors, 2 bad usage or
# unreadable file), --out-dir, --depfile, --no-line-directives, --diagnostics-format=json,
# `roopc build -o` and `roopc run -- ARGS` (with its cache under $XDG_CACHE_HOME), and that
# `roopc run` gives the program the user's environment.
# Usage: driver.sh ROOPC WORKDIR
set -u
roopc=$1 work=$2
rm -rf "$work" && mkdir -p "$work/src" "$work/out" "$work/cache"
cd "$work/src" || exit 1
fails=0
check() { # check DESCRIPTION EXPECTED ACTUAL
  if [[ "$2" != "$3" ]]; then
    echo "FAIL: $1: expected [$2], got [$3]"
    fails=$((fails + 1))
  fi
}

cat >args.pas <<'PAS'
program Args;
{ echoes its parameters and exits with their count }
var
  i: integer;
begin
  for i := 1 to ParamCount do
    writeln(i, ': ', ParamStr(i));
  Halt(ParamCount)
end.
PAS
cat >bad.pas <<'PAS'
program Bad;
begin
  x := 1
end.
PAS

timeout 30 "$roopc" --out-dir "$work/out" --depfile "$work/out/args.d" args.pas
check "translate status" 0 $?
[[ -f $work/out/args.cpp && -f $work/out/args.units.cpp ]]
check "args.cpp and args.units.cpp written" 0 $?
grep -q '^#line [0-9]* "args.pas"$' "$work/out/args.cpp"
check "#line names the file as given" 0 $?
dep=$(cat "$work/out/args.d")
check "depfile" "$work/out/args.cpp: $work/src/args.pas" "$dep"

timeout 30 "$roopc" --no-line-directives --out-dir "$work/out" args.pas
check "--no-line-directives status" 0 $?
grep -c '#line' "$work/out/args.cpp" >/dev/null
check "no #line left" 1 $?

timeout 30 "$roopc" bad.pas 2>"$work/bad.err"
check "source errors give status 1" 1 $?
check "diagnostic text" "bad.pas:3:3: error: unknown identifier 'x'" "$(head -1 "$work/bad.err")"
timeout 30 "$roopc" --diagnostics-format=json bad.pas 2>"$work/bad.json"
check "json status" 1 $?
grep -q '"line": *3' "$work/bad.json" && grep -q "unknown identifier 'x'" "$work/bad.json"
check "json diagnostic" 0 $?

timeout 30 "$roopc" missing.pas 2>/dev/null
check "unreadable file gives status 2" 2 $?
timeout 30 "$roopc" --no-such-option args.pas 2>/dev/null
check "bad usage gives status 2" 2 $?
timeout 30 "$roopc" 2>/dev/null
check "no input gives status 2" 2 $?

timeout 300 "$roopc" build args.pas -o "$work/args" 2>"$work/build.err"
check "roopc build status" 0 $?
out=$(timeout 10 "$work/args" one two three)
check "built program exit status" 3 $?
check "built program output" "1: one
2: two
3: three" "$out"

export XDG_CACHE_HOME=$work/cache
out=$(timeout 300 "$roopc" run args.pas -- alpha beta)
check "roopc run passes the program's status" 2 $?
check "roopc run output" "1: alpha
2: beta" "$out"
entries=$(find "$work/cache/roopc" -type f -perm -u+x | wc -l)
check "one cached executable" 1 "$entries"
out=$(timeout 60 "$roopc" run args.pas -- again)
check "cached run status" 1 $?
check "cache reused" 1 "$(find "$work/cache/roopc" -type f -perm -u+x | wc -l)"

# roopc changes nothing in the environment: the program it runs sees the one roopc was started
# with (an earlier roopc re-executed itself with a malloc tunable and had to restore it).
cat >env.pas <<'PAS'
program Env;
uses dos;
begin
  writeln('[', GetEnv('GLIBC_TUNABLES'), '][', GetEnv('ROOPC_TEST_ENV'), ']')
end.
PAS
out=$(env -u GLIBC_TUNABLES -u ROOPC_TEST_ENV timeout 300 "$roopc" run env.pas)
check "roopc run: no GLIBC_TUNABLES for the program when the user had none" "[][]" "$out"
out=$(GLIBC_TUNABLES=glibc.malloc.check=0 ROOPC_TEST_ENV='a b' timeout 60 "$roopc" run env.pas)
check "roopc run: the user's environment, unchanged" "[glibc.malloc.check=0][a b]" "$out"

if [[ $fails -ne 0 ]]; then
  exit 1
fi
echo "ok: driver checks passed"
