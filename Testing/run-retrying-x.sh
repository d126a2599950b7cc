#!/usr/bin/env bash
# Runs a test program that renders (pvpython, pvbatch, VTK C++); when it aborts because
# it could not open its X display ("bad X server connection"), waits and runs it again,
# up to three attempts. Under xvfb-run on the 2-core CI machine this hit about one
# ParaView test per full ctest run (a different one each time, the X tests already one
# at a time under RESOURCE_LOCK x_display), and each passed alone. Every other failure
# is returned on the first attempt.
set -u
log=$(mktemp)
trap 'rm -f "$log"' EXIT
status=0
for attempt in 1 2 3; do
  "$@" > >(tee "$log") 2>&1
  status=$?
  wait # for tee to finish writing the log
  if [ "$status" -eq 0 ] || ! grep -q 'bad X server connection' "$log"; then
    exit "$status"
  fi
  echo "run-retrying-x: attempt $attempt of 3 could not open the X display ${DISPLAY:-unset}" >&2
  [ "$attempt" -lt 3 ] && sleep 5
done
exit "$status"
