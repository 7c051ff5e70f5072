#!/usr/bin/env bash
# The main job: build, then run a SIL mission (default: the paper's collapsed room).
#   toolchain/run_mission.sh [config/missions/NAME.yaml] [snbv_sil options...]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
mission=${1:-config/missions/collapsed_room.yaml}
shift || true

toolchain/setup.sh
export CCACHE_BASEDIR="$PWD"
export CCACHE_NOHASHDIR=1
cmake --preset default >/dev/null
cmake --build --preset default -j "$(nproc)" --target snbv_sil snbv_onboard
name=$(basename "$mission" .yaml)
exec build/default/sim_hil/snbv_sil mission --mission "$mission" --out "results/$name" "$@"
