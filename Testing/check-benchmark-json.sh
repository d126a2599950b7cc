#!/usr/bin/env bash
# Runs a benchmark program (its arguments follow) and fails unless it exits 0 and prints
# one valid JSON object, with no NaN or Infinity, which JSON has not. A format check only:
# its timings are not looked at (benchmarks are never pass/fail on speed). Exits 77
# (ctest: skipped) when an argument after --cgal-data names no folder.
set -euo pipefail
args=("$@")
for ((k = 1; k + 1 < ${#args[@]}; ++k)); do
  if [ "${args[k]}" = --cgal-data ] && [ ! -d "${args[k + 1]}" ]; then
    echo "skipped: no libcgal-demo data at ${args[k + 1]} (see scripts/fetch-cgal-data.sh)"
    exit 77
  fi
done
out=$(mktemp)
trap 'rm -f "$out"' EXIT
"$@" > "$out"
python3 -c '
import json, sys
def refuse(name):
    raise ValueError("%s is not JSON" % name)
with open(sys.argv[1]) as f:
    value = json.load(f, parse_constant=refuse)
if not isinstance(value, dict):
    sys.exit("the output is not one JSON object")
print("valid JSON, %d top-level keys" % len(value))
' "$out"
