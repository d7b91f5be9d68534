#!/usr/bin/env bash
# Builds the fuzz target with clang and runs it for a bounded time on a copy
# of the committed corpus. Usage: fuzz_smoke.sh SOURCE_DIR BUILD_DIR [SECONDS]
set -euo pipefail
source="$1" build="$2" seconds="${3:-20}"
cmake -S "$source/tests/fuzz" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo > /dev/null
cmake --build "$build" -j2 > /dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$source/tests/fuzz/corpus" "$work/corpus"
"$build/fuzz_check_input" "$work/corpus" -max_total_time="$seconds" -timeout=5 -rss_limit_mb=1024 -max_len=4096 \
  -print_final_stats=1 2>&1 | tail -n 12
