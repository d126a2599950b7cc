#!/usr/bin/env bash
# Runs a test program that renders (pvpython, pvbatch, VTK C++). When it aborts because
# it could not open its X display ("bad X server connection"), runs it again on an X
# server of its own (xvfb-run -a), up to two more attempts. Every other failure is
# returned on the first attempt.
# Why: under the suite's shared Xvfb on the 2-core CI machine, one ParaView test aborted
# so in 4 of 8 full ctest runs (the X tests already one at a time under RESOURCE_LOCK
# x_display), once on all three attempts 5 s apart on the same shared server, while the
# same test passed 12 of 12 times alone; the cause is not found.
set -u
log=$(mktemp)
trap 'rm -f "$log"' EXIT
status=0
for attempt in 1 2 3; do
  if [ "$attempt" -eq 1 ]; then
    "$@" > >(tee "$log") 2>&1
  else
    xvfb-run -a -s "-screen 0 1280x1024x24" "$@" > >(tee "$log") 2>&1
  fi
  status=$?
  wait # for tee to finish writing the log
  if [ "$status" -eq 0 ] || ! grep -q 'bad X server connection' "$log"; then
    exit "$status"
  fi
  echo "run-retrying-x: attempt $attempt of 3 could not open the X display ${DISPLAY:-unset}" >&2
done
exit "$status"
