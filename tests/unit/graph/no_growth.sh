#!/usr/bin/env bash
# A program that does not use Graph links none of the Graph unit (libroopl_graph.a, which
# `roopc build` always passes) and does not need libpng; a program that uses it has both.
# Usage: no_growth.sh ROOPC WORKDIR
set -u
roopc=$1 work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
cat >plain.pas <<'PAS'
program Plain;
uses Crt;
begin
  Writeln('no pictures here');
end.
PAS
cat >drawing.pas <<'PAS'
program Drawing;
uses Graph;
var Gd, Gm: Integer;
begin
  Gd := Detect;
  InitGraph(Gd, Gm, '');
  Circle(100, 100, 50);
  Writeln(GetPixel(150, 100));
  CloseGraph;
end.
PAS
for p in plain drawing; do
  if ! timeout 300 "$roopc" build $p.pas -o $p >$p.log 2>&1; then
    echo "FAIL: roopc build $p.pas"; cat $p.log; exit 1
  fi
done
fail=0
[[ $(./plain) == "no pictures here" ]] || { echo "FAIL: plain's output"; fail=1; }
[[ $(ROOPL_GRAPH=none ./drawing) == "15" ]] || { echo "FAIL: drawing's output"; fail=1; }
if nm -C plain | grep -q -E ' graph::'; then
  echo "FAIL: plain links Graph objects:"; nm -C plain | grep -E ' graph::' | head; fail=1
fi
if readelf -d plain | grep -q 'libpng'; then
  echo "FAIL: plain needs libpng"; fail=1
fi
if readelf -d plain | grep -q -i 'sdl'; then
  echo "FAIL: plain needs SDL"; fail=1
fi
nm -C drawing | grep -q 'graph::InitGraph' || { echo "FAIL: drawing lacks graph::InitGraph"; fail=1; }
readelf -d drawing | grep -q 'libpng' || { echo "FAIL: drawing does not link libpng"; fail=1; }
if readelf -d drawing | grep -q -i 'sdl'; then
  echo "FAIL: drawing links SDL (it must be loaded with dlopen when asked)"; fail=1
fi
echo "plain: $(stat -c %s plain) bytes, drawing: $(stat -c %s drawing) bytes"
exit $fail
