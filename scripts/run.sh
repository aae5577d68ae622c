#!/usr/bin/env bash
# Fresh Debian 12 to a running gazed: installs the packages, builds, and starts the
# service on its embedded default. Arguments go to gazed (e.g. --config FILE), except
# --viewer, which starts gazeview beside it (on gazed's default address and domain;
# GAZEVIEW_ARGS adds its flags) and serves the page at http://127.0.0.1:8080/.
set -euo pipefail
cd "$(dirname "$0")/.."
viewer=0
gazed_args=()
for arg in "$@"; do
  if [ "$arg" = --viewer ]; then viewer=1; else gazed_args+=("$arg"); fi
done
scripts/install-deps.sh
scripts/build.sh
build="${GAZED_BUILD_DIR:-build}"
if [ "$viewer" = 0 ]; then exec "$build/service/gazed" "${gazed_args[@]}"; fi

"$build/service/gazed" "${gazed_args[@]}" &
gazed_pid=$!
trap 'kill -TERM "$gazed_pid" 2>/dev/null; wait "$gazed_pid"' EXIT
for _ in $(seq 100); do  # up to 20 s for gazed to serve
  "$build/clients/gazectl" health >/dev/null 2>&1 && break
  kill -0 "$gazed_pid" 2>/dev/null || exit 1
  sleep 0.2
done
# shellcheck disable=SC2086  # GAZEVIEW_ARGS is a list of flags
"$build/clients/gazeview" ${GAZEVIEW_ARGS:-}
