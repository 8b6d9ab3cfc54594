#!/usr/bin/env bash
# ROOPL_GRAPH=window on a display (Xvfb, installed by scripts/setup): the Graph program opens
# its window through SDL2, keeps drawing while the window shows it, writes no picture file and
# no complaint, and ends normally. Then the same program without a display and with the
# window asked for: one line on standard error, the same output. Usage: window_xvfb.sh ROOPC WORKDIR
set -u
roopc=$1 work=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
cat >live.pas <<'PAS'
program Live;
uses Crt, Graph;
var Gd, Gm, I: Integer;
begin
  Gd := Detect;
  InitGraph(Gd, Gm, '');
  for I := 1 to 40 do
  begin
    SetColor(I mod 15 + 1);
    Circle(320, 240, I * 5);
    Delay(5);
  end;
  Writeln('drawn: ', GetPixel(520, 240));
  CloseGraph;
end.
PAS
if ! timeout 300 "$roopc" build live.pas -o live >build.log 2>&1; then
  echo "FAIL: roopc build live.pas"; cat build.log; exit 1
fi
for tool in xvfb-run xauth; do
  command -v $tool >/dev/null || { echo "FAIL: $tool is missing (run scripts/setup)"; exit 1; }
done
fail=0
# under the asan preset: what SDL2 and D-Bus keep after SDL_Quit is theirs, not a leak of ours
export LSAN_OPTIONS="suppressions=$here/lsan.supp:print_suppressions=0"
out=$(ROOPL_GRAPH=window timeout 60 xvfb-run -a ./live 2>err.txt </dev/null)
status=$?
[[ $status -eq 0 ]] || { echo "FAIL: exit status $status under Xvfb"; fail=1; }
[[ $out == "drawn: 11" ]] || { echo "FAIL: output under Xvfb: $out"; fail=1; }
if [[ -s err.txt ]]; then echo "FAIL: standard error under Xvfb:"; cat err.txt; fail=1; fi
compgen -G '*.png' >/dev/null && { echo "FAIL: a picture file was written"; ls *.png; fail=1; }
out=$(env -u DISPLAY -u WAYLAND_DISPLAY ROOPL_GRAPH=window timeout 60 ./live 2>err.txt </dev/null)
[[ $? -eq 0 && $out == "drawn: 11" ]] || { echo "FAIL: without a display: $out"; fail=1; }
grep -q 'ROOPL_GRAPH=window: no display' err.txt || { echo "FAIL: no message without a display:"; cat err.txt; fail=1; }
exit $fail
