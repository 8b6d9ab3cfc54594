#!/usr/bin/env bash
# The layout acceptance test (README.md here): Free Pascal writes TP-layout data files
# (mkdata.pas), a roopc-built program reads them and writes its own (readdata.pas); the text
# it prints and the files it writes must match, byte for byte.
#   run.sh ROOPC FPC WORKDIR
set -euo pipefail
roopc=$1 fpc=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work"
cp "$here/mkdata.pas" "$here/readdata.pas" .
"$fpc" -Mtp -O1 -FE. mkdata.pas > fpc.log 2>&1 || { cat fpc.log; exit 1; }
./mkdata
"$roopc" build readdata.pas -o readdata > roopc.log 2>&1 || { cat roopc.log; exit 1; }
./readdata > actual.txt
{
  echo "SizeOf(TPart) = 41"
  echo "records: 4"
  cat expected.txt
  echo "untyped: 4 records"
  echo "record 3 by BlockRead (1): 32767 washer 10m, now at 3"
  echo "record 1: 1 bolt 0.100"
} > wanted.txt
diff -u wanted.txt actual.txt
for f in copy.dat rebuilt.dat; do
  cmp parts.dat "$f" || { echo "$f differs from parts.dat"; od -An -tx1 parts.dat | head; od -An -tx1 "$f" | head; exit 1; }
done
cmp reals.dat myreals.dat || { echo "6-byte reals differ"; od -An -tx1 reals.dat; od -An -tx1 myreals.dat; exit 1; }
echo "layout: parts.dat read field by field; copy.dat, rebuilt.dat and myreals.dat byte for byte"
