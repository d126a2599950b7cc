#!/usr/bin/env bash
# Runs a benchmark program (its path and arguments follow) and fails unless it exits 0
# and prints one valid JSON object, with no NaN or Infinity, which JSON has not. A format
# check only: its timings are not looked at (benchmarks are never pass/fail on speed).
# With --cgal-data first, the program is also given --cgal-data "$SURFELKIT_CGAL_DATA",
# and the check exits 77 (ctest: skipped) when that variable is not set, as the other
# tests on real data do. SURFELKIT_PYTHON3 names the interpreter (default python3).
set -euo pipefail
cgal=()
if [ "${1:-}" = --cgal-data ]; then
  shift
  if [ -z "${SURFELKIT_CGAL_DATA:-}" ]; then
    echo "skipped: SURFELKIT_CGAL_DATA is not set (see scripts/fetch-cgal-data.sh)"
    exit 77
  fi
  [ -d "$SURFELKIT_CGAL_DATA" ] || { echo "SURFELKIT_CGAL_DATA=$SURFELKIT_CGAL_DATA is not a folder" >&2; exit 1; }
  cgal=(--cgal-data "$SURFELKIT_CGAL_DATA")
fi
out=$(mktemp)
trap 'rm -f "$out"' EXIT
"$@" "${cgal[@]}" > "$out"
"${SURFELKIT_PYTHON3:-python3}" -c '
import json, sys
def refuse(name):
    raise ValueError("%s is not JSON" % name)
with open(sys.argv[1]) as f:
    value = json.load(f, parse_constant=refuse)
if not isinstance(value, dict):
    sys.exit("the output is not one JSON object")
print("valid JSON, %d top-level keys" % len(value))
' "$out"
