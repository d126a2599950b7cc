#!/usr/bin/env bash
# Runs a test program that renders (pvpython, pvbatch, VTK C++). When it aborts because
# it could not open its X display ("bad X server connection"), runs it again on an X
# server of its own (xvfb-run -a), up to five more attempts, 2 s apart. Every other
# failure is returned on the first attempt.
# Why: an X server resets when its last client disconnects, and a connection opened
# during the reset is dropped. ParaView opens the display twice at start-up (a probe for
# OpenGL, then the window), and with the test the only client the second open can meet
# the reset: XOpenDisplay failed with errno 104, connection reset by peer (seen with an
# LD_PRELOAD shim). A pvbatch script that only shows one sphere failed so in 6 of 24 runs
# on a default Xvfb, in 0 of 24 on one started with -noreset. scripts/test.sh now starts
# the suite's server with -noreset, and so do the retries here; the retries stay for
# whatever else drops a connection.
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
    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "$@" > >(tee "$log") 2>&1
  fi
  status=$?
  wait # for tee to finish writing the log
  if [ "$status" -eq 0 ] || ! grep -q 'bad X server connection' "$log"; then
    exit "$status"
  fi
  echo "run-retrying-x: attempt $attempt of $attempts could not open its X display" >&2
done
exit "$status"
