#!/usr/bin/env bash
# Runs a test command under a fresh virtual X server: xvfb-run on a randomly chosen display (not
# -a, whose pick of the first free display races with any other Xvfb being started). When the X
# server itself fails -- Xvfb does not start, or the client cannot connect -- the attempt is
# repeated on another display after a pause (under load a server can fail several times in a
# row: three attempts within 3 s all failed once while two builds ran), at most five times; a
# failure of the test itself is never retried.
# The server runs with -noreset: by default an X server resets when its last client leaves, and
# a test that closes one window and opens the next (each vtkRenderWindow is a client) can
# connect during the reset and be hung up on. Under load that raced often: Filters.
# ScanlineSelection (21 windows in turn) lost its connection in about 5 of 16 runs beside two
# busy loops, with every retry, and in none of 14 with -noreset.
#   scripts/xvfb-test.sh [-s "Xvfb options"] COMMAND [ARGS...]
set -uo pipefail
server_args="-screen 0 1280x1024x24"
if [ "${1:-}" = "-s" ]; then
  server_args=$2
  shift 2
fi
server_args="$server_args -noreset"
log=$(mktemp)
trap 'rm -f "$log"' EXIT
for attempt in 1 2 3 4 5; do
  display=$((100 + RANDOM % 800))
  xvfb-run -n "$display" -s "$server_args" "$@" > "$log" 2>&1
  status=$?
  cat "$log"
  if [ $status -eq 0 ] ||
    ! grep -q -E "bad X server connection|Xvfb failed to start|cannot open display" "$log"; then
    exit $status
  fi
  echo "xvfb-test: the X server failed on display :$display (attempt $attempt); retrying" >&2
  sleep "$attempt"
done
exit $status
