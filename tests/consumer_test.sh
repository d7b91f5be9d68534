#!/usr/bin/env bash
# Installs qwell from BUILD into a scratch prefix, builds tests/consumer
# against it with find_package(qwell), and checks that it runs.
set -euo pipefail
build="$1" source="$2"
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" > /dev/null
cmake -S "$source/tests/consumer" -B "$prefix/consumer-build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$prefix/consumer-build" > /dev/null
value=$("$prefix/consumer-build/consumer")
echo "consumer printed beta = $value"
[ "${value:0:10}" = "$("$build/qwell" eval beta --digits 30 --format json | python3 -c 'import json,sys; print(json.load(sys.stdin)["value"])' | cut -c1-10)" ]
