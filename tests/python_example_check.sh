#!/usr/bin/env bash
# The example implementation in another language (examples/python/quartic_well.py),
# checked as a maintainer would in their CI.
#   python_example_check.sh passes QWELL SOURCE_DIR   its rows and envelope pass qwell check
#                                                     (the envelope's JUnit report: 1005 test cases)
#   python_example_check.sh perturbed QWELL SOURCE_DIR a perturbed beta row fails it
set -euo pipefail
mode="$1" qwell="$2" source="$3"
example="$source/examples/python/quartic_well.py"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
case "$mode" in
  passes)
    python3 "$example" rows > "$out/rows.csv"
    python3 "$example" envelope > "$out/envelope.csv"
    "$qwell" check "$out/rows.csv" --digits 12
    "$qwell" check "$out/envelope.csv" --digits 12 --format junit > "$out/junit.xml"
    python3 -c 'import sys, xml.etree.ElementTree as E
n = len(list(E.parse(sys.argv[1]).getroot().iter("testcase")))
sys.exit(0 if n == 1005 else 1)' "$out/junit.xml"
    ;;
  perturbed)
    python3 "$example" rows | sed 's/^beta,0.78689/beta,0.78699/' > "$out/rows.csv"
    if "$qwell" check "$out/rows.csv" --digits 12 > /dev/null; then exit 1; fi
    ;;
  *) echo "usage: python_example_check.sh passes|perturbed QWELL SOURCE_DIR" >&2; exit 2 ;;
esac
