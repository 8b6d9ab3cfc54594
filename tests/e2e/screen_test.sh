#!/usr/bin/env bash
# CTest driver for a screen test: builds DIR/NAME.pas with roopc build and runs it with
# screen_check on a pseudo-terminal against DIR/NAME.expect.
# Usage: screen_test.sh ROOPC SCREEN_CHECK SRC_BASE WORKDIR
set -u
roopc=$1 check=$2 base=$3 work=$4
name=$(basename "$base")
rm -rf "$work" && mkdir -p "$work"
cp "$base.pas" "$work/"
if ! (cd "$work" && timeout 300 "$roopc" build "$name.pas" -o "$name") >"$work/build.log" 2>&1; then
  echo "FAIL: roopc build $name.pas"; cat "$work/build.log"; exit 1
fi
cd "$work" && timeout 60 "$check" "$base.expect" "./$name"
