#!/usr/bin/env bash
# Runs a test program that renders (pvpython, pvbatch, VTK C++). When it aborts because
# it could not open its X display ("bad X server connection"), runs it again on an X
# server of its own (xvfb-run -a), up to five more attempts, 2 s apart. Every other
# failure is returned on the first attempt.
# Why: opening the display fails now and then whatever the test does. A pvbatch script
# that only shows one sphere aborted so in 2 of 8 runs, each on a fresh xvfb-run -a
# server, and under pvpython in 1 of 8 runs on one long-lived Xvfb with nothing else
# running; the server logs nothing. With three attempts, all three of
# pvbatch.test_graph_geodesics failed in one fresh-clone CI run (of 05e995b). The cause
# is not found.
set -u
log=$(mktemp)
trap 'rm -f "$log"' EXIT
status=0
attempts=6
for attempt in $(seq 1 "$attempts"); do
  if [ "$attempt" -eq 1 ]; then
    "$@" > >(tee "$log") 2>&1
  else
    sleep 2
    xvfb-run -a -s "-screen 0 1280x1024x24" "$@" > >(tee "$log") 2>&1
  fi
  status=$?
  wait # for tee to finish writing the log
  if [ "$status" -eq 0 ] || ! grep -q 'bad X server connection' "$log"; then
    exit "$status"
  fi
  echo "run-retrying-x: attempt $attempt of $attempts could not open its X display" >&2
done
exit "$status"
