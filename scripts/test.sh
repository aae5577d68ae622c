#!/usr/bin/env bash
# Fresh Debian 12 to a tested gazed: installs the packages, builds, and runs the whole
# test suite with ctest. Prints how long each stage took.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${GAZED_BUILD_DIR:-build}
stage() { local start=$SECONDS; "$@"; echo "test.sh: '$*' took $((SECONDS - start)) s"; }
stage scripts/install-deps.sh
# RelWithDebInfo's code without its debug info (-g does not change what GCC generates):
# the tests run the same binaries, built about a fifth faster.
stage scripts/build.sh -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -DNDEBUG"
export MESA_SHADER_CACHE_DIR="$PWD/$build_dir/mesa-shader-cache"
cd "$build_dir"
stage ctest --output-on-failure -j "$(nproc)" --timeout 300
