#!/usr/bin/env bash
# Fuzzes every gaze.v1 request message through gazed's validation (tests/fuzz) with clang's
# libFuzzer and AddressSanitizer/UndefinedBehaviorSanitizer, for SECONDS (default 600),
# starting from the kept corpus; then merges the inputs that found new code into it.
#
#   scripts/fuzz.sh [SECONDS]        needs Debian's clang (apt-get install clang)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-600}
build=${GAZED_FUZZ_BUILD:-$root/build-fuzz}
corpus=$root/tests/fuzz/corpus/request
flags="-fsanitize=address,undefined -fsanitize=fuzzer-no-link -fno-omit-frame-pointer"
cmake -S "$root" -B "$build" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGAZED_LIBFUZZER=ON -DGAZED_WERROR=OFF \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" > /dev/null
cmake --build "$build" -j2 --target request_fuzzer
found=$(mktemp -d)
trap 'rm -rf "$found"' EXIT
# Leaks at exit, and Fast DDS 2.9 deleting its statistics writer by the wrong type as it
# shuts down, are the libraries' own: not what this looks for.
export ASAN_OPTIONS=detect_leaks=0:new_delete_type_mismatch=0 MESA_SHADER_CACHE_DIR="$build/mesa_shader_cache"
status=0
"$build/tests/request_fuzzer" -max_total_time="$seconds" -timeout=30 -print_final_stats=1 \
  -artifact_prefix="$build/" "$found" "$corpus" || status=$?
"$build/tests/request_fuzzer" -merge=1 "$corpus" "$found" || true  # keep what found new code
echo "corpus: $(ls "$corpus" | wc -l) inputs in $corpus; a failing input is saved in $build/ as crash-*"
exit $status
