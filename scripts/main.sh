#!/usr/bin/env bash
# README command 1: install, build, run qwell's main job.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$here/scripts/build.sh"
"$here/build/qwell" verify "$@"
