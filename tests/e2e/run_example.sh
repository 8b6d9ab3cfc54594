#!/usr/bin/env bash
# run_example.sh EXE STEM [MODE VAL2SIM TRACE_CHECK]: runs an example end to end and checks it.
#   STEM.out    the expected standard output (required)
#   STEM.in     the sensor script (ROOPL_INPUTS / val2sim --inputs), when present
#   STEM.stdin  standard input, when present
#   STEM.exit   the expected exit status (default 0)
#   STEM.facts  facts the trace must show (tests/e2e/trace_check.cpp), when present
#   STEM.faults a val2sim --faults specification for MODE faults
#   STEM.png    the picture a Graph example leaves (ROOPL_GRAPH), compared by roopl_pngcmp
# MODE: sim (default) = the built-in simulator in the program's process (ROOPL_PORT unset);
# tcp = val2sim as a separate process on a TCP port; pty = val2sim on a pseudo-terminal at
# 9600 baud; faults = tcp with the line damaged as STEM.faults says (dropped, corrupted,
# duplicated and delayed bytes). In tcp/pty/faults mode VAL2SIM runs val2/ROOPL.V2 and writes
# the trace; the program's output and the trace facts must be the same as with the built-in
# simulator.
set -uo pipefail
exe=$1 stem=$2 mode=${3:-sim} val2sim=${4:-} trace_check=${5:-}
name=$(basename "$stem")

work=$(mktemp -d)
sim_pid=
cleanup() {
  if [ -n "$sim_pid" ]; then kill "$sim_pid" 2>/dev/null; wait "$sim_pid" 2>/dev/null; fi
  rm -rf "$work"
}
trap cleanup EXIT

input=/dev/null
[ -f "$stem.stdin" ] && input=$stem.stdin
expected_status=0
[ -f "$stem.exit" ] && expected_status=$(cat "$stem.exit")
trace=$work/trace.csv
inputs_args=()
unset ROOPL_PORT ROOPL_INPUTS ROOPL_TRACE ROOPL_PLOT
# A Graph example keeps its picture in the work folder (never a window during the tests).
export ROOPL_GRAPH=$work/$name.png
unset DISPLAY WAYLAND_DISPLAY
if [ -f "$stem.in" ]; then inputs_args=(--inputs "$stem.in"); fi

case $mode in
sim)
  [ -f "$stem.in" ] && export ROOPL_INPUTS=$stem.in
  export ROOPL_TRACE=$trace
  ;;
tcp | pty | faults)
  case $mode in
  tcp) line_args=(--tcp 0) ;;
  pty) line_args=(--pty --baud 9600) ;;
  faults) line_args=(--tcp 0 --faults "$(grep -v '^#' "$stem.faults" | tr -d ' \n')") ;;
  esac
  # val2sim's first line on stdout names the serial line: "val2sim: serial line on PORT".
  mkfifo "$work/announce"
  "$val2sim" "${line_args[@]}" "${inputs_args[@]}" --trace "$trace" \
    > "$work/announce" 2> "$work/val2sim.err" &
  sim_pid=$!
  exec 3< "$work/announce"
  port=
  if IFS= read -r -t 20 first <&3; then
    port=${first#val2sim: serial line on }
  fi
  # Keep reading (and dropping) what val2sim prints, so it never blocks on a full pipe.
  cat <&3 > "$work/val2sim.out" &
  exec 3<&-
  if [ -z "$port" ] || [ "$port" = "${first:-}" ]; then
    echo "e2e: val2sim did not announce its serial line" >&2
    cat "$work/val2sim.err" >&2
    exit 1
  fi
  export ROOPL_PORT=$port
  ;;
*)
  echo "e2e: unknown mode $mode" >&2
  exit 2
  ;;
esac

actual=$work/stdout
timeout 120 "$exe" < "$input" > "$actual" 2> "$work/stderr"
status=$?

if [ -n "$sim_pid" ]; then
  # The session has ended (QuitRobot); stop the controller, which then writes the trace.
  kill -TERM "$sim_pid" 2>/dev/null
  wait "$sim_pid" 2>/dev/null
  sim_pid=
fi

failed=0
if ! diff -u "$stem.out" "$actual"; then
  echo "e2e: output of $name ($mode) differs from $stem.out" >&2
  failed=1
fi
if [ "$status" != "$expected_status" ]; then
  echo "e2e: $name ($mode) exit status $status, expected $expected_status" >&2
  failed=1
fi
if [ -f "$stem.facts" ]; then
  if [ -z "$trace_check" ]; then
    echo "e2e: $stem.facts needs the trace checker" >&2
    failed=1
  elif ! "$trace_check" "$trace" "$stem.facts"; then
    echo "e2e: the trace of $name ($mode) does not show $stem.facts" >&2
    failed=1
  fi
fi
if [ -f "$stem.png" ]; then
  pngcmp=$(dirname "$exe")/roopl_pngcmp
  if [ ! -f "$ROOPL_GRAPH" ]; then
    echo "e2e: $name ($mode) left no picture ($stem.png expected)" >&2
    failed=1
  elif ! "$pngcmp" "$stem.png" "$ROOPL_GRAPH" >&2; then
    echo "e2e: the picture of $name ($mode) differs from $stem.png" >&2
    failed=1
  fi
fi
if [ "$failed" != 0 ]; then
  echo "--- stderr of $name:" >&2
  head -c 4000 "$work/stderr" >&2
fi
exit "$failed"
