#!/usr/bin/env bash
# Configures and builds gazed in build/ (or $GAZED_BUILD_DIR) with every core. Arguments
# go to the configure step (e.g. -DCMAKE_CXX_FLAGS_RELWITHDEBINFO=...).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${GAZED_BUILD_DIR:-build}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE:-RelWithDebInfo} "$@"
cmake --build "$build_dir" -j "$(nproc)"
